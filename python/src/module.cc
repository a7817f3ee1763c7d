// The compiled part of the `sotp` Python package. The Python layer (python/sotp/__init__.py)
// re-exports these names; docs/python.md describes the API.
#include "common.h"

#include "sotp/core/errors.h"

PYBIND11_MODULE(_sotp, m) {
  namespace py = pybind11;
  m.doc() = "Compiled core of the sotp package (use `import sotp`).";
  // Bad input (a key, a value, a shape) is a ValueError carrying the C++ message, which names the
  // offending key or argument; a numerical failure (e.g. a singular mass matrix) a RuntimeError.
  // The module keeps both types alive for the interpreter's lifetime.
  const auto& input_error =
      py::register_exception<sotp::InputError>(m, "InputError", PyExc_ValueError);
  const auto& numerical_error =
      py::register_exception<sotp::NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  sotp::python::SetErrorTypes(input_error.ptr(), numerical_error.ptr());
  sotp::python::BindModels(m);
  sotp::python::BindPlan(m);
  sotp::python::BindSolve(m);
  sotp::python::BindProblems(m);
}
