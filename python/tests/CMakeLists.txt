# The pytest suite, run by ctest with the build's interpreter on the freshly built package, one
# ctest per file so that they run in parallel. pytest exits 5 (a failure) when a file collects
# no test; `python.collect` also fails when the whole suite collects fewer than the tests listed
# here expect (a file that stopped being collected, a parametrization that went empty).
set(SOTP_PYTEST_ENV
    PYTHONPATH=${SOTP_PYTHON_DIR}
    SOTP_CLI=$<TARGET_FILE:sotp>
    SOTP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    $<$<TARGET_EXISTS:sotp_rocr6>:SOTP_ROCR6_PLUGIN=$<TARGET_FILE:sotp_rocr6>>
    PYTHONDONTWRITEBYTECODE=1
    ${SOTP_PYTHON_SANITIZE_ENV})
set(SOTP_PYTEST_MIN_TESTS 64)
foreach(name model plan solve problem interrupt examples)
  add_test(NAME python.pytest.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest.${name} PROPERTIES ENVIRONMENT "${SOTP_PYTEST_ENV}"
                       TIMEOUT 300)
endforeach()
add_test(NAME python.collect
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_collected.py
                 ${CMAKE_CURRENT_SOURCE_DIR} ${SOTP_PYTEST_MIN_TESTS}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.collect PROPERTIES ENVIRONMENT "${SOTP_PYTEST_ENV}" TIMEOUT 120)
