// The two built-in collocation methods: only their interval equations and quadrature differ.
#include <memory>
#include <string>

#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

std::string RowLabel(const Phase& ph, int k, const char* kind, int i) {
  return "phase '" + ph.name + "' / interval " + std::to_string(k) + " / " + kind + " / " +
         ph.state_name(i);
}

class Trapezoidal final : public Transcription {
 public:
  TranscriptionKind kind() const override { return TranscriptionKind::kTrapezoidal; }
  std::vector<double> InteriorPoints() const override { return {}; }
  std::vector<double> QuadratureWeights(double h) const override { return {h / 2, h / 2}; }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, int xk, int /*xm*/, int x1,
                       int Fk, int /*Fm*/, int F1, std::vector<int>* rows) const override {
    for (int i = 0; i < ph.nx; ++i) {
      const int r = nlp.AddConstraint(0.0, 0.0, RowLabel(ph, k, "defect", i));
      nlp.AddLinearTerm(r, x1 + i, 1.0);
      nlp.AddLinearTerm(r, xk + i, -1.0);
      nlp.AddTerm(r, Fk, i, -h / 2);
      nlp.AddTerm(r, F1, i, -h / 2);
      rows->push_back(r);
    }
  }
};

/// Hermite–Simpson in separated form (Kelly 2017 §4; the paper's eqs. 14-15).
class HermiteSimpson final : public Transcription {
 public:
  TranscriptionKind kind() const override { return TranscriptionKind::kHermiteSimpson; }
  std::vector<double> InteriorPoints() const override { return {0.5}; }
  std::vector<double> QuadratureWeights(double h) const override {
    return {h / 6, 4 * h / 6, h / 6};
  }

 protected:
  void AddIntervalRows(Nlp& nlp, const Phase& ph, int k, double h, int xk, int xm, int x1,
                       int Fk, int Fm, int F1, std::vector<int>* rows) const override {
    for (int i = 0; i < ph.nx; ++i) {
      const int r = nlp.AddConstraint(0.0, 0.0, RowLabel(ph, k, "defect", i));
      nlp.AddLinearTerm(r, x1 + i, 1.0);
      nlp.AddLinearTerm(r, xk + i, -1.0);
      nlp.AddTerm(r, Fk, i, -h / 6);
      nlp.AddTerm(r, Fm, i, -4 * h / 6);
      nlp.AddTerm(r, F1, i, -h / 6);
      rows->push_back(r);
    }
    for (int i = 0; i < ph.nx; ++i) {
      const int r = nlp.AddConstraint(0.0, 0.0, RowLabel(ph, k, "interpolation", i));
      nlp.AddLinearTerm(r, xm + i, 1.0);
      nlp.AddLinearTerm(r, xk + i, -0.5);
      nlp.AddLinearTerm(r, x1 + i, -0.5);
      nlp.AddTerm(r, Fk, i, -h / 8);
      nlp.AddTerm(r, F1, i, h / 8);
      rows->push_back(r);
    }
  }
};

}  // namespace

std::unique_ptr<Transcription> MakeTranscription(TranscriptionKind kind) {
  if (kind == TranscriptionKind::kTrapezoidal) return std::make_unique<Trapezoidal>();
  return std::make_unique<HermiteSimpson>();
}

}  // namespace sotp
