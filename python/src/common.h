#pragma once
/// @file common.h
/// Shared pieces of the `sotp._sotp` extension: numpy <-> Eigen conversions whose errors are
/// sotp::InputError naming the argument, a std::ostream whose lines go to a Python callable, and
/// the interrupt check that turns Ctrl-C during a solve into KeyboardInterrupt.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sotp::python {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

void BindModels(py::module_& m);
void BindPlan(py::module_& m);
void BindSolve(py::module_& m);
void BindProblems(py::module_& m);

/// A C-contiguous float64 copy of `obj` (anything numpy.asarray accepts).
/// @throws sotp::InputError naming `what` when it is not numeric.
Array AsArray(py::handle obj, const std::string& what);

/// A 1-D array of `n` finite values (n < 0: any length); with `allow_infinite`, +-inf too (bounds).
/// @throws sotp::InputError naming `what`.
Eigen::VectorXd ToVector(py::handle obj, const std::string& what, Eigen::Index n = -1,
                         bool allow_infinite = false);

/// Rows of a (n,) or (N, n) array of finite values; `batched` tells which it was.
/// @throws sotp::InputError naming `what` and the shape.
std::vector<Eigen::VectorXd> ToRows(py::handle obj, const std::string& what, Eigen::Index n,
                                    bool* batched);

/// numpy copies (C order) of Eigen data.
py::array_t<double> ToNumpy(const Eigen::VectorXd& v);
py::array_t<double> ToNumpy(const Eigen::MatrixXd& m);
/// Stacks equally shaped matrices into a (N, rows, cols) array; `vectors`: column vectors into
/// (N, rows). `rows`/`cols` give the shape when `ms` is empty (N = 0).
py::array_t<double> Stack(const std::vector<Eigen::MatrixXd>& ms, bool vectors,
                          Eigen::Index rows = 0, Eigen::Index cols = 0);

/// The Python types of sotp.InputError and sotp.NumericalError (registered by the module), for
/// errors raised by hand (PyErr_SetString) where pybind11 does not translate.
PyObject* InputErrorType();
PyObject* NumericalErrorType();
void SetErrorTypes(PyObject* input_error, PyObject* numerical_error);

/// Stops solves on Ctrl-C. While the GIL is released, Check() (called from the solvers'
/// per-iteration hook and from the progress stream) takes the GIL and runs Python's signal
/// handlers; a KeyboardInterrupt (or any exception from a handler or a Python callback, see
/// Record) is kept and makes every later Check() return true. After the solve, with the GIL
/// held, RaiseIfPending() re-raises it.
class Interrupt {
 public:
  bool Check();
  /// Keeps the Python error that is set (PyErr_Occurred) as the pending one, if none is kept.
  void Record();
  bool pending() const { return pending_; }
  void RaiseIfPending();
  Interrupt() = default;
  Interrupt(const Interrupt&) = delete;  // owns references to the kept error
  Interrupt& operator=(const Interrupt&) = delete;
  ~Interrupt();

 private:
  bool pending_ = false;
  PyObject* type_ = nullptr;
  PyObject* value_ = nullptr;
  PyObject* traceback_ = nullptr;
};

/// A std::ostream that hands each complete line (without the newline) to `sink`, taking the GIL
/// for the call, and checks `interrupt` after each line. `sink` None drops the lines.
class LineStream : public std::ostream {
 public:
  LineStream(py::object sink, Interrupt* interrupt);
  ~LineStream() override;

 private:
  class Buffer;
  std::unique_ptr<Buffer> buffer_;
};

}  // namespace sotp::python
