#include "ipopt_options.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>

#include "internal/option_parsing.h"
#include "sotp/core/errors.h"

namespace sotp::internal {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string Prefix(const std::string& key, const std::string& value) {
  return "Ipopt option '" + key + "' = '" + value + "': ";
}

std::string Number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A few registered names that look like `key`, to make a typo easy to fix.
std::string Suggestions(Ipopt::RegisteredOptions& registered, const std::string& key) {
  const std::string lower = Lower(key);
  const std::string stem = lower.substr(0, std::min<size_t>(4, lower.size()));
  std::vector<std::string> hits;
  for (const auto& [name, option] : registered.RegisteredOptionsList()) {
    (void)option;
    const std::string n = Lower(name);
    if (n.find(lower) != std::string::npos || lower.find(n) != std::string::npos ||
        (stem.size() == 4 && n.compare(0, 4, stem) == 0)) {
      hits.push_back(name);
    }
    if (hits.size() == 6) break;
  }
  if (hits.empty()) return "";
  std::string s = "; similar options: ";
  for (size_t i = 0; i < hits.size(); ++i) s += (i ? ", " : "") + hits[i];
  return s;
}

std::string Bounds(const Ipopt::RegisteredOption& option, bool integer) {
  std::string lo = "-inf", hi = "+inf", lo_bracket = "[", hi_bracket = "]";
  if (option.HasLower()) {
    lo = integer ? std::to_string(option.LowerInteger()) : Number(option.LowerNumber());
    if (!integer && option.LowerStrict()) lo_bracket = "(";
  }
  if (option.HasUpper()) {
    hi = integer ? std::to_string(option.UpperInteger()) : Number(option.UpperNumber());
    if (!integer && option.UpperStrict()) hi_bracket = ")";
  }
  return lo_bracket + lo + ", " + hi + hi_bracket;
}

// Ipopt opens its output_file in Initialize and then fails without saying why: check that
// the file can be opened for appending (removing it again if this made it).
void CheckOutputFile(const std::string& key, const std::string& file) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(file, ec);
  // A FIFO would block the probe (and Ipopt) until a reader appears (/dev/null is fine).
  const auto type = std::filesystem::status(file, ec).type();
  if (type == std::filesystem::file_type::directory) {
    throw InputError(Prefix(key, file) + "is a directory, expected a file name");
  }
  if (type == std::filesystem::file_type::fifo || type == std::filesystem::file_type::socket) {
    throw InputError(Prefix(key, file) + "is a pipe or socket, expected a file name");
  }
  std::FILE* f = std::fopen(file.c_str(), "a");
  if (!f) {
    throw InputError(Prefix(key, file) + "cannot be opened for writing (" + std::strerror(errno) +
                     ")");
  }
  std::fclose(f);
  if (!existed) std::filesystem::remove(file, ec);
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& UnavailableIpoptSettings() {
  static const std::vector<std::pair<std::string, std::string>> kSettings = {
      {"linear_solver", "ma27"},         {"linear_solver", "ma57"},
      {"linear_solver", "ma77"},         {"linear_solver", "ma86"},
      {"linear_solver", "ma97"},         {"linear_solver", "pardiso"},
      {"linear_solver", "wsmp"},         {"linear_solver", "custom"},
      {"linear_system_scaling", "mc19"}, {"nlp_scaling_method", "equilibration-based"},
      {"dependency_detector", "ma28"},   {"dependency_detector", "wsmp"},
  };
  return kSettings;
}

void CheckIpoptOption(Ipopt::RegisteredOptions& registered, const std::string& key,
                      const std::string& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = registered.GetOption(key);
  if (!Ipopt::IsValid(option)) {
    throw InputError("unknown Ipopt option '" + key + "' (value '" + value + "')" +
                     Suggestions(registered, key));
  }
  if (key == "option_file_name") {
    // Options read from a file would bypass these checks (an HSL linear_solver there can abort
    // the process); sotp never reads ipopt.opt either.
    throw InputError(Prefix(key, value) + "not supported: give the options in the solver's "
                                          "options map instead, where they are checked");
  }
  if (key == "nlp_scaling_method" && Lower(Trim(value)) == "user-scaling") {
    throw InputError(Prefix(key, value) +
                     "sotp's NLPs provide no user scaling factors, so "
                     "Ipopt refuses it at the solve (status -12); use gradient-based or none");
  }
  if (key == "output_file") CheckOutputFile(key, Trim(value));
  switch (option->Type()) {
    case Ipopt::OT_String: {
      if (!option->IsValidStringSetting(Trim(value))) {
        std::string valid;
        for (const auto& entry : option->GetValidStrings()) {
          valid += (valid.empty() ? "" : ", ") + entry.value_;
        }
        throw InputError(Prefix(key, value) + "not a valid setting (valid: " + valid + ")");
      }
      const std::string lower = Lower(Trim(value));
      for (const auto& [k, v] : UnavailableIpoptSettings()) {
        if (k == key && v == lower) {
          throw InputError(Prefix(key, value) +
                           "needs a linear-algebra library (HSL, Pardiso or WSMP) that this "
                           "Ipopt build does not contain; only MUMPS is built in, and loading a "
                           "missing library at run time can abort the process");
        }
      }
      break;
    }
    case Ipopt::OT_Number: {
      double v = 0.0;
      if (!ParseDouble(value, &v)) throw InputError(Prefix(key, value) + "not a number");
      if (!option->IsValidNumberSetting(v)) {
        throw InputError(Prefix(key, value) + "out of range " + Bounds(*option, false));
      }
      break;
    }
    case Ipopt::OT_Integer: {
      int v = 0;
      if (!ParseInt(value, &v)) throw InputError(Prefix(key, value) + "not an integer");
      if (!option->IsValidIntegerSetting(v)) {
        throw InputError(Prefix(key, value) + "out of range " + Bounds(*option, true));
      }
      break;
    }
    default: throw InputError(Prefix(key, value) + "option of unknown type");
  }
}

bool ApplyIpoptOption(Ipopt::IpoptApplication& app, const std::string& key,
                      const std::string& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app.RegOptions()->GetOption(key);
  if (!Ipopt::IsValid(option)) return false;
  switch (option->Type()) {
    case Ipopt::OT_String: return app.Options()->SetStringValue(key, Trim(value));
    case Ipopt::OT_Number: {
      double v = 0.0;
      return ParseDouble(value, &v) && app.Options()->SetNumericValue(key, v);
    }
    case Ipopt::OT_Integer: {
      int v = 0;
      return ParseInt(value, &v) && app.Options()->SetIntegerValue(key, v);
    }
    default: return false;
  }
}

}  // namespace sotp::internal
