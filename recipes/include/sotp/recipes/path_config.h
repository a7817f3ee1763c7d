#pragma once
/// @file path_config.h
/// The `path:` section of a `sotp plan` config as a plain struct, its YAML parser and the factory
/// that turns it into a Path. yaml-cpp stays out of this header: the parser takes the YAML text of
/// the section (from a yaml-cpp caller: `YAML::Dump(root["path"])`).
///
/// YAML forms (lengths in mm, angles in rad; `normal`/`axis` default to [0, 0, 1]):
///   type: line      start: [x,y,z]  end: [x,y,z]
///   type: circle    center: [..] radius: r  [normal: [..]] [start: [..] | start_angle: a]
///   [clockwise: bool] type: arc       center: [..] radius: r  [normal: [..]] [start: [..] |
///   start_angle: a] sweep: rad type: helix     center: [..] radius: r  pitch: mm_per_turn  turns:
///   n  [axis: [..]] [start_angle: a] type: polyline  waypoints: [[..], [..], ...]  blend_radius: r
///   type: csv       file: path.csv   (x,y,z per row; relative paths resolved against `base_dir`)
///   type: spline    waypoints: [[..], ...]   (the CSV path with inline points)
/// With `start` given, the radius is |start − center| and `radius`, if also given, must match it.
/// Unknown keys are an error (a misspelt key would otherwise be silently ignored).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sotp/recipes/path.h"

namespace sotp::recipes {

/// Everything a path can be built from. Which fields are used depends on `type`.
struct PathConfig {
  /// line | arc | circle | helix | polyline | csv | spline. No default: must be given.
  std::string type;
  /// line: first point; arc/circle: optional start point on the circle (mm).
  std::optional<Eigen::Vector3d> start;
  /// line: last point (mm).
  std::optional<Eigen::Vector3d> end;
  /// arc/circle/helix: center (mm); for the helix a point on the axis at the start height.
  std::optional<Eigen::Vector3d> center;
  /// arc/circle/helix radius, mm. Unset means: take it from `start` (arc/circle) or error.
  std::optional<double> radius;
  /// arc/circle plane normal, helix axis; normalized on use. Default +z.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// arc/circle/helix start angle in rad about `normal` from the in-plane u axis. Default 0.
  std::optional<double> start_angle;
  /// arc sweep in rad, signed (positive = counter-clockwise about `normal`), |sweep| ≤ 2π.
  std::optional<double> sweep;
  /// circle: go clockwise about `normal`. Default false (the paper's eq. 65 is counter-clockwise).
  bool clockwise = false;
  /// helix rise per turn, mm (may be ≤ 0). Default 0.
  double pitch = 0.0;
  /// helix number of turns (> 0). Default 1.
  double turns = 1.0;
  /// polyline/spline points (mm).
  std::vector<Eigen::Vector3d> waypoints;
  /// polyline corner blend radius, mm (> 0).
  std::optional<double> blend_radius;
  /// csv: file name; relative names are resolved against `base_dir`.
  std::string file;
  /// Directory relative csv names are resolved against (usually the config file's directory).
  std::string base_dir;
};

/// Parses the YAML text of a `path:` section (a mapping) into a PathConfig. Fields are checked for
/// presence and type only; geometric checks happen in MakePath.
/// @param yaml_text  the section's YAML, e.g. "type: circle\ncenter: [250, 350, 300]\nradius: 100".
/// @param base_dir   stored in PathConfig::base_dir for csv files.
/// @throws sotp::InputError naming the key ("path.radius") for malformed YAML, a missing or
///         unknown key, or a value of the wrong type.
PathConfig ParsePathConfig(const std::string& yaml_text, const std::string& base_dir = "");

/// Builds the path described by `config`.
/// @throws sotp::InputError naming the field and value ("path.radius = 0: must be > 0") for an
///         unknown type, a missing field, or any geometric error of the Make*Path functions.
std::unique_ptr<Path> MakePath(const PathConfig& config);

}  // namespace sotp::recipes
