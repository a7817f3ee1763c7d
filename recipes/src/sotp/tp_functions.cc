#include "tp_functions.h"

#include <algorithm>
#include <array>
#include <limits>
#include <memory>

#include "model_workspaces.h"
#include "path_point.h"
#include "rnea_hessian.h"
#include "sotp/core/point_function.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"

namespace sotp::recipes::internal {
namespace {

// [qd, qdd, sd, sdd]: a selection, so its derivatives are written out.
class StateRate final : public NlpFunction {
 public:
  explicit StateRate(const FullPointLayout& l) : l_(l) {
    for (int i = 0; i < l.n; ++i) src_.push_back(l.qd + i);
    for (int i = 0; i < l.n; ++i) src_.push_back(l.qdd + i);
    src_.push_back(l.sd);
    src_.push_back(l.sdd);
  }
  int num_inputs() const override { return l_.num_inputs; }
  int num_outputs() const override { return static_cast<int>(src_.size()); }
  bool HasHessian() const override { return true; }
  bool Evaluate(const double* z, double* out) const override {
    for (size_t i = 0; i < src_.size(); ++i) out[i] = z[src_[i]];
    return true;
  }
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Evaluate(z, out);
    const int ni = num_inputs();
    std::fill(jac, jac + num_outputs() * ni, 0.0);
    for (size_t i = 0; i < src_.size(); ++i) jac[i * ni + src_[i]] = 1.0;
    return true;
  }
  bool EvaluateHessian(const double*, const double*, double* hess) const override {
    std::fill(hess, hess + num_inputs() * num_inputs(), 0.0);
    return true;
  }
  std::vector<bool> JacobianStructure() const override {
    const int ni = num_inputs();
    std::vector<bool> st(static_cast<size_t>(num_outputs()) * ni, false);
    for (size_t i = 0; i < src_.size(); ++i) st[i * ni + src_[i]] = true;
    return st;
  }
  std::vector<bool> HessianStructure() const override {
    return std::vector<bool>(static_cast<size_t>(num_inputs()) * num_inputs(), false);
  }

 private:
  FullPointLayout l_;
  std::vector<int> src_;
};

// ID(q, qd, a) - tau on the full point inputs; the derivatives are taken over [q, qd, a] only.
// Up to InverseDynamicsDerivatives::kMaxDof joints they come from its structure-exploiting exact
// passes (rnea_hessian.h; on ROCR6 the Hessian is ~20x, the Jacobian ~3x faster than the
// nested-Jet AD of models::rnea it replaces); larger models fall back to that AD.
template <int kChunk>
class DynamicsResidual final : public NlpFunction {
 public:
  DynamicsResidual(std::shared_ptr<const models::RobotModel> model, const FullPointLayout& l)
      : n_(model->dof()), l_(l),
        rnea_(RneaFunctor<kChunk>{model, std::make_shared<ModelWorkspaces<kChunk>>(*model)}, 3 * n_,
              n_),
        y_(3 * n_), jac_(3 * n_ * n_), hess_(9 * n_ * n_) {
    // The model outlives derivs_: rnea_'s functor holds it.
    if (InverseDynamicsDerivatives::Supports(*model)) {
      derivs_ = std::make_unique<InverseDynamicsDerivatives>(*model);
    }
    // ID = M(q) a + h(q, qd): linear in a and M does not depend on qd, so with chunks
    // [q | qd | a] of n inputs each the (a, a) and (a, qd) blocks vanish.
    if (kChunk == n_) {
      rnea_.SetZeroHessianBlock(2, 2);
      rnea_.SetZeroHessianBlock(2, 1);
    }
  }
  int num_inputs() const override { return l_.num_inputs; }
  int num_outputs() const override { return n_; }
  bool HasHessian() const override { return true; }
  bool Evaluate(const double* z, double* out) const override {
    Gather(z);
    if (!rnea_.Evaluate(y_.data(), out)) return false;
    for (int i = 0; i < n_; ++i) out[i] -= z[l_.tau + i];
    return true;
  }
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Gather(z);
    if (derivs_) {
      derivs_->Jacobian(y_.data(), y_.data() + n_, y_.data() + 2 * n_, out, jac_.data());
    } else if (!rnea_.EvaluateJacobian(y_.data(), out, jac_.data())) {
      return false;
    }
    const int ni = num_inputs(), ny = 3 * n_;
    std::fill(jac, jac + n_ * ni, 0.0);
    for (int i = 0; i < n_; ++i) {
      out[i] -= z[l_.tau + i];
      for (int j = 0; j < ny; ++j) jac[i * ni + Map(j)] = jac_[i * ny + j];
      jac[i * ni + l_.tau + i] = -1.0;
    }
    return true;
  }
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
    Gather(z);
    if (derivs_) {
      derivs_->WeightedHessian(y_.data(), y_.data() + n_, y_.data() + 2 * n_, w, hess_.data());
    } else if (!rnea_.EvaluateHessian(y_.data(), w, hess_.data())) {
      return false;
    }
    const int ni = num_inputs(), ny = 3 * n_;
    std::fill(hess, hess + ni * ni, 0.0);
    for (int a = 0; a < ny; ++a) {
      for (int b = 0; b < ny; ++b) hess[Map(a) * ni + Map(b)] = hess_[a * ny + b];
    }
    return true;
  }
  // The patterns are those rnea_ detected on [q, qd, a] (sotp/core/autodiff.h; both derivative
  // paths compute the same exact derivatives).
  std::vector<bool> JacobianStructure() const override {
    const int ni = num_inputs(), ny = 3 * n_;
    const std::vector<bool> r = rnea_.JacobianStructure();
    std::vector<bool> s(static_cast<size_t>(n_) * ni, false);
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < ny; ++j) s[i * ni + Map(j)] = r[i * ny + j];
      s[i * ni + l_.tau + i] = true;
    }
    return s;
  }
  std::vector<bool> HessianStructure() const override {
    const int ni = num_inputs(), ny = 3 * n_;
    const std::vector<bool> r = rnea_.HessianStructure();
    std::vector<bool> s(static_cast<size_t>(ni) * ni, false);
    for (int a = 0; a < ny; ++a) {
      for (int b = 0; b < ny; ++b) s[Map(a) * ni + Map(b)] = r[a * ny + b];
    }
    return s;
  }

 private:
  // [q, qd, a] -> z index
  int Map(int j) const {
    return j < n_ ? l_.q + j : j < 2 * n_ ? l_.qd + j - n_ : l_.qdd + j - 2 * n_;
  }
  void Gather(const double* z) const {
    for (int j = 0; j < 3 * n_; ++j) y_[j] = z[Map(j)];
  }
  int n_;
  FullPointLayout l_;
  AutoDiffFunction<RneaFunctor<kChunk>, kChunk> rnea_;
  std::unique_ptr<InverseDynamicsDerivatives> derivs_;  // null: fall back to rnea_
  mutable std::vector<double> y_, jac_, hess_;
};

// |J_p(q) qd|^2 (mm/s)^2 from y = [q, qd] (2n inputs), in the workspaces of its scalar type.
struct ToolSpeedSquared {
  static constexpr bool kFixedJetWidth = true;  // workspaces for the 6-wide Jets only
  std::shared_ptr<const models::RobotModel> model;
  std::shared_ptr<ModelWorkspaces<6>> ws;
  template <typename T>
  bool operator()(const T* y, T* out) const {
    const int n = model->dof();
    models::Vec<T>& q = ws->template vectors<T>()[0];
    for (int i = 0; i < n; ++i) q(i) = y[i];
    Eigen::Matrix<T, 6, Eigen::Dynamic> J;
    models::tool_jacobian(*model, ws->template data<T>(), q, J);
    T sum = T(0.0);
    for (int r = 0; r < 3; ++r) {
      T v = T(0.0);
      for (int i = 0; i < n; ++i) v += J(r, i) * y[n + i];
      v = v * 1000.0;  // m/s -> mm/s
      sum += v * v;
    }
    out[0] = sum;
    return true;
  }
};

// f(y) on the point inputs z with y = z[index]: its derivatives scattered into z's.
class GatheredFunction final : public NlpFunction {
 public:
  GatheredFunction(std::shared_ptr<NlpFunction> f, std::vector<int> index, int num_inputs)
      : f_(std::move(f)), index_(std::move(index)), ni_(num_inputs), y_(index_.size()),
        jac_(index_.size() * f_->num_outputs()), hess_(index_.size() * index_.size()) {}
  int num_inputs() const override { return ni_; }
  int num_outputs() const override { return f_->num_outputs(); }
  bool HasHessian() const override { return f_->HasHessian(); }
  bool Evaluate(const double* z, double* out) const override {
    Gather(z);
    return f_->Evaluate(y_.data(), out);
  }
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Gather(z);
    if (!f_->EvaluateJacobian(y_.data(), out, jac_.data())) return false;
    const int m = num_outputs(), ny = static_cast<int>(index_.size());
    std::fill(jac, jac + m * ni_, 0.0);
    for (int r = 0; r < m; ++r) {
      for (int a = 0; a < ny; ++a) jac[r * ni_ + index_[a]] = jac_[r * ny + a];
    }
    return true;
  }
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
    Gather(z);
    if (!f_->EvaluateHessian(y_.data(), w, hess_.data())) return false;
    const int ny = static_cast<int>(index_.size());
    std::fill(hess, hess + ni_ * ni_, 0.0);
    for (int a = 0; a < ny; ++a) {
      for (int b = 0; b < ny; ++b) hess[index_[a] * ni_ + index_[b]] = hess_[a * ny + b];
    }
    return true;
  }
  std::vector<bool> JacobianStructure() const override {
    const std::vector<bool> r = f_->JacobianStructure();
    const int m = num_outputs(), ny = static_cast<int>(index_.size());
    std::vector<bool> s(static_cast<size_t>(m) * ni_, false);
    for (int o = 0; o < m; ++o) {
      for (int a = 0; a < ny; ++a) s[o * ni_ + index_[a]] = r[o * ny + a];
    }
    return s;
  }
  std::vector<bool> HessianStructure() const override {
    const std::vector<bool> r = f_->HessianStructure();
    const int ny = static_cast<int>(index_.size());
    std::vector<bool> s(static_cast<size_t>(ni_) * ni_, false);
    for (int a = 0; a < ny; ++a) {
      for (int b = 0; b < ny; ++b) s[index_[a] * ni_ + index_[b]] = r[a * ny + b];
    }
    return s;
  }

 private:
  void Gather(const double* z) const {
    for (size_t a = 0; a < index_.size(); ++a) y_[a] = z[index_[a]];
  }
  std::shared_ptr<NlpFunction> f_;
  std::vector<int> index_;
  int ni_;
  mutable std::vector<double> y_, jac_, hess_;
};

// w * sum of the first `count` controls squared on z = [x, u, p, t]: quadratic, so its
// derivatives are written out (AD of it over all point inputs cost ~5 % of a full TP run).
class ControlEnergy final : public NlpFunction {
 public:
  ControlEnergy(int nx, int nu, int np, int count, double w)
      : nx_(nx), ni_(nx + nu + np + 1), count_(count), w_(w) {}
  int num_inputs() const override { return ni_; }
  int num_outputs() const override { return 1; }
  bool HasHessian() const override { return true; }
  bool Evaluate(const double* z, double* out) const override {
    double sum = 0.0;
    for (int i = 0; i < count_; ++i) sum += z[nx_ + i] * z[nx_ + i];
    out[0] = w_ * sum;
    return true;
  }
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Evaluate(z, out);
    std::fill(jac, jac + ni_, 0.0);
    for (int i = 0; i < count_; ++i) jac[nx_ + i] = 2.0 * w_ * z[nx_ + i];
    return true;
  }
  bool EvaluateHessian(const double*, const double* weights, double* hess) const override {
    std::fill(hess, hess + ni_ * ni_, 0.0);
    for (int i = 0; i < count_; ++i) hess[(nx_ + i) * ni_ + nx_ + i] = 2.0 * w_ * weights[0];
    return true;
  }
  std::vector<bool> JacobianStructure() const override {
    std::vector<bool> st(ni_, false);
    for (int i = 0; i < count_; ++i) st[nx_ + i] = true;
    return st;
  }
  std::vector<bool> HessianStructure() const override {
    std::vector<bool> st(static_cast<size_t>(ni_) * ni_, false);
    for (int i = 0; i < count_; ++i) st[(nx_ + i) * ni_ + nx_ + i] = true;
    return st;
  }

 private:
  int nx_, ni_, count_;
  double w_;
};

// Reduced: tau, qd, qdd along the PP cubic, inputs [s, sd, sdd, t]. Along a fixed joint path
//   tau = A(s) sdd + B(s) sd^2 + g(s) + friction(q'(s) sd),
//   A = M q' (+ armature q'),  B = M q'' + C(q, q') q' (+ armature q''),
// so the only hard dependence is on s. A, B, g and their first two s-derivatives come from
// three RNEA passes with a one-direction nested Jet, cached per point; the AD scalar then only
// carries the second-order Taylor expansion in s, which is exact for first and second
// derivatives at the point.
constexpr int kReducedChunk = 4;
using J11 = ceres::Jet<ceres::Jet<double, 1>, 1>;

class ArcTermsCache {
 public:
  /// With `tool`, also the tool point's p'(s) and p''(s) (mm) and their s-derivatives.
  ArcTermsCache(std::shared_ptr<const models::RobotModel> model, PpCubic cubic, bool tool)
      : model_(std::move(model)), cubic_(std::move(cubic)), n_(model_->dof()), tool_(tool),
        drive_(*model_), data_(*model_), q_(n_), dq_(n_), ddq_(n_), zero_(n_), A_(n_), B_(n_),
        g_(n_) {
    for (auto& e : entries_) e.terms.resize(n_, 9);
    for (int i = 0; i < n_; ++i) zero_(i) = J11(ceres::Jet<double, 1>(0.0));
  }
  bool friction() const { return drive_.friction; }
  bool tool() const { return tool_; }
  const PpCubic& cubic() const { return cubic_; }
  const models::RobotModel& model() const { return *model_; }

  struct Entry {
    double s = std::numeric_limits<double>::quiet_NaN();
    Eigen::MatrixXd terms;                // n x 9: [A, A', A'', B, B', B'', g, g', g'']
    Eigen::Matrix<double, 3, 6> tool_pp;  // with tool(): see At
  };
  /// The terms at s: `terms`, and with tool() `tool_pp`, the tool point's p' and p'' (mm) with
  /// their first two s-derivatives each, p(s) = fKine(q~(s)): p' = J_p q~' and p'' = the tool
  /// acceleration along q~ at unit arc speed (models::tool_acceleration).
  const Entry& At(double s) {
    for (const auto& e : entries_) {
      if (e.s == s) return e;
    }
    Entry& e = entries_[next_];
    next_ = (next_ + 1) % kEntries;
    e.s = s;
    ceres::Jet<double, 1> inner(s);
    inner.v[0] = 1.0;
    J11 sj(inner);
    sj.v[0] = ceres::Jet<double, 1>(1.0);
    EvalCubic(cubic_, sj, q_.data(), dq_.data(), ddq_.data());
    PathTorqueCoefficients(*model_, drive_, data_, q_, dq_, ddq_, zero_, &A_, &B_, &g_);
    auto store = [&](int col, const models::Vec<J11>& v) {
      for (int i = 0; i < n_; ++i) {
        e.terms(i, col) = v(i).a.a;
        e.terms(i, col + 1) = v(i).a.v[0];
        e.terms(i, col + 2) = v(i).v[0].v[0];
      }
    };
    store(0, A_);
    store(3, B_);
    store(6, g_);
    if (tool_) {
      for (int which = 0; which < 2; ++which) {
        // p' is the tool acceleration of (q~, 0, q~'), p'' that of (q~, q~', q~'').
        models::tool_acceleration(*model_, data_, q_, which == 0 ? zero_ : dq_,
                                  which == 0 ? dq_ : ddq_, tool_a_);
        for (int r = 0; r < 3; ++r) {
          e.tool_pp(r, 3 * which) = 1000.0 * tool_a_(r).a.a;
          e.tool_pp(r, 3 * which + 1) = 1000.0 * tool_a_(r).a.v[0];
          e.tool_pp(r, 3 * which + 2) = 1000.0 * tool_a_(r).v[0].v[0];
        }
      }
    }
    return e;
  }

 private:
  static constexpr int kEntries = 16;
  std::shared_ptr<const models::RobotModel> model_;
  PpCubic cubic_;
  int n_;
  bool tool_;
  DriveTerms drive_;
  models::RobotData<J11> data_;
  models::Vec<J11> q_, dq_, ddq_, zero_, A_, B_, g_;
  Eigen::Matrix<J11, 3, 1> tool_a_;
  std::array<Entry, kEntries> entries_;
  int next_ = 0;
};

// With `jerk` the inputs are [s, sd, sdd, sddd, t] and the outputs [tau, qd, qdd, qddd] (4n),
// qddd = q~''' sd^3 + 3 q~'' sd sdd + q~' sddd.
struct ReducedTerms {
  std::shared_ptr<ArcTermsCache> cache;
  bool energy_only = false;
  double weight = 1.0;
  bool jerk = false;
  ArcScale scale;  // with jerk: z[2] = sdd / scale.sdd, z[3] = sddd / scale.sddd
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const models::RobotModel& model = cache->model();
    const int n = model.dof();
    const double s0 = models::ValueOf(z[0]);
    const ArcTermsCache::Entry& entry = cache->At(s0);
    const Eigen::MatrixXd& c = entry.terms;
    const T ds = z[0] - s0, sd = z[1], sdd = jerk ? z[2] * scale.sdd : z[2];
    const T sd2 = sd * sd;
    T q[16] = {}, dq[16] = {}, ddq[16] = {}, tau[16] = {};
    if (n > 16) return false;
    EvalCubic(cache->cubic(), z[0], q, dq, ddq);
    models::Vec<T> qd(cache->friction() ? n : 0);
    for (int i = 0; i < n; ++i) {
      const T A = Taylor(ds, c(i, 0), c(i, 1), c(i, 2));
      const T B = Taylor(ds, c(i, 3), c(i, 4), c(i, 5));
      const T g = Taylor(ds, c(i, 6), c(i, 7), c(i, 8));
      tau[i] = A * sdd + B * sd2 + g;
      if (cache->friction()) qd(i) = dq[i] * sd;
    }
    if (cache->friction()) {
      const models::Vec<T> f = models::friction_torques<T>(model, qd);
      for (int i = 0; i < n; ++i) tau[i] = tau[i] + f(i);
    }
    if (energy_only) {
      out[0] = tau[0] * tau[0];
      for (int i = 1; i < n; ++i) out[0] += tau[i] * tau[i];
      out[0] = out[0] * weight;
      return true;
    }
    for (int i = 0; i < n; ++i) {
      out[i] = tau[i];
      out[n + i] = dq[i] * sd;
      out[2 * n + i] = ddq[i] * sd2 + dq[i] * sdd;
    }
    if (jerk) {
      const T sddd = z[3] * scale.sddd;
      for (int i = 0; i < n; ++i) {
        const double dddq = 6.0 * cache->cubic().c(i, 3);
        out[3 * n + i] = dddq * sd2 * sd + 3.0 * ddq[i] * sd * sdd + dq[i] * sddd;
      }
    }
    if (cache->tool()) out[(jerk ? 4 : 3) * n] = ToolAccelerationSquared(entry, ds, sd, sdd);
    return true;
  }
  // The second-order Taylor expansion v + v' ds + v'' ds^2 / 2 of a cached term.
  template <typename T>
  static T Taylor(const T& ds, double v, double d1, double d2) {
    return v + ds * (d1 + 0.5 * d2 * ds);
  }
  // |p'(s) sdd + p''(s) sd^2|^2, (mm/s^2)^2, at s = entry.s + ds.
  template <typename T>
  static T ToolAccelerationSquared(const ArcTermsCache::Entry& entry, const T& ds, const T& sd,
                                   const T& sdd) {
    const Eigen::Matrix<double, 3, 6>& p = entry.tool_pp;
    T sum = T(0.0);
    for (int r = 0; r < 3; ++r) {
      const T dp = Taylor(ds, p(r, 0), p(r, 1), p(r, 2));
      const T ddp = Taylor(ds, p(r, 3), p(r, 4), p(r, 5));
      const T a = dp * sdd + ddp * (sd * sd);
      sum += a * a;
    }
    return sum;
  }
};

// ReducedTerms at fraction a of a Hermite–Simpson interval (see ReducedFunctions::between).
// NX states per point, a chain: x_i' = rate[i] x_{i+1}, the last one's rate is the control's,
// so each point's NLP variables [x, u] hold every state's rate right after it.
// The terms take s and sd from their state interpolants, and the arc acceleration (and with
// NX = 3 the arc jerk) as the sampled motion has them: the slope of sd's interpolant, the
// quadratic through sd's rates at the three points (NX = 2: the controls; NX = 3: the sdd
// states, whose own cubic interpolant is another curve), and that quadratic's slope. The limit
// check measures the joint and tool accelerations and the jerk on that sampled motion.
template <int NX>
struct ReducedTermsBetween {
  ReducedTerms terms;
  double a, h;  // fraction, normalized interval width
  std::array<double, NX> rate;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    static_assert(NX == 2 || NX == 3, "states (s, sd) or (s, sd, sdd)");
    constexpr int w = NX + 1;  // variables per point
    const T* pk = z;
    const T* pm = z + w;
    const T* p1 = z + 2 * w;
    const T ht = (z[3 * w + 1] - z[3 * w]) * h;  // interval duration
    T y[NX + 2];
    for (int i = 0; i < 2; ++i) {
      const T fk = pk[i + 1] * rate[i], fm = pm[i + 1] * rate[i], f1 = p1[i + 1] * rate[i];
      y[i] = pk[i] + ht * (fk * a + (-3.0 * fk + 4.0 * fm - f1) * (0.5 * a * a) +
                           (2.0 * fk - 4.0 * fm + 2.0 * f1) * (a * a * a / 3.0));
    }
    // The quadratic through sd's rate inputs (index 2 of every point) and its slope in a.
    y[2] = pk[2] * (2.0 * (a - 0.5) * (a - 1.0)) - pm[2] * (4.0 * a * (a - 1.0)) +
           p1[2] * (2.0 * a * (a - 0.5));
    if constexpr (NX == 3) {
      const T slope = pk[2] * (4.0 * a - 3.0) - pm[2] * (8.0 * a - 4.0) + p1[2] * (4.0 * a - 1.0);
      y[3] = slope / (ht * rate[2]);  // d/dt of rate[1] y[2], in the control's scaling
    }
    y[NX + 1] = y[0];  // the time argument is unused
    return terms(y, out);
  }
};

// The jerk qddd at one end of a Hermite–Simpson interval of the jerk form (states s, sd, sdd,
// control sddd) as the sampled motion has it. The samples take sd from its state interpolant,
// a cubic whose rate is the quadratic through the three points' sdd; its slope there, not the
// control, is the sampled arc jerk: by the method's defect rows (2 u_k + 2 u_m - u_1) / 3 at the
// start and (-u_k + 2 u_m + 2 u_1) / 3 at the end, up to 5/3 of |u| when the controls
// alternate. Inputs [s, sd, sdd] of the end point, then u_k, u_m, u_1 (scaled as ReducedTerms
// takes them); outputs qddd (n).
struct ReducedJerkAtEnd {
  ReducedTerms terms;
  int end;  // 0: the interval's start, 1: its end
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const T sddd = end == 0 ? (2.0 * z[3] + 2.0 * z[4] - z[5]) * (1.0 / 3.0)
                            : (-z[3] + 2.0 * z[4] + 2.0 * z[5]) * (1.0 / 3.0);
    const T y[5] = {z[0], z[1], z[2], sddd, z[0]};  // the time argument is unused
    T all[4 * 16 + 1];                              // [tau, qd, qdd, qddd (, |a_tool|^2)]
    const int n = terms.cache->model().dof();
    if (n > 16 || !terms(y, all)) return false;
    for (int i = 0; i < n; ++i) out[i] = all[3 * n + i];
    return true;
  }
};

// The arc speed sd(a) on a Hermite–Simpson interval (a in [0, 1]) is the cubic
// sd_k + ht (sdd_k a + (-3 sdd_k + 4 sdd_m - sdd_1) a^2 / 2 + (2 sdd_k - 4 sdd_m + 2 sdd_1) a^3 /
// 3) (the method's state interpolant, as ReducedTermsBetween). Outputs: the two inner Bernstein
// coefficients of each half, [0, 1/2] and [1/2, 1]; each half lies in the convex hull of its
// four coefficients, whose outer two are the collocation points' own sd.
struct ArcSpeedHull {
  double h;          // normalized interval width
  double sdd_scale;  // sdd = sdd_scale * its input
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const T ht = (z[10] - z[9]) * h;
    const T& sdk = z[1];
    const T uk = z[2] * sdd_scale, um = z[5] * sdd_scale, u1 = z[8] * sdd_scale;
    const T c1 = ht * uk, c2 = ht * (-3.0 * uk + 4.0 * um - u1) * 0.5;
    const T c3 = ht * (2.0 * uk - 4.0 * um + 2.0 * u1) * (1.0 / 3.0);
    for (int half = 0; half < 2; ++half) {
      // sd(a0 + sigma / 2) = d0 + d1 sigma + d2 sigma^2 + d3 sigma^3
      const double a0 = 0.5 * half;
      const T d0 = sdk + a0 * (c1 + a0 * (c2 + a0 * c3));
      const T d1 = 0.5 * (c1 + a0 * (2.0 * c2 + 3.0 * a0 * c3));
      const T d2 = 0.25 * (c2 + 3.0 * a0 * c3);
      out[2 * half] = d0 + d1 * (1.0 / 3.0);
      out[2 * half + 1] = d0 + d1 * (2.0 / 3.0) + d2 * (1.0 / 3.0);
    }
    return true;
  }
};

}  // namespace

std::shared_ptr<NlpFunction> MakeArcSpeedHull(double h, double sdd_scale) {
  return std::make_shared<AutoDiffFunction<ArcSpeedHull, 11>>(ArcSpeedHull{h, sdd_scale}, 11, 4);
}

FullPointLayout FullPointLayout::Make(int n) {  // [q, qd, s, sd | tau, qdd, sdd | t]
  FullPointLayout l;
  l.n = n;
  l.q = 0;
  l.qd = n;
  l.s = 2 * n;
  l.sd = 2 * n + 1;
  l.tau = 2 * n + 2;
  l.qdd = 3 * n + 2;
  l.sdd = 4 * n + 2;
  l.nx = 2 * n + 2;
  l.nu = 2 * n + 1;
  l.num_inputs = l.nx + l.nu + 1;
  return l;
}

std::shared_ptr<NlpFunction> MakeStateRate(const FullPointLayout& layout) {
  return std::make_shared<StateRate>(layout);
}

std::shared_ptr<NlpFunction> MakeDynamicsResidual(std::shared_ptr<const models::RobotModel> model,
                                                  const FullPointLayout& layout) {
  if (model->dof() == 6) return std::make_shared<DynamicsResidual<6>>(std::move(model), layout);
  return std::make_shared<DynamicsResidual<8>>(std::move(model), layout);
}

std::shared_ptr<NlpFunction> MakeToolSpeedSquared(std::shared_ptr<const models::RobotModel> model,
                                                  const FullPointLayout& layout) {
  const int n = model->dof();
  std::vector<int> index;
  for (int i = 0; i < n; ++i) index.push_back(layout.q + i);
  for (int i = 0; i < n; ++i) index.push_back(layout.qd + i);
  auto ws = std::make_shared<ModelWorkspaces<6>>(*model);
  auto f = std::make_shared<AutoDiffFunction<ToolSpeedSquared, 6>>(
      ToolSpeedSquared{std::move(model), std::move(ws)}, 2 * n, 1);
  // Dense on [q, qd]: the speed does not depend on the base rotation about a vertical axis
  // (ROCR6's q1), so the detection finds a structural zero there that rounding breaks
  // (-2.6e-16 at other points: a failed evaluation in builds that check the structure, found by
  // the sanitized build).
  f->SetStructure(std::vector<bool>(2 * n, true), std::vector<bool>(4 * n * n, true));
  return std::make_shared<GatheredFunction>(std::move(f), std::move(index), layout.num_inputs);
}

std::shared_ptr<NlpFunction> MakeControlEnergy(int nx, int nu, int np, int count, double weight) {
  return std::make_shared<ControlEnergy>(nx, nu, np, count, weight);
}

namespace {
struct FinalTime {
  template <typename T>
  bool operator()(const T*, const T&, const T*, const T& tf, const T*, T* out) const {
    out[0] = tf;
    return true;
  }
};
}  // namespace

std::shared_ptr<NlpFunction> MakeFinalTime(int nx, int np) {
  return MakeEventFunction(FinalTime{}, nx, np, 1);
}

ReducedFunctions MakeReducedFunctions(std::shared_ptr<const models::RobotModel> model,
                                      const PpCubic& cubic, double energy_weight, bool jerk,
                                      const ArcScale& scale, bool tool_acceleration) {
  const int n = model->dof();
  // One cache for both, so each point's A, B, g are computed once per NLP point.
  auto cache = std::make_shared<ArcTermsCache>(std::move(model), cubic, tool_acceleration);
  ReducedFunctions f;
  const ReducedTerms joint{cache, false, 1.0, jerk, scale};
  const ReducedTerms energy{cache, true, energy_weight, jerk, scale};
  // Outputs [tau, qd, qdd (, qddd) (, |a_tool|^2)].
  const int outputs = (jerk ? 4 : 3) * n + (tool_acceleration ? 1 : 0);
  if (jerk) {
    f.joint_terms =
        std::make_shared<AutoDiffFunction<ReducedTerms, kReducedChunk + 1>>(joint, 5, outputs);
    if (energy_weight > 0) {
      f.energy = std::make_shared<AutoDiffFunction<ReducedTerms, kReducedChunk + 1>>(energy, 5, 1);
    }
    const std::array<double, 3> rate = {1.0, scale.sdd, scale.sddd / scale.sdd};
    f.between = [joint, outputs, rate](double a, double h) -> std::shared_ptr<NlpFunction> {
      return std::make_shared<AutoDiffFunction<ReducedTermsBetween<3>, 14>>(
          ReducedTermsBetween<3>{joint, a, h, rate}, 14, outputs);
    };
    for (int end = 0; end < 2; ++end) {
      f.jerk_at_end[end] = std::make_shared<AutoDiffFunction<ReducedJerkAtEnd, 6>>(
          ReducedJerkAtEnd{joint, end}, 6, n);
    }
    return f;
  }
  f.joint_terms =
      std::make_shared<AutoDiffFunction<ReducedTerms, kReducedChunk>>(joint, 4, outputs);
  if (energy_weight > 0) {
    f.energy = std::make_shared<AutoDiffFunction<ReducedTerms, kReducedChunk>>(energy, 4, 1);
  }
  f.between = [joint, outputs](double a, double h) -> std::shared_ptr<NlpFunction> {
    return std::make_shared<AutoDiffFunction<ReducedTermsBetween<2>, 11>>(
        ReducedTermsBetween<2>{joint, a, h, {1.0, 1.0}}, 11, outputs);
  };
  return f;
}

}  // namespace sotp::recipes::internal
