#include "cli/budget.h"

#include <cmath>

#include "cli/output.h"
#include "sotp/core/errors.h"

namespace sotp::cli {
namespace {

// Points with their own x and u per mesh interval.
double PointsPerInterval(TranscriptionKind kind, int degree) {
  switch (kind) {
    case TranscriptionKind::kTrapezoidal: return 1;
    case TranscriptionKind::kHermiteSimpson:
    case TranscriptionKind::kHermiteSimpsonCompressed: return 2;
    case TranscriptionKind::kRadau: return degree > 0 ? degree : kDefaultRadauDegree;
  }
  return 2;
}

}  // namespace

double OcpVariables(const Problem& problem, TranscriptionKind kind, int degree, int intervals) {
  double variables = 0;
  for (const Phase& ph : problem.phases) {
    variables +=
        (intervals + 1.0) * PointsPerInterval(kind, degree) * (static_cast<double>(ph.nx) + ph.nu) +
        ph.np;
  }
  return variables;
}

void CheckNlpBudget(const std::string& key, double value, double variables,
                    const std::string& what) {
  const double bytes = variables * kBytesPerVariable;
  if (bytes <= kMaxNlpBytes) return;
  throw InputError(key + " = " + MessageNumber(value, 6) + ": " + what + " would have about " +
                   MessageNumber(variables, 3) + " variables (estimated " +
                   MessageNumber(bytes / 1e9, 3) + " GB at " + MessageNumber(kBytesPerVariable, 4) +
                   " bytes each, above the cap of " + MessageNumber(kMaxNlpBytes / 1e9, 3) +
                   " GB; README.md, Resource budgets)");
}

std::string SampleBudgetMessage(const std::string& key, double value, double duration_s,
                                double samples) {
  if (std::isfinite(samples) && samples <= kMaxSamples) return "";
  return key + " = " + MessageNumber(value, 6) + ": the " + MessageNumber(duration_s, 6) +
         " s trajectory would need " + MessageNumber(samples, 3) + " samples, above the cap of " +
         MessageNumber(kMaxSamples, 3) + " (README.md, Resource budgets)";
}

double LoadTimeBudget(const Config& cfg, std::optional<double> flag) {
  if (flag) {
    if (!(*flag > 0)) {
      throw InputError("--max-time: must be a positive number of seconds, got " +
                       FormatNumber(*flag));
    }
    return *flag;
  }
  const double v = cfg.GetDouble("time_budget_s", kDefaultTimeBudgetS);
  if (!(v > 0)) {
    throw InputError("time_budget_s: must be a positive number of seconds (or none), got " +
                     FormatNumber(v));
  }
  return v;
}

}  // namespace sotp::cli
