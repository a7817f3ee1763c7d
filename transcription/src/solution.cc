#include "sotp/transcription/solution.h"

#include <algorithm>

#include "lagrange.h"
#include "sotp/core/errors.h"

namespace sotp {

std::string ToString(TranscriptionKind kind) {
  switch (kind) {
    case TranscriptionKind::kTrapezoidal: return "trapezoidal";
    case TranscriptionKind::kHermiteSimpson: return "hermite-simpson";
    case TranscriptionKind::kHermiteSimpsonCompressed: return "hermite-simpson-compressed";
    case TranscriptionKind::kRadau: return "radau";
  }
  return "?";
}

std::vector<TranscriptionKind> TranscriptionKinds() {
  return {TranscriptionKind::kTrapezoidal, TranscriptionKind::kHermiteSimpson,
          TranscriptionKind::kHermiteSimpsonCompressed, TranscriptionKind::kRadau};
}

TranscriptionKind ParseTranscriptionKind(const std::string& name) {
  std::string names;
  for (TranscriptionKind k : TranscriptionKinds()) {
    if (name == ToString(k)) return k;
    names += (names.empty() ? "'" : ", '") + ToString(k) + "'";
  }
  throw InputError("transcription: unknown value '" + name + "' (expected one of " + names + ")");
}

int MethodOrder(TranscriptionKind kind, int degree) {
  switch (kind) {
    case TranscriptionKind::kTrapezoidal: return 2;
    case TranscriptionKind::kRadau: return 2 * degree - 1;
    default: return 4;
  }
}

namespace {

// The Radau interpolant of interval k: nodes s = 0, interior..., 1 and the matching columns.
struct RadauInterval {
  std::vector<double> s;
  std::vector<int> cols;  // -1 node k, -2 node k+1, else the interior column
};

RadauInterval RadauNodes(const PhaseSolution& ps, int k) {
  RadauInterval r;
  r.s.push_back(0.0);
  r.cols.push_back(-1);
  const int m = ps.InteriorCount(k), first = ps.InteriorBegin(k);
  for (int j = 0; j < m; ++j) {
    r.s.push_back(ps.InteriorOffset(k, j));
    r.cols.push_back(first + j);
  }
  r.s.push_back(1.0);
  r.cols.push_back(-2);
  return r;
}

// sum_j basis_j * column j of (node k | interior | node k+1) of `nodes` / `inner`.
Eigen::VectorXd Combine(const RadauInterval& r, const std::vector<double>& basis, int k,
                        const Eigen::MatrixXd& nodes, const Eigen::MatrixXd& inner) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(nodes.rows());
  for (size_t j = 0; j < r.s.size(); ++j) {
    const int c = r.cols[j];
    v += basis[j] * (c == -1 ? nodes.col(k) : c == -2 ? nodes.col(k + 1) : inner.col(c));
  }
  return v;
}

// Radau interpolant derivative `order` (0, 1, 2) in time of `nodes`/`inner` at `time`.
Eigen::VectorXd RadauValue(const PhaseSolution& ps, double time, int order,
                           const Eigen::MatrixXd& nodes, const Eigen::MatrixXd& inner) {
  const int k = ps.IntervalOf(time);
  const double h = ps.t[k + 1] - ps.t[k];
  const double s = (std::clamp(time, ps.t0, ps.tf) - ps.t[k]) / h;
  const RadauInterval r = RadauNodes(ps, k);
  std::vector<double> l(r.s.size()), dl(r.s.size()), d2l(r.s.size());
  internal::LagrangeBasis(r.s, s, l.data(), dl.data(), d2l.data());
  if (order == 0) return Combine(r, l, k, nodes, inner);
  if (order == 1) return Combine(r, dl, k, nodes, inner) / h;
  return Combine(r, d2l, k, nodes, inner) / (h * h);
}

}  // namespace

int PhaseSolution::IntervalOf(double time) const {
  const int n = intervals();
  const auto it = std::upper_bound(t.data(), t.data() + t.size(), time);
  const int k = static_cast<int>(it - t.data()) - 1;
  return std::clamp(k, 0, n - 1);
}

Eigen::VectorXd PhaseSolution::State(double time) const {
  if (kind == TranscriptionKind::kRadau) return RadauValue(*this, time, 0, x, xc);
  const int k = IntervalOf(time);
  const double h = t[k + 1] - t[k];
  const double tau = std::clamp(time, t0, tf) - t[k];
  const Eigen::VectorXd& fk = f.col(k);
  const Eigen::VectorXd& f1 = f.col(k + 1);
  if (kind == TranscriptionKind::kTrapezoidal) {
    return x.col(k) + fk * tau + (f1 - fk) * (tau * tau / (2.0 * h));
  }
  const Eigen::VectorXd& fmid = fm.col(k);
  const double s = tau / h;
  return x.col(k) + fk * tau + 0.5 * (-3.0 * fk + 4.0 * fmid - f1) * (tau * s) +
         (1.0 / 3.0) * (2.0 * fk - 4.0 * fmid + 2.0 * f1) * (tau * s * s);
}

Eigen::VectorXd PhaseSolution::StateRate(double time) const {
  if (kind == TranscriptionKind::kRadau) return RadauValue(*this, time, 1, x, xc);
  const int k = IntervalOf(time);
  const double h = t[k + 1] - t[k];
  const double s = (std::clamp(time, t0, tf) - t[k]) / h;
  const Eigen::VectorXd& fk = f.col(k);
  const Eigen::VectorXd& f1 = f.col(k + 1);
  if (kind == TranscriptionKind::kTrapezoidal) return fk + (f1 - fk) * s;
  const Eigen::VectorXd& fmid = fm.col(k);
  return fk + (-3.0 * fk + 4.0 * fmid - f1) * s + (2.0 * fk - 4.0 * fmid + 2.0 * f1) * (s * s);
}

Eigen::VectorXd PhaseSolution::StateAcceleration(double time) const {
  if (kind == TranscriptionKind::kRadau) return RadauValue(*this, time, 2, x, xc);
  const int k = IntervalOf(time);
  const double h = t[k + 1] - t[k];
  const double s = (std::clamp(time, t0, tf) - t[k]) / h;
  const Eigen::VectorXd& fk = f.col(k);
  const Eigen::VectorXd& f1 = f.col(k + 1);
  if (kind == TranscriptionKind::kTrapezoidal) return (f1 - fk) / h;
  const Eigen::VectorXd& fmid = fm.col(k);
  return ((-3.0 * fk + 4.0 * fmid - f1) + 2.0 * s * (2.0 * fk - 4.0 * fmid + 2.0 * f1)) / h;
}

Eigen::VectorXd PhaseSolution::Control(double time) const {
  if (kind == TranscriptionKind::kRadau) return RadauValue(*this, time, 0, u, uc);
  const int k = IntervalOf(time);
  const double h = t[k + 1] - t[k];
  const double s = (std::clamp(time, t0, tf) - t[k]) / h;
  if (kind == TranscriptionKind::kTrapezoidal) return u.col(k) * (1.0 - s) + u.col(k + 1) * s;
  // Quadratic through (0, u_k), (1/2, u_m), (1, u_k+1) in s.
  return u.col(k) * (2.0 * (s - 0.5) * (s - 1.0)) - um.col(k) * (4.0 * s * (s - 1.0)) +
         u.col(k + 1) * (2.0 * s * (s - 0.5));
}

}  // namespace sotp
