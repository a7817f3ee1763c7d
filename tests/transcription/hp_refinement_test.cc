// hp meshes of the radau transcription: a degree per mesh interval (Mesh::degree) through Build,
// Reconstruct, the interpolants and the error estimate; the Patterson–Hager–Rao decision
// (HpFromErrors); exponential convergence of J in the degree on a smooth problem; hp refinement
// reaching the known optima with fewer NLP variables than h refinement on the smooth problems;
// bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "ipopt_solve.h"
#include "sotp/core/errors.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/ocp_solve.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/error_estimate.h"
#include "sotp/transcription/mesh_refinement.h"

namespace sotp {
namespace {

constexpr TranscriptionKind kRadau = TranscriptionKind::kRadau;

Mesh WithDegrees(Mesh m, std::vector<int> degrees) {
  m.degree = std::move(degrees);
  return m;
}

struct Solved {
  SolveResult result;
  double objective = 0.0;
  Solution solution;
  int variables = 0;
};

Solved SolveOn(const Problem& problem, const std::vector<Mesh>& meshes, int degree = 3) {
  auto cp = MakeTranscription(kRadau, degree)->Build(problem, meshes);
  SolverOptions options;
  options.tolerance = 1e-13;
  options.constraint_tolerance = 1e-13;
  Solved s;
  s.result = MakeSolver("ipopt")->Solve(cp->nlp(), options);
  EXPECT_TRUE(s.result.success()) << s.result.FullReport();
  s.objective = cp->Objective(s.result.x);
  s.solution = cp->Reconstruct(s.result.x);
  s.solution.objective = s.objective;
  s.variables = cp->nlp().num_variables();
  return s;
}

TEST(HpMesh, SplitKeepsTheDegreesAndValidateChecksThem) {
  const Mesh m = WithDegrees(Mesh::FromPoints({0, 1, 3, 4}), {2, 5, 3});
  EXPECT_NO_THROW(m.Validate("m"));
  const Mesh s = m.Split({1, 2, 1});
  EXPECT_EQ(s.degree, (std::vector<int>{2, 5, 5, 3}));
  const Mesh hp = m.Split({1, 3, 1}, {4, 3, 3});
  EXPECT_EQ(hp.degree, (std::vector<int>{4, 3, 3, 3, 3}));
  EXPECT_EQ(hp.intervals(), 5);
  EXPECT_TRUE(Mesh::Uniform(3).Split({2, 1, 1}).degree.empty());  // no degrees stay none
  EXPECT_EQ(m.DegreeOf(1, 7), 5);
  EXPECT_EQ(Mesh::Uniform(2).DegreeOf(1, 7), 7);
  auto message = [](const Mesh& bad) {
    try {
      bad.Validate("phase 'p' mesh");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(WithDegrees(Mesh::Uniform(3), {3, 3})).find("2 degrees for 3 intervals"),
            std::string::npos);
  EXPECT_NE(message(WithDegrees(Mesh::Uniform(2), {3, 0})).find("degree of interval 1"),
            std::string::npos);
  EXPECT_NE(message(WithDegrees(Mesh::Uniform(2), {31, 3})).find("got 31"), std::string::npos);
}

TEST(HpMesh, OnlyRadauTakesADegreePerInterval) {
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  const std::vector<Mesh> meshes = {WithDegrees(Mesh::Uniform(2), {3, 4})};
  for (TranscriptionKind kind : TranscriptionKinds()) {
    if (kind == kRadau) continue;
    try {
      MakeTranscription(kind)->Build(bp.problem, meshes);
      ADD_FAILURE() << ToString(kind) << " took per-interval degrees";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("needs the radau transcription"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(MakeTranscription(kRadau)->Build(bp.problem, meshes));
}

TEST(HpMesh, DegreesEqualToTheTranscriptionsGiveTheSameNlpAndSolution) {
  // The uniform-degree path (no Mesh::degree) and explicit equal degrees are the same NLP, to
  // the bit: same variables, rows, initial point and Ipopt solution.
  const examples::BuiltinProblem bp = examples::MakeBrysonDenham();
  for (int K : {2, 4}) {
    const Solved a = SolveOn(bp.problem, {Mesh::Uniform(6)}, K);
    const Solved b =
        SolveOn(bp.problem, {WithDegrees(Mesh::Uniform(6), std::vector<int>(6, K))}, K);
    EXPECT_EQ(a.variables, b.variables);
    EXPECT_EQ(a.objective, b.objective) << "K " << K;
    EXPECT_EQ(a.result.iterations, b.result.iterations);
    EXPECT_TRUE(a.result.x == b.result.x);
    // And a transcription of another default degree with explicit degrees K: the same too.
    auto other = MakeTranscription(kRadau, K + 1)
                     ->Build(bp.problem, {WithDegrees(Mesh::Uniform(6), std::vector<int>(6, K))});
    EXPECT_EQ(other->nlp().num_variables(), a.variables);
    EXPECT_TRUE(
        other->nlp().initial_point() ==
        MakeTranscription(kRadau, K)->Build(bp.problem, {Mesh::Uniform(6)})->nlp().initial_point());
  }
}

TEST(HpMesh, MixedDegreesHaveTheirOwnPointsInterpolantsAndQuadrature) {
  // lq-scalar (x* = sinh(1 - t)/sinh 1) on intervals of degrees 2, 5, 3: K_k points each.
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  const Mesh mesh = WithDegrees(Mesh::FromPoints({0, 0.3, 0.8, 1}), {2, 5, 3});
  const auto tr = MakeTranscription(kRadau);
  auto cp = tr->Build(bp.problem, {mesh});
  EXPECT_EQ(cp->num_points(0), 2 + 5 + 3 + 1);
  EXPECT_EQ(cp->node_point(0, 0), 0);
  EXPECT_EQ(cp->node_point(0, 1), 2);
  EXPECT_EQ(cp->node_point(0, 2), 7);
  EXPECT_EQ(cp->node_point(0, 3), 10);
  const Phase& ph = bp.problem.phases[0];
  EXPECT_EQ(cp->nlp().num_variables(), 2 + 11 * (ph.nx + ph.nu));
  // The interior points of interval 1 are the degree-5 LGR points on [0.3, 0.8].
  const std::vector<double> lgr5 = tr->InteriorPointsForDegree(5);
  ASSERT_EQ(lgr5.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(cp->point_sigma(0, 3 + i), 0.3 + 0.5 * lgr5[i]);
  }
  const Solved s = SolveOn(bp.problem, {mesh});
  const PhaseSolution& ps = s.solution.phases[0];
  EXPECT_EQ(ps.InteriorCount(0), 1);
  EXPECT_EQ(ps.InteriorCount(1), 4);
  EXPECT_EQ(ps.InteriorCount(2), 2);
  EXPECT_EQ(ps.InteriorBegin(2), 5);
  EXPECT_EQ(ps.xc.cols(), 7);
  EXPECT_DOUBLE_EQ(ps.InteriorOffset(1, 2), lgr5[2]);
  for (int i = 0; i <= 50; ++i) {
    const double t = i / 50.0;
    EXPECT_NEAR(ps.State(t)[0], examples::LqScalarExactState(t), 5e-3) << t;
  }
  // The node states lie between those of all-degree-2 and all-degree-5 meshes on the same
  // points, and the estimate is finite on every interval.
  auto node_error = [](const PhaseSolution& p) {
    double worst = 0.0;
    for (int k = 0; k <= p.intervals(); ++k) {
      worst = std::max(worst, std::abs(p.x(0, k) - examples::LqScalarExactState(p.t[k])));
    }
    return worst;
  };
  const double e_mixed = node_error(ps);
  const double e2 =
      node_error(SolveOn(bp.problem, {WithDegrees(mesh, {2, 2, 2})}).solution.phases[0]);
  const double e5 =
      node_error(SolveOn(bp.problem, {WithDegrees(mesh, {5, 5, 5})}).solution.phases[0]);
  std::printf("max node error: degrees 2,2,2 %.2e; 2,5,3 %.2e; 5,5,5 %.2e\n", e2, e_mixed, e5);
  EXPECT_LT(e_mixed, e2);
  EXPECT_GT(e_mixed, e5);
  const DiscretizationError de = EstimateDiscretizationError(bp.problem, s.solution, *tr);
  ASSERT_EQ(de.intervals[0].size(), 3u);
  for (double v : de.intervals[0]) EXPECT_TRUE(std::isfinite(v));
  // J by the per-interval quadratures is within the estimate's order of the optimum.
  ASSERT_TRUE(bp.reference.has_value());
  EXPECT_LT(std::abs(s.objective - *bp.reference), 1e-3);
}

// Measured on this build (Ipopt, tol 1e-13), lq-scalar on the mesh {0, 0.4, 1} with both
// intervals of degree K, relative error of J:
//   see the printed table; each degree up divides the error by at least 10 until round-off.
TEST(PRefinement, ObjectiveErrorFallsExponentiallyInTheDegree) {
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  ASSERT_TRUE(bp.reference.has_value());
  std::vector<int> degrees;
  std::vector<double> errors;
  for (int K = 1; K <= 7; ++K) {
    const Solved s = SolveOn(bp.problem, {WithDegrees(Mesh::FromPoints({0, 0.4, 1}), {K, K})});
    const double e = std::abs(s.objective - *bp.reference) / std::abs(*bp.reference);
    std::printf("K = %d: %d variables, relative J error %.2e\n", K, s.variables, e);
    if (e < 1e-13) break;  // round-off
    degrees.push_back(K);
    errors.push_back(e);
  }
  ASSERT_GE(errors.size(), 4u);
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LT(errors[i], errors[i - 1] / 10) << "K " << degrees[i];
  }
  // Exponential: log10(error) falls linearly in K (fitted slope at most -1.5 decades per
  // degree); an algebraic rate K^-r would flatten, its ratio e_K / e_K+1 tending to 1.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(errors.size());
  for (size_t i = 0; i < errors.size(); ++i) {
    const double x = degrees[i], y = std::log10(errors[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("fitted slope %.2f decades per degree\n", slope);
  EXPECT_LT(slope, -1.5);
  // Raising the degree of one interval only lowers the error too, by less than both.
  const Solved one = SolveOn(bp.problem, {WithDegrees(Mesh::FromPoints({0, 0.4, 1}), {2, 4})});
  const double e_one = std::abs(one.objective - *bp.reference) / std::abs(*bp.reference);
  EXPECT_LT(e_one, errors[1]);
  EXPECT_GT(e_one, errors[3]);
}

TEST(HpDecision, FollowsPattersonHagerRao) {
  // tol 1e-6, min 3, max 10, at most 11 pieces.
  const std::vector<double> e = {1e-7, 1e-4, 1e2, 2e-6, std::nan(""), 1e-3, 1e-3};
  const std::vector<int> n = {3, 3, 3, 9, 4, 1, 10};
  const HpDecision d = HpFromErrors(e, n, 1e-6, 3, 10, 11);
  // under the tolerance: kept
  EXPECT_EQ(d.pieces[0], 1);
  EXPECT_EQ(d.degrees[0], 3);
  // log_3(100) = 4.19: P = 5, 3 + 5 <= 10: degree 8, same width
  EXPECT_EQ(d.pieces[1], 1);
  EXPECT_EQ(d.degrees[1], 8);
  // log_3(1e8) = 16.8: P = 17, 20 > 10: split into ceil(20 / 3) = 7 of degree 3
  EXPECT_EQ(d.pieces[2], 7);
  EXPECT_EQ(d.degrees[2], 3);
  // log_9(2) = 0.32: P = 1, 9 + 1 <= 10: degree 10
  EXPECT_EQ(d.pieces[3], 1);
  EXPECT_EQ(d.degrees[3], 10);
  // not evaluable: split (P = max + 1 = 11: ceil(15 / 3) = 5 pieces)
  EXPECT_EQ(d.pieces[4], 5);
  EXPECT_EQ(d.degrees[4], 3);
  // N = 1 takes base 2: log_2(1000) = 9.97, P = 10, 11 > 10: split into ceil(11 / 3) = 4
  EXPECT_EQ(d.pieces[5], 4);
  EXPECT_EQ(d.degrees[5], 3);
  // at the maximum already: P = ceil(log_10(1000)) = 3, 13 > 10: ceil(13 / 3) = 5 pieces
  EXPECT_EQ(d.pieces[6], 5);
  // a small split: max(ceil((N + P) / N_min), 2) = 2 when N + P <= 2 N_min
  const HpDecision small = HpFromErrors({2e-6}, {10}, 1e-6, 6, 10, 11);
  EXPECT_EQ(small.pieces[0], 2);
  EXPECT_EQ(small.degrees[0], 6);
  // the cap on pieces
  EXPECT_EQ(HpFromErrors({1e30}, {3}, 1e-6, 3, 10, 4).pieces[0], 4);
}

TEST(HpRefinementInput, IsRefusedWithTheKeyNamed) {
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  auto message = [&](TranscriptionKind kind, int degree, const MeshRefinementOptions& o) {
    try {
      RefineMesh(bp.problem, *MakeTranscription(kind, degree), {Mesh::Uniform(4)},
                 testing_support::IpoptSolve(), o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  MeshRefinementOptions o;
  o.method = RefinementMethod::kHp;
  EXPECT_NE(message(TranscriptionKind::kHermiteSimpson, 0, o).find("mesh_refinement.method"),
            std::string::npos);
  o.min_degree = 0;
  EXPECT_NE(message(kRadau, 3, o).find("mesh_refinement.min_degree"), std::string::npos);
  o.min_degree = 4;
  o.max_degree = 3;
  EXPECT_NE(message(kRadau, 3, o).find("mesh_refinement.max_degree"), std::string::npos);
  o.min_degree = 3;
  o.max_degree = 31;
  EXPECT_NE(message(kRadau, 3, o).find("got 31"), std::string::npos);
  o.max_degree = 5;
  const std::string below = message(kRadau, 6, o);
  EXPECT_NE(below.find("mesh_refinement.max_degree: 5 is below the degree 6"), std::string::npos)
      << below;
  EXPECT_THROW(ParseRefinementMethod("p"), InputError);
  EXPECT_EQ(ParseRefinementMethod("hp"), RefinementMethod::kHp);
  EXPECT_EQ(ResolveRefinementMethod(RefinementMethod::kDefault, *MakeTranscription(kRadau)),
            RefinementMethod::kHp);
  EXPECT_EQ(ResolveRefinementMethod(RefinementMethod::kDefault,
                                    *MakeTranscription(TranscriptionKind::kHermiteSimpson)),
            RefinementMethod::kH);
}

// hp against h refinement of radau (K = 3 on 8 intervals, the same start) on the built-in
// problems. `smooth` ones must need fewer NLP variables with hp than with h (both converged);
// where the problem has a known optimum, hp's J must be within 10 tol (plus the reference's own
// digits) of it. On the non-smooth ones (Bryson–Denham's constrained arc, the double
// integrator's switch) hp is not required to converge within max_iterations: the estimate
// underrates high-degree intervals across a corner (docs/framework.md), but J still gets there.
struct HpCase {
  std::string problem;
  double tolerance;
  int max_iterations;
  bool smooth;
  bool must_converge;
  double reference_digits;  // the reference's own relative precision; < 0: no reference
};

void PrintTo(const HpCase& c, std::ostream* os) { *os << c.problem; }

OcpSolveReport Refine(const examples::BuiltinProblem& bp, RefinementMethod method, const HpCase& c,
                      std::ostream* progress) {
  OcpSolveOptions o;
  o.transcription = kRadau;
  o.transcription_degree = 3;
  o.intervals = 8;
  o.solver_options.tolerance = 1e-10;
  o.refine = true;
  o.refinement.tolerance = c.tolerance;
  o.refinement.max_iterations = c.max_iterations;
  o.refinement.method = method;
  o.progress = progress;
  return SolveOcp(bp.problem, o);
}

class HpRefinement : public ::testing::TestWithParam<HpCase> {};

TEST_P(HpRefinement, ReachesTheOptimum) {
  const HpCase c = GetParam();
  const examples::BuiltinProblem bp = examples::MakeProblem(c.problem);
  std::ostringstream progress;
  const OcpSolveReport hp = Refine(bp, RefinementMethod::kHp, c, &progress);
  SCOPED_TRACE(progress.str() + hp.refinement_message);
  EXPECT_TRUE(hp.success());
  if (c.must_converge) {
    EXPECT_TRUE(hp.refinement_converged);
  }
  double hp_error = std::nan("");
  if (c.reference_digits >= 0) {
    ASSERT_TRUE(bp.reference.has_value());
    hp_error = std::abs(hp.objective - *bp.reference) / std::abs(*bp.reference);
    EXPECT_LT(hp_error, 10 * c.tolerance + c.reference_digits);
  }
  // One progress line per iteration, with the degrees.
  int lines = 0;
  for (size_t p = progress.str().find("mesh refinement "); p != std::string::npos;
       p = progress.str().find("mesh refinement ", p + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, static_cast<int>(hp.refinement.size()));
  EXPECT_NE(progress.str().find(", degrees "), std::string::npos);
  ASSERT_FALSE(hp.refinement.empty());
  EXPECT_EQ(hp.refinement.back().variables, hp.problem->nlp().num_variables());
  const int hp_vars = hp.problem->nlp().num_variables();
  std::printf("%s tol %.0e: hp %d variables, %d intervals, %zu iterations, J error %.1e, %.2f s\n",
              c.problem.c_str(), c.tolerance, hp_vars, hp.problem->total_intervals(),
              hp.refinement.size(), hp_error, hp.total_solve_time_s);
  if (!c.smooth) return;
  const OcpSolveReport h = Refine(bp, RefinementMethod::kH, c, nullptr);
  EXPECT_TRUE(h.refinement_converged) << h.refinement_message;
  const int h_vars = h.problem->nlp().num_variables();
  std::printf("%s tol %.0e: h %d variables, %d intervals, %zu iterations, %.2f s\n",
              c.problem.c_str(), c.tolerance, h_vars, h.problem->total_intervals(),
              h.refinement.size(), h.total_solve_time_s);
  EXPECT_LT(hp_vars, h_vars);
  // Both meet the tolerance on J (against each other where there is no reference).
  EXPECT_LT(std::abs(hp.objective - h.objective), 10 * c.tolerance * std::abs(h.objective));
  // hp raised some degree above the start's 3.
  int top = 0;
  for (const Mesh& m : hp.problem->meshes()) {
    for (int d : m.degree) top = std::max(top, d);
  }
  EXPECT_GT(top, 3);
}

INSTANTIATE_TEST_SUITE_P(Problems, HpRefinement,
                         ::testing::Values(HpCase{"lq-scalar", 1e-8, 12, true, true, 1e-12},
                                           HpCase{"brachistochrone", 1e-6, 12, true, true, 2e-6},
                                           HpCase{"cart-pole", 1e-6, 12, true, true, -1},
                                           HpCase{"double-integrator", 1e-5, 20, false, true, 1e-9},
                                           HpCase{"bryson-denham", 1e-6, 25, false, false, 2e-6}),
                         [](const auto& param_info) {
                           std::string n = param_info.param.problem;
                           for (char& ch : n) {
                             if (ch == '-') ch = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace sotp
