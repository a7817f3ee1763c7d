// Time per constraint-Jacobian evaluation of the Hermite-Simpson cart-pole (examples/) with
// automatic differentiation, CPR colored finite differences and uncompressed (column by column)
// central differences, at 50, 200 and 800 intervals, plus the set-up costs: the transcription
// build (including Nlp::Finalize), rebuilding the sparsity pattern from its triplets, and the
// ColPack colouring. Prints a markdown table. Usage: sotp_sparse_jacobian_bench [min_seconds]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <vector>

#include "sotp/core/sparse/colored_fd.h"
#include "sotp/core/sparse/pattern.h"
#include "sotp/examples/problems.h"
#include "sotp/transcription/transcription.h"

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// CPU time of this thread: unlike wall time it does not grow when the machine is loaded and
/// the process is preempted (which otherwise penalizes long calls far more than short ones).
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// Median thread-CPU seconds per call of f over repeated runs lasting at least min_seconds of
/// CPU time in total (at least 3 runs).
double TimePerCall(const std::function<bool()>& f, double min_seconds) {
  std::vector<double> samples;
  const double start = ThreadCpuSeconds();
  while (samples.size() < 3 || ThreadCpuSeconds() - start < min_seconds) {
    const double t0 = ThreadCpuSeconds();
    if (!f()) {
      std::fprintf(stderr, "evaluation failed\n");
      return NAN;
    }
    samples.push_back(ThreadCpuSeconds() - t0);
    if (samples.size() >= 10000) break;
  }
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

/// Uncompressed central differences: two constraint evaluations per variable.
class DenseFiniteDifference {
 public:
  explicit DenseFiniteDifference(sotp::Nlp& nlp)
      : nlp_(nlp), x_(nlp.num_variables()), gp_(nlp.num_constraints()), gm_(nlp.num_constraints()) {
  }
  bool Evaluate(const double* x, double* values) {
    const auto& p = nlp_.jacobian_pattern();
    std::copy(x, x + x_.size(), x_.begin());
    for (int j = 0; j < p.num_cols(); ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
      x_[j] = x[j] + h;
      if (!nlp_.EvalConstraints(x_.data(), gp_.data())) return false;
      x_[j] = x[j] - h;
      if (!nlp_.EvalConstraints(x_.data(), gm_.data())) return false;
      x_[j] = x[j];
      for (int s = p.col_ptr()[j]; s < p.col_ptr()[j + 1]; ++s) {
        values[s] = (gp_[p.row_index()[s]] - gm_[p.row_index()[s]]) / (2.0 * h);
      }
    }
    return true;
  }

 private:
  sotp::Nlp& nlp_;
  std::vector<double> x_, gp_, gm_;
};

}  // namespace

int main(int argc, char** argv) {
  const double min_seconds = argc > 1 ? std::atof(argv[1]) : 0.5;
  std::printf("Hermite-Simpson cart-pole (examples/cart_pole). Evaluation times: median thread "
              "CPU time per call; set-up times: wall time of one run.\n\n");
  std::printf("| intervals | variables | rows | Jacobian nnz | colours | build + Finalize | "
              "pattern rebuild | colouring | g(x) | J AD | J fd-colored | J dense FD | "
              "dense / colored |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int intervals : {50, 200, 800}) {
    const sotp::examples::BuiltinProblem bp = sotp::examples::MakeProblem("cart-pole");
    std::vector<sotp::Mesh> meshes(bp.problem.phases.size(), sotp::Mesh::Uniform(intervals));
    auto transcription = sotp::MakeTranscription(sotp::TranscriptionKind::kHermiteSimpson);
    const auto t_build = Clock::now();
    auto cp = transcription->Build(bp.problem, meshes);
    const double build_s = Seconds(t_build, Clock::now());
    sotp::Nlp& nlp = cp->nlp();
    const auto& pattern = nlp.jacobian_pattern();

    const auto t_pattern = Clock::now();
    std::vector<int> slots;
    const auto rebuilt = sotp::sparse::SparsityPattern::Build(
        pattern.num_rows(), pattern.num_cols(), pattern.row_index(), pattern.col_index(), &slots);
    const double pattern_s = Seconds(t_pattern, Clock::now());
    if (rebuilt.nnz() != pattern.nnz()) std::fprintf(stderr, "pattern rebuild mismatch\n");

    sotp::sparse::ColoredFiniteDifference colored(nlp);
    DenseFiniteDifference dense(nlp);
    Eigen::VectorXd x = nlp.initial_point();
    std::vector<double> values(pattern.nnz()), g(nlp.num_constraints());
    // Alternate between two points so the Nlp's value cache never answers.
    Eigen::VectorXd x2 = x;
    x2[0] += 1e-9;
    bool flip = false;
    auto next = [&]() -> const double* { return (flip = !flip) ? x.data() : x2.data(); };
    const double g_s =
        TimePerCall([&] { return nlp.EvalConstraints(next(), g.data()); }, min_seconds);
    const double ad_s =
        TimePerCall([&] { return nlp.EvalJacobianExact(next(), values.data()); }, min_seconds);
    const double fd_s =
        TimePerCall([&] { return colored.Evaluate(next(), values.data()); }, min_seconds);
    const double dense_s =
        TimePerCall([&] { return dense.Evaluate(next(), values.data()); }, min_seconds);
    std::printf("| %d | %d | %d | %d | %d | %.2f ms | %.3f ms | %.3f ms | %.1f us | %.1f us | "
                "%.1f us | %.2f ms | %.0fx |\n",
                intervals, nlp.num_variables(), nlp.num_constraints(), pattern.nnz(),
                colored.num_colors(), build_s * 1e3, pattern_s * 1e3,
                colored.coloring_seconds() * 1e3, g_s * 1e6, ad_s * 1e6, fd_s * 1e6, dense_s * 1e3,
                dense_s / fd_s);
  }
  return 0;
}
