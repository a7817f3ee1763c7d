#include "cli/plot_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#ifndef SOTP_SOURCE_DIR
#define SOTP_SOURCE_DIR ""
#endif

namespace sotp::cli {
namespace {

namespace fs = std::filesystem;

std::string FindScript(const std::string& script) {
  if (script == "plot_plan.py") {
    if (const char* env = std::getenv("SOTP_PLOT_SCRIPT"); env && *env) return env;
  }
  std::vector<fs::path> candidates;
  if (!std::string(SOTP_SOURCE_DIR).empty()) {
    candidates.push_back(fs::path(SOTP_SOURCE_DIR) / "recipes/plots" / script);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / "../../recipes/plots" / script);
  for (const auto& c : candidates) {
    if (fs::exists(c, ec)) return c.lexically_normal().string();
  }
  return "";
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool RunPlotScript(const std::string& command, const std::string& script,
                   const std::vector<std::string>& args) {
  const std::string python = "/usr/bin/python3";
  const std::string path = FindScript(script);
  const std::string warning = "sotp " + command + ": warning: ";
  if (path.empty()) {
    std::cerr << warning << "plot script " << script << " not found; no plots\n";
    return false;
  }
  if (::access(python.c_str(), X_OK) != 0) {
    std::cerr << warning << python << " not found; no plots\n";
    return false;
  }
  std::cout << std::flush;
  std::string cmd = Quote(python) + " " + Quote(path);
  for (const std::string& a : args) cmd += " " + Quote(a);
  const int status = std::system(cmd.c_str());
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (rc != 0) {
    std::cerr << warning << "plotting failed (" << cmd << " exited with " << rc
              << "; is matplotlib installed?); the results are unaffected\n";
    return false;
  }
  return true;
}

}  // namespace sotp::cli
