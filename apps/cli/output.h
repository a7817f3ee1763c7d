#pragma once
/// @file output.h
/// Output files that appear whole or not at all: each file is written to a temporary name in
/// the target directory and renamed into place. The directory is created on the first write,
/// so a run that fails validation leaves nothing behind.

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace sotp::cli {

class OutputDir {
 public:
  explicit OutputDir(std::string path) : path_(std::move(path)) {}
  const std::string& path() const { return path_; }
  /// Writes `content` to path/name atomically. @throws std::runtime_error on I/O failure.
  void Write(const std::string& name, const std::string& content) const;
  /// Full path of a file in the directory.
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  /// Creates the directory (and parents) if needed.
  void Create() const;
  /// Checks, before any work, that files can be written into the directory: `flag` (the option
  /// that named it, e.g. "--out") is named in the error when the path is empty, is or lies under
  /// a file, or cannot be created or written (a read-only place, /proc). Probes by creating the
  /// missing directories and a temporary file, and removes both again, so nothing is left.
  /// @throws sotp::InputError
  void CheckWritable(const std::string& flag) const;

 private:
  std::string path_;
};

/// Formats a double for CSV/JSON with full precision ("nan"/"inf" spelled out in CSV).
std::string FormatNumber(double v);

/// A double for JSON: the number itself when finite, else its FormatNumber spelling as a string
/// ("inf", "-inf", "nan"), which JSON has no number for.
nlohmann::json JsonNumber(double v);

}  // namespace sotp::cli
