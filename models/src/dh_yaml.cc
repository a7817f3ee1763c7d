// YAML form of a DH table (schema in dh.h). Every key is checked: a typo is an error, not a
// silently ignored default.
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "internal/model_file.h"
#include "sotp/core/errors.h"
#include "sotp/models/dh.h"

namespace sotp::models {
namespace {

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& msg) const {
    throw InputError(origin_ + ": " + path + ": " + msg);
  }

  void CheckKeys(const YAML::Node& node, const std::string& path,
                 std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) Fail(path, "expected a mapping");
    std::set<std::string> ok(allowed.begin(), allowed.end());
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!ok.count(key)) {
        std::string list;
        for (const auto& k : ok) list += (list.empty() ? "" : ", ") + k;
        Fail(path.empty() ? key : path + "." + key, "unknown key (allowed: " + list + ")");
      }
    }
  }

  double Number(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Fail(path, "expected a number");
    const std::string& s = node.Scalar();
    if (s == "inf" || s == ".inf" || s == "+inf" || s == "+.inf")
      return std::numeric_limits<double>::infinity();
    if (s == "-inf" || s == "-.inf") return -std::numeric_limits<double>::infinity();
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(path, "expected a number, got '" + s + "'");
    }
    if (std::isnan(v)) Fail(path, "expected a number, got '" + s + "' (not a number)");
    return v;
  }

  double Number(const YAML::Node& parent, const char* key, const std::string& path,
                double fallback) const {
    const YAML::Node n = parent[key];
    if (!n) return fallback;
    return Number(n, path + "." + key);
  }

  std::string String(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Fail(path, "expected a string");
    return node.Scalar();
  }

  Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() != 3) Fail(path, "expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v(i) = Number(node[i], path + "[" + std::to_string(i) + "]");
    return v;
  }

  Transform Frame(const YAML::Node& node, const std::string& path) const {
    CheckKeys(node, path, {"xyz", "rpy"});
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    if (node["xyz"]) xyz = Vector3(node["xyz"], path + ".xyz");
    if (node["rpy"]) rpy = Vector3(node["rpy"], path + ".rpy");
    return Transform::FromXyzRpy(xyz, rpy);
  }

  Inertia Inertial(const YAML::Node& node, const std::string& path) const {
    CheckKeys(node, path, {"mass", "com", "inertia"});
    Inertia in;
    if (!node["mass"]) Fail(path + ".mass", "missing");
    in.mass = Number(node["mass"], path + ".mass");
    if (in.mass < 0.0) Fail(path + ".mass", "negative mass " + node["mass"].Scalar());
    if (node["com"]) in.com = Vector3(node["com"], path + ".com");
    if (const YAML::Node I = node["inertia"]) {
      const std::string p = path + ".inertia";
      CheckKeys(I, p, {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
      const double ixx = Number(I, "ixx", p, 0), iyy = Number(I, "iyy", p, 0),
                   izz = Number(I, "izz", p, 0), ixy = Number(I, "ixy", p, 0),
                   ixz = Number(I, "ixz", p, 0), iyz = Number(I, "iyz", p, 0);
      in.rotational << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    }
    return in;
  }

  const std::string& origin() const { return origin_; }

 private:
  std::string origin_;
};

}  // namespace

DhTable ParseDhYaml(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin + ": malformed YAML: " + e.what());
  }
  const Reader r(origin);
  if (!root || !root.IsMap()) r.Fail("<root>", "expected a mapping with 'name' and 'joints'");
  r.CheckKeys(
      root, "",
      {"name", "description", "convention", "gravity", "base", "tool", "joints", "sources"});
  DhTable t;
  if (!root["name"]) r.Fail("name", "missing");
  t.name = r.String(root["name"], "name");
  if (root["description"]) t.description = r.String(root["description"], "description");
  if (root["convention"]) {
    const std::string c = r.String(root["convention"], "convention");
    if (c == "standard") {
      t.convention = DhConvention::kStandard;
    } else if (c == "modified") {
      t.convention = DhConvention::kModified;
    } else {
      r.Fail("convention", "unknown DH convention '" + c + "' (expected standard or modified)");
    }
  }
  if (root["gravity"]) t.gravity = r.Vector3(root["gravity"], "gravity");
  if (root["base"]) t.base = r.Frame(root["base"], "base");
  if (root["tool"]) t.tool = r.Frame(root["tool"], "tool");
  const YAML::Node joints = root["joints"];
  if (!joints || !joints.IsSequence() || joints.size() == 0)
    r.Fail("joints", "expected a non-empty list of joints");
  for (size_t i = 0; i < joints.size(); ++i) {
    const YAML::Node j = joints[i];
    std::string path = "joints[" + std::to_string(i) + "]";
    if (!j.IsMap()) r.Fail(path, "expected a mapping");
    DhLink row;
    row.name = j["name"] ? r.String(j["name"], path + ".name") : "joint" + std::to_string(i + 1);
    path += " ('" + row.name + "')";
    r.CheckKeys(
        j, path,
        {"name", "link", "type", "a", "alpha", "d", "theta", "limits", "inertial", "drive"});
    if (j["link"]) row.link_name = r.String(j["link"], path + ".link");
    if (j["type"]) {
      row.type = JointTypeFromString(r.String(j["type"], path + ".type"), r.origin() + ": " + path);
      if (row.type == JointType::kFixed) r.Fail(path + ".type", "DH rows cannot be fixed");
    }
    row.a = r.Number(j, "a", path, 0.0);
    row.alpha = r.Number(j, "alpha", path, 0.0);
    row.d = r.Number(j, "d", path, 0.0);
    row.theta = r.Number(j, "theta", path, 0.0);
    if (const YAML::Node l = j["limits"]) {
      const std::string p = path + ".limits";
      r.CheckKeys(l, p, {"lower", "upper", "velocity", "acceleration", "effort"});
      row.limits.lower = r.Number(l, "lower", p, row.limits.lower);
      row.limits.upper = r.Number(l, "upper", p, row.limits.upper);
      row.limits.velocity = r.Number(l, "velocity", p, row.limits.velocity);
      row.limits.acceleration = r.Number(l, "acceleration", p, row.limits.acceleration);
      row.limits.effort = r.Number(l, "effort", p, row.limits.effort);
    }
    if (j["inertial"]) row.inertia = r.Inertial(j["inertial"], path + ".inertial");
    if (const YAML::Node dr = j["drive"]) {
      const std::string p = path + ".drive";
      r.CheckKeys(dr, p, {"armature", "viscous", "coulomb", "coulomb_smoothing"});
      row.drive.armature = r.Number(dr, "armature", p, 0.0);
      row.drive.viscous = r.Number(dr, "viscous", p, 0.0);
      row.drive.coulomb = r.Number(dr, "coulomb", p, 0.0);
      row.drive.coulomb_smoothing = r.Number(dr, "coulomb_smoothing", p, 1e-2);
    }
    t.links.push_back(std::move(row));
  }
  if (const YAML::Node s = root["sources"]) {
    if (!s.IsSequence()) r.Fail("sources", "expected a list of {item, source}");
    for (size_t i = 0; i < s.size(); ++i) {
      const std::string p = "sources[" + std::to_string(i) + "]";
      r.CheckKeys(s[i], p, {"item", "source"});
      t.sources.push_back({s[i]["item"] ? r.String(s[i]["item"], p + ".item") : "",
                           s[i]["source"] ? r.String(s[i]["source"], p + ".source") : ""});
    }
  }
  return t;
}

RobotModel LoadDhYamlFile(const std::string& path) {
  internal::RequireRegularFile(path, "model file");
  std::ifstream in(path);
  if (!in) throw InputError("cannot read model file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const DhTable table = ParseDhYaml(ss.str(), path);
  try {
    return BuildFromDh(table);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace sotp::models
