// YAML parsing, the MakePath factory, CSV waypoints, and the error messages for bad input.

#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sotp/core/errors.h"
#include "sotp/recipes/path_config.h"

namespace sotp::recipes {
namespace {

std::unique_ptr<Path> FromYaml(const std::string& yaml, const std::string& base = "") {
  return MakePath(ParsePathConfig(yaml, base));
}

/// The InputError message of `f`, or "" if it did not throw one.
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_INPUT_ERROR(expr, fragment)                                                  \
  do {                                                                                      \
    const std::string msg = ErrorOf([&] { (void)(expr); });                                 \
    EXPECT_NE(msg.find(fragment), std::string::npos)                                        \
        << "expected an InputError mentioning '" << (fragment) << "', got '" << msg << "'"; \
  } while (0)

TEST(PathConfig, PaperCircleFromYaml) {
  auto a = FromYaml("type: circle\ncenter: [250, 350, 300]\nradius: 100\n");
  auto b = FromYaml("type: circle\ncenter: [250, 350, 300]\nstart: [350, 350, 300]\n");
  auto ref = MakePaperCirclePath();
  for (double s : {0.0, 100.0, 400.0, ref->length()}) {
    EXPECT_LT((a->position(s) - ref->position(s)).norm(), 1e-12);
    EXPECT_LT((b->position(s) - ref->position(s)).norm(), 1e-12);
  }
  auto cw = FromYaml("type: circle\ncenter: [0, 0, 0]\nradius: 10\nclockwise: true\n");
  EXPECT_LT(cw->tangent(0).y(), -0.99);
}

TEST(PathConfig, EveryType) {
  EXPECT_NEAR(FromYaml("{type: line, start: [0,0,0], end: [3,4,0]}")->length(), 5, 1e-12);
  EXPECT_NEAR(FromYaml("{type: arc, center: [0,0,0], radius: 10, sweep: 1.5}")->length(), 15,
              1e-12);
  EXPECT_NEAR(FromYaml("{type: helix, center: [0,0,0], radius: 10, pitch: 0, turns: 2, "
                       "axis: [0,0,1]}")
                  ->length(),
              40 * M_PI, 1e-10);
  EXPECT_NEAR(
      FromYaml("{type: polyline, waypoints: [[0,0,0],[10,0,0]], blend_radius: 1}")->length(), 10,
      1e-12);
  EXPECT_NEAR(FromYaml("{type: spline, waypoints: [[0,0,0],[10,0,0],[20,0,0]]}")->length(), 20,
              1e-10);
}

TEST(PathConfig, CsvWithHeaderCommentsAndRelativeName) {
  const std::string dir = SOTP_TEST_TMPDIR;
  {
    std::ofstream f(dir + "/waypoints_ok.csv");
    f << "x,y,z\n# a comment\n0,0,0\n10, 5, 0\n\n20;0;1\n30 5 2\n";
  }
  auto p = FromYaml("{type: csv, file: waypoints_ok.csv}", dir);
  EXPECT_LT((p->position(0) - Eigen::Vector3d::Zero()).norm(), 1e-12);
  EXPECT_LT((p->position(p->length()) - Eigen::Vector3d(30, 5, 2)).norm(), 1e-9);
  EXPECT_NEAR(p->d_position(p->length() / 2).norm(), 1.0, 1e-9);

  {
    std::ofstream f(dir + "/waypoints_bad.csv");
    f << "x,y,z\n0,0,0\n1,2\n";
  }
  EXPECT_INPUT_ERROR(FromYaml("{type: csv, file: waypoints_bad.csv}", dir), "line 3");
  {
    std::ofstream f(dir + "/waypoints_one.csv");
    f << "0,0,0\n";
  }
  EXPECT_INPUT_ERROR(FromYaml("{type: csv, file: waypoints_one.csv}", dir), "need at least 2");
  EXPECT_INPUT_ERROR(FromYaml("{type: csv, file: does_not_exist.csv}", dir), "path.file");
}

TEST(PathConfig, BadInputNamesTheField) {
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0], radius: 0}"), "path.radius = 0");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0], radius: -2}"), "path.radius = -2");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0]}"), "path.radius");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,.nan,0], radius: 5}"), "path.center");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0], radius: abc}"), "path.radius");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0], radius: 3}"), "path.center");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0], radius: 3, normal: [0,0,0]}"),
                     "path.normal");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0], start: [1,0,1]}"), "path.start");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0], radius: 2, start: [1,0,0]}"),
                     "path.radius");
  EXPECT_INPUT_ERROR(FromYaml("{type: circel, center: [0,0,0], radius: 3}"),
                     "path.type = 'circel'");
  EXPECT_INPUT_ERROR(FromYaml("{center: [0,0,0], radius: 3}"), "path.type");
  EXPECT_INPUT_ERROR(FromYaml("{type: circle, center: [0,0,0], radius: 3, sweep: 1}"),
                     "path.sweep: unknown key");
  EXPECT_INPUT_ERROR(FromYaml("{type: arc, center: [0,0,0], radius: 3, sweep: 7}"),
                     "path.sweep = 7");
  EXPECT_INPUT_ERROR(FromYaml("{type: line, start: [1,1,1], end: [1,1,1]}"), "path.end");
  EXPECT_INPUT_ERROR(FromYaml("{type: line, start: [1,1,1]}"), "path.end");
  EXPECT_INPUT_ERROR(FromYaml("{type: helix, center: [0,0,0], radius: 3, turns: 0}"),
                     "path.turns = 0");
  EXPECT_INPUT_ERROR(FromYaml("{type: polyline, waypoints: [[0,0,0]], blend_radius: 1}"),
                     "path.waypoints");
  EXPECT_INPUT_ERROR(FromYaml("{type: spline, waypoints: [[0,0,0]]}"), "path.waypoints");
  EXPECT_INPUT_ERROR(
      FromYaml("{type: polyline, waypoints: [[0,0,0],[10,0,0],[10,10,0]], blend_radius: 20}"),
      "path.blend_radius = 20: too big");
  EXPECT_INPUT_ERROR(
      FromYaml("{type: polyline, waypoints: [[0,0,0],[10,0,0],[10,10,0]], blend_radius: 0}"),
      "path.blend_radius = 0");
  EXPECT_INPUT_ERROR(
      FromYaml("{type: polyline, waypoints: [[0,0,0],[10,0,0],[0,0,0]], blend_radius: 1}"),
      "path.waypoints[1]");
  EXPECT_INPUT_ERROR(
      FromYaml("{type: polyline, waypoints: [[0,0,0],[10,0,0],[10,0,0]], blend_radius: 1}"),
      "path.waypoints[2]");
  EXPECT_INPUT_ERROR(ParsePathConfig("type: [circle"), "path: malformed YAML");
}

}  // namespace
}  // namespace sotp::recipes
