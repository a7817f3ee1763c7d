// The full TP's dynamics residual ID(q, qd, qdd) - tau (tp_functions.h): its structure-
// exploiting exact Jacobian and Hessian (rnea_hessian.h) against forward-over-forward nested-Jet
// AD of models::rnea over all of [q, qd, qdd] (the implementation before, without even the
// zero-block shortcuts), and against central differences of the Jacobian.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "model_workspaces.h"
#include "sotp/core/autodiff.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/models/robot_model.h"
#include "tp_functions.h"

namespace sotp::recipes::internal {
namespace {

using ModelPtr = std::shared_ptr<const models::RobotModel>;

// Reference Jacobian (n x 3n) and Hessian (3n x 3n) over y = [q, qd, a].
struct Reference {
  virtual ~Reference() = default;
  virtual void Jacobian(const double* y, double* out, double* jac) const = 0;
  virtual void Hessian(const double* y, const double* w, double* hess) const = 0;
};
template <int kChunk>
struct ReferenceN final : Reference {
  explicit ReferenceN(const ModelPtr& m)
      : ad(RneaFunctor<kChunk>{m, std::make_shared<ModelWorkspaces<kChunk>>(*m)}, 3 * m->dof(),
           m->dof()) {}
  void Jacobian(const double* y, double* out, double* jac) const override {
    ad.EvaluateJacobian(y, out, jac);
  }
  void Hessian(const double* y, const double* w, double* hess) const override {
    ad.EvaluateHessian(y, w, hess);
  }
  AutoDiffFunction<RneaFunctor<kChunk>, kChunk> ad;
};

std::unique_ptr<Reference> MakeReference(const ModelPtr& m) {
  if (m->dof() == 6) return std::make_unique<ReferenceN<6>>(m);
  return std::make_unique<ReferenceN<8>>(m);
}

// [q, qd, a] -> point input index
int MapY(const FullPointLayout& l, int j) {
  const int n = l.n;
  return j < n ? l.q + j : j < 2 * n ? l.qd + j - n : l.qdd + j - 2 * n;
}

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// A 7-joint chain: ROCR6 plus a prismatic tip joint, with armature and friction on every joint
// (exercises the prismatic recursion, the 8-wide instantiation and the drive terms).
ModelPtr SevenJointModel() {
  models::RobotModelSpec spec = models::MakeModel("rocr6")->ToSpec();
  models::Joint j;
  j.name = "slide";
  j.link_name = "slider";
  j.type = models::JointType::kPrismatic;
  j.origin.p = Eigen::Vector3d(0.02, -0.01, 0.05);
  j.origin.R =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()).toRotationMatrix();
  j.axis = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  j.inertia.mass = 0.7;
  j.inertia.com = Eigen::Vector3d(0.01, 0.02, 0.03);
  j.inertia.rotational = Eigen::Vector3d(2e-3, 3e-3, 1e-3).asDiagonal();
  spec.joints.push_back(j);
  for (size_t i = 0; i < spec.joints.size(); ++i) {
    spec.joints[i].drive.armature = 0.05 + 0.01 * static_cast<double>(i);
    spec.joints[i].drive.viscous = 0.3;
    spec.joints[i].drive.coulomb = 1.5;
    spec.joints[i].drive.coulomb_smoothing = 0.05;
  }
  return std::make_shared<const models::RobotModel>(spec);
}

// A 3-joint chain with a prismatic middle joint (the 6-wide instantiation below its width).
ModelPtr ThreeJointModel() {
  models::RobotModelSpec spec;
  spec.name = "rpr";
  for (int i = 0; i < 3; ++i) {
    models::Joint j;
    j.name = "j" + std::to_string(i);
    j.link_name = "l" + std::to_string(i);
    j.type = i == 1 ? models::JointType::kPrismatic : models::JointType::kRevolute;
    j.origin.p = Eigen::Vector3d(0.1 * i, 0.05, 0.2);
    j.origin.R = Eigen::AngleAxisd(0.4 * (i + 1), Eigen::Vector3d(1.0, -1.0, 0.3).normalized())
                     .toRotationMatrix();
    j.axis = i == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(0.3, 1.0, 0.1).normalized();
    j.inertia.mass = 1.0 + i;
    j.inertia.com = Eigen::Vector3d(0.05, -0.02, 0.1 * (i + 1));
    j.inertia.rotational = Eigen::Vector3d(0.02, 0.03, 0.01).asDiagonal();
    j.drive.armature = 0.1;
    j.drive.viscous = 0.2 * i;
    j.drive.coulomb = 0.8;
    j.drive.coulomb_smoothing = 0.02;
    spec.joints.push_back(j);
  }
  return std::make_shared<const models::RobotModel>(spec);
}

struct Case {
  std::string name;
  ModelPtr model;
};

std::vector<Case> Cases() {
  return {{"rocr6", models::MakeModel("rocr6")},
          {"puma560", models::MakeModel("puma560")},
          {"ur5", models::MakeModel("ur5")},
          {"seven_joint_prismatic", SevenJointModel()},
          {"three_joint_prismatic", ThreeJointModel()}};
}

constexpr int kStates = 25;

// Random point inputs; some velocities are inside the Coulomb smoothing band, where its tanh
// has curvature.
std::vector<double> RandomPoint(const FullPointLayout& l, std::mt19937& rng, int k) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> z(l.num_inputs);
  for (double& x : z) x = 2.0 * u(rng);
  for (int i = 0; i < l.n; ++i) {
    z[l.q + i] = 3.1 * u(rng);
    z[l.qd + i] = (k % 3 == 0 ? 0.03 : 2.0) * u(rng);
    z[l.qdd + i] = 6.0 * u(rng);
    z[l.tau + i] = 50.0 * u(rng);
  }
  return z;
}

TEST(DynamicsResidual, ModelsUnderTestHaveDriveTerms) {
  // ROCR6 has no armature or friction, so the drive terms are covered by the other models.
  int with_drive = 0;
  for (const Case& c : Cases()) with_drive += c.model->has_drive_terms() ? 1 : 0;
  EXPECT_GE(with_drive, 3);
}

TEST(DynamicsResidual, MatchesNestedJetAutoDiff) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Case& c : Cases()) {
    const int n = c.model->dof(), ny = 3 * n;
    const FullPointLayout l = FullPointLayout::Make(n);
    const auto f = MakeDynamicsResidual(c.model, l);
    const auto ref = MakeReference(c.model);
    const int ni = l.num_inputs;
    double worst_h = 0.0, worst_j = 0.0;
    for (int k = 0; k < kStates; ++k) {
      const std::vector<double> z = RandomPoint(l, rng, k);
      std::vector<double> w(n);
      for (double& x : w) x = u(rng);
      std::vector<double> y(ny);
      for (int j = 0; j < ny; ++j) y[j] = z[MapY(l, j)];

      std::vector<double> out(n), out_ref(n), jac(n * ni), jac_ref(n * ny);
      ASSERT_TRUE(f->EvaluateJacobian(z.data(), out.data(), jac.data()));
      ref->Jacobian(y.data(), out_ref.data(), jac_ref.data());
      std::vector<double> jac_ref_full(n * ni, 0.0), out_eval(n);
      ASSERT_TRUE(f->Evaluate(z.data(), out_eval.data()));
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(out[i], out_ref[i] - z[l.tau + i], 1e-10 * (1.0 + std::abs(out_ref[i])));
        EXPECT_NEAR(out[i], out_eval[i], 1e-10 * (1.0 + std::abs(out_ref[i])));
        for (int j = 0; j < ny; ++j) jac_ref_full[i * ni + MapY(l, j)] = jac_ref[i * ny + j];
        jac_ref_full[i * ni + l.tau + i] = -1.0;
      }
      const double jscale = MaxAbs(jac_ref_full);
      for (size_t e = 0; e < jac.size(); ++e) {
        worst_j = std::max(worst_j, std::abs(jac[e] - jac_ref_full[e]) / jscale);
      }

      std::vector<double> hess(ni * ni), hess_ref(ny * ny), hess_ref_full(ni * ni, 0.0);
      ASSERT_TRUE(f->EvaluateHessian(z.data(), w.data(), hess.data()));
      ref->Hessian(y.data(), w.data(), hess_ref.data());
      for (int a = 0; a < ny; ++a) {
        for (int b = 0; b < ny; ++b) {
          hess_ref_full[MapY(l, a) * ni + MapY(l, b)] = hess_ref[a * ny + b];
        }
      }
      const double hscale = MaxAbs(hess_ref_full);
      ASSERT_GT(hscale, 0.0);
      for (size_t e = 0; e < hess.size(); ++e) {
        worst_h = std::max(worst_h, std::abs(hess[e] - hess_ref_full[e]) / hscale);
      }
    }
    EXPECT_LE(worst_j, 1e-9) << c.name;
    EXPECT_LE(worst_h, 1e-9) << c.name;
    std::cout << c.name << ": max |dJ| / max |J| = " << worst_j
              << ", max |dH| / max |H| = " << worst_h << "\n";
  }
}

TEST(DynamicsResidual, HessianMatchesCentralDifferencesOfTheJacobian) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Case& c : Cases()) {
    const int n = c.model->dof();
    const FullPointLayout l = FullPointLayout::Make(n);
    const auto f = MakeDynamicsResidual(c.model, l);
    const int ni = l.num_inputs;
    double worst = 0.0;
    for (int k = 0; k < kStates; ++k) {
      const std::vector<double> z = RandomPoint(l, rng, k);
      std::vector<double> w(n);
      for (double& x : w) x = u(rng);
      std::vector<double> hess(ni * ni), fd(ni * ni);
      ASSERT_TRUE(f->EvaluateHessian(z.data(), w.data(), hess.data()));
      // Column j of the Hessian is d(J^T w)/dz_j.
      std::vector<double> zp = z, out(n), jp(n * ni), jm(n * ni);
      for (int j = 0; j < ni; ++j) {
        const double h = 1e-6 * (1.0 + std::abs(z[j]));
        zp[j] = z[j] + h;
        ASSERT_TRUE(f->EvaluateJacobian(zp.data(), out.data(), jp.data()));
        zp[j] = z[j] - h;
        ASSERT_TRUE(f->EvaluateJacobian(zp.data(), out.data(), jm.data()));
        zp[j] = z[j];
        for (int r = 0; r < ni; ++r) {
          double s = 0.0;
          for (int i = 0; i < n; ++i) s += w[i] * (jp[i * ni + r] - jm[i * ni + r]);
          fd[r * ni + j] = s / (2.0 * h);
        }
      }
      const double scale = MaxAbs(hess);
      for (size_t e = 0; e < hess.size(); ++e) {
        worst = std::max(worst, std::abs(hess[e] - fd[e]) / scale);
      }
    }
    EXPECT_LE(worst, 1e-6) << c.name;
    std::cout << c.name << ": max |H - FD| / max |H| = " << worst << "\n";
  }
}

// The arc speed's Hermite–Simpson cubic on one interval (reduced form, sd(a) = sd_k +
// ht ∫ of the quadratic sdd through the interval's three values): with its points' sd and the
// four inner Bernstein coefficients of its halves (MakeArcSpeedHull) within a cap, the cubic,
// sampled densely, never exceeds the cap; each half's coefficients reproduce that half exactly
// (de Casteljau at its midpoint), and a constant speed gives coefficients equal to it.
TEST(ArcSpeedHull, BernsteinCoefficientsOfBothHalvesBoundTheCubic) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = 0.25;  // normalized width
  for (int trial = 0; trial < 50; ++trial) {
    // z = [s, sd, sdd] at node k, midpoint, node k+1, then t0, tf.
    std::vector<double> z(11, 0.0);
    z[1] = 100 + 10 * U(rng);
    z[2] = 400 * U(rng), z[5] = 400 * U(rng), z[8] = 400 * U(rng);
    z[9] = 0.3, z[10] = 0.3 + 0.2 * (1.5 + U(rng));
    const double ht = (z[10] - z[9]) * h;
    const double uk = z[2], um = z[5], u1 = z[8];
    auto sd = [&](double a) {
      return z[1] + ht * (uk * a + (-3 * uk + 4 * um - u1) * a * a / 2 +
                          (2 * uk - 4 * um + 2 * u1) * a * a * a / 3);
    };
    const auto f = MakeArcSpeedHull(h);
    ASSERT_EQ(f->num_inputs(), 11);
    ASSERT_EQ(f->num_outputs(), 4);
    double b[4];
    ASSERT_TRUE(f->Evaluate(z.data(), b));
    for (int half = 0; half < 2; ++half) {
      const double b0 = sd(0.5 * half), b1 = b[2 * half], b2 = b[2 * half + 1];
      const double b3 = sd(0.5 * half + 0.5);
      double top = -1e300, hull = std::max({b0, b1, b2, b3});
      for (int m = 0; m <= 200; ++m) {
        const double t = m / 200.0;
        const double bern = b0 * (1 - t) * (1 - t) * (1 - t) + 3 * b1 * t * (1 - t) * (1 - t) +
                            3 * b2 * t * t * (1 - t) + b3 * t * t * t;
        const double exact = sd(0.5 * half + 0.5 * t);
        EXPECT_NEAR(bern, exact, 1e-9 * std::abs(exact)) << trial << " half " << half;
        top = std::max(top, exact);
      }
      EXPECT_LE(top, hull * (1 + 1e-12)) << trial;
    }
  }
  std::vector<double> z(11, 0.0);
  z[1] = 80.0, z[10] = 1.0;  // sdd = 0: constant speed
  double b[4];
  ASSERT_TRUE(MakeArcSpeedHull(0.1)->Evaluate(z.data(), b));
  for (double v : b) EXPECT_DOUBLE_EQ(v, 80.0);
}

// A single-output point function f against `ref` (its value from the point inputs), its
// Jacobian against central differences of the value, its Hessian against central differences
// of the Jacobian, and no dependence on inputs where `used` is false; worst errors relative to
// max(1, |ref|).
struct PointCheck {
  double value = 0, jacobian = 0, hessian = 0;
};
PointCheck CheckPointFunction(const NlpFunction& f, const std::vector<double>& z, double ref,
                              const std::function<bool(int)>& used, const std::string& name) {
  const int ni = f.num_inputs();
  PointCheck worst;
  double v = 0;
  std::vector<double> jac(ni), jp(ni), jm(ni), hess(ni * ni);
  EXPECT_TRUE(f.EvaluateJacobian(z.data(), &v, jac.data()));
  const double scale = std::max(1.0, std::abs(ref));
  worst.value = std::abs(v - ref) / scale;
  const double w = 0.7;
  EXPECT_TRUE(f.EvaluateHessian(z.data(), &w, hess.data()));
  std::vector<double> zp = z;
  for (int j = 0; j < ni; ++j) {
    const double h = 1e-6 * (1.0 + std::abs(z[j]));
    double vp = 0, vm = 0;
    zp[j] = z[j] + h;
    EXPECT_TRUE(f.EvaluateJacobian(zp.data(), &vp, jp.data()));
    zp[j] = z[j] - h;
    EXPECT_TRUE(f.EvaluateJacobian(zp.data(), &vm, jm.data()));
    zp[j] = z[j];
    if (!used(j)) {
      EXPECT_EQ(jac[j], 0.0) << name << " input " << j;
    }
    worst.jacobian = std::max(worst.jacobian, std::abs(jac[j] - (vp - vm) / (2 * h)) / scale);
    for (int r = 0; r < ni; ++r) {
      const double fd = w * (jp[r] - jm[r]) / (2 * h);
      worst.hessian = std::max(worst.hessian, std::abs(hess[r * ni + j] - fd) / scale);
    }
  }
  return worst;
}

// The full form's tool-speed row (MakeToolSpeedSquared): |1000 J_p(q) qd|^2 against the model's
// double-precision tool Jacobian, its derivatives against central differences, and no
// dependence outside [q, qd] (CheckPointFunction).
TEST(ToolSpeedSquared, MatchesTheToolJacobianAndCentralDifferences) {
  std::mt19937 rng(5);
  for (const Case& c : Cases()) {
    const int n = c.model->dof();
    const FullPointLayout l = FullPointLayout::Make(n);
    const auto f = MakeToolSpeedSquared(c.model, l);
    auto in = [&](int j, int first) { return j >= first && j < first + n; };
    PointCheck worst;
    for (int k = 0; k < 10; ++k) {
      const std::vector<double> z = RandomPoint(l, rng, k);
      Eigen::VectorXd q(n), qd(n);
      for (int i = 0; i < n; ++i) q[i] = z[l.q + i], qd[i] = z[l.qd + i];
      const double ref =
          (1000.0 * models::tool_jacobian(*c.model, q).topRows(3) * qd).squaredNorm();
      const PointCheck e = CheckPointFunction(
          *f, z, ref, [&](int j) { return in(j, l.q) || in(j, l.qd); }, c.name);
      worst.value = std::max(worst.value, e.value);
      worst.jacobian = std::max(worst.jacobian, e.jacobian);
      worst.hessian = std::max(worst.hessian, e.hessian);
    }
    EXPECT_LE(worst.value, 1e-12) << c.name;
    EXPECT_LE(worst.jacobian, 1e-6) << c.name;
    EXPECT_LE(worst.hessian, 1e-6) << c.name;
    std::cout << c.name << ": tool speed^2 value " << worst.value << ", Jacobian " << worst.jacobian
              << ", Hessian " << worst.hessian << " (relative to max(1, |v|^2))\n";
  }
}

// A cubic joint path of n joints on [10, 30] mm, smooth and nonzero in every derivative.
PpCubic TestCubic(int n) {
  PpCubic cu;
  cu.s0 = 10.0;
  cu.s1 = 30.0;
  cu.c.resize(n, 4);
  for (int i = 0; i < n; ++i) {
    cu.c(i, 0) = 0.1 * i - 0.3;
    cu.c(i, 1) = 0.01 * (i + 1);
    cu.c(i, 2) = -2e-4 * (i - 2);
    cu.c(i, 3) = 3e-6 * (i + 1);
  }
  return cu;
}

// The reduced form's tool-acceleration output |p'(s) sdd + p''(s) sd^2|^2 (cached Taylor terms in
// s) against central differences in time of the tool velocity 1000 J_p(q~(s)) q~'(s) sd along a
// time law s(t), with and without a jerk limit (the output follows qddd then), and its
// derivatives in (s, sd, sdd) against central differences (CheckPointFunction).
TEST(ReducedToolAcceleration, IsTheTimeDerivativeOfTheToolVelocity) {
  const ModelPtr model = models::MakeModel("rocr6");
  const int n = model->dof();
  const PpCubic cu = TestCubic(n);
  // s(t) = 12 + 80 t + 900 t^2 - 4000 t^3 (mm).
  auto law = [](double t, double* z) {
    z[0] = 12 + 80 * t + 900 * t * t - 4000 * t * t * t;
    z[1] = 80 + 1800 * t - 12000 * t * t;
    z[2] = 1800 - 24000 * t;
  };
  auto velocity = [&](double t) -> Eigen::Vector3d {
    double z[3];
    law(t, z);
    Eigen::VectorXd q, qd, qdd;
    JointMotion(cu, z[0], z[1], z[2], &q, &qd, &qdd);
    return 1000.0 * models::tool_jacobian(*model, q).topRows(3) * qd;
  };
  for (const bool jerk : {false, true}) {
    const ArcScale scale{5000.0, 2e5};
    const ReducedFunctions rf = MakeReducedFunctions(model, cu, 0.0, jerk, scale, true);
    const int ni = jerk ? 5 : 4, out = (jerk ? 4 : 3) * n;
    ASSERT_EQ(rf.joint_terms->num_outputs(), out + 1);
    for (const double t : {0.0, 0.05, 0.11}) {
      std::vector<double> z(ni, 0.0);
      law(t, z.data());
      if (jerk) z[2] /= scale.sdd, z[3] = -24000 / scale.sddd;
      z[ni - 1] = t;
      const double h = 1e-5;
      const double ref = ((velocity(t + h) - velocity(t - h)) / (2 * h)).squaredNorm();
      std::vector<double> y(out + 1);
      ASSERT_TRUE(rf.joint_terms->Evaluate(z.data(), y.data()));
      EXPECT_NEAR(y[out], ref, 1e-7 * ref) << "jerk " << jerk << " t " << t;
      // The last output alone, for the derivative check.
      struct Last final : NlpFunction {
        std::shared_ptr<NlpFunction> f;
        int m;
        mutable std::vector<double> buf, jbuf, w;
        int num_inputs() const override { return f->num_inputs(); }
        int num_outputs() const override { return 1; }
        bool HasHessian() const override { return true; }
        bool Evaluate(const double* z, double* o) const override {
          buf.resize(m);
          if (!f->Evaluate(z, buf.data())) return false;
          o[0] = buf[m - 1];
          return true;
        }
        bool EvaluateJacobian(const double* z, double* o, double* jac) const override {
          buf.resize(m);
          jbuf.resize(m * num_inputs());
          if (!f->EvaluateJacobian(z, buf.data(), jbuf.data())) return false;
          o[0] = buf[m - 1];
          std::copy(jbuf.end() - num_inputs(), jbuf.end(), jac);
          return true;
        }
        bool EvaluateHessian(const double* z, const double* wt, double* hess) const override {
          w.assign(m, 0.0);
          w[m - 1] = wt[0];
          return f->EvaluateHessian(z, w.data(), hess);
        }
      } last;
      last.f = rf.joint_terms;
      last.m = out + 1;
      const PointCheck e = CheckPointFunction(
          last, z, ref, [&](int j) { return j < ni - 1; }, "reduced");
      EXPECT_LE(e.jacobian, 1e-6) << "jerk " << jerk << " t " << t;
      EXPECT_LE(e.hessian, 1e-6) << "jerk " << jerk << " t " << t;
    }
  }
}

// The reduced jerk form's joint jerk output qddd = q~''' sd^3 + 3 q~'' sd sdd + q~' sddd against
// central differences in time of its qdd output along a smooth time law s(t) (a cubic in t),
// with the scaled inputs (ArcScale) the NLP uses.
TEST(ReducedJerkTerms, JerkIsTheTimeDerivativeOfTheAcceleration) {
  const ModelPtr model = models::MakeModel("rocr6");
  const int n = model->dof();
  const PpCubic cu = TestCubic(n);
  const ArcScale scale{5000.0, 2e5};
  const ReducedFunctions rf = MakeReducedFunctions(model, cu, 0.0, true, scale);
  ASSERT_EQ(rf.joint_terms->num_inputs(), 5);
  ASSERT_EQ(rf.joint_terms->num_outputs(), 4 * n);
  // s(t) = 12 + 80 t + 900 t^2 - 4000 t^3 (mm), around t = 0.05 s.
  auto law = [](double t, double* z) {
    z[0] = 12 + 80 * t + 900 * t * t - 4000 * t * t * t;
    z[1] = 80 + 1800 * t - 12000 * t * t;
    z[2] = 1800 - 24000 * t;
    z[3] = -24000;
  };
  auto terms = [&](double t, std::vector<double>* out) {
    double z[5];
    law(t, z);
    z[2] /= scale.sdd;
    z[3] /= scale.sddd;
    z[4] = t;
    out->resize(4 * n);
    ASSERT_TRUE(rf.joint_terms->Evaluate(z, out->data()));
  };
  const double t = 0.05, h = 1e-5;
  std::vector<double> y, yp, ym;
  terms(t, &y);
  terms(t + h, &yp);
  terms(t - h, &ym);
  for (int i = 0; i < n; ++i) {
    const double fd = (yp[2 * n + i] - ym[2 * n + i]) / (2 * h);
    EXPECT_NEAR(y[3 * n + i], fd, 1e-6 * (1 + std::abs(fd))) << "joint " << i + 1;
    // and qdd is the time derivative of qd
    const double fd2 = (yp[n + i] - ym[n + i]) / (2 * h);
    EXPECT_NEAR(y[2 * n + i], fd2, 1e-6 * (1 + std::abs(fd2))) << "joint " << i + 1;
  }
}

}  // namespace
}  // namespace sotp::recipes::internal
