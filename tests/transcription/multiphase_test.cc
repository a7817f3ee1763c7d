// Multiphase assembly: block-move cut into two phases joined by a linkage gives the one-phase
// optimum J = 12 (Hermite–Simpson reproduces the cubic exactly on any mesh), with continuity
// linkages, with a general linkage function, and with a free switching time.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sotp/core/autodiff.h"
#include "sotp/core/errors.h"
#include "sotp/core/point_function.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

struct Dynamics {
  template <typename T>
  bool operator()(const T* x, const T* u, const T*, const T&, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0];
    return true;
  }
};

struct Effort {
  template <typename T>
  bool operator()(const T*, const T* u, const T*, const T&, T* out) const {
    out[0] = u[0] * u[0];
    return true;
  }
};

// Phase j of block-move on [a, b]: start fixed at rest for the first, end fixed for the last.
Phase BlockPhase(const std::string& name, EndpointBounds t0, EndpointBounds tf, bool first,
                 bool last) {
  Phase ph(name, 2, 1);
  ph.t0 = t0;
  ph.tf = tf;
  ph.t0_guess = t0.lower;
  ph.tf_guess = tf.upper;
  if (first) ph.x0_lower = ph.x0_upper = Eigen::Vector2d(0.0, 0.0);
  if (last) ph.xf_lower = ph.xf_upper = Eigen::Vector2d(1.0, 0.0);
  ph.x0_guess = Eigen::Vector2d(first ? 0.0 : 0.5, 0.0);
  ph.xf_guess = Eigen::Vector2d(last ? 1.0 : 0.5, 0.0);
  ph.dynamics = MakePointFunction<2, 1, 0>(Dynamics{}, 2);
  ph.lagrange = MakePointFunction<2, 1, 0>(Effort{}, 1);
  return ph;
}

Problem TwoPhaseBlockMove(double split) {
  Problem p;
  p.name = "block-move-2";
  p.phases.push_back(
      BlockPhase("first", EndpointBounds::Fixed(0.0), EndpointBounds::Fixed(split), true, false));
  p.phases.push_back(
      BlockPhase("second", EndpointBounds::Fixed(split), EndpointBounds::Fixed(1.0), false, true));
  return p;
}

// General linkage z = [xf_a (2), tf_a, x0_b (2), t0_b] -> xf_a - x0_b (2 rows).
struct StateJump {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = z[0] - z[3];
    out[1] = z[1] - z[4];
    return true;
  }
};

struct Solved {
  double objective;
  Solution solution;
  SolveResult result;
};

Solved Solve(const Problem& p, TranscriptionKind kind, const std::vector<Mesh>& meshes) {
  auto cp = MakeTranscription(kind)->Build(p, meshes);
  EXPECT_EQ(cp->meshes().size(), p.phases.size());
  SolverOptions options;
  options.tolerance = 1e-10;
  SolveResult r = MakeSolver("ipopt")->Solve(cp->nlp(), options);
  EXPECT_TRUE(r.success()) << r.FullReport();
  return {cp->Objective(r.x), cp->Reconstruct(r.x), r};
}

// Two-phase block-move at 0.5 joined by the general linkage function StateJump = 0.
Problem FunctionLinkedBlockMove() {
  Problem p = TwoPhaseBlockMove(0.5);
  Linkage l;
  l.phase_a = 0;
  l.phase_b = 1;
  l.continuity = false;
  l.function.name = "state jump";
  l.function.function = MakeAutoDiff<6>(StateJump{}, 6, 2);
  l.function.lower = l.function.upper = Eigen::Vector2d::Zero();
  p.linkages.push_back(l);
  return p;
}

// Two-phase block-move whose switching time is free in [0.2, 0.8], continuity-linked.
Problem FreeSwitchBlockMove() {
  Problem p;
  p.phases.push_back(
      BlockPhase("first", EndpointBounds::Fixed(0.0), EndpointBounds::Free(0.2, 0.8), true, false));
  p.phases.push_back(BlockPhase("second", EndpointBounds::Free(0.2, 0.8),
                                EndpointBounds::Fixed(1.0), false, true));
  p.phases[0].tf_guess = 0.6;
  p.phases[1].t0_guess = 0.4;
  p.LinkConsecutivePhases();
  return p;
}

TEST(Multiphase, ContinuityLinkagesGiveTheOnePhaseOptimum) {
  for (double split : {0.5, 0.3}) {
    Problem p = TwoPhaseBlockMove(split);
    p.LinkConsecutivePhases();
    ASSERT_EQ(p.linkages.size(), 1u);
    const Solved s = Solve(p, TranscriptionKind::kHermiteSimpson,
                           {Mesh::Uniform(5), Mesh::FromPoints({0.0, 0.4, 1.0})});
    EXPECT_NEAR(s.objective, 12.0, 12.0 * 1e-6) << "split " << split;
    ASSERT_EQ(s.solution.phases.size(), 2u);
    EXPECT_DOUBLE_EQ(s.solution.phases[0].tf, split);
    EXPECT_DOUBLE_EQ(s.solution.phases[1].t0, split);
    // Both phases follow the single-phase cubic, including across the joint.
    for (int i = 0; i <= 100; ++i) {
      const double t = i / 100.0;
      const PhaseSolution& ps = t <= split ? s.solution.phases[0] : s.solution.phases[1];
      EXPECT_NEAR(ps.State(t)[0], 3 * t * t - 2 * t * t * t, 1e-7) << t;
      EXPECT_NEAR(ps.Control(t)[0], 6 - 12 * t, 1e-6) << t;
    }
  }
}

TEST(Multiphase, GeneralLinkageFunctionGivesTheOnePhaseOptimum) {
  const Problem p = FunctionLinkedBlockMove();
  const Solved s =
      Solve(p, TranscriptionKind::kHermiteSimpson, {Mesh::Uniform(4), Mesh::Uniform(4)});
  EXPECT_NEAR(s.objective, 12.0, 12.0 * 1e-6);
  const Eigen::VectorXd jump = s.solution.phases[0].x.rightCols(1) - s.solution.phases[1].x.col(0);
  EXPECT_LT(jump.lpNorm<Eigen::Infinity>(), 1e-8);
}

TEST(Multiphase, WithoutLinkageThePhasesAreIndependent) {
  // The test above must be able to fail: unlinked, each phase moves freely and J drops below 12.
  const Problem p = TwoPhaseBlockMove(0.5);
  const Solved s =
      Solve(p, TranscriptionKind::kHermiteSimpson, {Mesh::Uniform(4), Mesh::Uniform(4)});
  EXPECT_LT(s.objective, 1.0);
}

TEST(Multiphase, FreeSwitchingTimeAndTrapezoidal) {
  // The switch time is free in [0.2, 0.8]; continuity ties tf of the first phase to t0 of the
  // second. Trapezoidal on 2 x 40 intervals: J within 1e-3 of 12 (second order in h).
  const Problem p = FreeSwitchBlockMove();
  const Solved s =
      Solve(p, TranscriptionKind::kTrapezoidal, {Mesh::Uniform(40), Mesh::Uniform(40)});
  EXPECT_NEAR(s.objective, 12.0, 12.0 * 1e-3);
  EXPECT_NEAR(s.solution.phases[0].tf, s.solution.phases[1].t0, 1e-9);
}

TEST(Multiphase, BuildRejectsBadLinkagesAndMeshCounts) {
  Problem p = TwoPhaseBlockMove(0.5);
  const auto tr = MakeTranscription(TranscriptionKind::kHermiteSimpson);
  EXPECT_THROW(tr->Build(p, {Mesh::Uniform(4)}), InputError);  // one mesh for two phases
  Linkage self;
  self.phase_a = self.phase_b = 1;
  p.linkages.push_back(self);
  EXPECT_THROW(tr->Build(p, {Mesh::Uniform(4), Mesh::Uniform(4)}), InputError);
  p.linkages.back().phase_a = 0;
  p.linkages.back().continuity = false;  // no function
  EXPECT_THROW(tr->Build(p, {Mesh::Uniform(4), Mesh::Uniform(4)}), InputError);
}

// The same jump written against the linkage's own arguments, built by MakeLinkageFunction.
struct TypedStateJump {
  template <typename T>
  bool operator()(const T* xf_a, const T& /*tf_a*/, const T* /*p_a*/, const T* x0_b,
                  const T& /*t0_b*/, const T* /*p_b*/, T* out) const {
    out[0] = xf_a[0] - x0_b[0];
    out[1] = xf_a[1] - x0_b[1];
    return true;
  }
};

Linkage TypedJumpLinkage(std::shared_ptr<NlpFunction> f) {
  Linkage l;
  l.continuity = false;
  l.function.name = "state jump";
  l.function.function = std::move(f);
  l.function.lower = l.function.upper = Eigen::Vector2d::Zero();
  return l;
}

TEST(Multiphase, MakeLinkageFunctionPacksTheLinkageArguments) {
  for (int runtime = 0; runtime < 2; ++runtime) {
    Problem p = TwoPhaseBlockMove(0.5);
    p.linkages.push_back(
        TypedJumpLinkage(runtime ? MakeLinkageFunction(TypedStateJump{}, 2, 0, 2, 0, 2)
                                 : MakeLinkageFunction<2, 0, 2, 0>(TypedStateJump{}, 2)));
    const Solved s =
        Solve(p, TranscriptionKind::kHermiteSimpson, {Mesh::Uniform(4), Mesh::Uniform(4)});
    EXPECT_NEAR(s.objective, 12.0, 12.0 * 1e-6);
  }
}

TEST(Multiphase, LinkageOfTheWrongSizeSaysWhatItGotAndWhatThePackingIs) {
  Problem p = TwoPhaseBlockMove(0.5);
  p.linkages.push_back(TypedJumpLinkage(MakeLinkageFunction(TypedStateJump{}, 2, 1, 2, 0, 2)));
  try {
    p.Validate();
    FAIL() << "accepted a 7-input linkage between 6-input phases";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("takes 7 inputs"), std::string::npos) << m;
    EXPECT_NE(m.find("packs 6"), std::string::npos) << m;
    EXPECT_NE(m.find("xf_a (2) + tf_a (1) + p_a (0)"), std::string::npos) << m;
  }
}

int CountRows(CollocationProblem& cp, const std::string& needle) {
  int n = 0;
  for (int r = 0; r < cp.nlp().num_constraints(); ++r) {
    n += cp.nlp().constraint_label(r).find(needle) != std::string::npos;
  }
  return n;
}

TEST(Multiphase, ContinuityRowsThatTheBoundsFixAreNotAdded) {
  const auto tr = MakeTranscription(TranscriptionKind::kHermiteSimpson);
  Problem fixed = TwoPhaseBlockMove(0.5);  // tf_a = t0_b = 0.5 fixed
  fixed.LinkConsecutivePhases();
  auto cp = tr->Build(fixed, {Mesh::Uniform(4), Mesh::Uniform(4)});
  EXPECT_EQ(CountRows(*cp, "/ time"), 0);
  EXPECT_EQ(CountRows(*cp, "/ state"), 2);
  Problem free = fixed;
  free.phases[0].tf = free.phases[1].t0 = EndpointBounds::Free(0.2, 0.8);
  cp = tr->Build(free, {Mesh::Uniform(4), Mesh::Uniform(4)});
  EXPECT_EQ(CountRows(*cp, "/ time"), 1);
  // Fixed to different values: continuity is impossible, and the message says why.
  Problem clash = fixed;
  clash.phases[1].t0 = EndpointBounds::Fixed(0.6);
  try {
    tr->Build(clash, {Mesh::Uniform(4), Mesh::Uniform(4)});
    FAIL() << "accepted tf_a = 0.5 linked to t0_b = 0.6";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time is fixed to 0.5"), std::string::npos) << e.what();
  }
}

// Minimum time for the double integrator (Dynamics above) from rest at 0 to rest at 1 with
// |u| <= 1: bang-bang, T* = 2 (switch at t = 1).

TEST(Helpers, MakeFinalTimeGivesMinimumTime) {
  Phase ph("min-time", 2, 1);
  ph.tf = EndpointBounds::Free(0.1, 10.0);
  ph.tf_guess = 3.0;
  ph.u_lower[0] = -1.0;
  ph.u_upper[0] = 1.0;
  ph.x0_lower = ph.x0_upper = Eigen::Vector2d(0.0, 0.0);
  ph.xf_lower = ph.xf_upper = Eigen::Vector2d(1.0, 0.0);
  ph.xf_guess = Eigen::Vector2d(1.0, 0.0);
  ph.dynamics = MakePointFunction<2, 1, 0>(Dynamics{}, 2);
  ph.mayer = MakeFinalTime(ph);
  Problem p;
  p.phases.push_back(ph);
  const Solved s = Solve(p, TranscriptionKind::kHermiteSimpson, {Mesh::Uniform(40)});
  EXPECT_NEAR(s.objective, 2.0, 2e-3);
  // MakeDuration with a free start gives the same duration.
  p.phases[0].t0 = EndpointBounds::Free(-1.0, 1.0);
  p.phases[0].mayer = MakeDuration(2, 0);
  const Solved d = Solve(p, TranscriptionKind::kHermiteSimpson, {Mesh::Uniform(40)});
  EXPECT_NEAR(d.solution.phases[0].tf - d.solution.phases[0].t0, 2.0, 2e-3);
}

struct FinalX {
  template <typename T>
  bool operator()(const T*, const T&, const T* xf, const T&, const T*, T* out) const {
    out[0] = xf[0];
    return true;
  }
};

TEST(Helpers, MaximizationIsReportedAsTheMaximizedValue) {
  // Maximum range of the double integrator: x(1)* = 0.25 (see examples/double_integrator.cc).
  Phase ph("range", 2, 1);
  ph.u_lower[0] = -1.0;
  ph.u_upper[0] = 1.0;
  ph.x0_lower = ph.x0_upper = Eigen::Vector2d(0.0, 0.0);
  ph.xf_lower[1] = ph.xf_upper[1] = 0.0;
  ph.dynamics = MakePointFunction<2, 1, 0>(Dynamics{}, 2);
  ph.mayer = MakeEventFunction<2, 0>(FinalX{}, 1);
  Problem p;
  p.phases.push_back(ph);
  p.maximize = true;
  const Solved s = Solve(p, TranscriptionKind::kHermiteSimpson, {Mesh::Uniform(40)});
  EXPECT_NEAR(s.objective, 0.25, 1e-3);
  EXPECT_NEAR(s.result.objective, 0.25, 1e-3);  // not -0.25
  EXPECT_TRUE(s.result.maximized);
  EXPECT_NE(s.result.BriefReport().find("(maximized)"), std::string::npos);
  EXPECT_NE(s.result.BriefReport().find("objective 0.25"), std::string::npos)
      << s.result.BriefReport();
}

struct Control {
  template <typename T>
  bool operator()(const T*, const T* u, const T*, const T&, T* out) const {
    out[0] = u[0];
    return true;
  }
};

// path_row finds the rows of a path constraint at a collocation point, and bounds changed
// after the build (Nlp::SetConstraintBounds, SetVariableBounds) take effect in the solve:
// block-move's control is u = 6 - 12 t, so a bound |u| <= 3 at the first node binds there.
TEST(Multiphase, PathRowsCanBeRetightenedAfterTheBuild) {
  Problem p = TwoPhaseBlockMove(0.5);
  BoundedFunction c;
  c.name = "u-limit";
  c.function = MakePointFunction<2, 1, 0>(Control{}, 1);
  c.lower = Eigen::VectorXd::Constant(1, -100.0);
  c.upper = Eigen::VectorXd::Constant(1, 100.0);
  c.skip_last_point = true;
  p.phases[0].path.push_back(c);
  p.LinkConsecutivePhases();
  auto cp = MakeTranscription(TranscriptionKind::kHermiteSimpson)
                ->Build(p, {Mesh::Uniform(4), Mesh::Uniform(4)});
  Nlp& nlp = cp->nlp();
  const int last = cp->num_points(0) - 1;
  EXPECT_EQ(cp->path_row(0, last, 0), -1);  // skipped
  const int row = cp->path_row(0, 0, 0);
  ASSERT_GE(row, 0);
  EXPECT_NE(nlp.constraint_label(row).find("point 0"), std::string::npos)
      << nlp.constraint_label(row);
  EXPECT_NE(nlp.constraint_label(row).find("u-limit"), std::string::npos);
  EXPECT_EQ(cp->path_row(0, 1, 0), row + 1);
  nlp.SetConstraintBounds(row, -3.0, 3.0);
  SolverOptions options;
  options.tolerance = 1e-10;
  const SolveResult r = MakeSolver("ipopt")->Solve(nlp, options);
  ASSERT_TRUE(r.success()) << r.FullReport();
  EXPECT_NEAR(r.x[cp->control_index(0, 0)], 3.0, 1e-6);
  EXPECT_GT(cp->Objective(r.x), 12.0);  // the unconstrained optimum is no longer feasible

  // A variable bound the same way: fix the first control at 2.
  nlp.SetVariableBounds(cp->control_index(0, 0), 2.0, 2.0);
  const SolveResult r2 = MakeSolver("ipopt")->Solve(nlp, options);
  ASSERT_TRUE(r2.success()) << r2.FullReport();
  EXPECT_NEAR(r2.x[cp->control_index(0, 0)], 2.0, 1e-9);

  EXPECT_THROW(nlp.SetConstraintBounds(nlp.num_constraints(), 0, 1), InputError);
  EXPECT_THROW(nlp.SetConstraintBounds(row, 1, 0), InputError);
  EXPECT_THROW(nlp.SetVariableBounds(-1, 0, 1), InputError);
  EXPECT_THROW(nlp.SetVariableBounds(0, std::nan(""), 1), InputError);
}

}  // namespace
}  // namespace sotp

namespace sotp {
namespace {

TEST(Messages, EndpointBoundsOutsideTheStateBoundsShowBothIntervals) {
  Problem p = TwoPhaseBlockMove(0.5);
  p.phases[0].x_upper[0] = 0.8;
  p.phases[0].x0_lower[0] = p.phases[0].x0_upper[0] = 0.9;
  try {
    MakeTranscription(TranscriptionKind::kHermiteSimpson)
        ->Build(p, {Mesh::Uniform(4), Mesh::Uniform(4)});
    FAIL() << "accepted x0 = 0.9 with x <= 0.8";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bounds on x0 component x0 [0.9, 0.9] do not meet the "
                                         "state bounds x_lower/x_upper [-inf, 0.8]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sotp

namespace sotp {
namespace {

// Dynamics that are NaN for x < 0.5: the initial guess (x from 0 to 1) hits it at once.
struct NanBelowHalf {
  template <typename T>
  bool operator()(const T* x, const T* u, const T*, const T&, T* xdot) const {
    using std::sqrt;
    xdot[0] = x[1];
    xdot[1] = u[0] + sqrt(x[0] - 0.5);  // sqrt of a negative number: NaN
    return true;
  }
};

TEST(Messages, NanFromAUserFunctionNamesFunctionPointComponentAndValueOnEveryBackend) {
  Problem p = TwoPhaseBlockMove(0.5);
  p.phases.resize(1);
  p.phases[0].tf = EndpointBounds::Fixed(1.0);
  p.phases[0].xf_lower = p.phases[0].xf_upper = Eigen::Vector2d(1.0, 0.0);
  p.phases[0].dynamics = MakePointFunction<2, 1, 0>(NanBelowHalf{}, 2);
  for (const char* backend : {"ipopt", "ipopt-lbfgs", "nlopt-slsqp", "nlopt-auglag"}) {
    auto cp = MakeTranscription(TranscriptionKind::kHermiteSimpson)->Build(p, {Mesh::Uniform(4)});
    const SolveResult r = MakeSolver(backend)->Solve(cp->nlp(), SolverOptions{});
    EXPECT_FALSE(r.success()) << backend;
    // Ipopt meets it first in a Jacobian pass ("has a non-finite derivative"), SLSQP in a value
    // pass ("= nan"); both name the function, the point, the component and the inputs.
    EXPECT_NE(r.message.find("first failed evaluation: function 'first.dynamics at start' output "
                             "x1 "),
              std::string::npos)
        << backend << ": " << r.message;
    EXPECT_TRUE(r.message.find("x1 = nan (value pass)") != std::string::npos ||
                r.message.find("x1 has a non-finite derivative") != std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("at first.x@start.x0 = 0, first.x@start.x1 = 0, first.u@start.u0 = 0"),
              std::string::npos)
        << r.message;
  }
}

// Compressed Hermite–Simpson and Radau (degree 3) reproduce the cubic optimum exactly too, so the
// multiphase cases above give J = 12 with them: continuity linkages on unequal meshes, a general
// linkage function, and a free switching time.
class MultiphaseNewMethods : public ::testing::TestWithParam<TranscriptionKind> {};

TEST_P(MultiphaseNewMethods, LinkagesAndFreeSwitchingTimeGiveTheOnePhaseOptimum) {
  const TranscriptionKind kind = GetParam();
  Problem p = TwoPhaseBlockMove(0.3);
  p.LinkConsecutivePhases();
  const Solved a = Solve(p, kind, {Mesh::Uniform(5), Mesh::FromPoints({0.0, 0.4, 1.0})});
  EXPECT_NEAR(a.objective, 12.0, 12.0 * 1e-6);
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    const PhaseSolution& ps = t <= 0.3 ? a.solution.phases[0] : a.solution.phases[1];
    EXPECT_NEAR(ps.State(t)[0], 3 * t * t - 2 * t * t * t, 1e-7) << t;
    EXPECT_NEAR(ps.Control(t)[0], 6 - 12 * t, 1e-6) << t;
  }

  const Solved g = Solve(FunctionLinkedBlockMove(), kind, {Mesh::Uniform(4), Mesh::Uniform(4)});
  EXPECT_NEAR(g.objective, 12.0, 12.0 * 1e-6);

  const Solved s = Solve(FreeSwitchBlockMove(), kind, {Mesh::Uniform(6), Mesh::Uniform(6)});
  EXPECT_NEAR(s.objective, 12.0, 12.0 * 1e-6);
  EXPECT_NEAR(s.solution.phases[0].tf, s.solution.phases[1].t0, 1e-9);
}

// Radau with a degree per interval, different in the two phases (>= 3, so the cubic optimum is
// exact): the same J = 12 with continuity linkages on unequal meshes and a free switching time.
TEST(MultiphaseMixedDegrees, LinkagesAndFreeSwitchingTimeGiveTheOnePhaseOptimum) {
  Problem p = TwoPhaseBlockMove(0.3);
  p.LinkConsecutivePhases();
  Mesh a = Mesh::Uniform(3), b = Mesh::FromPoints({0.0, 0.4, 1.0});
  a.degree = {3, 6, 4};
  b.degree = {5, 3};
  const Solved s = Solve(p, TranscriptionKind::kRadau, {a, b});
  EXPECT_NEAR(s.objective, 12.0, 12.0 * 1e-6);
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    const PhaseSolution& ps = t <= 0.3 ? s.solution.phases[0] : s.solution.phases[1];
    EXPECT_NEAR(ps.State(t)[0], 3 * t * t - 2 * t * t * t, 1e-7) << t;
    EXPECT_NEAR(ps.Control(t)[0], 6 - 12 * t, 1e-6) << t;
  }
  EXPECT_EQ(s.solution.phases[0].InteriorCount(1), 5);
  EXPECT_EQ(s.solution.phases[1].InteriorCount(0), 4);
  // A degree-1 interval (implicit Euler) cannot hold the cubic: J is off, so the check above can
  // fail. (Degree 2 still gives J = 12 to round-off: LGR with 2 points is exact for the linear
  // control and its square.)
  a.degree = {3, 1, 4};
  const Solved coarse = Solve(p, TranscriptionKind::kRadau, {a, b});
  EXPECT_GT(std::abs(coarse.objective - 12.0), 1e-6);
  Mesh fa = Mesh::Uniform(4), fb = Mesh::Uniform(3);
  fa.degree = {4, 3, 3, 5};
  fb.degree = {3, 7, 3};
  const Solved f = Solve(FreeSwitchBlockMove(), TranscriptionKind::kRadau, {fa, fb});
  EXPECT_NEAR(f.objective, 12.0, 12.0 * 1e-6);
  EXPECT_NEAR(f.solution.phases[0].tf, f.solution.phases[1].t0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Methods, MultiphaseNewMethods,
                         ::testing::Values(TranscriptionKind::kHermiteSimpsonCompressed,
                                           TranscriptionKind::kRadau),
                         [](const auto& param_info) {
                           return param_info.param == TranscriptionKind::kRadau
                                      ? std::string("Radau")
                                      : std::string("HermiteSimpsonCompressed");
                         });

}  // namespace
}  // namespace sotp
