// SolverOptions, SolverOptionsFromMap, the registry, and option validation of each backend.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "internal/backends.h"
#include "sotp/core/errors.h"
#include "sotp/solvers/registry.h"
#include "test_problems.h"

namespace sotp::testing {
namespace {

// Runs `f`, expects an InputError, and returns its message.
template <typename F>
std::string InputErrorMessage(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(SolverOptions, DefaultsAreValid) { EXPECT_EQ(SolverOptions{}.Validate(), ""); }

TEST(SolverOptions, ValidateNamesTheField) {
  SolverOptions o;
  o.tolerance = -1.0;
  EXPECT_TRUE(Contains(o.Validate(), "tolerance"));
  o = SolverOptions{};
  o.max_iterations = -3;
  EXPECT_TRUE(Contains(o.Validate(), "max_iterations"));
  o = SolverOptions{};
  o.constraint_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(Contains(o.Validate(), "constraint_tolerance"));
  o = SolverOptions{};
  o.max_wall_time_s = 0.0;
  EXPECT_TRUE(Contains(o.Validate(), "max_wall_time_s"));
  o = SolverOptions{};
  o.verbosity = -1;
  EXPECT_TRUE(Contains(o.Validate(), "verbosity"));
}

TEST(SolverOptions, FromMapSetsFieldsAndForwardsTheRest) {
  const SolverOptions o = SolverOptionsFromMap({{"max_iterations", "50"},
                                                {"tolerance", "1e-6"},
                                                {"constraint_tolerance", " 1e-7 "},
                                                {"verbosity", "1"},
                                                {"hessian", "limited-memory"},
                                                {"max_wall_time_s", "inf"},
                                                {"mu_strategy", "adaptive"}});
  EXPECT_EQ(o.max_iterations, 50);
  EXPECT_DOUBLE_EQ(o.tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(o.constraint_tolerance, 1e-7);
  EXPECT_EQ(o.verbosity, 1);
  EXPECT_EQ(o.hessian, SolverOptions::Hessian::kLimitedMemory);
  EXPECT_TRUE(std::isinf(o.max_wall_time_s));
  ASSERT_EQ(o.backend_options.size(), 1u);
  EXPECT_EQ(o.backend_options[0].first, "mu_strategy");
  EXPECT_EQ(o.backend_options[0].second, "adaptive");
  EXPECT_DOUBLE_EQ(SolverOptionsFromMap({{"max_wall_time_s", "2.5"}}).max_wall_time_s, 2.5);
}

TEST(SolverOptions, FromMapRejectsBadValuesNamingKeyAndValue) {
  for (const auto& entry :
       std::vector<std::pair<std::string, std::string>>{{"max_iterations", "abc"},
                                                        {"max_iterations", "-1"},
                                                        {"max_iterations", "1.5"},
                                                        {"tolerance", "0"},
                                                        {"tolerance", "x1e-3"},
                                                        {"constraint_tolerance", "nan"},
                                                        {"verbosity", "loud"},
                                                        {"hessian", "bfgs"},
                                                        {"max_wall_time_s", "-2"}}) {
    const std::string &key = entry.first, &value = entry.second;
    const std::string m = InputErrorMessage([&] { SolverOptionsFromMap({entry}); });
    EXPECT_TRUE(Contains(m, key)) << m;
    EXPECT_TRUE(Contains(m, value)) << m;
  }
}

TEST(SolverOptions, EnumsRoundTripThroughStrings) {
  for (SolveStatus s :
       {SolveStatus::kSolved, SolveStatus::kAcceptable, SolveStatus::kMaxIterations,
        SolveStatus::kMaxTime, SolveStatus::kInfeasible, SolveStatus::kEvaluationError,
        SolveStatus::kFailed, SolveStatus::kNotAvailable}) {
    SolveStatus parsed = SolveStatus::kFailed;
    ASSERT_TRUE(ParseSolveStatus(ToString(s), &parsed)) << ToString(s);
    EXPECT_EQ(parsed, s);
  }
  SolveStatus unused;
  EXPECT_FALSE(ParseSolveStatus("great", &unused));
  SolverOptions::Hessian h = SolverOptions::Hessian::kExact;
  ASSERT_TRUE(ParseHessian(ToString(SolverOptions::Hessian::kLimitedMemory), &h));
  EXPECT_EQ(h, SolverOptions::Hessian::kLimitedMemory);
}

TEST(Registry, KnowsEveryName) {
  const std::vector<std::string> names = SolverNames();
  EXPECT_EQ(names, (std::vector<std::string>{"ipopt", "ipopt-lbfgs", "nlopt-slsqp", "nlopt-auglag",
                                             "nlopt-mma", "nlopt-ccsaq"}));
  for (const std::string& n : names) {
    EXPECT_EQ(MakeSolver(n)->name(), n);
    EXPECT_FALSE(SolverDescription(n).empty()) << n;
  }
  EXPECT_FALSE(MakeSolver("nlopt-mma")->handles_equality_constraints());
  EXPECT_FALSE(MakeSolver("nlopt-ccsaq")->handles_equality_constraints());
  EXPECT_TRUE(MakeSolver("nlopt-auglag")->handles_equality_constraints());
  EXPECT_THROW(SolverDescription("snopt"), InputError);
#ifdef SOTP_TEST_HAVE_IPOPT
  EXPECT_TRUE(MakeSolver("ipopt")->available());
#endif
#ifdef SOTP_TEST_HAVE_NLOPT
  EXPECT_TRUE(MakeSolver("nlopt-slsqp")->available());
#endif
}

TEST(Registry, UnknownNameListsTheKnownOnes) {
  const std::string m = InputErrorMessage([] { MakeSolver("snopt"); });
  EXPECT_TRUE(Contains(m, "snopt")) << m;
  EXPECT_TRUE(Contains(m, "ipopt")) << m;
  EXPECT_TRUE(Contains(m, "nlopt-slsqp")) << m;
}

TEST(Registry, UnavailableBackendReportsInsteadOfFailing) {
  // The object MakeSolver returns for a backend compiled out.
  auto solver = internal::MakeUnavailableSolver("ipopt", "not built (test)");
  EXPECT_FALSE(solver->available());
  std::unique_ptr<Nlp> nlp = MakeHs071();
  const SolveResult r = solver->Solve(*nlp, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::kNotAvailable);
  EXPECT_EQ(r.message, "not built (test)");
  EXPECT_FALSE(r.success());
}

TEST(Registry, CompiledOutBackendsSayNotAvailable) {
  // A no-op in a build with every backend; the real check in one built with them switched off.
  for (const std::string& name : SolverNames()) {
    std::unique_ptr<NlpSolver> solver = MakeSolver(name);
    if (solver->available()) continue;
    std::unique_ptr<Nlp> nlp = MakeHs071();
    const SolveResult r = solver->Solve(*nlp, SolverOptions{});
    EXPECT_EQ(r.status, SolveStatus::kNotAvailable);
    EXPECT_NE(r.message.find("not available"), std::string::npos) << r.message;
    EXPECT_EQ(r.solver, name);
  }
}

// SolverOptions::stop_requested (the Python bindings' Ctrl-C): every backend polls it and stops
// with kFailed and a message saying so, after as many polls as it was allowed.
TEST(Registry, StopRequestedStopsEveryBackend) {
  for (const std::string& name : AvailableSolverNames()) {
    if (!MakeSolver(name)->handles_equality_constraints()) continue;  // HS071 has one
    std::unique_ptr<Nlp> nlp = MakeHs071();
    SolverOptions o;
    int polls = 0;
    o.stop_requested = [&polls] { return ++polls >= 3; };
    const SolveResult r = MakeSolver(name)->Solve(*nlp, o);
    EXPECT_EQ(r.status, SolveStatus::kFailed) << name << ": " << r.message;
    EXPECT_TRUE(Contains(r.message, "stopped by the caller")) << name << ": " << r.message;
    EXPECT_EQ(polls, 3) << name;
    // Without the hook the same problem solves.
    std::unique_ptr<Nlp> again = MakeHs071();
    EXPECT_TRUE(MakeSolver(name)->Solve(*again, SolverOptions{}).success()) << name;
  }
}

TEST(Registry, CommonFieldsAreValidatedBeforeTheBackend) {
  SolverOptions o;
  o.tolerance = 0.0;
  for (const std::string& name : AvailableSolverNames()) {
    const std::string m = InputErrorMessage([&] { MakeSolver(name)->ValidateOptions(o); });
    EXPECT_TRUE(Contains(m, "tolerance")) << m;
  }
}

#ifdef SOTP_TEST_HAVE_IPOPT
TEST(IpoptOptions, AcceptsRegisteredOptionsOfEveryType) {
  SolverOptions o;
  o.backend_options = {{"mu_strategy", "adaptive"},    // string
                       {"acceptable_tol", "1e-5"},     // number
                       {"max_cpu_time", "100"},        // number with a strict lower bound
                       {"acceptable_iter", "10"},      // integer
                       {"linear_solver", "mumps"},     // the built-in linear solver
                       {"output_file", "/dev/null"}};  // free-form string
  EXPECT_NO_THROW(MakeSolver("ipopt")->ValidateOptions(o));
}

TEST(IpoptOptions, RejectsUnknownKeysAndBadValuesNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"mu_stratgy", "adaptive"},  // unknown key
      {"mu_strategy", "fast"},     // not a valid setting
      {"tol", "small"},            // not a number
      {"tol", "-1"},               // out of range
      {"max_iter", "ten"},         // not an integer
      {"max_iter", "2.5"},         // not an integer either
      {"print_level", "99"},       // out of range
  };
  for (const auto& kv : bad) {
    SolverOptions o;
    o.backend_options = {kv};
    const std::string m = InputErrorMessage([&] { MakeSolver("ipopt")->ValidateOptions(o); });
    EXPECT_TRUE(Contains(m, kv.first)) << m;
    EXPECT_TRUE(Contains(m, kv.second)) << m;
  }
}

TEST(IpoptOptions, RejectsSolversThatAreNotBuiltIn) {
  for (const char* solver : {"ma27", "ma57", "ma77", "ma86", "ma97", "pardiso", "wsmp", "MA57"}) {
    SolverOptions o;
    o.backend_options = {{"linear_solver", solver}};
    const std::string m = InputErrorMessage([&] { MakeSolver("ipopt")->ValidateOptions(o); });
    EXPECT_TRUE(Contains(m, "linear_solver")) << m;
    EXPECT_TRUE(Contains(m, solver)) << m;
    EXPECT_TRUE(Contains(m, "MUMPS")) << m;
  }
  for (const auto& kv : std::vector<std::pair<std::string, std::string>>{
           {"linear_system_scaling", "mc19"},
           {"nlp_scaling_method", "equilibration-based"},
           {"dependency_detector", "ma28"},
           {"option_file_name", "ipopt.opt"}}) {  // a file would bypass these checks
    SolverOptions o;
    o.backend_options = {kv};
    const std::string m = InputErrorMessage([&] { MakeSolver("ipopt")->ValidateOptions(o); });
    EXPECT_TRUE(Contains(m, kv.first)) << m;
  }
}

TEST(IpoptOptions, SolveValidatesToo) {
  std::unique_ptr<Nlp> nlp = MakeHs071();
  SolverOptions o;
  o.backend_options = {{"no_such_option", "1"}};
  const std::string m = InputErrorMessage([&] { MakeSolver("ipopt")->Solve(*nlp, o); });
  EXPECT_TRUE(Contains(m, "no_such_option")) << m;
}
#endif

#ifdef SOTP_TEST_HAVE_NLOPT
TEST(SlsqpOptions, AcceptsItsStoppingCriteria) {
  SolverOptions o;
  o.backend_options = {{"ftol_rel", "1e-10"},
                       {"xtol_abs", "0"},
                       {"maxeval", "100"},
                       {"maxtime", "5"},
                       {"stopval", "-1e30"}};
  EXPECT_NO_THROW(MakeSolver("nlopt-slsqp")->ValidateOptions(o));
}

TEST(SlsqpOptions, RejectsUnknownKeysAndBadValues) {
  for (const auto& kv :
       std::vector<std::pair<std::string, std::string>>{{"mu_strategy", "adaptive"},
                                                        {"ftol_rel", "tiny"},
                                                        {"ftol_rel", "-1"},
                                                        {"maxeval", "1.5"},
                                                        {"maxtime", "0"}}) {
    SolverOptions o;
    o.backend_options = {kv};
    const std::string m = InputErrorMessage([&] { MakeSolver("nlopt-slsqp")->ValidateOptions(o); });
    EXPECT_TRUE(Contains(m, kv.first)) << m;
    EXPECT_TRUE(Contains(m, kv.second)) << m;
  }
}
#endif

}  // namespace
}  // namespace sotp::testing
