// SolverOptions: validation, string conversions and parsing from a string map.

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "internal/option_parsing.h"
#include "sotp/core/errors.h"
#include "sotp/solvers/solver.h"

namespace sotp {
namespace {

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string FormatNumber(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

InputError BadValue(const std::string& key, const std::string& value, const std::string& want) {
  return InputError("solver option " + Quote(key) + ": invalid value " + Quote(value) +
                    " (expected " + want + ")");
}

}  // namespace

namespace internal {

bool ParseDouble(const std::string& text, double* value) {
  const std::string s = Trim(text);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || std::isnan(v)) return false;
  *value = v;
  return true;
}

bool ParseInt(const std::string& text, int* value) {
  const std::string s = Trim(text);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max()) {
    return false;
  }
  *value = static_cast<int>(v);
  return true;
}

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

namespace {
// Levenshtein distance (insertions, deletions, substitutions of one character each).
int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string SimilarNames(const std::string& key, const std::vector<std::string>& known) {
  std::vector<std::pair<int, std::string>> hits;
  for (const std::string& name : known) {
    const int d = EditDistance(key, name);
    const bool stem = key.size() >= 4 && name.compare(0, 4, key, 0, 4) == 0;
    if (d <= 3 || stem) hits.emplace_back(stem ? std::min(d, 3) : d, name);
  }
  std::stable_sort(hits.begin(), hits.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (hits.empty()) return "";
  std::string s = "; similar options: ";
  for (size_t i = 0; i < hits.size() && i < 3; ++i) s += (i ? ", " : "") + hits[i].second;
  return s;
}

}  // namespace internal

std::string ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved: return "solved";
    case SolveStatus::kAcceptable: return "acceptable";
    case SolveStatus::kMaxIterations: return "max-iterations";
    case SolveStatus::kMaxTime: return "max-time";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kEvaluationError: return "evaluation-error";
    case SolveStatus::kFailed: return "failed";
    case SolveStatus::kNotAvailable: return "not-available";
  }
  return "unknown";
}

bool ParseSolveStatus(const std::string& name, SolveStatus* status) {
  for (SolveStatus s :
       {SolveStatus::kSolved, SolveStatus::kAcceptable, SolveStatus::kMaxIterations,
        SolveStatus::kMaxTime, SolveStatus::kInfeasible, SolveStatus::kEvaluationError,
        SolveStatus::kFailed, SolveStatus::kNotAvailable}) {
    if (ToString(s) == name) {
      *status = s;
      return true;
    }
  }
  return false;
}

SolverOptions WithDeadline(const SolverOptions& options, double budget_s,
                           std::chrono::steady_clock::time_point start) {
  SolverOptions o = options;
  const double used =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.max_wall_time_s = std::min(options.max_wall_time_s, std::max(1e-3, budget_s - used));
  return o;
}

std::string ToString(SolverOptions::Hessian hessian) {
  return hessian == SolverOptions::Hessian::kExact ? "exact" : "limited-memory";
}

bool ParseHessian(const std::string& name, SolverOptions::Hessian* hessian) {
  if (name == "exact") {
    *hessian = SolverOptions::Hessian::kExact;
  } else if (name == "limited-memory") {
    *hessian = SolverOptions::Hessian::kLimitedMemory;
  } else {
    return false;
  }
  return true;
}

std::string SolverOptions::Validate() const {
  if (max_iterations < 0) {
    return "solver option 'max_iterations': " + std::to_string(max_iterations) +
           " is negative (expected an integer >= 0)";
  }
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    return "solver option 'tolerance': " + FormatNumber(tolerance) +
           " is not a positive finite number";
  }
  if (!(constraint_tolerance > 0.0) || !std::isfinite(constraint_tolerance)) {
    return "solver option 'constraint_tolerance': " + FormatNumber(constraint_tolerance) +
           " is not a positive finite number";
  }
  if (verbosity < 0) {
    return "solver option 'verbosity': " + std::to_string(verbosity) +
           " is negative (expected 0, 1 or 2)";
  }
  if (!(max_wall_time_s > 0.0)) {
    return "solver option 'max_wall_time_s': " + FormatNumber(max_wall_time_s) +
           " is not positive (use inf for no limit)";
  }
  for (const auto& [key, value] : backend_options) {
    if (internal::Trim(key).empty()) {
      return "solver backend option with value '" + value + "' has an empty key";
    }
  }
  return "";
}

SolverOptions SolverOptionsFromMap(const std::vector<std::pair<std::string, std::string>>& kv) {
  SolverOptions options;
  for (const auto& [raw_key, value] : kv) {
    const std::string key = internal::Trim(raw_key);
    if (key == "max_iterations") {
      if (!internal::ParseInt(value, &options.max_iterations) || options.max_iterations < 0) {
        throw BadValue(key, value, "an integer >= 0");
      }
    } else if (key == "tolerance") {
      if (!internal::ParseDouble(value, &options.tolerance) || !(options.tolerance > 0.0) ||
          !std::isfinite(options.tolerance)) {
        throw BadValue(key, value, "a positive number");
      }
    } else if (key == "constraint_tolerance") {
      if (!internal::ParseDouble(value, &options.constraint_tolerance) ||
          !(options.constraint_tolerance > 0.0) || !std::isfinite(options.constraint_tolerance)) {
        throw BadValue(key, value, "a positive number");
      }
    } else if (key == "verbosity") {
      if (!internal::ParseInt(value, &options.verbosity) || options.verbosity < 0) {
        throw BadValue(key, value, "an integer >= 0");
      }
    } else if (key == "hessian") {
      if (!ParseHessian(internal::Trim(value), &options.hessian)) {
        throw BadValue(key, value, "exact or limited-memory");
      }
    } else if (key == "max_wall_time_s") {
      const std::string v = internal::Trim(value);
      if (v == "inf" || v == "infinity" || v == "none") {
        options.max_wall_time_s = std::numeric_limits<double>::infinity();
      } else if (!internal::ParseDouble(v, &options.max_wall_time_s) ||
                 !(options.max_wall_time_s > 0.0)) {
        throw BadValue(key, value, "a positive number of seconds, or inf");
      }
    } else if (key.empty()) {
      throw InputError("solver options: empty key (value " + Quote(value) + ")");
    } else {
      options.backend_options.emplace_back(key, internal::Trim(value));
    }
  }
  return options;
}

}  // namespace sotp
