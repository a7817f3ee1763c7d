#pragma once
/// @file nlp_function.h
/// The unit of evaluation and differentiation in sotp: a small dense vector function
/// g: R^n -> R^m of a few NLP variables (one collocation point, one boundary event, ...).
/// The NLP is assembled from such functions and linear maps over their outputs (see nlp.h), so
/// each function is evaluated once per point and its derivatives are small local blocks whose
/// structural nonzeros (JacobianStructure, HessianStructure) the NLP scatters into the global
/// sparse Jacobian and Hessian.

#include <vector>

namespace sotp {

/// A vector function g(z), z in R^n, g in R^m, with optional first and second derivatives.
/// Implementations report numerical failure (NaN, out of domain) by returning false, as Ipopt's
/// eval_* callbacks do; they never throw from the evaluation methods.
/// An instance may keep mutable scratch space: it is not safe to evaluate one instance from two
/// threads at once.
class NlpFunction {
 public:
  virtual ~NlpFunction() = default;

  virtual int num_inputs() const = 0;
  virtual int num_outputs() const = 0;

  /// Writes g(z) to out[0..m).
  virtual bool Evaluate(const double* z, double* out) const = 0;

  /// Writes g(z) to out[0..m) and the Jacobian dg/dz to jac, row-major m x n.
  virtual bool EvaluateJacobian(const double* z, double* out, double* jac) const = 0;

  /// Whether EvaluateHessian is implemented.
  virtual bool HasHessian() const { return false; }

  /// Writes the full symmetric n x n matrix sum_i w[i] * d^2 g_i / dz^2 to hess (row-major).
  virtual bool EvaluateHessian(const double* z, const double* w, double* hess) const {
    (void)z;
    (void)w;
    (void)hess;
    return false;
  }

  /// Structural nonzeros of the Jacobian, row-major m x n (true = may be nonzero). The default
  /// is dense. Declaring zeros shrinks the NLP's sparsity pattern; entries declared zero must be
  /// exactly zero at every point.
  virtual std::vector<bool> JacobianStructure() const {
    return std::vector<bool>(static_cast<size_t>(num_inputs()) * num_outputs(), true);
  }

  /// Structural nonzeros of the Hessian of sum_i w[i] g_i for any weights (the union of the
  /// outputs' Hessian patterns), symmetric n x n row-major. The default pairs every two inputs
  /// one output depends on (per JacobianStructure()); declaring more zeros shrinks the NLP's
  /// Hessian pattern. Entries declared zero must be exactly zero at every point.
  virtual std::vector<bool> HessianStructure() const {
    const int n = num_inputs(), m = num_outputs();
    const std::vector<bool> jac = JacobianStructure();
    std::vector<bool> hess(static_cast<size_t>(n) * n, false);
    for (int i = 0; i < m; ++i) {
      for (int a = 0; a < n; ++a) {
        if (!jac[i * n + a]) continue;
        for (int b = 0; b < n; ++b) {
          if (jac[i * n + b]) hess[a * n + b] = true;
        }
      }
    }
    return hess;
  }
};

}  // namespace sotp
