// sotp.solve for problems named in a config (built-in or plugin): apps/cli/solve_setup.h.
#include "solve_bindings.h"

#include <pybind11/stl.h>

#include <filesystem>

#include "cli/config.h"
#include "cli/output.h"

namespace sotp::python {

std::shared_ptr<SolveOutcome> Solve(const std::string& source, bool is_path,
                                    const std::vector<std::string>& sets, py::object log,
                                    examples::BuiltinProblem* given, Interrupt* interrupt) {
  auto load = [&](const std::vector<std::string>& s) {
    return is_path ? cli::Config::Load(source, s) : cli::Config::Parse(source, s);
  };
  cli::Config cfg = load(sets);
  if (given && !cfg.Has("derivatives")) {
    // A problem written in Python has values only: colored differences by default.
    std::vector<std::string> with_default = sets;
    with_default.push_back("derivatives=fd-colored");
    cfg = load(with_default);
  }
  auto out = std::make_shared<SolveOutcome>();
  const std::filesystem::path base =
      is_path ? std::filesystem::path(source).parent_path() : std::filesystem::path();
  out->setup = cli::LoadSolveSetup(cfg, base, given);
  out->setup.options.solver_options.stop_requested = [interrupt] { return interrupt->Check(); };
  {
    LineStream stream(std::move(log), interrupt);
    out->setup.options.progress = &stream;
    py::gil_scoped_release release;
    out->report = cli::RunSolve(out->setup);
  }
  out->setup.options.progress = nullptr;
  out->setup.options.solver_options.stop_requested = nullptr;
  interrupt->RaiseIfPending();
  return out;
}

namespace {

py::list Phases(const SolveOutcome& o) {
  py::list phases;
  for (const PhaseSolution& ps : o.report.solution.phases) {
    py::dict d;
    d["t"] = ToNumpy(ps.t);
    d["x"] = ToNumpy(Eigen::MatrixXd(ps.x.transpose()));
    d["u"] = ToNumpy(Eigen::MatrixXd(ps.u.transpose()));
    d["p"] = ToNumpy(ps.p);
    d["t0"] = ps.t0;
    d["tf"] = ps.tf;
    phases.append(d);
  }
  return phases;
}

}  // namespace

void BindSolve(py::module_& m) {
  py::class_<SolveOutcome, std::shared_ptr<SolveOutcome>>(
      m, "SolveOutcome", "A finished solve (wrapped by sotp.SolveResult).")
      .def_property_readonly("status",
                             [](const SolveOutcome& o) { return ToString(o.report.result.status); })
      .def_property_readonly("success", [](const SolveOutcome& o) { return o.report.success(); })
      .def_property_readonly("message",
                             [](const SolveOutcome& o) { return o.report.result.message; })
      .def_property_readonly("objective", [](const SolveOutcome& o) { return o.report.objective; })
      .def_property_readonly(
          "summary_json",
          [](const SolveOutcome& o) { return cli::SolveSummaryJson(o.setup, o.report); })
      .def_property_readonly("x", [](const SolveOutcome& o) { return ToNumpy(o.report.x); })
      .def_property_readonly("phases", &Phases)
      .def(
          "save",
          [](const SolveOutcome& o, const std::string& dir) {
            const cli::OutputDir out(dir);
            out.Write("solution.csv", cli::SolutionCsv(o.setup.builtin, o.report.solution));
            out.Write("summary.json", cli::SolveSummaryJson(o.setup, o.report));
            return std::vector<std::string>{"solution.csv", "summary.json"};
          },
          py::arg("dir"));
  m.def(
      "_solve",
      [](const std::string& source, bool is_path, const std::vector<std::string>& sets,
         py::object log) {
        Interrupt interrupt;
        return Solve(source, is_path, sets, std::move(log), nullptr, &interrupt);
      },
      py::arg("source"), py::arg("is_path"), py::arg("sets"), py::arg("log"));
  m.def("problems", &examples::ProblemNames, "Names of the built-in problems.");
}

}  // namespace sotp::python
