// `sotp model NAME ...`: look at a robot model from the command line.
//   --fk q1,...,qn                 tool pose as JSON {"position_mm": [3], "rotation": [9,
//   row-major]}
//   --id --q ... --qd ... --qdd ...  joint torques as JSON {"tau": [n]} (N·m)
//   --urdf OUT.urdf                export (written to a temporary file, then renamed)
//   --info                         dof, limits (null = unlimited) and parameter sources as JSON
// NAME is a registered name, a .urdf or .yaml model file, or a plugin .so.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/config.h"
#include "sotp/core/errors.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/models/urdf.h"

namespace sotp::cli {
namespace {

struct ModelArgs {
  std::string name;
  std::string fk;  // comma-separated lists, parsed strictly by ToVector
  bool id = false;
  std::string q, qd, qdd;
  std::string urdf;
  bool info = false;
};

ModelArgs& Args() {
  static ModelArgs args;
  return args;
}

// "q1,...,qn": every entry a finite number, no empty entry (a trailing comma is an error).
Eigen::VectorXd ToVector(const models::RobotModel& model, const std::string& text,
                         const std::string& option) {
  std::vector<double> v;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item =
        text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const std::string where = option + " value " + std::to_string(v.size() + 1);
    if (item.find_first_not_of(" \t") == std::string::npos) {
      throw InputError(where + " is empty in '" + text + "' (a stray or trailing comma?)");
    }
    const std::optional<double> x = ParseWholeNumber(item);
    if (!x) throw InputError(where + ": expected a number, got '" + item + "'");
    if (!std::isfinite(*x)) throw InputError(where + " must be finite, got '" + item + "'");
    v.push_back(*x);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (static_cast<int>(v.size()) != model.dof()) {
    throw InputError(option + " has " + std::to_string(v.size()) + " values but model '" +
                     model.name() + "' has " + std::to_string(model.dof()) + " joints");
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

nlohmann::json Limit(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json Info(const models::RobotModel& m) {
  nlohmann::json j;
  j["name"] = m.name();
  j["description"] = m.description();
  j["dof"] = m.dof();
  j["units"] = "SI: m, rad, kg, N m; limits null = unlimited";
  j["gravity"] = {m.gravity().x(), m.gravity().y(), m.gravity().z()};
  j["joints"] = nlohmann::json::array();
  for (const models::Joint& jt : m.joints()) {
    j["joints"].push_back({{"name", jt.name},
                           {"type", models::ToString(jt.type)},
                           {"lower", Limit(jt.limits.lower)},
                           {"upper", Limit(jt.limits.upper)},
                           {"velocity", Limit(jt.limits.velocity)},
                           {"acceleration", Limit(jt.limits.acceleration)},
                           {"effort", Limit(jt.limits.effort)},
                           {"mass", jt.inertia.mass},
                           {"armature", jt.drive.armature},
                           {"viscous", jt.drive.viscous},
                           {"coulomb", jt.drive.coulomb}});
  }
  j["sources"] = nlohmann::json::array();
  for (const models::ParameterSource& s : m.sources())
    j["sources"].push_back({{"item", s.item}, {"source", s.source}});
  return j;
}

int Run() {
  const ModelArgs& a = Args();
  const int actions =
      (a.fk.empty() ? 0 : 1) + (a.id ? 1 : 0) + (a.urdf.empty() ? 0 : 1) + (a.info ? 1 : 0);
  if (actions != 1) throw InputError("give exactly one of --fk, --id, --urdf, --info");
  const std::shared_ptr<const models::RobotModel> model = models::MakeModel(a.name);
  if (!a.fk.empty()) {
    const Eigen::VectorXd q = ToVector(*model, a.fk, "--fk");
    const models::Pose<double> pose = models::tool_pose(*model, q);
    nlohmann::json j;
    j["position_mm"] = {1000.0 * pose.p.x(), 1000.0 * pose.p.y(), 1000.0 * pose.p.z()};
    std::vector<double> r;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) r.push_back(pose.R(i, k));
    j["rotation"] = r;
    std::cout << j.dump() << "\n";
  } else if (a.id) {
    if (a.q.empty()) throw InputError("--id needs --q (and optionally --qd, --qdd; default zero)");
    const Eigen::VectorXd q = ToVector(*model, a.q, "--q");
    const Eigen::VectorXd qd =
        a.qd.empty() ? Eigen::VectorXd::Zero(model->dof()).eval() : ToVector(*model, a.qd, "--qd");
    const Eigen::VectorXd qdd = a.qdd.empty() ? Eigen::VectorXd::Zero(model->dof()).eval()
                                              : ToVector(*model, a.qdd, "--qdd");
    const Eigen::VectorXd tau = models::inverse_dynamics(*model, q, qd, qdd);
    nlohmann::json j;
    j["tau"] = std::vector<double>(tau.data(), tau.data() + tau.size());
    std::cout << j.dump() << "\n";
  } else if (!a.urdf.empty()) {
    models::WriteUrdfFile(*model, a.urdf);
    std::cerr << "wrote " << a.urdf << "\n";
  } else {
    std::cout << Info(*model).dump(2) << "\n";
  }
  return kExitOk;
}

void Setup(CLI::App& sub) {
  ModelArgs& a = Args();
  sub.add_option("model", a.name, "registered name, .urdf, .yaml or plugin .so")->required();
  sub.add_option("--fk", a.fk, "joint positions q1,...,qn (rad / m): print the tool pose");
  sub.add_flag("--id", a.id, "print joint torques (N m) for --q, --qd, --qdd");
  sub.add_option("--q", a.q, "joint positions (rad / m), comma separated");
  sub.add_option("--qd", a.qd, "joint velocities (rad/s), comma separated");
  sub.add_option("--qdd", a.qdd, "joint accelerations (rad/s^2), comma separated");
  sub.add_option("--urdf", a.urdf, "export the model to this URDF file");
  sub.add_flag("--info", a.info, "print dof, limits and parameter sources");
}

const CommandRegistrar kModelCommand(Command{
    "model", "inspect a robot model: forward kinematics, inverse dynamics, URDF export, info",
    Setup, Run});

}  // namespace
}  // namespace sotp::cli
