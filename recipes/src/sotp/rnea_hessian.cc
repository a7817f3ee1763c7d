#include "rnea_hessian.h"

#include <ceres/jet.h>

#include <array>
#include <cmath>
#include <vector>

#include "sotp/models/dynamics.h"

namespace sotp::recipes::internal {
namespace {

// ---------------------------------------------------------------------------------------------
// Second-order truncated Taylor scalar in two groups of variables: x (N, to second order) and
// y (M, first order and mixed with x only). Flat storage
//   [value | d/dx (N) | d/dy (M) | d2/dx2 (lower triangle, N(N+1)/2) | d2/dx dy (N x M)]
// so the linear operations are plain loops over one array. Dropping the y-y monomials keeps a
// valid truncated algebra (they form an ideal with the monomials of degree >= 3), so every
// retained derivative is exact.
template <int N, int M>
struct Taylor2 {
  static constexpr int kGy = 1 + N;
  static constexpr int kHxx = kGy + M;
  static constexpr int kHxy = kHxx + N * (N + 1) / 2;
  static constexpr int kSize = kHxy + N * M;

  Taylor2() = default;  // uninitialized; Taylor2{} is zero
  explicit Taylor2(double value) : d{} { d[0] = value; }

  double d[kSize];
};

template <int N, int M>
inline Taylor2<N, M> operator+(const Taylor2<N, M>& x, const Taylor2<N, M>& y) {
  Taylor2<N, M> r;
  for (int k = 0; k < Taylor2<N, M>::kSize; ++k) r.d[k] = x.d[k] + y.d[k];
  return r;
}
template <int N, int M>
inline Taylor2<N, M> operator-(const Taylor2<N, M>& x, const Taylor2<N, M>& y) {
  Taylor2<N, M> r;
  for (int k = 0; k < Taylor2<N, M>::kSize; ++k) r.d[k] = x.d[k] - y.d[k];
  return r;
}
template <int N, int M>
inline Taylor2<N, M> operator-(const Taylor2<N, M>& x) {
  Taylor2<N, M> r;
  for (int k = 0; k < Taylor2<N, M>::kSize; ++k) r.d[k] = -x.d[k];
  return r;
}
template <int N, int M>
inline Taylor2<N, M>& operator+=(Taylor2<N, M>& x, const Taylor2<N, M>& y) {
  for (int k = 0; k < Taylor2<N, M>::kSize; ++k) x.d[k] += y.d[k];
  return x;
}
template <int N, int M>
inline Taylor2<N, M> operator+(const Taylor2<N, M>& x, double s) {
  Taylor2<N, M> r = x;
  r.d[0] += s;
  return r;
}
template <int N, int M>
inline Taylor2<N, M> operator-(double s, const Taylor2<N, M>& x) {
  Taylor2<N, M> r = -x;
  r.d[0] += s;
  return r;
}
template <int N, int M>
inline Taylor2<N, M> operator*(double s, const Taylor2<N, M>& x) {
  Taylor2<N, M> r;
  for (int k = 0; k < Taylor2<N, M>::kSize; ++k) r.d[k] = s * x.d[k];
  return r;
}
template <int N, int M>
inline Taylor2<N, M> operator*(const Taylor2<N, M>& x, double s) {
  return s * x;
}
// (xy)'' = x y'' + y x'' + x' y'^T + y' x'^T
template <int N, int M>
inline Taylor2<N, M> operator*(const Taylor2<N, M>& x, const Taylor2<N, M>& y) {
  using T = Taylor2<N, M>;
  T r;
  const double xa = x.d[0], ya = y.d[0];
  for (int k = 1; k < T::kSize; ++k) r.d[k] = xa * y.d[k] + ya * x.d[k];
  r.d[0] = xa * ya;
  const double* xg = x.d + 1;
  const double* yg = y.d + 1;
  double* h = r.d + T::kHxx;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j <= i; ++j) *h++ += xg[i] * yg[j] + xg[j] * yg[i];
  }
  if constexpr (M > 0) {
    const double* xgy = x.d + T::kGy;
    const double* ygy = y.d + T::kGy;
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < M; ++j) *h++ += xg[i] * ygy[j] + yg[i] * xgy[j];
    }
  }
  return r;
}
// f(x) with f, f', f'' at the value: (f o x)'' = f' x'' + f'' x' x'^T.
template <int N, int M>
inline Taylor2<N, M> Compose(const Taylor2<N, M>& x, double f0, double f1, double f2) {
  using T = Taylor2<N, M>;
  T r;
  r.d[0] = f0;
  for (int k = 1; k < T::kSize; ++k) r.d[k] = f1 * x.d[k];
  const double* g = x.d + 1;
  double* h = r.d + T::kHxx;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j <= i; ++j) *h++ += f2 * g[i] * g[j];
  }
  if constexpr (M > 0) {
    const double* gy = x.d + T::kGy;
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < M; ++j) *h++ += f2 * g[i] * gy[j];
    }
  }
  return r;
}
template <int N, int M>
inline Taylor2<N, M> sin(const Taylor2<N, M>& x) {
  const double s = std::sin(x.d[0]), c = std::cos(x.d[0]);
  return Compose(x, s, c, -s);
}
template <int N, int M>
inline Taylor2<N, M> cos(const Taylor2<N, M>& x) {
  const double s = std::sin(x.d[0]), c = std::cos(x.d[0]);
  return Compose(x, c, -s, -c);
}

// ---------------------------------------------------------------------------------------------
// 3-vectors and row-major 3x3 matrices of any scalar; mixed double x T products stay T.
template <typename S>
// NOLINTNEXTLINE(bugprone-reserved-identifier): clang-tidy 14 names the implicit array copy.
struct Vec3 {
  S x[3];
  const S& operator[](int i) const { return x[i]; }
};
template <typename S>
struct Mat3 {
  S m[9];
};

template <typename T>
inline Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}};
}
template <typename T>
inline Vec3<T>& operator+=(Vec3<T>& a, const Vec3<T>& b) {
  for (int i = 0; i < 3; ++i) a.x[i] += b.x[i];
  return a;
}
template <typename S, typename B>
inline auto Scale(const S& s, const Vec3<B>& a) -> Vec3<decltype(s * a[0])> {
  return {{s * a[0], s * a[1], s * a[2]}};
}
template <typename A, typename B>
inline auto Cross(const Vec3<A>& a, const Vec3<B>& b) -> Vec3<decltype(a[0] * b[0])> {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
template <typename A, typename B>
inline auto Dot(const Vec3<A>& a, const Vec3<B>& b) -> decltype(a[0] * b[0]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <typename A, typename B>
inline auto Mul(const Mat3<A>& r, const Vec3<B>& v) -> Vec3<decltype(r.m[0] * v[0])> {
  return {{r.m[0] * v[0] + r.m[1] * v[1] + r.m[2] * v[2],
           r.m[3] * v[0] + r.m[4] * v[1] + r.m[5] * v[2],
           r.m[6] * v[0] + r.m[7] * v[1] + r.m[8] * v[2]}};
}
template <typename A, typename B>
inline auto MulT(const Mat3<A>& r, const Vec3<B>& v) -> Vec3<decltype(r.m[0] * v[0])> {
  return {{r.m[0] * v[0] + r.m[3] * v[1] + r.m[6] * v[2],
           r.m[1] * v[0] + r.m[4] * v[1] + r.m[7] * v[2],
           r.m[2] * v[0] + r.m[5] * v[1] + r.m[8] * v[2]}};
}

Vec3<double> FromEigen(const Eigen::Vector3d& v) { return {{v.x(), v.y(), v.z()}}; }
Mat3<double> FromEigen(const Eigen::Matrix3d& a) {
  Mat3<double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[3 * i + j] = a(i, j);
  return r;
}

// Model constants in double. The joint frame's pose in its parent is
//   revolute:  R = O (I + sin q K + (1 - cos q) K^2) = O + sin q OK + (1 - cos q) OK2,  p = p0
//   prismatic: R = O,  p = p0 + q u  with u = O axis,
// as in models::update_kinematics.
struct Link {
  Mat3<double> O, OK, OK2, inertia;
  Vec3<double> p0, u, axis, com;
  double mass = 0.0;
  bool revolute = true;
};

struct Chain {
  int n = 0;
  std::vector<Link> links;
  Vec3<double> gravity;
  std::vector<double> armature, viscous, coulomb, smoothing;

  explicit Chain(const models::RobotModel& model) : n(model.dof()) {
    for (const models::Joint& j : model.joints()) {
      const Eigen::Matrix3d K = models::internal::Skew(j.axis);
      Link l;
      l.O = FromEigen(j.origin.R);
      l.OK = FromEigen(Eigen::Matrix3d(j.origin.R * K));
      l.OK2 = FromEigen(Eigen::Matrix3d(j.origin.R * K * K));
      l.inertia = FromEigen(j.inertia.rotational);
      l.p0 = FromEigen(j.origin.p);
      l.u = FromEigen(Eigen::Vector3d(j.origin.R * j.axis));
      l.axis = FromEigen(j.axis);
      l.com = FromEigen(j.inertia.com);
      l.mass = j.inertia.mass;
      l.revolute = j.type == models::JointType::kRevolute;
      links.push_back(l);
      armature.push_back(j.drive.armature);
      viscous.push_back(j.drive.viscous);
      coulomb.push_back(j.drive.coulomb);
      smoothing.push_back(j.drive.coulomb_smoothing);
    }
    gravity = FromEigen(model.gravity());
  }
};

template <typename T>
Vec3<T> ZeroVec() {
  return {{T{}, T{}, T{}}};
}

// Rigid-body RNEA (no drive terms) with the constants kept in double; the same recursion as
// models::rnea. Rotations of revolute joints are computed once by Kinematics and reused.
template <typename T>
class RigidRnea {
 public:
  explicit RigidRnea(const Chain& c) : c_(c) {}

  void Kinematics(const T* q) {
    using std::cos;
    using std::sin;
    for (int i = 0; i < c_.n; ++i) {
      const Link& l = c_.links[i];
      if (!l.revolute) continue;
      const T s = sin(q[i]);
      const T c1 = 1.0 - cos(q[i]);
      for (int k = 0; k < 9; ++k) R_[i].m[k] = s * l.OK.m[k] + c1 * l.OK2.m[k] + l.O.m[k];
    }
  }

  // tau (n) for the q of the last Kinematics call.
  void Dynamics(const T* q, const T* qd, const T* qdd, bool gravity, T* tau) {
    const int n = c_.n;
    Vec3<T> w_prev = ZeroVec<T>(), dw_prev = ZeroVec<T>(), a_prev = ZeroVec<T>();
    if (gravity) {
      for (int k = 0; k < 3; ++k) a_prev.x[k] = T(-c_.gravity[k]);
    }
    for (int i = 0; i < n; ++i) {
      const Link& l = c_.links[i];
      const Vec3<T> a_at_p = a_prev + CrossP(dw_prev, i, q) + Cross(w_prev, CrossP(w_prev, i, q));
      Vec3<T> w = RT(i, w_prev), dw = RT(i, dw_prev), a = RT(i, a_at_p);
      const Vec3<T> s_qd = Scale(qd[i], l.axis);
      if (l.revolute) {
        dw += Cross(w, s_qd) + Scale(qdd[i], l.axis);
        w += s_qd;
      } else {
        a += Scale(2.0, Cross(w, s_qd)) + Scale(qdd[i], l.axis);
      }
      w_[i] = w;
      dw_[i] = dw;
      acc_[i] = a;
      w_prev = w;
      dw_prev = dw;
      a_prev = a;
    }
    for (int i = n - 1; i >= 0; --i) {
      const Link& l = c_.links[i];
      const Vec3<T>& w = w_[i];
      const Vec3<T> a_com = acc_[i] + Cross(dw_[i], l.com) + Cross(w, Cross(w, l.com));
      const Vec3<T> F = Scale(l.mass, a_com);
      Vec3<T> f = F;
      Vec3<T> nm = Mul(l.inertia, dw_[i]) + Cross(w, Mul(l.inertia, w)) + Cross(l.com, F);
      if (i + 1 < n) {
        const Vec3<T> f_child = R(i + 1, force_[i + 1]);
        f += f_child;
        nm += R(i + 1, moment_[i + 1]) + PCross(i + 1, f_child, q);
      }
      force_[i] = f;
      moment_[i] = nm;
      tau[i] = Dot(l.revolute ? nm : f, l.axis);
    }
  }

 private:
  // R_i^T v and R_i v
  Vec3<T> RT(int i, const Vec3<T>& v) const {
    return c_.links[i].revolute ? MulT(R_[i], v) : MulT(c_.links[i].O, v);
  }
  Vec3<T> R(int i, const Vec3<T>& v) const {
    return c_.links[i].revolute ? Mul(R_[i], v) : Mul(c_.links[i].O, v);
  }
  // v x p_i and p_i x v
  Vec3<T> CrossP(const Vec3<T>& v, int i, const T* q) const {
    const Link& l = c_.links[i];
    Vec3<T> r = Cross(v, l.p0);
    if (!l.revolute) r += Scale(q[i], Cross(v, l.u));
    return r;
  }
  Vec3<T> PCross(int i, const Vec3<T>& v, const T* q) const {
    const Link& l = c_.links[i];
    Vec3<T> r = Cross(l.p0, v);
    if (!l.revolute) r += Scale(q[i], Cross(l.u, v));
    return r;
  }

  static constexpr int kMax = InverseDynamicsDerivatives::kMaxDof;
  const Chain& c_;
  std::array<Mat3<T>, kMax> R_;
  std::array<Vec3<T>, kMax> w_, dw_, acc_, force_, moment_;
};

}  // namespace

class InverseDynamicsDerivatives::Impl {
 public:
  virtual ~Impl() = default;
  virtual void Jacobian(const double* q, const double* qd, const double* a, double* tau,
                        double* jac) = 0;
  virtual void WeightedHessian(const double* q, const double* qd, const double* a, const double* w,
                               double* hess) = 0;
};

namespace {

// N: derivative width, >= dof.
template <int N>
class DerivativesN final : public InverseDynamicsDerivatives::Impl {
 public:
  using Jet = ceres::Jet<double, N>;
  using Jet2 = ceres::Jet<double, 2 * N>;
  using T2 = Taylor2<N, N>;

  explicit DerivativesN(const models::RobotModel& model)
      : model_(model), chain_(model), data_(model), q_(model.dof()), d0_(chain_), d1_(chain_),
        dj_(chain_), d2_(chain_) {}

  void Jacobian(const double* q, const double* qd, const double* a, double* tau,
                double* jac) override {
    // d/dq and d/dqd from one Jet pass; d/da = M(q) (with the armature) from the CRBA.
    const int n = chain_.n;
    std::array<Jet2, N> qj, qdj, aj, tj;
    for (int i = 0; i < n; ++i) {
      qj[i] = Jet2(q[i], i);
      qdj[i] = Jet2(qd[i], N + i);
      aj[i] = Jet2(a[i]);
    }
    dj_.Kinematics(qj.data());
    dj_.Dynamics(qj.data(), qdj.data(), aj.data(), true, tj.data());
    for (int i = 0; i < n; ++i) q_(i) = q[i];
    models::crba(model_, data_, q_);
    const int ny = 3 * n;
    for (int i = 0; i < n; ++i) {
      const double x = qd[i] / chain_.smoothing[i], t = std::tanh(x);
      tau[i] =
          tj[i].a + chain_.armature[i] * a[i] + chain_.viscous[i] * qd[i] + chain_.coulomb[i] * t;
      double* row = jac + i * ny;
      for (int k = 0; k < n; ++k) {
        row[k] = tj[i].v[k];
        row[n + k] = tj[i].v[N + k];
        row[2 * n + k] = data_.M[i * n + k];
      }
      row[n + i] += chain_.viscous[i] + chain_.coulomb[i] * (1.0 - t * t) / chain_.smoothing[i];
    }
  }

  void WeightedHessian(const double* q, const double* qd, const double* a, const double* w,
                       double* hess) override {
    const int n = chain_.n, ny = 3 * n;
    std::fill(hess, hess + ny * ny, 0.0);
    auto H = [&](int r, int c) -> double& { return hess[r * ny + c]; };

    // (q, q) and (q, qd): Taylor2 in q (second order) and qd (first order).
    {
      std::array<T2, N> q2, qd2, a2, t2;
      for (int i = 0; i < n; ++i) {
        q2[i] = T2(q[i]);
        q2[i].d[1 + i] = 1.0;
        qd2[i] = T2(qd[i]);
        qd2[i].d[T2::kGy + i] = 1.0;
        a2[i] = T2(a[i]);
      }
      d2_.Kinematics(q2.data());
      d2_.Dynamics(q2.data(), qd2.data(), a2.data(), true, t2.data());
      T2 phi = w[0] * t2[0];
      for (int i = 1; i < n; ++i) phi += w[i] * t2[i];
      const double* hxx = phi.d + T2::kHxx;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i; ++j) H(i, j) = H(j, i) = hxx[i * (i + 1) / 2 + j];
      }
      const double* hxy = phi.d + T2::kHxy;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) H(i, n + j) = H(n + j, i) = hxy[i * N + j];
      }
    }
    // (q, a): w^T M(q) a = a^T M(q) w, so the block is d(M(q) w)/dq; M w = rigid RNEA(q, 0, w)
    // without gravity (the armature is constant).
    {
      std::array<Jet, N> qj, zero, wj, mw;
      for (int i = 0; i < n; ++i) {
        qj[i] = Jet(q[i], i);
        zero[i] = Jet(0.0);
        wj[i] = Jet(w[i]);
      }
      d1_.Kinematics(qj.data());
      d1_.Dynamics(qj.data(), zero.data(), wj.data(), false, mw.data());
      for (int k = 0; k < n; ++k) {
        for (int i = 0; i < n; ++i) H(i, 2 * n + k) = H(2 * n + k, i) = mw[k].v[i];
      }
    }
    // (qd, qd): psi(v) = w^T c(q, v) = v^T A v, so psi(e_i + e_j) - psi(e_i) - psi(e_j) =
    // A_ij + A_ji is the Hessian entry exactly (no truncation error), and 2 psi(e_i) the
    // diagonal. Viscous friction is linear; the Coulomb tanh adds its second derivative.
    {
      std::array<double, N> v{}, zero{}, t{};
      d0_.Kinematics(q);
      auto psi = [&]() {
        d0_.Dynamics(q, v.data(), zero.data(), false, t.data());
        double s = 0.0;
        for (int k = 0; k < n; ++k) s += w[k] * t[k];
        return s;
      };
      std::array<double, N> pi{};
      for (int i = 0; i < n; ++i) {
        v[i] = 1.0;
        pi[i] = psi();
        v[i] = 0.0;
      }
      for (int i = 0; i < n; ++i) {
        const double x = qd[i] / chain_.smoothing[i], th = std::tanh(x);
        const double s = chain_.smoothing[i];
        H(n + i, n + i) =
            2.0 * pi[i] - w[i] * chain_.coulomb[i] * 2.0 * th * (1.0 - th * th) / (s * s);
        for (int j = 0; j < i; ++j) {
          v[i] = v[j] = 1.0;
          const double hij = psi() - pi[i] - pi[j];
          v[i] = v[j] = 0.0;
          H(n + i, n + j) = H(n + j, n + i) = hij;
        }
      }
    }
  }

 private:
  const models::RobotModel& model_;  // outlives this (the residual holds it)
  Chain chain_;
  models::RobotData<double> data_;
  Eigen::VectorXd q_;
  RigidRnea<double> d0_;
  RigidRnea<Jet> d1_;
  RigidRnea<Jet2> dj_;
  RigidRnea<T2> d2_;
};

}  // namespace

InverseDynamicsDerivatives::InverseDynamicsDerivatives(const models::RobotModel& model) {
  if (model.dof() <= 6) impl_ = std::make_unique<DerivativesN<6>>(model);
  else impl_ = std::make_unique<DerivativesN<kMaxDof>>(model);
}

InverseDynamicsDerivatives::~InverseDynamicsDerivatives() = default;

void InverseDynamicsDerivatives::Jacobian(const double* q, const double* qd, const double* a,
                                          double* tau, double* jac) const {
  impl_->Jacobian(q, qd, a, tau, jac);
}

void InverseDynamicsDerivatives::WeightedHessian(const double* q, const double* qd, const double* a,
                                                 const double* w, double* hess) const {
  impl_->WeightedHessian(q, qd, a, w, hess);
}

}  // namespace sotp::recipes::internal
