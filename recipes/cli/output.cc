#include "cli/output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "sotp/core/errors.h"

namespace sotp::cli {

void OutputDir::Create() const {
  std::error_code ec;
  std::filesystem::create_directories(path_, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + path_ + "': " + ec.message());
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

std::string FormatNumber(double v) { return MessageNumber(v, 12); }

}  // namespace sotp::cli
