// The built-in collocation methods: only their interval equations and quadrature differ.
#include <limits>
#include <memory>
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
  std::vector<double> InteriorPoints() const override { return {}; }
  std::vector<double> QuadratureWeights(double h) const override { return {h / 2, h / 2}; }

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
  std::vector<double> InteriorPoints() const override { return {0.5}; }
  std::vector<double> QuadratureWeights(double h) const override {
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
  std::vector<double> InteriorPoints() const override { return {0.5}; }
  std::vector<double> QuadratureWeights(double h) const override {
    return {h / 6, 4 * h / 6, h / 6};
  }
  bool InteriorStates() const override { return false; }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, const IntervalPoints& p,
                       bool /*last*/, std::vector<int>* rows) const override {
    AddSimpsonDefect(nlp, ph, k, h, p, rows);
  }
};

/// Legendre–Gauss–Radau orthogonal collocation of degree K on every mesh interval (Garg et al.,
/// Automatica 46(11), 2010; GPOPS-II, Patterson & Rao 2014): the state is the degree-K
/// polynomial through the K LGR points of the interval and its end, collocated at the K LGR
/// points in differential form.
class Radau final : public Transcription {
 public:
  explicit Radau(int K) : K_(K), s_(internal::RadauPoints(K)), w_(internal::RadauWeights(K)) {
    std::vector<double> support = s_;
    support.push_back(1.0);
    D_.assign(K, std::vector<double>(K + 1));
    for (int i = 0; i < K; ++i)
      internal::LagrangeBasis(support, s_[i], nullptr, D_[i].data(), nullptr);
    // The last interval's control at s = 1 from its K collocation controls.
    end_.resize(K);
    internal::LagrangeBasis(s_, 1.0, end_.data(), nullptr, nullptr);
  }
  TranscriptionKind kind() const override { return TranscriptionKind::kRadau; }
  int degree() const override { return K_; }
  int refinement_order() const override { return K_; }
  std::vector<double> InteriorPoints() const override {
    return std::vector<double>(s_.begin() + 1, s_.end());
  }
  std::vector<double> QuadratureWeights(double h) const override {
    std::vector<double> w;
    for (double v : w_) w.push_back(h * v);
    w.push_back(0.0);  // the interval's end is not a collocation point
    return w;
  }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, const IntervalPoints& p,
                       bool last, std::vector<int>* rows) const override {
    for (int c = 0; c < K_; ++c) {
      for (int i = 0; i < ph.nx; ++i) {
        const int r = nlp.AddConstraint(
            0.0, 0.0, RowLabel(ph, k, "defect at LGR point " + std::to_string(c), i));
        for (int j = 0; j <= K_; ++j) nlp.AddLinearTerm(r, p.x[j] + i, D_[c][j]);
        nlp.AddTerm(r, p.F[c], i, -h);
        rows->push_back(r);
      }
    }
    if (!last) return;
    // The phase's last node is no collocation point: its control is the extrapolation of the
    // last interval's, free of the control bounds (which hold at the collocation points; an
    // extrapolated polynomial may overshoot them without any collocated control doing so).
    for (int i = 0; i < ph.nu; ++i) {
      nlp.SetVariableBounds(p.u[K_] + i, -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity());
    }
    for (int i = 0; i < ph.nu; ++i) {
      const int r = nlp.AddConstraint(
          0.0, 0.0, "phase '" + ph.name + "' / end / control extrapolated / " + ph.control_name(i));
      nlp.AddLinearTerm(r, p.u[K_] + i, 1.0);
      for (int j = 0; j < K_; ++j) nlp.AddLinearTerm(r, p.u[j] + i, -end_[j]);
    }
  }

 private:
  int K_;
  std::vector<double> s_, w_, end_;
  std::vector<std::vector<double>> D_;
};

}  // namespace

std::unique_ptr<Transcription> MakeTranscription(TranscriptionKind kind, int degree) {
  switch (kind) {
    case TranscriptionKind::kTrapezoidal: return std::make_unique<Trapezoidal>();
    case TranscriptionKind::kHermiteSimpsonCompressed:
      return std::make_unique<HermiteSimpsonCompressed>();
    case TranscriptionKind::kRadau:
      if (degree < 0 || degree > 30) {
        throw InputError("radau degree: must be an integer in [1, 30], got " +
                         std::to_string(degree));
      }
      return std::make_unique<Radau>(degree == 0 ? kDefaultRadauDegree : degree);
    default: return std::make_unique<HermiteSimpson>();
  }
}

}  // namespace sotp
