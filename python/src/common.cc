#include "common.h"

#include <cmath>
#include <sstream>
#include <streambuf>

#include "sotp/core/errors.h"

namespace sotp::python {

namespace {
std::string Shape(const py::array& a) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) os << (i ? ", " : "") << a.shape(i);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

void CheckFinite(const double* p, py::ssize_t size, const std::string& what,
                 bool allow_infinite = false) {
  for (py::ssize_t i = 0; i < size; ++i) {
    if (allow_infinite ? std::isnan(p[i]) : !std::isfinite(p[i])) {
      throw InputError(what + ": entry " + std::to_string(i) + " is not finite (" +
                       MessageNumber(p[i]) + ")");
    }
  }
}
}  // namespace

Array AsArray(py::handle obj, const std::string& what) {
  if (!obj.is_none()) {
    Array a = Array::ensure(obj);  // numpy.asarray(obj, float64); null (error cleared) if not
    if (a) return a;
  }
  throw InputError(what + ": expected an array of numbers, got " + std::string(py::repr(obj)));
}

Eigen::VectorXd ToVector(py::handle obj, const std::string& what, Eigen::Index n,
                         bool allow_infinite) {
  const Array a = AsArray(obj, what);
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n)) {
    throw InputError(what + ": expected shape (" + (n >= 0 ? std::to_string(n) : "n") + ",), got " +
                     Shape(a));
  }
  CheckFinite(a.data(), a.size(), what, allow_infinite);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

std::vector<Eigen::VectorXd> ToRows(py::handle obj, const std::string& what, Eigen::Index n,
                                    bool* batched) {
  const Array a = AsArray(obj, what);
  const bool ok = (a.ndim() == 1 && a.shape(0) == n) || (a.ndim() == 2 && a.shape(1) == n);
  if (!ok) {
    throw InputError(what + ": expected shape (" + std::to_string(n) + ",) or (N, " +
                     std::to_string(n) + "), got " + Shape(a));
  }
  CheckFinite(a.data(), a.size(), what);
  *batched = a.ndim() == 2;
  const py::ssize_t rows = *batched ? a.shape(0) : 1;
  std::vector<Eigen::VectorXd> out;
  out.reserve(static_cast<size_t>(rows));
  for (py::ssize_t r = 0; r < rows; ++r)
    out.emplace_back(Eigen::Map<const Eigen::VectorXd>(a.data() + r * n, n));
  return out;
}

py::array_t<double> ToNumpy(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> ToNumpy(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

namespace {
PyObject* g_input_error = PyExc_ValueError;
PyObject* g_numerical_error = PyExc_RuntimeError;
}  // namespace

PyObject* InputErrorType() { return g_input_error; }
PyObject* NumericalErrorType() { return g_numerical_error; }
void SetErrorTypes(PyObject* input_error, PyObject* numerical_error) {
  g_input_error = input_error;
  g_numerical_error = numerical_error;
}

py::array_t<double> Stack(const std::vector<Eigen::MatrixXd>& ms, bool vectors,
                          Eigen::Index empty_rows, Eigen::Index empty_cols) {
  const Eigen::Index rows = ms.empty() ? empty_rows : ms.front().rows();
  const Eigen::Index cols = ms.empty() ? empty_cols : ms.front().cols();
  const auto count = static_cast<py::ssize_t>(ms.size());
  py::array_t<double> a = vectors ? py::array_t<double>({count, static_cast<py::ssize_t>(rows)})
                                  : py::array_t<double>({count, static_cast<py::ssize_t>(rows),
                                                         static_cast<py::ssize_t>(cols)});
  double* p = a.mutable_data();
  for (const Eigen::MatrixXd& m : ms)
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) *p++ = m(i, j);
  return a;
}

bool Interrupt::Check() {
  if (pending_) return true;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) Record();
  return pending_;
}

void Interrupt::Record() {
  if (!PyErr_Occurred()) return;
  if (pending_) {
    PyErr_Clear();
    return;
  }
  PyErr_Fetch(&type_, &value_, &traceback_);
  pending_ = true;
}

void Interrupt::RaiseIfPending() {
  if (!pending_) return;
  pending_ = false;
  PyErr_Restore(type_, value_, traceback_);
  type_ = value_ = traceback_ = nullptr;
  throw py::error_already_set();
}

Interrupt::~Interrupt() {
  if (type_ || value_ || traceback_) {
    py::gil_scoped_acquire gil;
    Py_XDECREF(type_);
    Py_XDECREF(value_);
    Py_XDECREF(traceback_);
  }
}

class LineStream::Buffer : public std::streambuf {
 public:
  Buffer(py::object sink, Interrupt* interrupt) : sink_(std::move(sink)), interrupt_(interrupt) {}
  ~Buffer() override {
    if (!line_.empty()) Emit();
    py::gil_scoped_acquire gil;
    sink_ = py::object();
  }

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    if (c == '\n') {
      Emit();
    } else {
      line_.push_back(static_cast<char>(c));
    }
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i) overflow(traits_type::to_int_type(s[i]));
    return n;
  }

 private:
  void Emit() {
    std::string line;
    line.swap(line_);
    {
      py::gil_scoped_acquire gil;
      if (!sink_.is_none() && !(interrupt_ && interrupt_->pending())) {
        try {
          sink_(line);
        } catch (py::error_already_set& e) {
          e.restore();
          if (interrupt_) interrupt_->Record();
          else PyErr_Clear();
        }
      }
    }
    if (interrupt_) interrupt_->Check();
  }

  py::object sink_;
  Interrupt* interrupt_;
  std::string line_;
};

LineStream::LineStream(py::object sink, Interrupt* interrupt)
    : std::ostream(nullptr), buffer_(std::make_unique<Buffer>(std::move(sink), interrupt)) {
  rdbuf(buffer_.get());
}

LineStream::~LineStream() { rdbuf(nullptr); }

}  // namespace sotp::python
