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
/// weighted sum of outputs use forward-over-forward `ad::Jet2` passes. When n is known at
/// compile time and small, choose C = n for a single pass (MakeAutoDiff picks this). Write the
/// functor as for `double`: constants as `T(1.0)`, mixed int/double arithmetic, `pow`,
/// `std::max(x, 0.0)` and the like compile for every one of these scalars (see scalar.h).
///
/// **Sparsity.** At construction the adapter finds the structural pattern of its Jacobian
/// (output x input) and of each output's Hessian (input x input) by evaluating first and second
/// derivatives at kStructureSamples = 4 points drawn from a fixed-seed generator: every
/// coordinate of magnitude in [0.2, 1.2] times a scale of 1, 0.01, 0.1 and 1 at the four points
/// (the small scales keep saturating terms such as a Coulomb friction tanh(qd / 0.01), whose
/// derivatives round to exactly zero at |qd| ~ 1, in range), signs random except at the first
/// point, which is all positive.
/// An entry is structural when it is nonzero at one of them. This is probabilistic: an entry
/// that is zero at every sample but not identically zero (a `max`/`min`/branch whose other
/// branch was never taken, a factor that vanishes exactly at the samples) is missed. Points
/// where the functor returns false, throws or gives a non-finite value are skipped; when fewer
/// than kMinStructureSamples succeed, the pattern is dense (always correct). A function whose
/// dependence changes with the point is the user's responsibility: declare its pattern with
/// SetStructure(). Builds with SOTP_CHECK_STRUCTURE (the default when NDEBUG is not defined)
/// check at every evaluation that an entry called zero is zero; if a finite one is not, the
/// evaluation prints the entry to stderr and returns false (a NaN or inf there is left to the
/// NLP's check of non-finite values, which names the function, point and output).
///
/// Hessian passes seed only the inputs whose Hessian row is structurally nonzero (those the
/// function depends on nonlinearly), with Jets as narrow as that set allows (2, 4 or C
/// directions), and skip the pairs of chunks with no structural entry: a function linear in most
/// of its inputs costs little. A functor that can only be instantiated with the scalars of its
/// own chunk width (double, `ad::Jet1<C>`, `ad::Jet2<C>`; e.g. one keeping a workspace per scalar
/// type) declares `static constexpr bool kFixedJetWidth = true;` and gets C-wide Hessian Jets.

#include "sotp/core/scalar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sotp/core/errors.h"
#include "sotp/core/nlp_function.h"

#ifndef SOTP_CHECK_STRUCTURE
#ifdef NDEBUG
#define SOTP_CHECK_STRUCTURE 0
#else
#define SOTP_CHECK_STRUCTURE 1
#endif
#endif

namespace sotp {

/// Points at which AutoDiffFunction evaluates derivatives to find its pattern, and how many must
/// succeed for the pattern to be used (otherwise it is dense).
inline constexpr int kStructureSamples = 4;
inline constexpr int kMinStructureSamples = 2;

/// Whether Functor may be instantiated with Jets narrower than its chunk (see the file comment).
template <typename F, typename = void>
struct AllowsNarrowJets : std::true_type {};
template <typename F>
struct AllowsNarrowJets<F, std::void_t<decltype(F::kFixedJetWidth)>>
    : std::bool_constant<!F::kFixedJetWidth> {};

/// NlpFunction adapter that differentiates `Functor` with Jets of `kChunk` directions.
template <typename Functor, int kChunk>
class AutoDiffFunction final : public NlpFunction {
 public:
  using Jet1 = ad::Jet1<kChunk>;
  using Jet2 = ad::Jet2<kChunk>;

  AutoDiffFunction(Functor functor, int num_inputs, int num_outputs)
      : functor_(std::move(functor)), n_(num_inputs), m_(num_outputs), z1_(num_inputs),
        out1_(num_outputs) {
    DetectStructure();
  }

  int num_inputs() const override { return n_; }
  int num_outputs() const override { return m_; }
  bool HasHessian() const override { return true; }
  const Functor& functor() const { return functor_; }

  std::vector<bool> JacobianStructure() const override { return jac_structure_; }
  std::vector<bool> HessianStructure() const override { return hess_structure_; }
  /// The structural pattern of output i's Hessian (n x n, symmetric, row-major).
  std::vector<bool> OutputHessianStructure(int i) const {
    const size_t nn = static_cast<size_t>(n_) * n_;
    return std::vector<bool>(output_hess_.begin() + i * nn, output_hess_.begin() + (i + 1) * nn);
  }
  /// Sample points the detection used (0: too few succeeded, the pattern is dense).
  int structure_samples() const { return structure_samples_; }

  /// Declares the pattern instead of the detected one: `jacobian` m x n row-major, `hessian`
  /// n x n (made symmetric) for the weighted sum of outputs (taken for every output).
  /// @throws sotp::InputError for wrong sizes.
  void SetStructure(std::vector<bool> jacobian, std::vector<bool> hessian) {
    const size_t mn = static_cast<size_t>(m_) * n_, nn = static_cast<size_t>(n_) * n_;
    if (jacobian.size() != mn || hessian.size() != nn) {
      throw InputError("AutoDiffFunction::SetStructure: sizes " + std::to_string(jacobian.size()) +
                       " and " + std::to_string(hessian.size()) + ", expected " +
                       std::to_string(mn) + " and " + std::to_string(nn));
    }
    jac_structure_ = std::move(jacobian);
    for (int a = 0; a < n_; ++a) {
      for (int b = 0; b < a; ++b) {
        const bool s = hessian[a * n_ + b] || hessian[b * n_ + a];
        hessian[a * n_ + b] = hessian[b * n_ + a] = s;
      }
    }
    output_hess_.clear();
    for (int i = 0; i < m_; ++i)
      output_hess_.insert(output_hess_.end(), hessian.begin(), hessian.end());
    Rebuild();
  }

  /// Declares the Hessian block of input chunks (a, b) (inputs [a C, a C + C) x [b C, b C + C),
  /// C = kChunk) identically zero, e.g. for a function linear in the inputs of chunk a.
  void SetZeroHessianBlock(int a, int b) {
    for (int i = 0; i < m_; ++i) {
      for (int ia = a * kChunk; ia < std::min(n_, (a + 1) * kChunk); ++ia) {
        for (int ib = b * kChunk; ib < std::min(n_, (b + 1) * kChunk); ++ib) {
          output_hess_[(static_cast<size_t>(i) * n_ + ia) * n_ + ib] = false;
          output_hess_[(static_cast<size_t>(i) * n_ + ib) * n_ + ia] = false;
        }
      }
    }
    Rebuild();
  }

  bool Evaluate(const double* z, double* out) const override { return functor_(z, out); }

  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    if (!JacobianPasses(z, out, jac)) return false;
#if SOTP_CHECK_STRUCTURE
    for (int k = 0; k < m_ * n_; ++k) {
      if (!jac_structure_[k] && IsStructuralViolation(jac[k])) {
        return Violation("Jacobian", k / n_, k % n_, jac[k]);
      }
    }
#endif
    return true;
  }

  bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
    std::fill(hess, hess + static_cast<size_t>(n_) * n_, 0.0);
#if SOTP_CHECK_STRUCTURE
    // Every pair, so that an entry called zero is seen if it is not.
    std::vector<int> all(n_);
    for (int j = 0; j < n_; ++j) all[j] = j;
    if (!HessianPasses<kChunk>(z, w, all, false, hess)) return false;
    for (int k = 0; k < n_ * n_; ++k) {
      if (!hess_structure_[k] && IsStructuralViolation(hess[k]))
        return Violation("Hessian", k / n_, k % n_, hess[k]);
    }
    return true;
#else
    const int k = static_cast<int>(seeds_.size());
    if (k == 0) return true;
    constexpr bool kNarrow = AllowsNarrowJets<Functor>::value;
    if constexpr (kNarrow && kChunk > 2) {
      if (k <= 2) return HessianPasses<2>(z, w, seeds_, true, hess);
    }
    if constexpr (kNarrow && kChunk > 4) {
      if (k <= 4) return HessianPasses<4>(z, w, seeds_, true, hess);
    }
    return HessianPasses<kChunk>(z, w, seeds_, true, hess);
#endif
  }

 private:
  // Values and the dense Jacobian in ceil(n / kChunk) first-order passes.
  bool JacobianPasses(const double* z, double* out, double* jac) const {
    if (n_ == 0) return functor_(z, out);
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
    return true;
  }

  // One forward-over-forward pass: outer directions on inputs a[0..wa), inner on b[0..wb).
  // out[i].v[p].v[q] = d2 out_i / dz_{a[p]} dz_{b[q]}.
  template <int W>
  bool SecondOrderPass(const double* z, const int* a, int wa, const int* b, int wb,
                       std::vector<ad::Jet2<W>>& zz, std::vector<ad::Jet2<W>>& out) const {
    zz.resize(n_);
    out.resize(m_);
    for (int j = 0; j < n_; ++j) zz[j] = ad::Jet2<W>(ad::InnerJet<W>(z[j]));
    for (int q = 0; q < wb; ++q) zz[b[q]].a.v[q] = 1.0;
    for (int p = 0; p < wa; ++p) zz[a[p]].v[p] = ad::InnerJet<W>(1.0);
    // The outer seed replaced v[p] by a constant 1: dv/d(inner) = 0, as it must be.
    return functor_(zz.data(), out.data());
  }

  template <int W>
  std::pair<std::vector<ad::Jet2<W>>*, std::vector<ad::Jet2<W>>*> Buffers() const {
    if constexpr (W == kChunk) {
      return {&z2_, &out2_};
    } else if constexpr (W == 2) {
      return {&z2_narrow_, &out2_narrow_};
    } else {
      static_assert(W == 4, "Hessian Jets are 2, 4 or kChunk wide");
      return {&z2_mid_, &out2_mid_};
    }
  }

  // Weighted Hessian over the pairs of `seeds` in chunks of W; with `masked`, only the chunk
  // pairs with a structural entry are evaluated and only structural entries written.
  template <int W>
  bool HessianPasses(const double* z, const double* w, const std::vector<int>& seeds, bool masked,
                     double* hess) const {
    auto [zz, oo] = Buffers<W>();
    const int k = static_cast<int>(seeds.size()), chunks = (k + W - 1) / W;
    for (int ca = 0; ca < chunks; ++ca) {
      const int wa = std::min(W, k - ca * W);
      const int* a = seeds.data() + ca * W;
      for (int cb = 0; cb <= ca; ++cb) {
        const int wb = std::min(W, k - cb * W);
        const int* b = seeds.data() + cb * W;
        bool any = !masked;
        for (int p = 0; p < wa && !any; ++p) {
          for (int q = 0; q < wb && !any; ++q) any = hess_structure_[a[p] * n_ + b[q]];
        }
        if (!any) continue;
        if (!SecondOrderPass<W>(z, a, wa, b, wb, *zz, *oo)) return false;
        for (int p = 0; p < wa; ++p) {
          for (int q = 0; q < wb; ++q) {
            if (masked && !hess_structure_[a[p] * n_ + b[q]]) continue;
            double h = 0.0;
            for (int i = 0; i < m_; ++i) h += w[i] * (*oo)[i].v[p].v[q];
            hess[a[p] * n_ + b[q]] = hess[b[q] * n_ + a[p]] = h;
          }
        }
      }
    }
    return true;
  }

  // Derivatives at z, dense: Jacobian (m x n) and every output's Hessian (m x n x n).
  bool DenseDerivatives(const double* z, std::vector<double>* jac,
                        std::vector<double>* hess) const {
    std::vector<double> out(m_);
    jac->assign(static_cast<size_t>(m_) * n_, 0.0);
    hess->assign(static_cast<size_t>(m_) * n_ * n_, 0.0);
    if (n_ == 0) return true;
    if (!JacobianPasses(z, out.data(), jac->data())) return false;
    std::vector<int> all(n_);
    for (int j = 0; j < n_; ++j) all[j] = j;
    const int chunks = (n_ + kChunk - 1) / kChunk;
    for (int ca = 0; ca < chunks; ++ca) {
      const int wa = std::min(kChunk, n_ - ca * kChunk);
      for (int cb = 0; cb <= ca; ++cb) {
        const int wb = std::min(kChunk, n_ - cb * kChunk);
        const int *a = all.data() + ca * kChunk, *b = all.data() + cb * kChunk;
        if (!SecondOrderPass<kChunk>(z, a, wa, b, wb, z2_, out2_)) return false;
        for (int i = 0; i < m_; ++i) {
          for (int p = 0; p < wa; ++p) {
            for (int q = 0; q < wb; ++q) {
              const double h = out2_[i].v[p].v[q];
              (*hess)[(static_cast<size_t>(i) * n_ + a[p]) * n_ + b[q]] = h;
              (*hess)[(static_cast<size_t>(i) * n_ + b[q]) * n_ + a[p]] = h;
            }
          }
        }
      }
    }
    for (double v : *jac) {
      if (!std::isfinite(v)) return false;
    }
    for (double v : *hess) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  }

  void DetectStructure() {
    const size_t mn = static_cast<size_t>(m_) * n_, mnn = mn * n_;
    jac_structure_.assign(mn, false);
    output_hess_.assign(mnn, false);
    std::mt19937 rng(0x5eed15u);
    std::uniform_real_distribution<double> magnitude(0.2, 1.2);
    std::bernoulli_distribution negative(0.5);
    std::vector<double> z(n_), jac, hess;
    structure_samples_ = 0;
    for (int attempt = 0; attempt < 4 * kStructureSamples && structure_samples_ < kStructureSamples;
         ++attempt) {
      constexpr double kScales[] = {1.0, 0.01, 0.1, 1.0};
      const double scale = kScales[attempt % 4];
      for (int j = 0; j < n_; ++j) {
        z[j] = scale * magnitude(rng);
        if (attempt > 0 && negative(rng)) z[j] = -z[j];
      }
      bool ok = false;
      try {
        ok = DenseDerivatives(z.data(), &jac, &hess);
      } catch (...) {  // a functor that throws off its domain: try another point
        ok = false;
      }
      if (!ok) continue;
      ++structure_samples_;
      for (size_t k = 0; k < mn; ++k) jac_structure_[k] = jac_structure_[k] || jac[k] != 0.0;
      for (size_t k = 0; k < mnn; ++k) output_hess_[k] = output_hess_[k] || hess[k] != 0.0;
    }
    if (structure_samples_ < kMinStructureSamples) {
      structure_samples_ = 0;
      jac_structure_.assign(mn, true);
      output_hess_.assign(mnn, true);
    }
    Rebuild();
  }

  // Union Hessian pattern and the seeded inputs from the per-output patterns.
  void Rebuild() {
    const size_t nn = static_cast<size_t>(n_) * n_;
    hess_structure_.assign(nn, false);
    for (int i = 0; i < m_; ++i) {
      for (size_t k = 0; k < nn; ++k) {
        hess_structure_[k] = hess_structure_[k] || output_hess_[i * nn + k];
      }
    }
    seeds_.clear();
    for (int a = 0; a < n_; ++a) {
      bool any = false;
      for (int b = 0; b < n_ && !any; ++b) any = hess_structure_[a * n_ + b];
      if (any) seeds_.push_back(a);
    }
  }

  // A finite nonzero where the pattern has a zero. A non-finite entry is not one: NaN or inf
  // there comes from a non-finite evaluation (0 * inf, a NaN the functor produced), which the
  // NLP's own evaluation check reports with the function, point and output it came from.
  static bool IsStructuralViolation(double v) { return v != 0.0 && std::isfinite(v); }

  bool Violation(const char* what, int r, int c, double value) const {
    if (!violation_reported_) {
      violation_reported_ = true;
      std::fprintf(stderr,
                   "sotp: AutoDiffFunction: %s entry (%d, %d) = %g where sparsity detection found "
                   "a structural zero; the function's dependence changes with the point: declare "
                   "its pattern with SetStructure() (see autodiff.h)\n",
                   what, r, c, value);
    }
    return false;
  }

  Functor functor_;
  int n_;
  int m_;
  int structure_samples_ = 0;
  std::vector<bool> jac_structure_;   // m x n
  std::vector<bool> output_hess_;     // m x n x n
  std::vector<bool> hess_structure_;  // n x n, union over outputs
  std::vector<int> seeds_;            // inputs with a structural Hessian entry
  mutable bool violation_reported_ = false;
  mutable std::vector<Jet1> z1_, out1_;
  mutable std::vector<Jet2> z2_, out2_;
  mutable std::vector<ad::Jet2<2>> z2_narrow_, out2_narrow_;
  mutable std::vector<ad::Jet2<4>> z2_mid_, out2_mid_;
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
