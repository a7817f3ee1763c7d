#include "sotp/core/ocp.h"

#include <cmath>
#include <limits>
#include <string>

#include "sotp/core/errors.h"

namespace sotp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Where(const Phase& ph, const std::string& field) {
  return "phase '" + ph.name + "': " + field;
}

void CheckSize(const Phase& ph, const Eigen::VectorXd& v, int n, const std::string& field) {
  if (v.size() != n) {
    throw InputError(Where(ph, field) + " has size " + std::to_string(v.size()) + ", expected " +
                     std::to_string(n));
  }
}

void CheckBounds(const Phase& ph, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int n,
                 const std::string& field) {
  CheckSize(ph, lo, n, field + "_lower");
  CheckSize(ph, hi, n, field + "_upper");
  for (int i = 0; i < n; ++i) {
    if (std::isnan(lo[i]) || std::isnan(hi[i]) || lo[i] > hi[i]) {
      throw InputError(Where(ph, field) + "[" + std::to_string(i) + "] bounds [" +
                       std::to_string(lo[i]) + ", " + std::to_string(hi[i]) + "] are empty");
    }
  }
}

void CheckFunction(const Phase& ph, const std::shared_ptr<const NlpFunction>& f, int inputs,
                   int outputs, const std::string& field) {
  if (!f) return;
  if (f->num_inputs() != inputs || (outputs >= 0 && f->num_outputs() != outputs)) {
    throw InputError(Where(ph, field) + " takes " + std::to_string(f->num_inputs()) +
                     " inputs and gives " + std::to_string(f->num_outputs()) +
                     " outputs; expected " + std::to_string(inputs) + " inputs" +
                     (outputs >= 0 ? " and " + std::to_string(outputs) + " outputs" : ""));
  }
}

void CheckBounded(const Phase& ph, const BoundedFunction& b, int inputs, const std::string& kind) {
  const std::string field = kind + " '" + b.name + "'";
  if (!b.function) throw InputError(Where(ph, field) + " has no function");
  CheckFunction(ph, b.function, inputs, -1, field);
  const int m = b.function->num_outputs();
  CheckBounds(ph, b.lower, b.upper, m, field);
  if (!b.component_names.empty() && static_cast<int>(b.component_names.size()) != m) {
    throw InputError(Where(ph, field) + " component_names has wrong size");
  }
}

std::string NameOr(const std::vector<std::string>& names, int i, const char* prefix) {
  return i < static_cast<int>(names.size()) ? names[i] : prefix + std::to_string(i);
}

}  // namespace

Phase::Phase(std::string name_in, int nx_in, int nu_in, int np_in)
    : name(std::move(name_in)), nx(nx_in), nu(nu_in), np(np_in) {
  x_lower = x0_lower = xf_lower = Eigen::VectorXd::Constant(nx, -kInf);
  x_upper = x0_upper = xf_upper = Eigen::VectorXd::Constant(nx, kInf);
  u_lower = Eigen::VectorXd::Constant(nu, -kInf);
  u_upper = Eigen::VectorXd::Constant(nu, kInf);
  p_lower = Eigen::VectorXd::Constant(np, -kInf);
  p_upper = Eigen::VectorXd::Constant(np, kInf);
  x0_guess = xf_guess = Eigen::VectorXd::Zero(nx);
  u_guess = Eigen::VectorXd::Zero(nu);
  p_guess = Eigen::VectorXd::Zero(np);
}

std::string Phase::state_name(int i) const { return NameOr(state_names, i, "x"); }
std::string Phase::control_name(int i) const { return NameOr(control_names, i, "u"); }
std::string Phase::parameter_name(int i) const { return NameOr(parameter_names, i, "p"); }

void Phase::Validate() const {
  if (nx <= 0 || nu < 0 || np < 0) {
    throw InputError(Where(*this, "dimensions") + " nx=" + std::to_string(nx) +
                     " nu=" + std::to_string(nu) + " np=" + std::to_string(np) + " are invalid");
  }
  CheckBounds(*this, x_lower, x_upper, nx, "x");
  CheckBounds(*this, u_lower, u_upper, nu, "u");
  CheckBounds(*this, p_lower, p_upper, np, "p");
  CheckBounds(*this, x0_lower, x0_upper, nx, "x0");
  CheckBounds(*this, xf_lower, xf_upper, nx, "xf");
  if (!(t0.lower <= t0.upper) || !(tf.lower <= tf.upper)) {
    throw InputError(Where(*this, "t0/tf") + " bounds are empty or NaN");
  }
  if (tf.upper <= t0.lower) {
    throw InputError(Where(*this, "tf") + " upper bound " + std::to_string(tf.upper) +
                     " is not after t0 lower bound " + std::to_string(t0.lower));
  }
  if (!dynamics) throw InputError(Where(*this, "dynamics") + " is not set");
  const int point_in = nx + nu + np + 1, event_in = 2 * nx + 2 + np;
  CheckFunction(*this, dynamics, point_in, nx, "dynamics");
  CheckFunction(*this, lagrange, point_in, 1, "lagrange");
  CheckFunction(*this, mayer, event_in, 1, "mayer");
  for (const auto& c : path) CheckBounded(*this, c, point_in, "path constraint");
  for (const auto& c : boundary) CheckBounded(*this, c, event_in, "boundary constraint");
  CheckSize(*this, x0_guess, nx, "x0_guess");
  CheckSize(*this, xf_guess, nx, "xf_guess");
  CheckSize(*this, u_guess, nu, "u_guess");
  CheckSize(*this, p_guess, np, "p_guess");
  if (guess.t.size() > 0) {
    const int k = static_cast<int>(guess.t.size());
    if (guess.x.rows() != nx || guess.x.cols() != k || guess.u.rows() != nu ||
        guess.u.cols() != k) {
      throw InputError(Where(*this, "guess") + " x must be nx x samples and u nu x samples");
    }
    for (int i = 1; i < k; ++i) {
      if (!(guess.t[i] > guess.t[i - 1])) {
        throw InputError(Where(*this, "guess.t") + " is not strictly increasing at sample " +
                         std::to_string(i));
      }
    }
  }
}

void Problem::LinkConsecutivePhases() {
  for (int j = 0; j + 1 < static_cast<int>(phases.size()); ++j) {
    Linkage l;
    l.phase_a = j;
    l.phase_b = j + 1;
    linkages.push_back(l);
  }
}

void Problem::Validate() const {
  if (phases.empty()) throw InputError("problem '" + name + "' has no phases");
  for (const auto& ph : phases) ph.Validate();
  const int np = static_cast<int>(phases.size());
  for (size_t k = 0; k < linkages.size(); ++k) {
    const Linkage& l = linkages[k];
    const std::string where = "problem '" + name + "': linkage " + std::to_string(k);
    if (l.phase_a < 0 || l.phase_a >= np || l.phase_b < 0 || l.phase_b >= np ||
        l.phase_a == l.phase_b) {
      throw InputError(where + " joins invalid phases " + std::to_string(l.phase_a) + " and " +
                       std::to_string(l.phase_b));
    }
    const Phase& a = phases[l.phase_a];
    const Phase& b = phases[l.phase_b];
    if (l.continuity) {
      if (a.nx != b.nx) throw InputError(where + ": continuity between phases of different nx");
    } else {
      const int in = a.nx + 1 + a.np + b.nx + 1 + b.np;
      if (!l.function.function) {
        throw InputError(where + " ('" + l.function.name + "') has no function");
      }
      if (l.function.function->num_inputs() != in) {
        throw InputError(where + " ('" + l.function.name + "') takes " +
                         std::to_string(l.function.function->num_inputs()) +
                         " inputs; the linkage packs " + std::to_string(in) + " = xf_a (" +
                         std::to_string(a.nx) + ") + tf_a (1) + p_a (" + std::to_string(a.np) +
                         ") + x0_b (" + std::to_string(b.nx) + ") + t0_b (1) + p_b (" +
                         std::to_string(b.np) + "); build it with MakeLinkageFunction");
      }
      const int m = l.function.function->num_outputs();
      if (l.function.lower.size() != m || l.function.upper.size() != m) {
        throw InputError(where + " ('" + l.function.name + "') bounds must have size " +
                         std::to_string(m));
      }
    }
  }
}

}  // namespace sotp
