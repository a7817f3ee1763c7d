#include "sotp/core/nlp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "sotp/core/errors.h"

namespace sotp {
namespace {

class ScopedTimer {
 public:
  explicit ScopedTimer(double* acc) : acc_(acc), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    *acc_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double* acc_;
  std::chrono::steady_clock::time_point start_;
};

bool SamePoint(const std::vector<double>& cached, const double* x, int n) {
  return static_cast<int>(cached.size()) == n &&
         (n == 0 || std::memcmp(cached.data(), x, sizeof(double) * n) == 0);
}

}  // namespace

void Nlp::CheckBuilding(const char* what) const {
  if (finalized_) throw InputError(std::string("Nlp::") + what + " called after Finalize()");
}

int Nlp::AddVariables(const std::string& name, int n, const Eigen::VectorXd& lower,
                      const Eigen::VectorXd& upper, const Eigen::VectorXd& initial,
                      const std::vector<std::string>& component_names) {
  CheckBuilding("AddVariables");
  if (n < 0 || lower.size() != n || upper.size() != n || initial.size() != n) {
    throw InputError("Nlp::AddVariables('" + name +
                     "'): bounds and initial values must have size " + std::to_string(n));
  }
  if (!component_names.empty() && static_cast<int>(component_names.size()) != n) {
    throw InputError("Nlp::AddVariables('" + name + "'): component_names must have size " +
                     std::to_string(n));
  }
  const int first = num_variables();
  x_lower_.conservativeResize(first + n);
  x_upper_.conservativeResize(first + n);
  x_initial_.conservativeResize(first + n);
  x_lower_.tail(n) = lower;
  x_upper_.tail(n) = upper;
  x_initial_.tail(n) = initial;
  for (int i = 0; i < n; ++i) {
    x_labels_.push_back(component_names.empty() ? name + "[" + std::to_string(i) + "]"
                                                : name + "." + component_names[i]);
  }
  return first;
}

int Nlp::AddFunction(std::shared_ptr<const NlpFunction> function, std::vector<int> inputs,
                     const std::string& label, std::vector<std::string> output_names) {
  CheckBuilding("AddFunction");
  if (!function) throw InputError("Nlp::AddFunction('" + label + "'): null function");
  if (static_cast<int>(inputs.size()) != function->num_inputs()) {
    throw InputError("Nlp::AddFunction('" + label + "'): " + std::to_string(inputs.size()) +
                     " inputs given, function takes " + std::to_string(function->num_inputs()));
  }
  std::set<int> seen;
  for (int v : inputs) {
    if (v < 0 || v >= num_variables()) {
      throw InputError("Nlp::AddFunction('" + label + "'): variable index " + std::to_string(v) +
                       " out of range");
    }
    if (!seen.insert(v).second) {
      throw InputError("Nlp::AddFunction('" + label + "'): variable " + x_labels_[v] +
                       " passed twice");
    }
  }
  FunctionEntry e;
  if (!output_names.empty() && static_cast<int>(output_names.size()) != function->num_outputs()) {
    throw InputError("Nlp::AddFunction('" + label + "'): " + std::to_string(output_names.size()) +
                     " output names for " + std::to_string(function->num_outputs()) + " outputs");
  }
  e.output_names = std::move(output_names);
  e.function = std::move(function);
  e.inputs = std::move(inputs);
  e.label = label;
  functions_.push_back(std::move(e));
  return num_functions() - 1;
}

namespace {
// Bounds [lower, upper] of the `kind` ("variable", "constraint") labelled `label` must be an
// interval (the message is built only on failure: Finalize checks every row).
void CheckBounds(const char* kind, const std::string& label, double lower, double upper) {
  if (std::isnan(lower) || std::isnan(upper) || lower > upper) {
    throw InputError(std::string(kind) + " " + label + ": bounds [" + std::to_string(lower) + ", " +
                     std::to_string(upper) + "] are empty or NaN");
  }
}
void CheckIndex(const char* what, int index, int size) {
  if (index < 0 || index >= size) {
    throw InputError(std::string(what) + ": index " + std::to_string(index) + " out of range [0, " +
                     std::to_string(size) + ")");
  }
}
}  // namespace

void Nlp::SetConstraintBounds(int row, double lower, double upper) {
  CheckIndex("Nlp::SetConstraintBounds", row, num_constraints());
  CheckBounds("constraint", g_labels_[row], lower, upper);
  g_lower_[row] = lower;
  g_upper_[row] = upper;
}

void Nlp::SetVariableBounds(int index, double lower, double upper) {
  CheckIndex("Nlp::SetVariableBounds", index, num_variables());
  CheckBounds("variable", x_labels_[index], lower, upper);
  if (finalized_ && fixed_[index] && lower != upper) {
    throw InputError("Nlp::SetVariableBounds: variable " + x_labels_[index] + " was fixed at " +
                     MessageNumber(x_lower_[index]) +
                     " when the NLP was finalized (its column is not in the Jacobian); it cannot "
                     "be freed to [" +
                     MessageNumber(lower) + ", " + MessageNumber(upper) + "]");
  }
  x_lower_[index] = lower;
  x_upper_[index] = upper;
}

int Nlp::AddConstraint(double lower, double upper, const std::string& label) {
  CheckBuilding("AddConstraint");
  const int r = num_constraints();
  g_lower_.conservativeResize(r + 1);
  g_upper_.conservativeResize(r + 1);
  g_lower_[r] = lower;
  g_upper_[r] = upper;
  g_labels_.push_back(label);
  return r;
}

void Nlp::AddTerm(int row, int function, int output, double coeff) {
  CheckBuilding("AddTerm");
  if (row < 0 || row >= num_constraints()) throw InputError("Nlp::AddTerm: bad row");
  if (function < 0 || function >= num_functions() || output < 0 ||
      output >= functions_[function].function->num_outputs()) {
    throw InputError("Nlp::AddTerm: bad function output for row " + g_labels_[row]);
  }
  terms_.push_back({row, function, output, coeff});
}

void Nlp::AddLinearTerm(int row, int variable, double coeff) {
  CheckBuilding("AddLinearTerm");
  if (row < 0 || row >= num_constraints()) throw InputError("Nlp::AddLinearTerm: bad row");
  if (variable < 0 || variable >= num_variables()) {
    throw InputError("Nlp::AddLinearTerm: bad variable for row " + g_labels_[row]);
  }
  linear_terms_.push_back({row, variable, coeff});
}

void Nlp::AddObjectiveTerm(int function, int output, double coeff) {
  CheckBuilding("AddObjectiveTerm");
  if (function < 0 || function >= num_functions() || output < 0 ||
      output >= functions_[function].function->num_outputs()) {
    throw InputError("Nlp::AddObjectiveTerm: bad function output");
  }
  terms_.push_back({-1, function, output, coeff});
}

void Nlp::AddObjectiveLinearTerm(int variable, double coeff) {
  CheckBuilding("AddObjectiveLinearTerm");
  if (variable < 0 || variable >= num_variables()) {
    throw InputError("Nlp::AddObjectiveLinearTerm: bad variable");
  }
  linear_terms_.push_back({-1, variable, coeff});
}

void Nlp::set_initial_point(const Eigen::VectorXd& x0) {
  if (x0.size() != num_variables()) {
    throw InputError("Nlp::set_initial_point: size " + std::to_string(x0.size()) + ", expected " +
                     std::to_string(num_variables()));
  }
  x_initial_ = x0;
}

void Nlp::set_initial_multipliers(const NlpMultipliers& m) {
  auto check = [](const Eigen::VectorXd& v, int size, const char* name) {
    if (v.size() != size) {
      throw InputError(std::string("Nlp::set_initial_multipliers: ") + name + " has size " +
                       std::to_string(v.size()) + ", expected " + std::to_string(size));
    }
    if (!v.allFinite()) {
      throw InputError(std::string("Nlp::set_initial_multipliers: ") + name +
                       " has a non-finite entry");
    }
  };
  check(m.lambda, num_constraints(), "lambda");
  check(m.z_lower, num_variables(), "z_lower");
  check(m.z_upper, num_variables(), "z_upper");
  initial_multipliers_ = {m.lambda, m.z_lower.cwiseMax(0.0), m.z_upper.cwiseMax(0.0)};
}

std::string ToString(SparsityMode mode) { return mode == SparsityMode::kExact ? "exact" : "block"; }

SparsityMode ParseSparsityMode(const std::string& name) {
  if (name == "block") return SparsityMode::kBlock;
  if (name == "exact") return SparsityMode::kExact;
  throw InputError("sparsity: unknown value '" + name + "' (expected 'block' or 'exact')");
}

void Nlp::SetSparsity(SparsityMode jacobian, SparsityMode hessian) {
  if (jacobian == jac_mode_ && hessian == hess_mode_) return;
  if (finalized_ && jacobian_override_) {
    throw InputError(
        "Nlp::SetSparsity: a Jacobian override (e.g. colored finite differences) is built on the "
        "current pattern; choose the sparsity before installing it");
  }
  jac_mode_ = jacobian;
  hess_mode_ = hessian;
  if (finalized_) BuildPatterns();
}

void Nlp::Finalize() {
  CheckBuilding("Finalize");
  const int n = num_variables();
  for (int j = 0; j < n; ++j) {
    CheckBounds("variable", x_labels_[j], x_lower_[j], x_upper_[j]);
    if (!std::isfinite(x_initial_[j])) {
      throw InputError("variable " + x_labels_[j] + ": initial value is not finite");
    }
  }
  for (int r = 0; r < num_constraints(); ++r) {
    CheckBounds("constraint", g_labels_[r], g_lower_[r], g_upper_[r]);
  }
  fixed_.assign(n, 0);
  for (int j = 0; j < n; ++j) fixed_[j] = x_lower_[j] == x_upper_[j];

  // Buffers per function.
  int out_size = 0, jac_size = 0, hess_size = 0, max_in = 0;
  structures_.clear();
  for (auto& f : functions_) {
    const int m = f.function->num_outputs(), ni = f.function->num_inputs();
    f.out_offset = out_size;
    f.jac_offset = jac_size;
    f.hess_slot_offset = hess_size;
    out_size += m;
    jac_size += m * ni;
    hess_size += ni * ni;
    max_in = std::max(max_in, ni);
    has_hessian_ = has_hessian_ && f.function->HasHessian();
    structures_.push_back(f.function->JacobianStructure());
    if (static_cast<int>(structures_.back().size()) != m * ni) {
      throw InputError("function " + f.label + ": JacobianStructure() has wrong size");
    }
  }
  out_.assign(out_size, 0.0);
  jac_.assign(jac_size, 0.0);
  weights_.assign(out_size, 0.0);
  z_.assign(max_in, 0.0);
  local_hess_.assign(static_cast<size_t>(max_in) * max_in, 0.0);
  hess_size_ = hess_size;
  BuildPatterns();
  finalized_ = true;
  value_valid_ = jac_valid_ = false;
}

void Nlp::BuildPatterns() {
  const int n = num_variables();
  // Jacobian pattern: one entry per (constraint term, structurally nonzero local input of a free
  // variable) and per linear constraint term on a free variable.
  auto jac_entry = [&](const Term& t, int l) {
    const FunctionEntry& f = functions_[t.function];
    const bool structural = jac_mode_ == SparsityMode::kBlock ||
                            structures_[t.function][t.output * f.function->num_inputs() + l];
    return structural && !fixed_[f.inputs[l]];
  };
  std::vector<int> rows, cols;
  term_jac_slot_begin_.clear();
  for (const Term& t : terms_) {
    term_jac_slot_begin_.push_back(static_cast<int>(rows.size()));
    if (t.row < 0) continue;
    const FunctionEntry& f = functions_[t.function];
    const int ni = f.function->num_inputs();
    for (int l = 0; l < ni; ++l) {
      if (!jac_entry(t, l)) continue;
      rows.push_back(t.row);
      cols.push_back(f.inputs[l]);
    }
  }
  const int num_term_entries = static_cast<int>(rows.size());
  for (const LinearTerm& t : linear_terms_) {
    if (t.row < 0 || fixed_[t.variable]) continue;
    rows.push_back(t.row);
    cols.push_back(t.variable);
  }
  std::vector<int> slots;
  jac_pattern_ = sparse::SparsityPattern::Build(num_constraints(), n, rows, cols, &slots);
  // Expand term slots to one per local input (-1 for structural zeros).
  term_jac_slots_.clear();
  for (size_t k = 0; k < terms_.size(); ++k) {
    const Term& t = terms_[k];
    int e = term_jac_slot_begin_[k];
    term_jac_slot_begin_[k] = static_cast<int>(term_jac_slots_.size());
    if (t.row < 0) continue;
    const FunctionEntry& f = functions_[t.function];
    const int ni = f.function->num_inputs();
    for (int l = 0; l < ni; ++l) {
      term_jac_slots_.push_back(jac_entry(t, l) ? slots[e++] : -1);
    }
  }
  linear_jac_slot_.clear();
  int e = num_term_entries;
  for (const LinearTerm& t : linear_terms_) {
    linear_jac_slot_.push_back(t.row < 0 || fixed_[t.variable] ? -1 : slots[e++]);
  }

  // Hessian pattern: lower triangle of every function's structural input pairs (a >= b, one
  // slot per unordered pair so the scatter adds each value once) between free variables.
  rows.clear();
  cols.clear();
  std::vector<int> local;  // per entry: index into hess_slots_
  for (const auto& f : functions_) {
    const int ni = f.function->num_inputs();
    std::vector<bool> hs = f.function->HessianStructure();
    if (static_cast<int>(hs.size()) != ni * ni) {
      throw InputError("function " + f.label + ": HessianStructure() has wrong size");
    }
    if (hess_mode_ == SparsityMode::kBlock) hs.assign(hs.size(), true);
    for (int a = 0; a < ni; ++a) {
      if (fixed_[f.inputs[a]]) continue;
      for (int b = 0; b <= a; ++b) {
        if (!(hs[a * ni + b] || hs[b * ni + a]) || fixed_[f.inputs[b]]) continue;
        rows.push_back(f.inputs[a]);
        cols.push_back(f.inputs[b]);
        local.push_back(f.hess_slot_offset + a * ni + b);
      }
    }
  }
  hess_pattern_ = sparse::SparsityPattern::Build(n, n, rows, cols, &slots, true);
  hess_slots_.assign(hess_size_, -1);
  for (size_t k = 0; k < local.size(); ++k) hess_slots_[local[k]] = slots[k];
}

void Nlp::Gather(int fi, const double* x) {
  const FunctionEntry& f = functions_[fi];
  for (size_t l = 0; l < f.inputs.size(); ++l) z_[l] = x[f.inputs[l]];
}

bool Nlp::NoteFailure(int fi, const double* out, int bad_output, const char* pass) {
  if (!evaluation_failure_.empty()) return false;
  const FunctionEntry& f = functions_[fi];
  auto output_name = [&](int i) {
    return i < static_cast<int>(f.output_names.size()) ? f.output_names[i]
                                                       : "#" + std::to_string(i);
  };
  std::string m = "function '" + f.label + "'";
  if (bad_output < 0) {
    m += " returned false";
  } else if (out == nullptr) {
    m += " output " + output_name(bad_output) + " has a non-finite derivative";
  } else {
    m += " output " + output_name(bad_output) + " = " + MessageNumber(out[bad_output]);
  }
  m += std::string(" (") + pass + ") at";
  const int n = f.function->num_inputs();
  constexpr int kShown = 12;
  for (int k = 0; k < n && k < kShown; ++k) {
    m += (k ? ", " : " ") + x_labels_[f.inputs[k]] + " = " + MessageNumber(z_[k]);
  }
  if (n > kShown) m += ", ... (" + std::to_string(n) + " inputs)";
  evaluation_failure_ = std::move(m);
  return false;
}

bool Nlp::UpdateValues(const double* x) {
  const int n = num_variables();
  if (value_valid_ && SamePoint(value_x_, x, n)) return true;
  value_valid_ = false;
  for (int fi = 0; fi < num_functions(); ++fi) {
    Gather(fi, x);
    const FunctionEntry& f = functions_[fi];
    double* out = out_.data() + f.out_offset;
    if (!f.function->Evaluate(z_.data(), out)) return NoteFailure(fi, nullptr, -1, "value pass");
    for (int i = 0; i < f.function->num_outputs(); ++i) {
      if (!std::isfinite(out[i])) return NoteFailure(fi, out, i, "value pass");
    }
  }
  value_x_.assign(x, x + n);
  value_valid_ = true;
  return true;
}

bool Nlp::UpdateJacobians(const double* x) {
  const int n = num_variables();
  if (jac_valid_ && SamePoint(jac_x_, x, n)) return true;
  jac_valid_ = false;
  for (int fi = 0; fi < num_functions(); ++fi) {
    Gather(fi, x);
    const FunctionEntry& f = functions_[fi];
    double* out = out_.data() + f.out_offset;
    double* jac = jac_.data() + f.jac_offset;
    if (!f.function->EvaluateJacobian(z_.data(), out, jac)) {
      return NoteFailure(fi, nullptr, -1, "Jacobian pass");
    }
    const int size = f.function->num_outputs() * f.function->num_inputs();
    for (int k = 0; k < size; ++k) {
      if (!std::isfinite(jac[k])) {
        return NoteFailure(fi, nullptr, k / f.function->num_inputs(), "Jacobian pass");
      }
    }
  }
  jac_x_.assign(x, x + n);
  jac_valid_ = true;
  // The Jacobian pass also produced the values.
  value_x_ = jac_x_;
  value_valid_ = true;
  return true;
}

bool Nlp::EvalObjective(const double* x, double* obj) {
  ScopedTimer timer(&stats_.seconds);
  ++stats_.objective_evals;
  if (!UpdateValues(x)) return false;
  double f = objective_constant_;
  for (const Term& t : terms_) {
    if (t.row < 0) f += t.coeff * out_[functions_[t.function].out_offset + t.output];
  }
  for (const LinearTerm& t : linear_terms_) {
    if (t.row < 0) f += t.coeff * x[t.variable];
  }
  *obj = f;
  return std::isfinite(f);
}

bool Nlp::EvalGradient(const double* x, double* grad) {
  ScopedTimer timer(&stats_.seconds);
  ++stats_.gradient_evals;
  if (!UpdateJacobians(x)) return false;
  const int n = num_variables();
  std::fill(grad, grad + n, 0.0);
  for (const Term& t : terms_) {
    if (t.row >= 0) continue;
    const FunctionEntry& f = functions_[t.function];
    const int ni = f.function->num_inputs();
    const double* row = jac_.data() + f.jac_offset + t.output * ni;
    for (int l = 0; l < ni; ++l) grad[f.inputs[l]] += t.coeff * row[l];
  }
  for (const LinearTerm& t : linear_terms_) {
    if (t.row < 0) grad[t.variable] += t.coeff;
  }
  return true;
}

bool Nlp::EvalConstraints(const double* x, double* g) {
  ScopedTimer timer(&stats_.seconds);
  ++stats_.constraint_evals;
  if (!UpdateValues(x)) return false;
  std::fill(g, g + num_constraints(), 0.0);
  for (const Term& t : terms_) {
    if (t.row >= 0) g[t.row] += t.coeff * out_[functions_[t.function].out_offset + t.output];
  }
  for (const LinearTerm& t : linear_terms_) {
    if (t.row >= 0) g[t.row] += t.coeff * x[t.variable];
  }
  return true;
}

bool Nlp::EvalJacobian(const double* x, double* values) {
  if (jacobian_override_) {
    // Not timed here: the override's own Eval* calls are, so the time is counted once.
    ++stats_.jacobian_evals;
    return jacobian_override_(x, values);
  }
  return EvalJacobianExact(x, values);
}

bool Nlp::EvalJacobianExact(const double* x, double* values) {
  ScopedTimer timer(&stats_.seconds);
  ++stats_.jacobian_evals;
  if (!UpdateJacobians(x)) return false;
  std::fill(values, values + jac_pattern_.nnz(), 0.0);
  for (size_t k = 0; k < terms_.size(); ++k) {
    const Term& t = terms_[k];
    if (t.row < 0) continue;
    const FunctionEntry& f = functions_[t.function];
    const int ni = f.function->num_inputs();
    const double* row = jac_.data() + f.jac_offset + t.output * ni;
    const int* slot = term_jac_slots_.data() + term_jac_slot_begin_[k];
    for (int l = 0; l < ni; ++l) {
      if (slot[l] >= 0) values[slot[l]] += t.coeff * row[l];
    }
  }
  for (size_t k = 0; k < linear_terms_.size(); ++k) {
    if (linear_jac_slot_[k] >= 0) values[linear_jac_slot_[k]] += linear_terms_[k].coeff;
  }
  return true;
}

bool Nlp::EvalJacobianTransposeProduct(const double* x, const double* lambda, double* out) {
  ScopedTimer timer(&stats_.seconds);
  if (!UpdateJacobians(x)) return false;
  std::fill(out, out + num_variables(), 0.0);
  for (const Term& t : terms_) {
    if (t.row < 0) continue;
    const FunctionEntry& f = functions_[t.function];
    const int ni = f.function->num_inputs();
    const double* row = jac_.data() + f.jac_offset + t.output * ni;
    const double c = t.coeff * lambda[t.row];
    for (int l = 0; l < ni; ++l) out[f.inputs[l]] += c * row[l];
  }
  for (const LinearTerm& t : linear_terms_) {
    if (t.row >= 0) out[t.variable] += t.coeff * lambda[t.row];
  }
  return true;
}

bool Nlp::EvalHessian(const double* x, double obj_factor, const double* lambda, double* values) {
  ScopedTimer timer(&stats_.seconds);
  ++stats_.hessian_evals;
  if (!has_hessian_) return false;
  std::fill(weights_.begin(), weights_.end(), 0.0);
  for (const Term& t : terms_) {
    const double mult = t.row < 0 ? obj_factor : lambda[t.row];
    weights_[functions_[t.function].out_offset + t.output] += t.coeff * mult;
  }
  std::fill(values, values + hess_pattern_.nnz(), 0.0);
  for (int fi = 0; fi < num_functions(); ++fi) {
    const FunctionEntry& f = functions_[fi];
    const int m = f.function->num_outputs(), ni = f.function->num_inputs();
    const double* w = weights_.data() + f.out_offset;
    bool any = false;
    for (int i = 0; i < m; ++i) any = any || w[i] != 0.0;
    if (!any || ni == 0) continue;
    Gather(fi, x);
    // A block pattern reads entries a function need not write (its structural zeros).
    if (hess_mode_ == SparsityMode::kBlock) {
      std::fill(local_hess_.begin(), local_hess_.begin() + static_cast<size_t>(ni) * ni, 0.0);
    }
    if (!f.function->EvaluateHessian(z_.data(), w, local_hess_.data())) {
      return NoteFailure(fi, nullptr, -1, "Hessian pass");
    }
    const int* slot = hess_slots_.data() + f.hess_slot_offset;
    for (int k = 0; k < ni * ni; ++k) {
      if (slot[k] < 0) continue;
      if (!std::isfinite(local_hess_[k])) return false;
      values[slot[k]] += local_hess_[k];
    }
  }
  return true;
}

Nlp::Violation Nlp::MaxViolation(const double* x) {
  Violation v;
  std::vector<double> g(num_constraints());
  if (!EvalConstraints(x, g.data())) {
    v.max = std::numeric_limits<double>::infinity();
    v.label = "(constraints could not be evaluated: non-finite value)";
    return v;
  }
  for (int r = 0; r < num_constraints(); ++r) {
    const double d = std::max(g_lower_[r] - g[r], g[r] - g_upper_[r]);
    if (d > v.max) {
      v.max = d;
      v.label = g_labels_[r];
    }
  }
  for (int j = 0; j < num_variables(); ++j) {
    const double d = std::max(x_lower_[j] - x[j], x[j] - x_upper_[j]);
    if (d > v.max) {
      v.max = d;
      v.label = "bound on " + x_labels_[j];
    }
  }
  return v;
}

}  // namespace sotp
