// URDF -> RobotModel through urdfdom, plus the sotp extension element (see urdf.h).
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>

#include "internal/model_file.h"
#include "sotp/core/errors.h"
#include "sotp/models/urdf.h"

namespace sotp::models {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Transform ToTransform(const urdf::Pose& pose) {
  Transform t;
  const urdf::Rotation& r = pose.rotation;
  t.R = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  t.p = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

double Attribute(const TiXmlElement* e, const char* key, double fallback, const std::string& what) {
  const char* s = e->Attribute(key);
  if (s == nullptr) return fallback;
  const std::string v(s);
  if (v == "inf") return kInf;
  if (v == "-inf") return -kInf;
  try {
    size_t used = 0;
    const double x = std::stod(v, &used);
    if (used != v.size()) throw std::invalid_argument(v);
    return x;
  } catch (const std::exception&) {
    throw InputError(what + ": attribute " + key + "='" + v + "' is not a number");
  }
}

// Each of `keys` present on `e` (may be null) must be finite numbers separated by whitespace:
// three for xyz and rpy, one otherwise.
void RequireFiniteNumbers(const TiXmlElement* e, std::initializer_list<const char*> keys,
                          const std::string& what) {
  if (e == nullptr) return;
  for (const char* key : keys) {
    const char* s = e->Attribute(key);
    if (s == nullptr) continue;
    std::istringstream is(s);
    std::string word;
    int count = 0;
    while (is >> word) {
      ++count;
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v)) {
        throw InputError(what + ": attribute " + key + "='" + s + "': '" + word +
                         "' is not a finite number (urdfdom would drop the element)");
      }
    }
    const std::string k(key);
    const int expected = k == "xyz" || k == "rpy" ? 3 : 1;
    if (count != expected) {
      throw InputError(what + ": attribute " + key + "='" + s + "': expected " +
                       std::to_string(expected) + " number" + (expected > 1 ? "s" : "") +
                       " (urdfdom would drop the element)");
    }
  }
}

struct Extension {
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  std::string description;
  std::vector<ParameterSource> sources;
  struct JointExtra {
    double armature = 0.0, acceleration = kInf, smoothing = 1e-2;
  };
  std::map<std::string, JointExtra> joints;
};

// Checks the raw XML before urdfdom sees it, so errors can name the element (urdfdom only logs),
// and reads the <sotp_extension> element.
Extension PreParse(const std::string& xml, const std::string& origin) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw InputError(origin + ": malformed URDF (XML error at line " +
                     std::to_string(doc.ErrorRow()) + ", column " + std::to_string(doc.ErrorCol()) +
                     "): " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw InputError(origin + ": malformed URDF: no <robot> element");
  static const std::set<std::string> kTypes = {"revolute", "continuous", "prismatic", "fixed"};
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const char* type = j->Attribute("type");
    const std::string what = origin + ": joint '" + (name ? name : "?") + "'";
    if (type == nullptr) throw InputError(what + ": missing type attribute");
    if (!kTypes.count(type)) {
      throw InputError(what + ": unknown or unsupported joint type '" + std::string(type) +
                       "' (expected revolute, continuous, prismatic or fixed)");
    }
  }
  // urdfdom logs a number it cannot parse and drops the element (a <mass value="nan"/> loses
  // the link's inertia), and it takes "nan" and "inf" as numbers: every numeric attribute
  // sotp reads must be finite numbers, named by element here.
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const std::string what =
        origin + ": joint '" + (j->Attribute("name") ? j->Attribute("name") : "?") + "'";
    RequireFiniteNumbers(j->FirstChildElement("origin"), {"xyz", "rpy"}, what + " <origin>");
    RequireFiniteNumbers(j->FirstChildElement("axis"), {"xyz"}, what + " <axis>");
    RequireFiniteNumbers(j->FirstChildElement("limit"), {"lower", "upper", "effort", "velocity"},
                         what + " <limit>");
    RequireFiniteNumbers(j->FirstChildElement("dynamics"), {"damping", "friction"},
                         what + " <dynamics>");
  }
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const TiXmlElement* inertial = l->FirstChildElement("inertial");
    if (inertial) {
      const std::string what =
          origin + ": link '" + (l->Attribute("name") ? l->Attribute("name") : "?") + "'";
      RequireFiniteNumbers(inertial->FirstChildElement("origin"), {"xyz", "rpy"},
                           what + " <inertial><origin>");
      RequireFiniteNumbers(inertial->FirstChildElement("mass"), {"value"},
                           what + " <inertial><mass>");
      RequireFiniteNumbers(inertial->FirstChildElement("inertia"),
                           {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"},
                           what + " <inertial><inertia>");
    }
    const TiXmlElement* mass = inertial ? inertial->FirstChildElement("mass") : nullptr;
    if (mass) {
      const std::string what =
          origin + ": link '" + (l->Attribute("name") ? l->Attribute("name") : "?") + "'";
      const double m = Attribute(mass, "value", 0.0, what + " <mass>");
      if (m < 0.0) throw InputError(what + ": negative mass " + mass->Attribute("value") + " kg");
    }
  }
  Extension ext;
  const TiXmlElement* e = robot->FirstChildElement("sotp_extension");
  if (e == nullptr) return ext;
  const std::string what = origin + ": <sotp_extension>";
  if (const TiXmlElement* g = e->FirstChildElement("gravity")) {
    std::istringstream is(g->Attribute("xyz") ? g->Attribute("xyz") : "");
    if (!(is >> ext.gravity.x() >> ext.gravity.y() >> ext.gravity.z()))
      throw InputError(what + ": <gravity xyz> needs three numbers");
  }
  if (const TiXmlElement* d = e->FirstChildElement("description")) {
    if (d->GetText()) ext.description = d->GetText();
  }
  for (const TiXmlElement* s = e->FirstChildElement("source"); s;
       s = s->NextSiblingElement("source")) {
    ext.sources.push_back({s->Attribute("item") ? s->Attribute("item") : "",
                           s->Attribute("source") ? s->Attribute("source") : ""});
  }
  for (const TiXmlElement* j = e->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    if (name == nullptr) throw InputError(what + ": <joint> without name");
    const std::string w = what + " joint '" + name + "'";
    Extension::JointExtra x;
    x.armature = Attribute(j, "armature", 0.0, w);
    x.acceleration = Attribute(j, "acceleration", kInf, w);
    x.smoothing = Attribute(j, "coulomb_smoothing", 1e-2, w);
    ext.joints[name] = x;
  }
  return ext;
}

Inertia ToInertia(const urdf::LinkConstSharedPtr& link) {
  Inertia in;
  if (!link->inertial) return in;
  const urdf::Inertial& u = *link->inertial;
  const Transform com_frame = ToTransform(u.origin);
  Eigen::Matrix3d I;
  I << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
  in.mass = u.mass;
  in.com = com_frame.p;
  in.rotational = com_frame.R * I * com_frame.R.transpose();
  return in;
}

}  // namespace

RobotModel ParseUrdf(const std::string& xml, const std::string& origin) {
  const Extension ext = PreParse(xml, origin);
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  if (!urdf_model) {
    throw InputError(origin +
                     ": malformed URDF (urdfdom rejected it; its log above names the element)");
  }
  RobotModelSpec spec;
  spec.name = urdf_model->getName();
  spec.description = ext.description;
  spec.gravity = ext.gravity;
  spec.sources = ext.sources;
  urdf::LinkConstSharedPtr link = urdf_model->getRoot();
  if (!link) throw InputError(origin + ": URDF has no root link");
  spec.base_name = link->name;
  spec.tool_name = link->name;
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() > 1) {
      throw InputError(origin + ": link '" + link->name + "' has " +
                       std::to_string(link->child_joints.size()) +
                       " child joints; only serial chains are supported");
    }
    const urdf::JointSharedPtr& uj = link->child_joints.front();
    const std::string what = origin + ": joint '" + uj->name + "'";
    Joint j;
    j.name = uj->name;
    j.link_name = uj->child_link_name;
    switch (uj->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: j.type = JointType::kRevolute; break;
      case urdf::Joint::PRISMATIC: j.type = JointType::kPrismatic; break;
      case urdf::Joint::FIXED: j.type = JointType::kFixed; break;
      default: throw InputError(what + ": unsupported joint type");
    }
    j.origin = ToTransform(uj->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
    if (uj->limits && uj->type != urdf::Joint::FIXED) {
      if (uj->type != urdf::Joint::CONTINUOUS) {
        j.limits.lower = uj->limits->lower;
        j.limits.upper = uj->limits->upper;
      }
      j.limits.effort = uj->limits->effort > 0.0 ? uj->limits->effort : kInf;
      j.limits.velocity = uj->limits->velocity > 0.0 ? uj->limits->velocity : kInf;
    }
    if (uj->dynamics && uj->type != urdf::Joint::FIXED) {
      j.drive.viscous = uj->dynamics->damping;
      j.drive.coulomb = uj->dynamics->friction;
    }
    if (auto it = ext.joints.find(j.name); it != ext.joints.end()) {
      j.drive.armature = it->second.armature;
      j.drive.coulomb_smoothing = it->second.smoothing;
      j.limits.acceleration = it->second.acceleration;
    }
    link = urdf_model->getLink(uj->child_link_name);
    if (!link) throw InputError(what + ": child link '" + uj->child_link_name + "' not found");
    j.inertia = ToInertia(link);
    spec.tool_name = link->name;
    spec.joints.push_back(std::move(j));
  }
  try {
    return RobotModel(std::move(spec));
  } catch (const InputError& e) {
    throw InputError(origin + ": " + e.what());
  }
}

RobotModel LoadUrdfFile(const std::string& path) {
  internal::RequireRegularFile(path, "URDF file");
  std::ifstream in(path);
  if (!in) throw InputError("cannot read URDF file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseUrdf(ss.str(), path);
}

}  // namespace sotp::models
