/// @file path_config.cc
/// The path factory: the `path:` YAML section -> PathConfig -> Path (every error message prefixed
/// by its config key, "path."), and the CSV waypoint reader.

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "internal/checks.h"
#include "internal/yaml_util.h"
#include "sotp/core/files.h"
#include "sotp/recipes/path_config.h"

namespace sotp::recipes {
namespace {

using internal::Num;
using internal::ReadBool;
using internal::ReadDouble;
using internal::ReadVec3;

/// Splits on commas, semicolons, tabs and blanks; empty fields between separators are dropped.
std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool ParseDouble(const std::string& text, double* v) {
  errno = 0;
  char* end = nullptr;
  *v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && errno != ERANGE;
}

template <typename T>
const T& Required(const std::optional<T>& v, const std::string& field, const std::string& type) {
  if (!v) throw InputError("path." + field + ": required for path type '" + type + "'");
  return *v;
}

std::unique_ptr<Path> MakeArcOrCircle(const PathConfig& c, double sweep) {
  const Eigen::Vector3d& center = Required(c.center, "center", c.type);
  if (c.start && c.start_angle)
    throw InputError("path.start_angle: give either path.start or path.start_angle, not both");
  if (c.start) {
    auto path = MakeArcPathFromStart(center, c.normal, *c.start, sweep);
    if (c.radius) {
      const double r = (*c.start - center).norm();
      if (std::abs(*c.radius - r) > 1e-6 * std::max(1.0, r))
        internal::Fail("radius", Num(*c.radius),
                       "does not match |start - center| = " + Num(r) + " mm");
    }
    return path;
  }
  return MakeArcPath(center, Required(c.radius, "radius", c.type), c.normal,
                     c.start_angle.value_or(0.0), sweep);
}

std::unique_ptr<Path> MakePathUnprefixed(const PathConfig& c) {
  const std::string& t = c.type;
  if (t == "line") return MakeLinePath(Required(c.start, "start", t), Required(c.end, "end", t));
  if (t == "circle") return MakeArcOrCircle(c, c.clockwise ? -2.0 * M_PI : 2.0 * M_PI);
  if (t == "arc") return MakeArcOrCircle(c, Required(c.sweep, "sweep", t));
  if (t == "helix")
    return MakeHelixPath(Required(c.center, "center", t), Required(c.radius, "radius", t), c.pitch,
                         c.turns, c.normal, c.start_angle.value_or(0.0));
  if (t == "polyline")
    return MakeBlendedPolylinePath(c.waypoints, Required(c.blend_radius, "blend_radius", t));
  if (t == "spline") return MakeSplinePath(c.waypoints);
  if (t == "csv") {
    if (c.file.empty()) throw InputError("path.file: required for path type 'csv'");
    std::filesystem::path f(c.file);
    if (f.is_relative() && !c.base_dir.empty()) f = std::filesystem::path(c.base_dir) / f;
    return MakeSplinePath(ReadWaypointsCsv(f.string()));
  }
  throw InputError("path.type = '" + t +
                   "': unknown path type (expected line, arc, circle, helix, polyline, csv or "
                   "spline)");
}

}  // namespace

std::unique_ptr<Path> MakePath(const PathConfig& config) {
  try {
    return MakePathUnprefixed(config);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind("path.", 0) == 0) throw;
    throw InputError("path." + what);
  }
}

std::vector<Eigen::Vector3d> ReadWaypointsCsv(const std::string& filename) {
  if (const std::string why = IrregularFileReason(filename); !why.empty()) {
    internal::Fail("path.file", "'" + filename + "'", why + ", expected a CSV file");
  }
  std::ifstream in(filename);
  if (!in) internal::Fail("path.file", "'" + filename + "'", "cannot be opened");
  std::vector<Eigen::Vector3d> points;
  std::string line;
  int line_no = 0;
  bool seen_data_or_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto fields = SplitFields(line);
    if (fields.empty() || fields[0][0] == '#') continue;
    const std::string where = "path.file '" + filename + "' line " + std::to_string(line_no);
    double xyz[3];
    bool numeric = fields.size() == 3;
    for (size_t k = 0; k < fields.size() && k < 3 && numeric; ++k)
      numeric = ParseDouble(fields[k], &xyz[k]);
    if (!numeric) {
      bool any_number = false;
      for (const auto& f : fields) {
        double dummy;
        any_number = any_number || ParseDouble(f, &dummy);
      }
      // A first non-blank row without any number is a header.
      if (!seen_data_or_header && !any_number) {
        seen_data_or_header = true;
        continue;
      }
      throw InputError(where + ": expected 3 numbers x,y,z (mm), got '" + line + "'");
    }
    seen_data_or_header = true;
    const Eigen::Vector3d p(xyz[0], xyz[1], xyz[2]);
    if (!p.allFinite()) throw InputError(where + ": non-finite coordinate in '" + line + "'");
    if (p.cwiseAbs().maxCoeff() > internal::kMaxCoordinateMm) {
      throw InputError(where + ": coordinate beyond +-" +
                       internal::Num(internal::kMaxCoordinateMm) + " mm in '" + line + "'");
    }
    points.push_back(p);
  }
  if (points.size() < 2)
    internal::Fail("path.file", "'" + filename + "'",
                   "has " + std::to_string(points.size()) + " waypoints, need at least 2");
  return points;
}

PathConfig ParsePathConfig(const std::string& yaml_text, const std::string& base_dir) {
  const YAML::Node node = internal::Load(yaml_text, "path");
  static const std::map<std::string, std::set<std::string>> kKeys = {
      {"line", {"type", "start", "end"}},
      {"circle", {"type", "center", "radius", "normal", "start", "start_angle", "clockwise"}},
      {"arc", {"type", "center", "radius", "normal", "start", "start_angle", "sweep"}},
      {"helix", {"type", "center", "radius", "pitch", "turns", "axis", "start_angle"}},
      {"polyline", {"type", "waypoints", "blend_radius"}},
      {"spline", {"type", "waypoints"}},
      {"csv", {"type", "file"}},
  };
  if (!node["type"])
    throw InputError("path.type: required (line, arc, circle, helix, polyline, csv, spline)");
  PathConfig c;
  c.base_dir = base_dir;
  c.type = node["type"].IsScalar() ? node["type"].Scalar() : "";
  const auto keys = kKeys.find(c.type);
  if (keys == kKeys.end())
    throw InputError("path.type = '" + c.type +
                     "': unknown path type (expected line, arc, circle, helix, polyline, csv or "
                     "spline)");
  internal::CheckKeys(node, keys->second, "path.", " for path type '" + c.type + "'");

  if (node["start"]) c.start = ReadVec3(node["start"], "path.start");
  if (node["end"]) c.end = ReadVec3(node["end"], "path.end");
  if (node["center"]) c.center = ReadVec3(node["center"], "path.center");
  if (node["radius"]) c.radius = ReadDouble(node["radius"], "path.radius");
  if (node["normal"]) c.normal = ReadVec3(node["normal"], "path.normal");
  if (node["axis"]) c.normal = ReadVec3(node["axis"], "path.axis");
  if (node["start_angle"]) c.start_angle = ReadDouble(node["start_angle"], "path.start_angle");
  if (node["sweep"]) c.sweep = ReadDouble(node["sweep"], "path.sweep");
  if (node["clockwise"]) c.clockwise = ReadBool(node["clockwise"], "path.clockwise");
  if (node["pitch"]) c.pitch = ReadDouble(node["pitch"], "path.pitch");
  if (node["turns"]) c.turns = ReadDouble(node["turns"], "path.turns");
  if (node["blend_radius"]) c.blend_radius = ReadDouble(node["blend_radius"], "path.blend_radius");
  if (node["file"]) {
    if (!node["file"].IsScalar()) throw InputError("path.file: expected a file name");
    c.file = node["file"].Scalar();
  }
  if (node["waypoints"]) {
    const YAML::Node w = node["waypoints"];
    if (!w.IsSequence()) throw InputError("path.waypoints: expected a list of [x, y, z]");
    for (size_t i = 0; i < w.size(); ++i)
      c.waypoints.push_back(ReadVec3(w[i], "path.waypoints[" + std::to_string(i) + "]"));
  } else if (c.type == "polyline" || c.type == "spline") {
    throw InputError("path.waypoints: required for path type '" + c.type + "'");
  }
  return c;
}

}  // namespace sotp::recipes
