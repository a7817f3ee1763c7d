#pragma once
/// @file bench_config.h
/// The matrix of `sotp bench CONFIG.yaml`: problems x transcriptions x solvers x mesh sizes (or
/// mesh-refinement tolerances), read and validated before anything runs (docs/framework.md,
/// "sotp bench").

#include <filesystem>
#include <string>
#include <vector>

#include "cli/problem_source.h"
#include "cli/transcription_choice.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/solver.h"
#include "sotp/transcription/mesh_refinement.h"
#include "sotp/transcription/solution.h"

namespace sotp::cli {

class Config;

struct BenchSolver {
  std::string label;  ///< `label:` or the name
  std::string name;   ///< registry name
  SolverOptions options;
};

struct BenchProblem {
  ProblemSpec spec;
  examples::BuiltinProblem problem;
};

struct BenchConfig {
  std::vector<BenchProblem> problems;
  std::vector<TranscriptionChoice> transcriptions;
  std::vector<BenchSolver> solvers;
  /// Mesh axis: uniform interval counts, or (when refinement_tolerances is not empty) the
  /// tolerances of mesh refinement started from refinement_intervals.
  std::vector<int> intervals;
  std::vector<double> refinement_tolerances;
  int refinement_intervals = 10;
  int refinement_max_iterations = 10;
  /// mesh_refinement.method: default (hp for radau, h for the others), h, or hp (radau only).
  RefinementMethod refinement_method = RefinementMethod::kDefault;
  /// Reference objective: "auto" uses the problem's known optimum when it has one and a fine-mesh
  /// solve otherwise; "fine-mesh" always solves on the fine mesh.
  std::string reference = "auto";
  int reference_intervals = 0;  ///< fine mesh; 0 = 8 x the largest mesh of the axis
  TranscriptionChoice reference_transcription;
  std::string reference_solver = "ipopt";
  double cell_time_limit_s = 60.0;  ///< per solve, unless a solver's options set their own

  int cells() const;
  bool refinement_axis() const { return !refinement_tolerances.empty(); }
};

/// Reads and validates the matrix; relative plugin paths are taken against `base_dir`.
/// @throws sotp::InputError naming the key (e.g. "transcriptions[2]") and the value.
BenchConfig LoadBenchConfig(const Config& cfg, const std::filesystem::path& base_dir);

}  // namespace sotp::cli
