#pragma once
// Internal: how a collocation point's arc length s depends on its NLP inputs z: in the PP stage
// s is the point's time argument (the independent variable is s itself); in the full TP it is a
// state. Both are affine in one input.

#include <vector>

namespace sotp::recipes::internal {

class ArcLengthMap {
 public:
  virtual ~ArcLengthMap() = default;
  virtual double Value(const double* z) const = 0;
  /// Adds ds/dz to g (size num_inputs).
  virtual void AddGradient(const double* z, double scale, double* g) const = 0;
  /// Adds scale * d2s/dz2 to H (num_inputs x num_inputs, row-major).
  virtual void AddHessian(const double* z, double scale, double* H, int num_inputs) const = 0;
  /// Inputs s depends on.
  virtual std::vector<int> Dependencies() const = 0;
};

/// s = offset + scale * z[index].
class AffineArcLength final : public ArcLengthMap {
 public:
  AffineArcLength(int index, double offset, double scale)
      : index_(index), offset_(offset), scale_(scale) {}
  double Value(const double* z) const override { return offset_ + scale_ * z[index_]; }
  void AddGradient(const double*, double scale, double* g) const override {
    g[index_] += scale * scale_;
  }
  void AddHessian(const double*, double, double*, int) const override {}
  std::vector<int> Dependencies() const override { return {index_}; }

 private:
  int index_;
  double offset_, scale_;
};

}  // namespace sotp::recipes::internal
