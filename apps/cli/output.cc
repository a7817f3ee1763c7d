#include "cli/output.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "sotp/core/errors.h"

namespace sotp::cli {

void OutputDir::Create() const {
  std::error_code ec;
  std::filesystem::create_directories(path_, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory '" + path_ + "': " + ec.message());
}

void OutputDir::Write(const std::string& name, const std::string& content) const {
  Create();
  const std::string final_path = File(name);
  const std::string tmp = path_ + "/." + name + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write '" + tmp + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, final_path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename into '" + final_path + "': " + ec.message());
  }
}

void OutputDir::CheckWritable(const std::string& flag) const {
  namespace fs = std::filesystem;
  const std::string what = flag + " '" + path_ + "'";
  if (path_.empty()) throw InputError(flag + ": an empty output directory name");
  std::error_code ec;
  // The missing directories, deepest first, and the nearest ancestor that exists.
  std::vector<fs::path> missing;
  fs::path existing = fs::absolute(path_, ec).lexically_normal();
  if (ec) throw InputError(what + ": " + ec.message());
  while (!fs::exists(fs::status(existing, ec))) {
    missing.push_back(existing);
    if (!existing.has_relative_path()) break;
    existing = existing.parent_path();
  }
  if (!fs::is_directory(fs::status(existing, ec))) {
    throw InputError(what + (missing.empty() ? ": exists and is not a directory"
                                             : ": lies under '" + existing.string() +
                                                   "', which is not a directory"));
  }
  fs::create_directories(path_, ec);
  if (ec) throw InputError(what + ": cannot create the output directory: " + ec.message());
  const fs::path probe = fs::path(path_) / (".sotp-probe." + std::to_string(::getpid()));
  bool writable = false;
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    out << "probe\n";
    out.flush();
    writable = static_cast<bool>(out);
  }
  fs::remove(probe, ec);
  for (const fs::path& dir : missing) fs::remove(dir, ec);  // empty again: deepest first
  if (!writable) throw InputError(what + ": the output directory is not writable");
}

std::string FormatNumber(double v) { return MessageNumber(v, 12); }

nlohmann::json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(FormatNumber(v));
}

}  // namespace sotp::cli
