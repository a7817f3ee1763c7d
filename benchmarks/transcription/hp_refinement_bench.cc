// h against hp mesh refinement of the radau transcription (Patterson, Hager & Rao 2015; see
// transcription/mesh_refinement.h) on the built-in problems with a known optimum: both start from
// the same mesh (N0 intervals of degree K) and refine to the same tolerance with Ipopt. Prints a
// markdown table per tolerance: refinement iterations, final intervals and degrees, NLP
// variables, estimated error, relative error of J against the problem's reference, total NLP
// solve time, and whether the refinement converged.
//
//   sotp_hp_refinement_bench [--tolerances 1e-6,1e-8] [--intervals N0] [--degree K]
//                            [--max-iterations M] [--problems a,b,...]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "sotp/examples/problems.h"
#include "sotp/solvers/ocp_solve.h"

namespace {

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

struct Config {
  std::vector<double> tolerances{1e-6, 1e-8};
  int intervals = 8;
  int degree = 3;
  int max_iterations = 25;
  std::vector<std::string> problems{"lq-scalar",         "bryson-denham", "brachistochrone",
                                    "double-integrator", "cart-pole",     "robot-arm"};
};

int Usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--tolerances T1,T2] [--intervals N0] [--degree K] [--max-iterations M] "
               "[--problems a,b]\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Config cfg;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--tolerances") && has_value) {
      cfg.tolerances.clear();
      for (const std::string& t : SplitList(argv[++i]))
        cfg.tolerances.push_back(std::atof(t.c_str()));
    } else if (!std::strcmp(argv[i], "--intervals") && has_value) {
      cfg.intervals = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--max-iterations") && has_value) {
      cfg.max_iterations = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--degree") && has_value) {
      cfg.degree = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--problems") && has_value) {
      cfg.problems = SplitList(argv[++i]);
    } else {
      return Usage(argv[0]);
    }
  }
  if (cfg.tolerances.empty() || cfg.intervals < 1 || cfg.degree < 1 || cfg.max_iterations < 1) {
    return Usage(argv[0]);
  }
  std::printf("# radau mesh refinement, h against hp (start: %d intervals of degree %d, Ipopt "
              "tol 1e-10, at most %d refinement iterations, hp: min_degree 3, max_degree 10)\n",
              cfg.intervals, cfg.degree, cfg.max_iterations);
  for (double tol : cfg.tolerances) {
    std::printf("\n## tolerance %.0e\n\n", tol);
    std::printf("| problem | method | iterations | intervals | degrees | variables | estimated "
                "error | J rel. error | solve s | converged |\n");
    std::printf("|---|---|---:|---:|---|---:|---:|---:|---:|---|\n");
    for (const std::string& name : cfg.problems) {
      const sotp::examples::BuiltinProblem bp = sotp::examples::MakeProblem(name);
      for (sotp::RefinementMethod method :
           {sotp::RefinementMethod::kH, sotp::RefinementMethod::kHp}) {
        sotp::OcpSolveOptions o;
        o.transcription = sotp::TranscriptionKind::kRadau;
        o.transcription_degree = cfg.degree;
        o.intervals = cfg.intervals;
        o.solver_options.tolerance = 1e-10;
        o.refine = true;
        o.refinement.tolerance = tol;
        o.refinement.max_iterations = cfg.max_iterations;
        o.refinement.method = method;
        const sotp::OcpSolveReport rep = sotp::SolveOcp(bp.problem, o);
        int lo = 100, hi = 0;
        for (const sotp::Mesh& m : rep.problem->meshes()) {
          for (int k = 0; k < m.intervals(); ++k) {
            const int d = m.DegreeOf(k, cfg.degree);
            lo = std::min(lo, d);
            hi = std::max(hi, d);
          }
        }
        const double err = bp.reference ? std::abs(rep.objective - *bp.reference) /
                                              std::max(1e-300, std::abs(*bp.reference))
                                        : std::nan("");
        char degrees[32];
        if (lo == hi) {
          std::snprintf(degrees, sizeof(degrees), "%d", lo);
        } else {
          std::snprintf(degrees, sizeof(degrees), "%d-%d", lo, hi);
        }
        std::printf("| %s | %s | %zu | %d | %s | %d | %.1e | %.1e | %.2f | %s |\n", name.c_str(),
                    sotp::ToString(method).c_str(), rep.refinement.size(),
                    rep.problem->total_intervals(), degrees, rep.problem->nlp().num_variables(),
                    rep.estimated_error, err, rep.total_solve_time_s,
                    rep.refinement_converged ? "yes" : "no");
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
