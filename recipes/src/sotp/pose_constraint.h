#pragma once
// Internal: the path constraint (paper eqs. 16 and 45) as a point function of NLP inputs z,
//   c(z) = [ p(q) - R(s)                         (mm, 3)
//            1/2 vee(Rd(s)^T R(q) - R(q)^T Rd(s))  (rad, 3; only with an orientation profile) ]
// where q = z[0..n), p, R is the tool pose, R(s) the path, Rd(s) the desired tool orientation and
// s = s(z) an ArcLengthMap. The orientation error is the sine-scaled rotation vector of Rd^T R,
// zero exactly at R = Rd on the solution branch. Derivatives in q are exact (AD of the
// kinematics); in s they use the path's analytic derivatives for the position and central
// differences of Rd(s) for a varying orientation (exactly zero for a constant one).

#include <memory>
#include <optional>
#include <vector>

#include "arc_length_map.h"
#include "sotp/core/nlp_function.h"
#include "sotp/models/robot_model.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"

namespace sotp::recipes::internal {

class PoseConstraint final : public NlpFunction {
 public:
  PoseConstraint(std::shared_ptr<const models::RobotModel> model, std::shared_ptr<const Path> path,
                 std::optional<OrientationProfile> orientation, int num_inputs,
                 std::shared_ptr<const ArcLengthMap> arc_length);

  int num_inputs() const override { return ni_; }
  int num_outputs() const override { return orientation_ ? 6 : 3; }
  bool HasHessian() const override { return true; }
  bool Evaluate(const double* z, double* out) const override;
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override;
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override;
  std::vector<bool> JacobianStructure() const override;

 private:
  // c at (phi, s) where phi = [p (mm), vec R].
  void Residual(const double* phi, double s, double* out) const;
  void OrientationMap(double s, double L[3][9]) const;
  // dc/ds and d2c/ds2 at (phi, s) (num_outputs each).
  void SDerivatives(const double* phi, double s, double* dc, double* ddc) const;

  std::shared_ptr<const models::RobotModel> model_;
  std::shared_ptr<const Path> path_;
  std::optional<OrientationProfile> orientation_;
  std::shared_ptr<const ArcLengthMap> s_map_;
  std::shared_ptr<NlpFunction> features_;
  int n_, ni_;
  mutable std::vector<double> phi_, phi_jac_, phi_hess_, omega_, grad_s_;
};

}  // namespace sotp::recipes::internal

namespace sotp::recipes::internal {

/// g(q) = c([q, s]) for a function c of [q (n), s] at a fixed arc length s (n inputs).
class FixedArcLengthFunction final : public NlpFunction {
 public:
  FixedArcLengthFunction(std::shared_ptr<const NlpFunction> c, double s);
  int num_inputs() const override { return n_; }
  int num_outputs() const override { return c_->num_outputs(); }
  bool HasHessian() const override { return c_->HasHessian(); }
  bool Evaluate(const double* q, double* out) const override;
  bool EvaluateJacobian(const double* q, double* out, double* jac) const override;
  bool EvaluateHessian(const double* q, const double* w, double* hess) const override;

 private:
  std::shared_ptr<const NlpFunction> c_;
  int n_;
  double s_;
  mutable std::vector<double> z_, jac_, hess_;
};

/// The path constraint differentiated along the path: for c([q, s]) = 0 held for all s by the
/// joint path q(s) with u = dq/ds, its rate
///   r(q, u) = dc/dq (q, s) u + dc/ds (q, s)          (inputs [q (n), u (n)], s fixed)
/// must vanish too. Imposed with c at the mesh nodes it gives the PP the exact slope of the ideal
/// joint path there (see path_planning.cc). Value and Jacobian are exact (c's Jacobian and
/// per-output Hessians); in the Hessian of w^T r the (q, u) block is exact (the Hessian of w^T c)
/// and the (q, q) block, a third derivative of c along d = [u, 1], is the central difference of
/// c's exact Hessian over a step of 1e-4 mm of path (relative error ~1e-10; it shapes Ipopt's
/// steps, not the solution, whose conditions are r and its exact Jacobian).
class PathRateConstraint final : public NlpFunction {
 public:
  PathRateConstraint(std::shared_ptr<const NlpFunction> c, double s);
  int num_inputs() const override { return 2 * n_; }
  int num_outputs() const override { return m_; }
  bool HasHessian() const override { return c_->HasHessian(); }
  bool Evaluate(const double* z, double* out) const override;
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override;
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override;

 private:
  // c's Jacobian at [q, s] into jac_ and r into out.
  bool Rate(const double* z, double* out) const;
  std::shared_ptr<const NlpFunction> c_;
  int n_, m_;
  double s_;
  mutable std::vector<double> zc_, dir_, cout_, jac_, hess_, hess2_, w_;
};

}  // namespace sotp::recipes::internal
