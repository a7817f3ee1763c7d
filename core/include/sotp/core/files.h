#pragma once
/// @file files.h
/// Input files named by the user (configs, CSV paths, URDF and DH YAML models, plugins): a
/// directory or a device where a file is expected is named as such, rather than read as an
/// empty document or handed to dlopen.

#include <filesystem>
#include <string>

namespace sotp {

/// Why `path` cannot be read as a file: "is a directory", "is not a regular file (a device,
/// socket or pipe)", or "" when it is a regular file or does not exist (the caller's own open
/// reports that).
inline std::string IrregularFileReason(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st)) return "is a directory";
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    return "is not a regular file (a device, socket or pipe)";
  }
  return "";
}

}  // namespace sotp
