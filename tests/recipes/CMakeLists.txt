# Tests of the recipe layer. The geometry tests need only sotp::recipes_geometry.
if(TARGET sotp::recipes_geometry)
  add_executable(recipes_geometry_test
    path_test.cc
    path_config_test.cc
    orientation_test.cc
    servo_test.cc
  )
  target_link_libraries(recipes_geometry_test PRIVATE sotp::recipes_geometry GTest::gtest_main)
  sotp_target_defaults(recipes_geometry_test)
  target_compile_definitions(recipes_geometry_test PRIVATE
    SOTP_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(recipes_geometry_test PROPERTIES LABELS recipes)
endif()

# The plotting script, on a tiny synthetic output directory, with Debian's python (numpy+matplotlib).
if(EXISTS /usr/bin/python3)
  add_test(NAME recipes_plot_plan
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.sh /usr/bin/python3
            ${PROJECT_SOURCE_DIR}/recipes/plots/plot_plan.py ${CMAKE_CURRENT_BINARY_DIR}/plot_test)
  set_tests_properties(recipes_plot_plan PROPERTIES LABELS recipes)
endif()

# The execution check: servo-rate deviation and limit ratios, tracking simulation, input checks.
if(TARGET sotp_recipes AND TARGET sotp::models)
  add_executable(recipes_execution_test execution_test.cc)
  target_link_libraries(recipes_execution_test PRIVATE sotp_recipes sotp::models GTest::gtest_main)
  sotp_target_defaults(recipes_execution_test)
  gtest_discover_tests(recipes_execution_test PROPERTIES LABELS recipes TIMEOUT 60)
endif()

# `sotp plan`: the built binary on the paper's circle and on bad input (plan_cli_test.cc), and
# every example config end to end. The polyline (~200 key nodes; 8 s idle, 36 s on a loaded
# machine) carries the label "slow".
if(TARGET sotp)
  find_package(nlohmann_json REQUIRED)
  add_executable(plan_cli_test plan_cli_test.cc)
  target_link_libraries(plan_cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
  target_include_directories(plan_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(plan_cli_test PRIVATE
    SOTP_CLI_PATH="$<TARGET_FILE:sotp>"
    SOTP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOTP_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}/plan_cli")
  add_dependencies(plan_cli_test sotp)
  sotp_target_defaults(plan_cli_test)
  # 300 s: under the sanitizers (make sanitize) the longest cases take up to 100 s (Release: 18 s).
  gtest_discover_tests(plan_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "recipes;cli"
                       TIMEOUT 300)
  foreach(example rocr6_circle rocr6_circle_smooth rocr6_line rocr6_csv rocr6_helix rocr6_polyline)
    add_test(NAME plan_example_${example}
      COMMAND sotp plan ${PROJECT_SOURCE_DIR}/examples/${example}.yaml --no-plots
              --out ${CMAKE_CURRENT_BINARY_DIR}/plan_examples/${example})
    set_tests_properties(plan_example_${example} PROPERTIES LABELS "recipes;examples" TIMEOUT 300)
  endforeach()
  set_tests_properties(plan_example_rocr6_polyline PROPERTIES
                       LABELS "recipes;examples;slow")
endif()

# Issue 5's acceptance tests of the SOTP recipe through the library API: PP with refinement on the
# paper's circle, reduced TP with limits and the execution check, the one-joint closed form, full
# vs reduced TP, bad input and the baselines.
if(TARGET sotp_recipes AND TARGET sotp::models)
  add_executable(sotp_recipe_test sotp_recipe_test.cc)
  target_link_libraries(sotp_recipe_test PRIVATE sotp_recipes sotp::models GTest::gtest_main)
  sotp_target_defaults(sotp_recipe_test)
  # 300 s: OneJointFullFormulationWithMoreIntervals takes 27 s in Release and ran past 120 s under
  # the sanitizers.
  gtest_discover_tests(sotp_recipe_test PROPERTIES LABELS recipes TIMEOUT 300)
endif()

# The full TP's dynamics residual: its exact structure-exploiting Jacobian and Hessian against
# nested-Jet AD of models::rnea and against central differences (internal header tp_functions.h).
if(TARGET sotp_recipes AND TARGET sotp::models)
  add_executable(dynamics_residual_test dynamics_residual_test.cc)
  target_link_libraries(dynamics_residual_test PRIVATE sotp_recipes sotp::models GTest::gtest_main)
  target_include_directories(dynamics_residual_test PRIVATE ${PROJECT_SOURCE_DIR}/recipes/src/sotp)
  sotp_target_defaults(dynamics_residual_test)
  gtest_discover_tests(dynamics_residual_test PROPERTIES LABELS recipes TIMEOUT 60)
endif()

# The convex TP's row selection (internal header limit_polygon.h) on hand-made polygons.
if(TARGET sotp_recipes)
  add_executable(limit_polygon_test limit_polygon_test.cc)
  target_link_libraries(limit_polygon_test PRIVATE sotp_recipes GTest::gtest_main)
  target_include_directories(limit_polygon_test PRIVATE ${PROJECT_SOURCE_DIR}/recipes/src/sotp)
  sotp_target_defaults(limit_polygon_test)
  gtest_discover_tests(limit_polygon_test PROPERTIES LABELS recipes)
endif()

# The jerk limit's C2 joint path and rest-segment shape (internal headers tp_common.h,
# convex_segment.h) against closed forms.
if(TARGET sotp_recipes)
  add_executable(jerk_path_test jerk_path_test.cc)
  target_link_libraries(jerk_path_test PRIVATE sotp_recipes GTest::gtest_main)
  target_include_directories(jerk_path_test PRIVATE ${PROJECT_SOURCE_DIR}/recipes/src/sotp)
  sotp_target_defaults(jerk_path_test)
  gtest_discover_tests(jerk_path_test PROPERTIES LABELS recipes)
endif()

# Path planning: closed-form pose derivatives against AD, the PP error estimate and refinement,
# and the baseline's error at the PP's points (internal headers of recipes/src/sotp).
if(TARGET sotp_recipes AND TARGET sotp::models)
  add_executable(path_planning_test path_planning_test.cc)
  target_link_libraries(path_planning_test PRIVATE sotp_recipes sotp::models GTest::gtest_main)
  target_include_directories(path_planning_test PRIVATE ${PROJECT_SOURCE_DIR}/recipes/src/sotp)
  sotp_target_defaults(path_planning_test)
  gtest_discover_tests(path_planning_test PROPERTIES LABELS recipes TIMEOUT 120)
endif()
