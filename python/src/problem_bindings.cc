// Problems written in Python (sotp.Problem / sotp.Phase, python/sotp/problem.py): each callable
// becomes an NlpFunction that calls back into Python with the GIL taken. Only values come from
// Python; derivatives are the NLP's colored (CPR) finite differences on the structure the
// transcription knows (derivatives: fd-colored, the default for these problems), or each
// function's own Jacobian (derivatives: ad): the user's Jacobian callable if given, else central
// differences; the Hessian is the backend's quasi-Newton approximation.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>

#include "common.h"
#include "solve_bindings.h"
#include "sotp/core/errors.h"
#include "sotp/core/ocp.h"

namespace sotp::python {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A point function f(x, u, p, t) or an event function f(x0, t0, xf, tf, p) written in Python.
class PyFunction final : public NlpFunction {
 public:
  enum class Kind { kPoint, kEvent };

  /// `jacobian` (None: central differences) returns the m x inputs Jacobian, columns in the
  /// packed order: (x, u, p, t) or (x0, t0, xf, tf, p).
  PyFunction(py::object f, py::object jacobian, Kind kind, int nx, int nu, int np, int m,
             std::string label, std::shared_ptr<Interrupt> interrupt)
      : f_(std::move(f)), jacobian_(std::move(jacobian)), kind_(kind), nx_(nx), nu_(nu), np_(np),
        m_(m), n_(kind == Kind::kPoint ? nx + nu + np + 1 : 2 * nx + 2 + np),
        label_(std::move(label)), interrupt_(std::move(interrupt)) {}

  ~PyFunction() override {
    py::gil_scoped_acquire gil;
    f_ = py::object();
    jacobian_ = py::object();
  }

  int num_inputs() const override { return n_; }
  int num_outputs() const override { return m_; }

  bool Evaluate(const double* z, double* out) const override { return Guarded(z, out, nullptr); }

  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    if (!jacobian_.is_none()) return Guarded(z, out, jac);
    return CentralDifferences(z, out, jac);
  }

  /// Calls the function (and its Jacobian) once, GIL held, and checks what they return.
  /// @throws sotp::InputError naming the function; Python's exception from the function itself.
  void CheckAt(const std::vector<double>& z) const {
    std::vector<double> out(static_cast<size_t>(m_)), jac(static_cast<size_t>(m_) * n_);
    if (!Call(z.data(), out.data(), jacobian_.is_none() ? nullptr : jac.data())) {
      throw InputError(label_ + ": returned a non-finite value at the initial guess");
    }
  }

 private:
  // Call with the GIL taken; a Python exception is kept by the Interrupt (which stops the
  // solver) and the evaluation fails.
  bool Guarded(const double* z, double* out, double* jac) const {
    if (interrupt_->pending()) return false;
    py::gil_scoped_acquire gil;
    try {
      return Call(z, out, jac);
    } catch (py::error_already_set& e) {
      e.restore();
      interrupt_->Record();
    } catch (const InputError& e) {  // e.g. a wrong output size: as at the guess (CheckAt)
      PyErr_SetString(InputErrorType(), e.what());
      interrupt_->Record();
    } catch (const NumericalError& e) {
      PyErr_SetString(NumericalErrorType(), e.what());
      interrupt_->Record();
    } catch (const std::exception& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
      interrupt_->Record();
    }
    return false;
  }

  // Central differences, step cbrt(eps) relative: error O(h^2) ~ 1e-11 relative.
  bool CentralDifferences(const double* z, double* out, double* jac) const {
    if (!Evaluate(z, out)) return false;
    std::vector<double> zz(z, z + n_), plus(static_cast<size_t>(m_)),
        minus(static_cast<size_t>(m_));
    for (int j = 0; j < n_; ++j) {
      const double h = 6e-6 * std::max(1.0, std::abs(z[j]));
      zz[j] = z[j] + h;
      if (!Evaluate(zz.data(), plus.data())) return false;
      zz[j] = z[j] - h;
      if (!Evaluate(zz.data(), minus.data())) return false;
      zz[j] = z[j];
      for (int i = 0; i < m_; ++i) jac[i * n_ + j] = (plus[i] - minus[i]) / (2 * h);
    }
    return true;
  }

  // Writes f(z) to out and, if `jac`, the user's Jacobian to jac (row-major m x n).
  bool Call(const double* z, double* out, double* jac = nullptr) const {
    auto vec = [](const double* p, int size) {
      py::array_t<double> a(size);
      std::copy(p, p + size, a.mutable_data());
      return a;
    };
    auto call = [&](const py::object& f) {
      if (kind_ == Kind::kPoint) {
        return f(vec(z, nx_), vec(z + nx_, nu_), vec(z + nx_ + nu_, np_), z[nx_ + nu_ + np_]);
      }
      return f(vec(z, nx_), z[nx_], vec(z + nx_ + 1, nx_), z[2 * nx_ + 1],
               vec(z + 2 * nx_ + 2, np_));
    };
    bool finite = Copy(call(f_), m_, "", out);
    if (jac) finite = Copy(call(jacobian_), m_ * n_, " Jacobian", jac) && finite;
    return finite;
  }

  // Copies `size` values of `r` (any shape) to `out`; false if one is not finite.
  bool Copy(const py::object& r, int size, const char* what, double* out) const {
    // Array::ensure would clear the error of a failed conversion, and with it a Ctrl-C that
    // landed inside numpy: that one is the user's interrupt, not a wrong result.
    Array a;
    try {
      a = Array(r);
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt)) throw;
    }
    if (!a || a.size() != size) {
      PyErr_Clear();
      throw InputError(label_ + what + ": expected " +
                       (what[0] ? std::to_string(m_) + " x " + std::to_string(n_) + " = " : "") +
                       std::to_string(size) + " value(s), got " + std::string(py::repr(r)));
    }
    bool finite = true;
    for (int i = 0; i < size; ++i) {
      out[i] = a.data()[i];
      finite = finite && std::isfinite(out[i]);
    }
    return finite;
  }

  py::object f_, jacobian_;
  Kind kind_;
  int nx_, nu_, np_, m_, n_;
  std::string label_;
  std::shared_ptr<Interrupt> interrupt_;  // shared: the problem may outlive the solve call
};

Eigen::VectorXd Bound(py::handle phase, const char* name, int n, double fallback,
                      const std::string& where) {
  const py::object v = phase.attr(name);
  if (v.is_none()) return Eigen::VectorXd::Constant(n, fallback);
  const std::string what = where + "." + name;
  const Array a = AsArray(v, what);
  if (a.ndim() == 0) {
    if (std::isnan(a.data()[0])) throw InputError(what + ": is NaN");
    return Eigen::VectorXd::Constant(n, a.data()[0]);
  }
  return ToVector(v, what, n, true);
}

EndpointBounds Endpoint(py::handle phase, const char* name, const std::string& where) {
  const py::object v = phase.attr(name);
  if (py::isinstance<py::tuple>(v) || py::isinstance<py::list>(v)) {
    const Eigen::VectorXd lh = ToVector(v, where + "." + name + " (lo, hi)", 2);
    return EndpointBounds::Free(lh[0], lh[1]);
  }
  try {
    return EndpointBounds::Fixed(v.cast<double>());
  } catch (const py::cast_error&) {
    throw InputError(where + "." + name + ": expected a number (fixed) or (lo, hi) (free), got " +
                     std::string(py::repr(v)));
  }
}

// (t (K,), x (K, nx), u (K, nu)) samples of a guess, interpolated onto the mesh by the
// transcription.
TrajectoryGuess Guess(py::handle g, int nx, int nu, const std::string& what) {
  const auto parts = py::reinterpret_borrow<py::object>(g).cast<py::tuple>();
  if (parts.size() != 3) throw InputError(what + ": expected (t, x, u)");
  TrajectoryGuess guess;
  guess.t = ToVector(parts[0], what + " t");
  const Eigen::Index k = guess.t.size();
  auto samples = [&](py::handle obj, int n, const char* name) {
    const Array a = AsArray(obj, what + " " + name);
    if (a.ndim() != 2 || a.shape(0) != k || a.shape(1) != n) {
      throw InputError(what + " " + name + ": expected shape (" + std::to_string(k) + ", " +
                       std::to_string(n) + ")");
    }
    Eigen::MatrixXd m(n, k);
    for (Eigen::Index j = 0; j < k; ++j) {
      for (int i = 0; i < n; ++i) {
        m(i, j) = a.at(j, i);
        if (!std::isfinite(m(i, j))) {
          throw InputError(what + " " + name + "[" + std::to_string(j) + ", " + std::to_string(i) +
                           "]: must be finite, got " + std::to_string(m(i, j)));
        }
      }
    }
    return m;
  };
  guess.x = samples(parts[1], nx, "x");
  guess.u = samples(parts[2], nu, "u");
  return guess;
}

std::vector<std::string> Names(py::handle phase, const char* name) {
  const py::object v = phase.attr(name);
  return v.is_none() ? std::vector<std::string>{} : v.cast<std::vector<std::string>>();
}

// A Python int within [lowest, highest], else InputError naming `what`.
int BoundedInt(py::handle v, const std::string& what, long long lowest, long long highest) {
  if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v)) {
    throw InputError(what + ": expected an integer, got " + py::repr(v).cast<std::string>());
  }
  long long n = 0;
  try {
    n = v.cast<long long>();
  } catch (const py::cast_error&) {
    n = highest + 1;  // beyond long long: certainly too large
  }
  if (n < lowest || n > highest) {
    throw InputError(what + ": must be in [" + std::to_string(lowest) + ", " +
                     std::to_string(highest) + "], got " + py::repr(v).cast<std::string>());
  }
  return static_cast<int>(n);
}

constexpr long long kMaxPhaseSize = 1000000;

// Builds the C++ phase of a sotp.Phase, wrapping its callables; `checks` collects the functions
// with the point they are first called at (the guess), so sizes are checked before solving.
Phase MakePhase(py::handle p, const std::shared_ptr<Interrupt>& interrupt,
                std::vector<std::pair<std::shared_ptr<PyFunction>, std::vector<double>>>* checks) {
  const std::string name = p.attr("name").cast<std::string>();
  const std::string where = "phase '" + name + "'";
  // Sizes are bounded before anything is allocated (and so that nx + nu + np + 1 fits an int).
  const int nx = BoundedInt(p.attr("nx"), where + ".nx", 1, kMaxPhaseSize),
            nu = BoundedInt(p.attr("nu"), where + ".nu", 0, kMaxPhaseSize),
            np = BoundedInt(p.attr("np"), where + ".np", 0, kMaxPhaseSize);
  Phase ph(name, nx, nu, np);
  ph.state_names = Names(p, "state_names");
  ph.control_names = Names(p, "control_names");
  ph.parameter_names = Names(p, "parameter_names");
  ph.x_lower = Bound(p, "x_lower", nx, -kInf, where);
  ph.x_upper = Bound(p, "x_upper", nx, kInf, where);
  ph.u_lower = Bound(p, "u_lower", nu, -kInf, where);
  ph.u_upper = Bound(p, "u_upper", nu, kInf, where);
  ph.p_lower = Bound(p, "p_lower", np, -kInf, where);
  ph.p_upper = Bound(p, "p_upper", np, kInf, where);
  ph.x0_lower = Bound(p, "x0_lower", nx, -kInf, where);
  ph.x0_upper = Bound(p, "x0_upper", nx, kInf, where);
  ph.xf_lower = Bound(p, "xf_lower", nx, -kInf, where);
  ph.xf_upper = Bound(p, "xf_upper", nx, kInf, where);
  ph.t0 = Endpoint(p, "t0", where);
  ph.tf = Endpoint(p, "tf", where);
  auto middle = [](const EndpointBounds& b) {
    if (std::isfinite(b.lower) && std::isfinite(b.upper)) return 0.5 * (b.lower + b.upper);
    return std::isfinite(b.lower) ? b.lower + 1.0 : std::isfinite(b.upper) ? b.upper - 1.0 : 0.0;
  };
  auto time_guess = [&](const char* key, const EndpointBounds& b) {
    const py::object v = p.attr(key);
    if (v.is_none()) return middle(b);
    const double t = v.cast<double>();
    if (!std::isfinite(t)) {
      throw InputError(where + "." + key + ": must be finite, got " + std::to_string(t));
    }
    return t;
  };
  ph.t0_guess = time_guess("t0_guess", ph.t0);
  ph.tf_guess = time_guess("tf_guess", ph.tf);
  auto finite_or = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    Eigen::VectorXd v(a.size());
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      v[i] = std::isfinite(a[i]) ? a[i] : std::isfinite(b[i]) ? b[i] : 0.0;
    }
    return v;
  };
  // Default guess: the fixed (or bounded) ends, as the C++ Phase does for its defaults.
  ph.x0_guess = p.attr("x0_guess").is_none()
                    ? finite_or(ph.x0_lower, ph.x0_upper)
                    : ToVector(p.attr("x0_guess"), where + ".x0_guess", nx);
  ph.xf_guess = p.attr("xf_guess").is_none()
                    ? finite_or(ph.xf_lower, ph.xf_upper)
                    : ToVector(p.attr("xf_guess"), where + ".xf_guess", nx);
  ph.u_guess = p.attr("u_guess").is_none() ? Eigen::VectorXd::Zero(nu).eval()
                                           : ToVector(p.attr("u_guess"), where + ".u_guess", nu);
  ph.p_guess = p.attr("p_guess").is_none() ? Eigen::VectorXd::Zero(np).eval()
                                           : ToVector(p.attr("p_guess"), where + ".p_guess", np);

  if (!p.attr("guess").is_none()) ph.guess = Guess(p.attr("guess"), nx, nu, where + ".guess");

  std::vector<double> point(static_cast<size_t>(nx + nu + np + 1));
  std::copy(ph.x0_guess.data(), ph.x0_guess.data() + nx, point.begin());
  std::copy(ph.u_guess.data(), ph.u_guess.data() + nu, point.begin() + nx);
  std::copy(ph.p_guess.data(), ph.p_guess.data() + np, point.begin() + nx + nu);
  point.back() = ph.t0_guess;
  std::vector<double> event;
  event.insert(event.end(), ph.x0_guess.data(), ph.x0_guess.data() + nx);
  event.push_back(ph.t0_guess);
  event.insert(event.end(), ph.xf_guess.data(), ph.xf_guess.data() + nx);
  event.push_back(ph.tf_guess);
  event.insert(event.end(), ph.p_guess.data(), ph.p_guess.data() + np);

  auto wrap = [&](py::object f, py::object jacobian, PyFunction::Kind kind, int m,
                  const std::string& label) {
    auto fn = std::make_shared<PyFunction>(std::move(f), std::move(jacobian), kind, nx, nu, np, m,
                                           where + " " + label, interrupt);
    checks->emplace_back(fn, kind == PyFunction::Kind::kPoint ? point : event);
    return fn;
  };
  if (p.attr("dynamics").is_none()) throw InputError(where + ".dynamics: required");
  ph.dynamics = wrap(p.attr("dynamics"), p.attr("dynamics_jacobian"), PyFunction::Kind::kPoint, nx,
                     "dynamics");
  if (!p.attr("lagrange").is_none()) {
    ph.lagrange = wrap(p.attr("lagrange"), p.attr("lagrange_jacobian"), PyFunction::Kind::kPoint, 1,
                       "lagrange");
  }
  if (!p.attr("mayer").is_none()) {
    ph.mayer =
        wrap(p.attr("mayer"), p.attr("mayer_jacobian"), PyFunction::Kind::kEvent, 1, "mayer");
  }
  for (const char* list : {"path", "boundary"}) {
    const bool is_path = std::string(list) == "path";
    for (py::handle c : p.attr(list)) {
      BoundedFunction bf;
      bf.name = c.attr("name").cast<std::string>();
      const std::string label = std::string(list) + " '" + bf.name + "'";
      bf.lower = ToVector(c.attr("lower"), where + " " + label + " lower", -1, true);
      const int m = static_cast<int>(bf.lower.size());
      bf.upper = ToVector(c.attr("upper"), where + " " + label + " upper", m, true);
      bf.function = wrap(c.attr("function"), c.attr("jacobian"),
                         is_path ? PyFunction::Kind::kPoint : PyFunction::Kind::kEvent, m, label);
      (is_path ? ph.path : ph.boundary).push_back(std::move(bf));
    }
  }
  return ph;
}

}  // namespace

void BindProblems(py::module_& m) {
  m.def(
      "_solve_problem",
      [](py::handle problem, const std::string& source, bool is_path,
         const std::vector<std::string>& sets, py::object log) {
        auto interrupt = std::make_shared<Interrupt>();
        examples::BuiltinProblem b;
        b.name = problem.attr("name").cast<std::string>();
        b.description = "written in Python";
        b.problem.name = b.name;
        b.problem.maximize = problem.attr("maximize").cast<bool>();
        std::vector<std::pair<std::shared_ptr<PyFunction>, std::vector<double>>> checks;
        for (py::handle p : problem.attr("phases"))
          b.problem.phases.push_back(MakePhase(p, interrupt, &checks));
        if (b.problem.phases.empty()) throw InputError("problem '" + b.name + "': has no phase");
        if (b.problem.phases.size() > 1) b.problem.LinkConsecutivePhases();
        for (const auto& [fn, z] : checks) fn->CheckAt(z);
        b.default_intervals =
            BoundedInt(problem.attr("default_intervals"), "problem.default_intervals", 1, 1000000);
        return Solve(source, is_path, sets, std::move(log), &b, interrupt.get());
      },
      py::arg("problem"), py::arg("source"), py::arg("is_path"), py::arg("sets"), py::arg("log"),
      "Solves a sotp.Problem with the method keys of a YAML file (is_path) or YAML text.");
}

}  // namespace sotp::python
