// sotp.plan: the `sotp plan` pipeline (apps/cli/plan_run.h) from Python, on the same validated
// setup (apps/cli/plan_config.h) and writing the same files (apps/cli/plan_output.h).
#include <pybind11/stl.h>

#include <chrono>
#include <memory>

#include "cli/budget.h"
#include "cli/config.h"
#include "cli/output.h"
#include "cli/plan_config.h"
#include "cli/plan_output.h"
#include "cli/plan_run.h"
#include "common.h"

namespace sotp::python {
namespace {

// The setup and the run that points at it, kept together.
struct PlanOutcome {
  cli::PlanSetup setup;
  cli::PlanRun run;
};

std::shared_ptr<PlanOutcome> Plan(const std::string& source, bool is_path,
                                  const std::vector<std::string>& sets, py::object log) {
  const auto start = std::chrono::steady_clock::now();
  const cli::Config cfg =
      is_path ? cli::Config::Load(source, sets) : cli::Config::Parse(source, sets);
  auto out = std::make_shared<PlanOutcome>();
  out->setup = cli::LoadPlanSetup(cfg, is_path ? source : std::string("<dict>"));
  const double budget = cli::LoadTimeBudget(cfg);
  Interrupt interrupt;
  const auto stop = [&interrupt] { return interrupt.Check(); };
  out->setup.pp.solver_options.stop_requested = stop;
  out->setup.tp.solver_options.stop_requested = stop;
  {
    LineStream stream(std::move(log), &interrupt);
    py::gil_scoped_release release;
    out->run = cli::RunPlan(out->setup, stream, start, budget);
  }
  interrupt.RaiseIfPending();
  // The hook refers to this frame's Interrupt: drop it so that nothing can call it later.
  out->setup.pp.solver_options.stop_requested = nullptr;
  out->setup.tp.solver_options.stop_requested = nullptr;
  return out;
}

// A dict of named arrays.
py::dict Arrays(std::initializer_list<std::pair<const char*, py::object>> items) {
  py::dict d;
  for (const auto& [name, value] : items) d[name] = value;
  return d;
}

py::dict Trajectory(const recipes::PlannedTrajectory& t) {
  return Arrays({{"t", ToNumpy(t.t)},
                 {"s", ToNumpy(t.s)},
                 {"q", ToNumpy(t.q)},
                 {"qd", ToNumpy(t.qd)},
                 {"tau", ToNumpy(t.tau)}});
}

py::dict Servo(const recipes::ExecutionReport& r) {
  return Arrays({{"t", ToNumpy(r.servo.t)},
                 {"q", ToNumpy(r.servo.q)},
                 {"qd", ToNumpy(r.servo.qd)},
                 {"qdd", ToNumpy(r.servo.qdd)},
                 {"tau", ToNumpy(r.servo_tau)},
                 {"deviation_mm", ToNumpy(r.servo_deviation_mm)},
                 {"s_mm", ToNumpy(r.servo_s_mm)},
                 {"tool_speed_mm_s", ToNumpy(r.servo_tool_speed_mm_s)}});
}

py::dict Simulation(const recipes::ExecutionReport& r) {
  return Arrays({{"t", ToNumpy(r.sim_t)},
                 {"q", ToNumpy(r.sim_q)},
                 {"tau", ToNumpy(r.sim_tau)},
                 {"deviation_mm", ToNumpy(r.sim_deviation_mm)},
                 {"tracking_error_mm", ToNumpy(r.sim_tracking_error_mm)}});
}

}  // namespace

void BindPlan(py::module_& m) {
  py::class_<PlanOutcome, std::shared_ptr<PlanOutcome>>(
      m, "PlanOutcome", "A finished plan (wrapped by sotp.PlanResult).")
      .def_property_readonly("status", [](const PlanOutcome& o) { return o.run.status; })
      .def_property_readonly("message", [](const PlanOutcome& o) { return o.run.message; })
      .def_property_readonly("summary_json",
                             [](const PlanOutcome& o) { return cli::PlanSummaryJson(o.run); })
      .def_property_readonly("key_s",
                             [](const PlanOutcome& o) {
                               const Eigen::VectorXd s = Eigen::Map<const Eigen::VectorXd>(
                                   o.run.pp.key_s.data(),
                                   static_cast<Eigen::Index>(o.run.pp.key_s.size()));
                               return ToNumpy(s);
                             })
      .def_property_readonly("key_q", [](const PlanOutcome& o) { return ToNumpy(o.run.pp.key_q); })
      .def_property_readonly("trajectory",
                             [](const PlanOutcome& o) -> py::object {
                               if (!o.run.tp) return py::none();
                               return Trajectory(o.run.tp->trajectory);
                             })
      .def_property_readonly("servo",
                             [](const PlanOutcome& o) -> py::object {
                               if (!o.run.execution) return py::none();
                               return Servo(*o.run.execution);
                             })
      .def_property_readonly("simulation",
                             [](const PlanOutcome& o) -> py::object {
                               if (!o.run.execution || !o.run.execution->simulated)
                                 return py::none();
                               return Simulation(*o.run.execution);
                             })
      .def_property_readonly("model",
                             [](const PlanOutcome& o) {
                               return std::const_pointer_cast<models::RobotModel>(o.setup.model);
                             })
      .def(
          "save",
          [](const PlanOutcome& o, const std::string& dir) {
            return cli::WritePlanOutputs(cli::OutputDir(dir), o.run);
          },
          py::arg("dir"));
  m.def("_plan", &Plan, py::arg("source"), py::arg("is_path"), py::arg("sets"), py::arg("log"),
        "Runs the plan of a YAML file (is_path) or YAML text; lines of progress go to log(line).");
}

}  // namespace sotp::python
