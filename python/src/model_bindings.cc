// sotp.Model: robot models (registered names, URDF, DH YAML, plugins) with kinematics and
// dynamics on numpy arrays; every function also takes a batch of N configurations as (N, n).
#include <pybind11/stl.h>

#include <Eigen/LU>  // determinant

#include <limits>
#include <memory>

#include "common.h"
#include "sotp/core/errors.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/ik.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/models/urdf.h"

namespace sotp::python {
namespace {

using models::RobotModel;
// pybind11 holders are of non-const types; every method below takes the model as const.
using ModelPtr = std::shared_ptr<RobotModel>;

// Applies f to every row of the batch `q` (and of the optional same-shaped `others`), returning
// one result per row or, unbatched, the single result; `vectors`: f returns column vectors.
template <typename F>
py::object Map(const RobotModel& m, py::handle q,
               const std::vector<std::pair<py::handle, const char*>>& others, bool vectors, F f) {
  bool batched = false;
  const auto rows = ToRows(q, "q", m.dof(), &batched);
  std::vector<std::vector<Eigen::VectorXd>> args;
  for (const auto& [obj, name] : others) {
    bool b = false;
    args.push_back(ToRows(obj, name, m.dof(), &b));
    if (b != batched || args.back().size() != rows.size()) {
      throw InputError(std::string(name) + ": must have the shape of q (" +
                       std::to_string(rows.size()) + (batched ? " rows" : " vector") + ")");
    }
  }
  std::vector<Eigen::MatrixXd> out;
  out.reserve(rows.size());
  {
    py::gil_scoped_release release;
    for (size_t k = 0; k < rows.size(); ++k) {
      std::vector<const Eigen::VectorXd*> a;
      for (const auto& v : args) a.push_back(&v[k]);
      out.push_back(f(rows[k], a));
    }
  }
  if (!batched) {
    const Eigen::MatrixXd& r = out.front();
    return vectors ? py::object(ToNumpy(Eigen::VectorXd(r.col(0)))) : py::object(ToNumpy(r));
  }
  if (out.empty()) {  // (0, ...): the shape of one result, from f at zeros
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.dof());
    const std::vector<const Eigen::VectorXd*> a(args.size(), &zero);
    const Eigen::MatrixXd shape = f(zero, a);
    return Stack(out, vectors, shape.rows(), shape.cols());
  }
  return Stack(out, vectors);
}

Eigen::VectorXd Limits(const RobotModel& m, double models::JointLimits::*field) {
  Eigen::VectorXd v(m.dof());
  for (int i = 0; i < m.dof(); ++i) v[i] = m.joint(i).limits.*field;
  return v;
}

}  // namespace

void BindModels(py::module_& mod) {
  py::class_<models::IkResult>(mod, "IkResult", "Result of Model.ik (a failure is ok=False).")
      .def_readonly("ok", &models::IkResult::ok, "whether the target was reached")
      .def_property_readonly(
          "q", [](const models::IkResult& r) { return ToNumpy(r.q); }, "best iterate (n,), rad / m")
      .def_readonly("position_error_m", &models::IkResult::position_error_m)
      .def_readonly("rotation_error_rad", &models::IkResult::rotation_error_rad)
      .def_readonly("min_singular_value", &models::IkResult::min_singular_value)
      .def_readonly("iterations", &models::IkResult::iterations)
      .def_readonly("message", &models::IkResult::message, "why it failed, or 'converged'")
      .def("__repr__", [](const models::IkResult& r) {
        return "IkResult(ok=" + std::string(r.ok ? "True" : "False") + ", message='" + r.message +
               "')";
      });

  py::class_<RobotModel, ModelPtr>(mod, "Model", R"(A robot model (SI units: m, rad, kg, N m).

Load one with Model.load(name_or_path): a registered name (Model.registered()), a .urdf or DH
.yaml file, or a model plugin .so. Positions of the tool are in millimetres, as in the CLI
(`sotp model NAME --fk ...`). Every array argument q, qd, qdd, tau may be one configuration (n,)
or a batch (N, n); the result is then stacked along a first axis of length N.)")
      .def_static(
          "load",
          [](const std::string& spec) {
            return std::const_pointer_cast<RobotModel>(models::MakeModel(spec));
          },
          py::arg("name_or_path"), "Loads a registered model, a URDF, a DH YAML or a plugin.")
      .def_static("registered", &models::RegisteredModels, "Names of the registered models.")
      .def_property_readonly("name", &RobotModel::name)
      .def_property_readonly("description", &RobotModel::description)
      .def_property_readonly("dof", &RobotModel::dof, "number of joints n")
      .def_property_readonly("joint_names",
                             [](const RobotModel& m) {
                               std::vector<std::string> names;
                               for (const auto& j : m.joints()) names.push_back(j.name);
                               return names;
                             })
      .def_property_readonly(
          "limits",
          [](const RobotModel& m) {
            py::dict d;
            d["lower"] = ToNumpy(Limits(m, &models::JointLimits::lower));
            d["upper"] = ToNumpy(Limits(m, &models::JointLimits::upper));
            d["velocity"] = ToNumpy(Limits(m, &models::JointLimits::velocity));
            d["acceleration"] = ToNumpy(Limits(m, &models::JointLimits::acceleration));
            d["effort"] = ToNumpy(Limits(m, &models::JointLimits::effort));
            return d;
          },
          "dict of (n,) arrays lower, upper (rad / m), velocity, acceleration, effort; inf = none")
      .def_property_readonly(
          "gravity", [](const RobotModel& m) { return ToNumpy(Eigen::VectorXd(m.gravity())); },
          "gravity vector in the base frame, m/s^2")
      .def(
          "fk",
          [](const RobotModel& m, py::handle q) {
            bool batched = false;
            const auto rows = ToRows(q, "q", m.dof(), &batched);
            std::vector<Eigen::MatrixXd> p, r;
            {
              py::gil_scoped_release release;
              for (const auto& qk : rows) {
                const models::Pose<double> pose = models::tool_pose(m, qk);
                p.emplace_back(1000.0 * pose.p);
                r.emplace_back(pose.R);
              }
            }
            if (!batched) return py::make_tuple(ToNumpy(Eigen::VectorXd(p[0])), ToNumpy(r[0]));
            return py::make_tuple(Stack(p, true, 3, 1), Stack(r, false, 3, 3));
          },
          py::arg("q"),
          "Tool pose: (position in mm (3,), rotation (3, 3)); batched (N, 3), (N, 3, 3).")
      .def(
          "jacobian",
          [](const RobotModel& m, py::handle q) {
            return Map(m, q, {}, false, [&](const Eigen::VectorXd& qk, const auto&) {
              return Eigen::MatrixXd(models::tool_jacobian(m, qk));
            });
          },
          py::arg("q"),
          "Geometric tool Jacobian (6, n): linear rows (m per rad) first, base frame.")
      .def(
          "tool_acceleration",
          [](const RobotModel& m, py::handle q, py::handle qd, py::handle qdd) {
            return Map(m, q, {{qd, "qd"}, {qdd, "qdd"}}, true,
                       [&](const Eigen::VectorXd& qk, const auto& a) {
                         return Eigen::MatrixXd(models::tool_acceleration(m, qk, *a[0], *a[1]));
                       });
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          "Tool-point acceleration J_p qdd + (dJ_p/dt) qd (3,), m/s^2, base frame.")
      .def(
          "inverse_dynamics",
          [](const RobotModel& m, py::handle q, py::handle qd, py::handle qdd) {
            return Map(
                m, q, {{qd, "qd"}, {qdd, "qdd"}}, true,
                [&](const Eigen::VectorXd& qk, const auto& a) {
                  return Eigen::MatrixXd(models::inverse_dynamics<double>(m, qk, *a[0], *a[1]));
                });
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), "Joint torques tau(q, qd, qdd) (n,), N m.")
      .def(
          "mass_matrix",
          [](const RobotModel& m, py::handle q) {
            return Map(m, q, {}, false, [&](const Eigen::VectorXd& qk, const auto&) {
              return Eigen::MatrixXd(models::mass_matrix<double>(m, qk));
            });
          },
          py::arg("q"), "Mass matrix M(q) (n, n), kg m^2, armature on the diagonal.")
      .def(
          "forward_dynamics",
          [](const RobotModel& m, py::handle q, py::handle qd, py::handle tau) {
            return Map(
                m, q, {{qd, "qd"}, {tau, "tau"}}, true,
                [&](const Eigen::VectorXd& qk, const auto& a) {
                  return Eigen::MatrixXd(models::forward_dynamics<double>(m, qk, *a[0], *a[1]));
                });
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"),
          "Joint accelerations qdd(q, qd, tau) (n,), rad/s^2.")
      .def(
          "ik",
          [](const RobotModel& m, py::handle position_mm, py::handle rotation, py::handle q_seed) {
            models::Pose<double> target;
            target.p = ToVector(position_mm, "position_mm", 3) / 1000.0;
            const bool position_only = rotation.is_none();
            target.R.setIdentity();
            if (!position_only) {
              const Array r = AsArray(rotation, "rotation");
              if (r.ndim() != 2 || r.shape(0) != 3 || r.shape(1) != 3) {
                throw InputError("rotation: expected a (3, 3) matrix");
              }
              for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 3; ++k) target.R(i, k) = r.at(i, k);
              // Bad input, not an IK miss: a rotation must be one.
              if (!target.R.allFinite()) throw InputError("rotation: must be finite");
              const double off = (target.R * target.R.transpose() - Eigen::Matrix3d::Identity())
                                     .cwiseAbs()
                                     .maxCoeff();
              if (off > 1e-6 || target.R.determinant() < 0) {
                throw InputError(
                    "rotation: not a rotation matrix (|R R^T - I| = " + std::to_string(off) +
                    ", det R = " + std::to_string(target.R.determinant()) + ")");
              }
            }
            const Eigen::VectorXd seed = q_seed.is_none() ? Eigen::VectorXd::Zero(m.dof()).eval()
                                                          : ToVector(q_seed, "q_seed", m.dof());
            py::gil_scoped_release release;
            return models::SolveIk(m, target, seed, {}, position_only);
          },
          py::arg("position_mm"), py::arg("rotation") = py::none(), py::arg("q_seed") = py::none(),
          "Inverse kinematics from q_seed (default zeros); rotation None = position only.\n"
          "Returns an IkResult; an unreachable target is ok=False, not an exception.")
      .def(
          "to_urdf",
          [](const RobotModel& m, const py::object& path) -> py::object {
            if (path.is_none()) return py::str(models::ExportUrdf(m));
            models::WriteUrdfFile(m, py::str(path));
            return py::none();
          },
          py::arg("path") = py::none(), "Writes the model as URDF to path (or returns the text).")
      .def("__repr__", [](const RobotModel& m) {
        return "Model('" + m.name() + "', dof=" + std::to_string(m.dof()) + ")";
      });
}

}  // namespace sotp::python
