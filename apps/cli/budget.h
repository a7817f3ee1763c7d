#pragma once
/// @file budget.h
/// Resource budgets of the CLI (docs/plan.md and docs/framework.md, "Resource budgets"): every
/// size and rate a config controls is estimated against these caps before the work it sizes,
/// and refused naming the key, its value and the estimate; a run-wide wall-time budget stops
/// solves and refinement loops cleanly.

#include <optional>
#include <string>

#include "cli/config.h"
#include "sotp/core/ocp.h"
#include "sotp/transcription/solution.h"

namespace sotp::cli {

/// Estimated peak memory of one NLP at most, bytes (1.5 GB, under the 2 GB a run may use).
constexpr double kMaxNlpBytes = 1.5e9;
/// The estimate's bytes per NLP variable: peak RSS / variables of `sotp solve` on
/// brachistochrone-like problems and of the PP and TP of `sotp plan`, rounded up (measured
/// with /usr/bin/time -v, docs/framework.md "Resource budgets").
constexpr double kBytesPerVariable = 6000;
/// Samples of one sampled trajectory at most (TP limit check, output samples, servo check,
/// simulation steps): 1e6 is 1000 s at the 1 ms limit-check period.
constexpr double kMaxSamples = 1e6;
/// The servo check must see at least this many samples of the trajectory to prove anything.
constexpr double kMinServoSamples = 10;
/// Default of --max-time / time_budget_s, s (an hour: generous, but not unbounded).
constexpr double kDefaultTimeBudgetS = 3600;

/// Throws sotp::InputError when an NLP of `variables` variables is estimated above kMaxNlpBytes:
/// "<key> = <value>: <what> would have about N variables (estimated X GB, cap 1.5 GB)".
void CheckNlpBudget(const std::string& key, double value, double variables,
                    const std::string& what);

/// Estimated NLP variables of `problem` transcribed by `kind` (`degree`: Radau's, <= 0 its
/// default) on `intervals` mesh intervals per phase: every point with its own x and u (an upper
/// bound for the compressed Hermite–Simpson form, whose midpoints have u only), plus parameters.
double OcpVariables(const Problem& problem, TranscriptionKind kind, int degree, int intervals);

/// "" when `samples` (duration_s x rate) is within kMaxSamples, otherwise a message naming the
/// key, its value, the duration and the estimate.
std::string SampleBudgetMessage(const std::string& key, double value, double duration_s,
                                double samples);

/// The run's wall-time budget, s: `flag` (--max-time) when given, else the config's
/// `time_budget_s`, else kDefaultTimeBudgetS. @throws sotp::InputError naming the flag or key
/// for a value that is not a positive number (inf / none: no budget).
double LoadTimeBudget(const Config& cfg, std::optional<double> flag = std::nullopt);

}  // namespace sotp::cli
