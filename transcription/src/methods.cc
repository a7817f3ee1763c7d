// The built-in collocation methods: only their interval equations and quadrature differ.
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "lagrange.h"
#include "sotp/core/errors.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

std::string RowLabel(const Phase& ph, int k, const std::string& kind, int i) {
  return "phase '" + ph.name + "' / interval " + std::to_string(k) + " / " + kind + " / " +
         ph.state_name(i);
}

class Trapezoidal final : public Transcription {
 public:
  TranscriptionKind kind() const override { return TranscriptionKind::kTrapezoidal; }
  std::vector<double> InteriorPointsForDegree(int /*degree*/) const override { return {}; }
  std::vector<double> QuadratureWeightsForDegree(double h, int /*degree*/) const override {
    return {h / 2, h / 2};
  }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, const IntervalPoints& p,
                       bool /*last*/, std::vector<int>* rows) const override {
    for (int i = 0; i < ph.nx; ++i) {
      const int r = nlp.AddConstraint(0.0, 0.0, RowLabel(ph, k, "defect", i));
      nlp.AddLinearTerm(r, p.x[1] + i, 1.0);
      nlp.AddLinearTerm(r, p.x[0] + i, -1.0);
      nlp.AddTerm(r, p.F[0], i, -h / 2);
      nlp.AddTerm(r, p.F[1], i, -h / 2);
      rows->push_back(r);
    }
  }
};

/// Simpson's defect (eq. 14), shared by both forms of Hermite–Simpson.
void AddSimpsonDefect(Nlp& nlp, const Phase& ph, int k, double h,
                      const Transcription::IntervalPoints& p, std::vector<int>* rows);

/// Hermite–Simpson in separated form (Kelly 2017 §4; the paper's eqs. 14-15).
class HermiteSimpson final : public Transcription {
 public:
  TranscriptionKind kind() const override { return TranscriptionKind::kHermiteSimpson; }
  std::vector<double> InteriorPointsForDegree(int /*degree*/) const override { return {0.5}; }
  std::vector<double> QuadratureWeightsForDegree(double h, int /*degree*/) const override {
    return {h / 6, 4 * h / 6, h / 6};
  }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, const IntervalPoints& p,
                       bool /*last*/, std::vector<int>* rows) const override {
    AddSimpsonDefect(nlp, ph, k, h, p, rows);
    for (int i = 0; i < ph.nx; ++i) {
      const int r = nlp.AddConstraint(0.0, 0.0, RowLabel(ph, k, "interpolation", i));
      nlp.AddLinearTerm(r, p.x[1] + i, 1.0);
      nlp.AddLinearTerm(r, p.x[0] + i, -0.5);
      nlp.AddLinearTerm(r, p.x[2] + i, -0.5);
      nlp.AddTerm(r, p.F[0], i, -h / 8);
      nlp.AddTerm(r, p.F[2], i, h / 8);
      rows->push_back(r);
    }
  }
};

void AddSimpsonDefect(Nlp& nlp, const Phase& ph, int k, double h,
                      const Transcription::IntervalPoints& p, std::vector<int>* rows) {
  for (int i = 0; i < ph.nx; ++i) {
    const int r = nlp.AddConstraint(0.0, 0.0, RowLabel(ph, k, "defect", i));
    nlp.AddLinearTerm(r, p.x[2] + i, 1.0);
    nlp.AddLinearTerm(r, p.x[0] + i, -1.0);
    nlp.AddTerm(r, p.F[0], i, -h / 6);
    nlp.AddTerm(r, p.F[1], i, -4 * h / 6);
    nlp.AddTerm(r, p.F[2], i, -h / 6);
    rows->push_back(r);
  }
}

/// Hermite–Simpson in compressed form (Betts 2010 §4.6.6; PSOPT): the midpoint state is
/// eq. 15's expression, substituted into the midpoint dynamics by the transcription layer
/// (midpoint_function.h), so only eq. 14 remains as a row.
class HermiteSimpsonCompressed final : public Transcription {
 public:
  TranscriptionKind kind() const override { return TranscriptionKind::kHermiteSimpsonCompressed; }
  std::vector<double> InteriorPointsForDegree(int /*degree*/) const override { return {0.5}; }
  std::vector<double> QuadratureWeightsForDegree(double h, int /*degree*/) const override {
    return {h / 6, 4 * h / 6, h / 6};
  }
  bool InteriorStates() const override { return false; }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, const IntervalPoints& p,
                       bool /*last*/, std::vector<int>* rows) const override {
    AddSimpsonDefect(nlp, ph, k, h, p, rows);
  }
};

/// Legendre–Gauss–Radau orthogonal collocation of degree K_k on mesh interval k (Garg et al.,
/// Automatica 46(11), 2010; GPOPS-II, Patterson & Rao 2014): the state is the degree-K_k
/// polynomial through the K_k LGR points of the interval and its end, collocated at the K_k LGR
/// points in differential form. K_k is the mesh's degree of the interval (Mesh::degree), or the
/// transcription's K where the mesh has none.
class Radau final : public Transcription {
 public:
  explicit Radau(int K) : K_(K) { rules_[K] = std::make_shared<const Rule>(K); }
  TranscriptionKind kind() const override { return TranscriptionKind::kRadau; }
  int degree() const override { return K_; }
  bool PerIntervalDegrees() const override { return true; }
  int refinement_order() const override { return K_; }
  int RefinementOrderForDegree(int degree) const override { return degree; }
  std::vector<double> InteriorPointsForDegree(int degree) const override {
    const Rule& r = RuleOf(degree);
    return std::vector<double>(r.s.begin() + 1, r.s.end());
  }
  std::vector<double> QuadratureWeightsForDegree(double h, int degree) const override {
    std::vector<double> w;
    for (double v : RuleOf(degree).w) w.push_back(h * v);
    w.push_back(0.0);  // the interval's end is not a collocation point
    return w;
  }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, const IntervalPoints& p,
                       bool last, std::vector<int>* rows) const override {
    const int K = static_cast<int>(p.x.size()) - 1;
    const Rule& rule = RuleOf(K);
    for (int c = 0; c < K; ++c) {
      for (int i = 0; i < ph.nx; ++i) {
        const int r = nlp.AddConstraint(
            0.0, 0.0, RowLabel(ph, k, "defect at LGR point " + std::to_string(c), i));
        for (int j = 0; j <= K; ++j) nlp.AddLinearTerm(r, p.x[j] + i, rule.D[c][j]);
        nlp.AddTerm(r, p.F[c], i, -h);
        rows->push_back(r);
      }
    }
    if (!last) return;
    // The phase's last node is no collocation point: its control is the extrapolation of the
    // last interval's, free of the control bounds (which hold at the collocation points; an
    // extrapolated polynomial may overshoot them without any collocated control doing so).
    for (int i = 0; i < ph.nu; ++i) {
      nlp.SetVariableBounds(p.u[K] + i, -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity());
    }
    for (int i = 0; i < ph.nu; ++i) {
      const int r = nlp.AddConstraint(
          0.0, 0.0, "phase '" + ph.name + "' / end / control extrapolated / " + ph.control_name(i));
      nlp.AddLinearTerm(r, p.u[K] + i, 1.0);
      for (int j = 0; j < K; ++j) nlp.AddLinearTerm(r, p.u[j] + i, -rule.end[j]);
    }
  }

 private:
  // The LGR points s, weights w, differentiation matrix D (D_ij = l_j'(s_i) over s_0..s_{K-1}, 1)
  // and the extrapolation to s = 1 of the collocated values (end) of degree K.
  struct Rule {
    explicit Rule(int K) : s(internal::RadauPoints(K)), w(internal::RadauWeights(K)), end(K) {
      std::vector<double> support = s;
      support.push_back(1.0);
      D.assign(K, std::vector<double>(K + 1));
      for (int i = 0; i < K; ++i)
        internal::LagrangeBasis(support, s[i], nullptr, D[i].data(), nullptr);
      internal::LagrangeBasis(s, 1.0, end.data(), nullptr, nullptr);
    }
    std::vector<double> s, w, end;
    std::vector<std::vector<double>> D;
  };
  // The rule of `degree`, computed on first use (a mesh's degrees are known only at Build).
  const Rule& RuleOf(int degree) const {
    if (degree < 1 || degree > kMaxRadauDegree) {
      throw InputError("radau: interval degree must be an integer in [1, " +
                       std::to_string(kMaxRadauDegree) + "], got " + std::to_string(degree));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = rules_.find(degree);
    if (it == rules_.end()) it = rules_.emplace(degree, std::make_shared<const Rule>(degree)).first;
    return *it->second;
  }

  int K_;
  mutable std::mutex mutex_;
  mutable std::map<int, std::shared_ptr<const Rule>> rules_;
};

}  // namespace

std::unique_ptr<Transcription> MakeTranscription(TranscriptionKind kind, int degree) {
  switch (kind) {
    case TranscriptionKind::kTrapezoidal: return std::make_unique<Trapezoidal>();
    case TranscriptionKind::kHermiteSimpsonCompressed:
      return std::make_unique<HermiteSimpsonCompressed>();
    case TranscriptionKind::kRadau:
      if (degree < 0 || degree > kMaxRadauDegree) {
        throw InputError("radau degree: must be an integer in [1, " +
                         std::to_string(kMaxRadauDegree) + "], got " + std::to_string(degree));
      }
      return std::make_unique<Radau>(degree == 0 ? kDefaultRadauDegree : degree);
    default: return std::make_unique<HermiteSimpson>();
  }
}

}  // namespace sotp
