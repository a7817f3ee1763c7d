// RobotModel -> URDF text. Numbers are printed with 17 significant digits so that an import
// reproduces the model to round-off.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "sotp/core/errors.h"
#include "sotp/models/urdf.h"

namespace sotp::models {
namespace {

std::string Num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v == 0.0 ? 0.0 : v);
  return buf;
}

std::string Vec3(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Origin(const Transform& t) {
  return "<origin xyz=\"" + Vec3(t.p) + "\" rpy=\"" + Vec3(t.Rpy()) + "\"/>";
}

void WriteLink(std::ostringstream& os, const std::string& name, const Inertia* in) {
  if (in == nullptr) {
    os << "  <link name=\"" << Escape(name) << "\"/>\n";
    return;
  }
  const Eigen::Matrix3d& I = in->rotational;
  os << "  <link name=\"" << Escape(name) << "\">\n"
     << "    <inertial>\n"
     << "      <origin xyz=\"" << Vec3(in->com) << "\" rpy=\"0 0 0\"/>\n"
     << "      <mass value=\"" << Num(in->mass) << "\"/>\n"
     << "      <inertia ixx=\"" << Num(I(0, 0)) << "\" ixy=\"" << Num(I(0, 1)) << "\" ixz=\""
     << Num(I(0, 2)) << "\" iyy=\"" << Num(I(1, 1)) << "\" iyz=\"" << Num(I(1, 2)) << "\" izz=\""
     << Num(I(2, 2)) << "\"/>\n"
     << "    </inertial>\n"
     << "  </link>\n";
}

}  // namespace

std::string ExportUrdf(const RobotModel& model) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<!-- Exported by sotp from model '" << Escape(model.name()) << "'. SI units. -->\n"
     << "<robot name=\"" << Escape(model.name()) << "\">\n";
  std::set<std::string> used;
  auto unique = [&](std::string name, const std::string& fallback) {
    if (name.empty()) name = fallback;
    while (used.count(name)) name += "_";
    used.insert(name);
    return name;
  };
  std::string parent = unique(model.base_name(), "base");
  WriteLink(os, parent, nullptr);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joint(i);
    const std::string child = unique(j.link_name, "link" + std::to_string(i + 1));
    const bool continuous =
        j.type == JointType::kRevolute && std::isinf(j.limits.lower) && std::isinf(j.limits.upper);
    const char* type = j.type == JointType::kPrismatic ? "prismatic"
                       : continuous                    ? "continuous"
                                                       : "revolute";
    os << "  <joint name=\"" << Escape(j.name) << "\" type=\"" << type << "\">\n"
       << "    <parent link=\"" << Escape(parent) << "\"/>\n"
       << "    <child link=\"" << Escape(child) << "\"/>\n"
       << "    " << Origin(j.origin) << "\n"
       << "    <axis xyz=\"" << Vec3(j.axis) << "\"/>\n";
    // URDF needs finite numbers; 0 effort/velocity means "not limited" to our importer.
    const double effort = std::isinf(j.limits.effort) ? 0.0 : j.limits.effort;
    const double velocity = std::isinf(j.limits.velocity) ? 0.0 : j.limits.velocity;
    os << "    <limit";
    if (!continuous) {
      const double big = 1e300;  // a prismatic joint without limits
      os << " lower=\"" << Num(std::isinf(j.limits.lower) ? -big : j.limits.lower) << "\" upper=\""
         << Num(std::isinf(j.limits.upper) ? big : j.limits.upper) << "\"";
    }
    os << " effort=\"" << Num(effort) << "\" velocity=\"" << Num(velocity) << "\"/>\n";
    if (j.drive.viscous != 0.0 || j.drive.coulomb != 0.0) {
      os << "    <dynamics damping=\"" << Num(j.drive.viscous) << "\" friction=\""
         << Num(j.drive.coulomb) << "\"/>\n";
    }
    os << "  </joint>\n";
    WriteLink(os, child, &j.inertia);
    parent = child;
  }
  const bool tool_is_last_link =
      model.tool_name() == parent && model.tool().p.isZero(0.0) && model.tool().R.isIdentity(0.0);
  if (!tool_is_last_link) {
    const std::string tool = unique(model.tool_name(), "tool");
    os << "  <joint name=\"" << Escape(tool) << "_fixed\" type=\"fixed\">\n"
       << "    <parent link=\"" << Escape(parent) << "\"/>\n"
       << "    <child link=\"" << Escape(tool) << "\"/>\n"
       << "    " << Origin(model.tool()) << "\n"
       << "  </joint>\n";
    WriteLink(os, tool, nullptr);
  }
  os << "  <sotp_extension>\n"
     << "    <gravity xyz=\"" << Vec3(model.gravity()) << "\"/>\n";
  if (!model.description().empty())
    os << "    <description>" << Escape(model.description()) << "</description>\n";
  for (const ParameterSource& s : model.sources())
    os << "    <source item=\"" << Escape(s.item) << "\" source=\"" << Escape(s.source) << "\"/>\n";
  for (const Joint& j : model.joints()) {
    os << "    <joint name=\"" << Escape(j.name) << "\" armature=\"" << Num(j.drive.armature)
       << "\" acceleration=\"" << Num(j.limits.acceleration) << "\" coulomb_smoothing=\""
       << Num(j.drive.coulomb_smoothing) << "\"/>\n";
  }
  os << "  </sotp_extension>\n</robot>\n";
  return os.str();
}

void WriteUrdfFile(const RobotModel& model, const std::string& path) {
  const std::string text = ExportUrdf(model);
  const std::string tmp = path + ".tmp" + std::to_string(std::hash<std::string>{}(path) % 100000);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write URDF file '" + path + "' (temporary '" + tmp + "')");
    out << text;
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError("cannot write URDF file '" + path + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("cannot rename the temporary file onto '" + path + "'");
  }
}

}  // namespace sotp::models
