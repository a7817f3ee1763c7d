#include "cli/bench_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "cli/budget.h"
#include "cli/config.h"
#include "cli/method_lists.h"
#include "cli/output.h"
#include "sotp/core/errors.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/mesh_refinement.h"

namespace sotp::cli {
namespace {

const std::vector<std::string> kKnownKeys = {"problems",
                                             "problems.*",
                                             "transcriptions",
                                             "transcriptions.*",
                                             "solvers",
                                             "solvers.*",
                                             "solver_options",
                                             "solver_options.*",
                                             "intervals",
                                             "intervals.*",
                                             "mesh_refinement",
                                             "mesh_refinement.tolerances",
                                             "mesh_refinement.tolerances.*",
                                             "mesh_refinement.intervals",
                                             "mesh_refinement.max_iterations",
                                             "mesh_refinement.method",
                                             "reference",
                                             "reference.source",
                                             "reference.intervals",
                                             "reference.transcription",
                                             "reference.transcription.*",
                                             "reference.solver",
                                             "cell_time_limit_s"};

// The items of a list-valued key ("all"-style words and single scalars become one item).
std::vector<YAML::Node> Items(const Config& cfg, const std::string& key) {
  const YAML::Node n = YAML::Load(cfg.Dump(key));
  std::vector<YAML::Node> items;
  if (n.IsSequence()) {
    for (const auto& item : n) items.push_back(item);
  } else if (n.IsDefined() && !n.IsNull()) {
    items.push_back(n);
  }
  return items;
}

std::string ItemKey(const std::string& key, size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

// One list item as a config of its own whose only key is "key[i]", so the usual accessors (and
// their messages) apply to it.
Config ItemConfig(const std::string& item_key, const YAML::Node& item) {
  YAML::Node wrap(YAML::NodeType::Map);
  wrap[item_key] = item;
  YAML::Emitter e;
  e << wrap;
  return Config::Parse(e.c_str(), {});
}

std::string Scalar(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) {
    YAML::Emitter e;
    e.SetMapFormat(YAML::Flow);
    e << n;
    throw InputError(key + ": expected a name, got " + std::string(e.c_str()));
  }
  return n.Scalar();
}

std::vector<BenchProblem> Problems(const Config& cfg, const std::filesystem::path& base_dir) {
  std::vector<BenchProblem> out;
  const std::vector<YAML::Node> items = Items(cfg, "problems");
  if (items.empty() || (items.size() == 1 && items[0].IsScalar() && items[0].Scalar() == "all")) {
    for (const std::string& name : examples::ProblemNames()) {
      ProblemSpec spec;
      spec.builtin = name;
      out.push_back({spec, examples::MakeProblem(name)});
    }
    return out;
  }
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string key = ItemKey("problems", i);
    const Config item = ItemConfig(key, items[i]);
    const ProblemSpec spec = ProblemSpecFromConfig(item, key, base_dir);
    out.push_back({spec, MakeProblem(spec, key)});
  }
  return out;
}

std::vector<TranscriptionChoice> Transcriptions(const Config& cfg) {
  std::vector<TranscriptionChoice> out;
  const std::vector<YAML::Node> items = Items(cfg, "transcriptions");
  if (items.empty() || (items.size() == 1 && items[0].IsScalar() && items[0].Scalar() == "all")) {
    for (const auto& [name, description] : TranscriptionList()) {
      out.push_back({ParseTranscriptionKind(name), 0});
    }
    return out;
  }
  for (size_t i = 0; i < items.size(); ++i) {
    // A name, or {name: radau, degree: K}.
    const std::string key = ItemKey("transcriptions", i);
    if (!items[i].IsMap()) Scalar(key, items[i]);
    out.push_back(ParseTranscriptionChoice(ItemConfig(key, items[i]), key, ""));
  }
  return out;
}

SolverOptions CheckedOptions(const std::string& key, const std::string& name,
                             const std::vector<std::pair<std::string, std::string>>& kv,
                             double cell_time_limit_s) {
  SolverOptions options;
  try {
    options = SolverOptionsFromMap(kv);
    if (!std::isfinite(options.max_wall_time_s)) options.max_wall_time_s = cell_time_limit_s;
    MakeSolver(name)->ValidateOptions(options);
  } catch (const InputError& e) {
    throw InputError(key + ": " + e.what());
  }
  return options;
}

std::string CheckedSolverName(const std::string& key, const std::string& name) {
  try {
    MakeSolver(name);
  } catch (const InputError& e) {
    throw InputError(key + ": " + e.what());
  }
  return name;
}

std::vector<BenchSolver> Solvers(const Config& cfg, double cell_time_limit_s) {
  if (cfg.Has("solver_options") && !cfg.IsMap("solver_options")) {
    throw InputError("solver_options: expected a map of options, got '" +
                     cfg.Dump("solver_options") + "'");
  }
  const auto common = cfg.GetScalarMap("solver_options");
  std::vector<YAML::Node> items = Items(cfg, "solvers");
  if (items.empty()) items.push_back(YAML::Node("ipopt"));
  std::vector<BenchSolver> out;
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string key = ItemKey("solvers", i);
    BenchSolver s;
    auto kv = common;
    if (items[i].IsMap()) {
      const Config item = ItemConfig(key, items[i]);
      item.CheckKnownKeys(
          {key, key + ".name", key + ".label", key + ".options", key + ".options.*"});
      s.name = CheckedSolverName(key + ".name", item.GetRequiredString(key + ".name"));
      s.label = item.GetString(key + ".label", s.name);
      for (const auto& o : item.GetScalarMap(key + ".options")) kv.push_back(o);
      s.options = CheckedOptions(key + ".options", s.name, kv, cell_time_limit_s);
    } else {
      s.name = CheckedSolverName(key, Scalar(key, items[i]));
      s.label = s.name;
      s.options = CheckedOptions("solver_options", s.name, kv, cell_time_limit_s);
    }
    for (const BenchSolver& other : out) {
      if (other.label == s.label) {
        throw InputError(key + ": the label '" + s.label + "' is used twice; give `label:`");
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

int PositiveInt(const std::string& key, const YAML::Node& n) {
  const std::string text = Scalar(key, n);
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 1 || v > 1000000) {
    throw InputError(key + ": expected an integer in [1, 1000000], got '" + text + "'");
  }
  return static_cast<int>(v);
}

double PositiveNumber(const std::string& key, const YAML::Node& n) {
  const std::string text = Scalar(key, n);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0.0) || !std::isfinite(v)) {
    throw InputError(key + ": expected a positive number, got '" + text + "'");
  }
  return v;
}

}  // namespace

int BenchConfig::cells() const {
  const size_t mesh = refinement_axis() ? refinement_tolerances.size() : intervals.size();
  return static_cast<int>(problems.size() * transcriptions.size() * solvers.size() * mesh);
}

BenchConfig LoadBenchConfig(const Config& cfg, const std::filesystem::path& base_dir) {
  cfg.CheckKnownKeys(kKnownKeys);
  for (const char* section : {"mesh_refinement", "reference"}) {
    if (cfg.Has(section) && !cfg.IsMap(section)) {
      throw InputError(std::string(section) + ": expected a map of keys, got '" +
                       cfg.Dump(section) + "'");
    }
  }
  BenchConfig b;
  b.cell_time_limit_s = cfg.GetDouble("cell_time_limit_s", b.cell_time_limit_s);
  if (!(b.cell_time_limit_s > 0.0)) {
    throw InputError("cell_time_limit_s: must be positive, got " +
                     FormatNumber(b.cell_time_limit_s));
  }
  b.transcriptions = Transcriptions(cfg);
  b.solvers = Solvers(cfg, b.cell_time_limit_s);

  if (cfg.Has("mesh_refinement")) {
    if (cfg.Has("intervals")) {
      throw InputError("intervals: give either intervals (uniform meshes) or mesh_refinement "
                       "(tolerances), not both");
    }
    const std::vector<YAML::Node> tols = Items(cfg, "mesh_refinement.tolerances");
    if (tols.empty()) throw InputError("mesh_refinement.tolerances: required, a list of numbers");
    for (size_t i = 0; i < tols.size(); ++i) {
      b.refinement_tolerances.push_back(
          PositiveNumber(ItemKey("mesh_refinement.tolerances", i), tols[i]));
    }
    b.refinement_intervals = cfg.GetInt("mesh_refinement.intervals", b.refinement_intervals);
    if (b.refinement_intervals < 1) {
      throw InputError("mesh_refinement.intervals: must be a positive integer, got " +
                       std::to_string(b.refinement_intervals));
    }
    b.refinement_max_iterations =
        cfg.GetInt("mesh_refinement.max_iterations", b.refinement_max_iterations);
    if (b.refinement_max_iterations < 1) {
      throw InputError("mesh_refinement.max_iterations: must be at least 1, got " +
                       std::to_string(b.refinement_max_iterations));
    }
    const std::string method = cfg.GetString("mesh_refinement.method", "default");
    if (method != "default") {
      try {
        b.refinement_method = ParseRefinementMethod(method);
      } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (or default: hp for radau, h for the others)");
      }
    }
    for (const TranscriptionChoice& t : b.transcriptions) {
      if (b.refinement_method == RefinementMethod::kHp && t.kind != TranscriptionKind::kRadau) {
        throw InputError("mesh_refinement.method: hp needs a degree per interval, which only "
                         "radau has (transcriptions lists " +
                         t.Label() + "); use default or h");
      }
    }
  } else {
    const std::vector<YAML::Node> ns = Items(cfg, "intervals");
    if (ns.empty())
      throw InputError("intervals: required (a list of interval counts), or give "
                       "mesh_refinement.tolerances");
    const bool list = YAML::Load(cfg.Dump("intervals")).IsSequence();
    for (size_t i = 0; i < ns.size(); ++i) {
      b.intervals.push_back(PositiveInt(list ? ItemKey("intervals", i) : "intervals", ns[i]));
    }
  }

  b.reference = cfg.GetString("reference.source", b.reference);
  if (b.reference != "auto" && b.reference != "fine-mesh") {
    throw InputError("reference.source: unknown value '" + b.reference +
                     "' (expected auto or fine-mesh)");
  }
  b.reference_intervals = cfg.GetInt("reference.intervals", 0);
  if (b.reference_intervals < 0 || (cfg.Has("reference.intervals") && b.reference_intervals < 1)) {
    throw InputError("reference.intervals: must be a positive integer, got " +
                     std::to_string(b.reference_intervals));
  }
  if (b.reference_intervals == 0) {
    const int largest =
        b.refinement_axis() ? 100 : *std::max_element(b.intervals.begin(), b.intervals.end());
    b.reference_intervals = 8 * largest;
  }
  b.reference_transcription =
      ParseTranscriptionChoice(cfg, "reference.transcription", "hermite-simpson");
  b.reference_solver =
      CheckedSolverName("reference.solver", cfg.GetString("reference.solver", "ipopt"));

  b.problems = Problems(cfg, base_dir);  // last: loading plugins is the slowest check
  // Every cell's NLP, and the reference's, must fit the memory budget (cli/budget.h).
  const int refined_max = std::max(b.refinement_intervals, MeshRefinementOptions{}.max_intervals);
  const int largest =
      b.refinement_axis() ? refined_max : *std::max_element(b.intervals.begin(), b.intervals.end());
  const std::string key = b.refinement_axis() ? "mesh_refinement (refined up to)" : "intervals";
  for (const BenchProblem& p : b.problems) {
    for (const TranscriptionChoice& t : b.transcriptions) {
      // Radau's default hp refinement may raise every degree to max_degree.
      const int degree = b.refinement_axis() && t.kind == TranscriptionKind::kRadau &&
                                 b.refinement_method != RefinementMethod::kH
                             ? std::max(MeshRefinementOptions{}.max_degree, t.degree)
                             : t.degree;
      CheckNlpBudget(key, largest, OcpVariables(p.problem.problem, t.kind, degree, largest),
                     "the " + t.Label() + " NLP of " + p.spec.Label());
    }
    if (b.reference == "fine-mesh" || !p.problem.reference) {
      CheckNlpBudget("reference.intervals", b.reference_intervals,
                     OcpVariables(p.problem.problem, b.reference_transcription.kind,
                                  b.reference_transcription.degree, b.reference_intervals),
                     "the reference NLP of " + p.spec.Label());
    }
  }
  return b;
}

}  // namespace sotp::cli
