#pragma once
// Model files (URDF, DH YAML): a directory or a device where a file is expected is named as
// such, rather than read as an empty document.
#include <string>

#include "sotp/core/errors.h"
#include "sotp/core/files.h"

namespace sotp::models::internal {

/// @throws sotp::InputError "`kind` 'path': is a directory, expected a file" (or "is not a
/// regular file ...").
inline void RequireRegularFile(const std::string& path, const std::string& kind) {
  const std::string why = IrregularFileReason(path);
  if (!why.empty()) throw InputError(kind + " '" + path + "': " + why + ", expected a file");
}

}  // namespace sotp::models::internal
