#pragma once
// Model files (URDF, DH YAML, plugin .so): a directory or a device where a file is expected is
// named as such, rather than read as an empty document or handed to dlopen.
#include <filesystem>
#include <string>

#include "sotp/core/errors.h"

namespace sotp::models::internal {

/// @throws sotp::InputError "`kind` 'path': is a directory ..." or "... is not a regular file".
inline void RequireRegularFile(const std::string& path, const std::string& kind) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st)) {
    throw InputError(kind + " '" + path + "': is a directory, expected a file");
  }
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw InputError(kind + " '" + path + "': is not a regular file (a device, socket or pipe)");
  }
}

}  // namespace sotp::models::internal
