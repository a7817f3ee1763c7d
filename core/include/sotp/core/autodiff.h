#pragma once
/// @file autodiff.h
/// Exact first and second derivatives of a function written once as a template on the scalar
/// type, by forward-mode automatic differentiation with `ceres::Jet`.
///
/// The functor has the form
/// @code
///   struct MyFunction {
///     template <typename T> bool operator()(const T* z, T* out) const;  // z: n, out: m
///   };
/// @endcode
/// Jacobians use `ad::Jet1<C>` in ceil(n / C) passes of C directions each; Hessians of a
/// weighted sum of outputs use forward-over-forward `ad::Jet2<C>` over the lower triangle of
/// chunk pairs. When n is known at compile time and small, choose C = n for a single pass
/// (MakeAutoDiff picks this). Write the functor as for `double`: constants as `T(1.0)`, mixed
/// int/double arithmetic, `pow`, `std::max(x, 0.0)` and the like compile for every one of these
/// scalars (see scalar.h).

#include "sotp/core/scalar.h"

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include "sotp/core/nlp_function.h"

namespace sotp {

/// NlpFunction adapter that differentiates `Functor` with Jets of `kChunk` directions.
template <typename Functor, int kChunk>
class AutoDiffFunction final : public NlpFunction {
 public:
  using Jet1 = ad::Jet1<kChunk>;
  using Jet2 = ad::Jet2<kChunk>;

  AutoDiffFunction(Functor functor, int num_inputs, int num_outputs)
      : functor_(std::move(functor)), n_(num_inputs), m_(num_outputs), z1_(num_inputs),
        out1_(num_outputs), z2_(num_inputs), out2_(num_outputs) {}

  int num_inputs() const override { return n_; }
  int num_outputs() const override { return m_; }
  bool HasHessian() const override { return true; }
  const Functor& functor() const { return functor_; }

  /// Declares the Hessian block of input chunks (a, b), a >= b, identically zero (e.g. a
  /// function linear in the inputs of chunk a), so its forward-over-forward pass is skipped.
  void SetZeroHessianBlock(int a, int b) { zero_blocks_.push_back({a, b}); }

  bool Evaluate(const double* z, double* out) const override { return functor_(z, out); }

  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    const int chunks = (n_ + kChunk - 1) / kChunk;
    for (int c = 0; c < chunks; ++c) {
      const int begin = c * kChunk;
      for (int j = 0; j < n_; ++j) {
        z1_[j] = Jet1(z[j]);
        if (j >= begin && j < begin + kChunk) z1_[j].v[j - begin] = 1.0;
      }
      if (!functor_(z1_.data(), out1_.data())) return false;
      const int width = std::min(kChunk, n_ - begin);
      for (int i = 0; i < m_; ++i) {
        if (c == 0) out[i] = out1_[i].a;
        for (int k = 0; k < width; ++k) jac[i * n_ + begin + k] = out1_[i].v[k];
      }
    }
    if (n_ == 0) return functor_(z, out);
    return true;
  }

  bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
    const int chunks = (n_ + kChunk - 1) / kChunk;
    for (int a = 0; a < chunks; ++a) {
      for (int b = 0; b <= a; ++b) {
        const int ba = a * kChunk, bb = b * kChunk;
        if (IsZeroBlock(a, b)) {
          const int wa = std::min(kChunk, n_ - ba), wb = std::min(kChunk, n_ - bb);
          for (int ka = 0; ka < wa; ++ka) {
            for (int kb = 0; kb < wb; ++kb) {
              hess[(ba + ka) * n_ + (bb + kb)] = hess[(bb + kb) * n_ + (ba + ka)] = 0.0;
            }
          }
          continue;
        }
        for (int j = 0; j < n_; ++j) {
          ad::InnerJet<kChunk> inner(z[j]);
          if (j >= bb && j < bb + kChunk) inner.v[j - bb] = 1.0;
          z2_[j] = Jet2(inner);
          if (j >= ba && j < ba + kChunk) z2_[j].v[j - ba] = 1.0;
        }
        if (!functor_(z2_.data(), out2_.data())) return false;
        const int wa = std::min(kChunk, n_ - ba), wb = std::min(kChunk, n_ - bb);
        for (int ka = 0; ka < wa; ++ka) {
          for (int kb = 0; kb < wb; ++kb) {
            double h = 0.0;
            for (int i = 0; i < m_; ++i) h += w[i] * out2_[i].v[ka].v[kb];
            hess[(ba + ka) * n_ + (bb + kb)] = h;
            hess[(bb + kb) * n_ + (ba + ka)] = h;
          }
        }
      }
    }
    return true;
  }

 private:
  bool IsZeroBlock(int a, int b) const {
    for (const auto& [za, zb] : zero_blocks_) {
      if (za == a && zb == b) return true;
    }
    return false;
  }

  Functor functor_;
  int n_;
  int m_;
  std::vector<std::pair<int, int>> zero_blocks_;
  mutable std::vector<Jet1> z1_, out1_;
  mutable std::vector<Jet2> z2_, out2_;
};

/// Chooses the Jet width: one pass when n <= 16 is known at compile time, chunks of 8 otherwise.
template <int kInputs>
constexpr int AutoDiffChunk() {
  return (kInputs > 0 && kInputs <= 16) ? kInputs : 8;  // NOLINT(bugprone-branch-clone): at 8
}

/// Makes an AD-differentiated NlpFunction. Pass kInputs = 0 when n is only known at run time.
template <int kInputs, typename Functor>
std::shared_ptr<NlpFunction> MakeAutoDiff(Functor functor, int num_inputs, int num_outputs) {
  return std::make_shared<AutoDiffFunction<Functor, AutoDiffChunk<kInputs>()>>(
      std::move(functor), num_inputs, num_outputs);
}

}  // namespace sotp
