# The avoidance benchmark (issue 18): its CI preset end to end through the experiment runner
# (`experiment avoid --preset ci`: a corridor and an office world, the published and the
# goal-seeking controller, short sonar-only runs of the whole mesh), whose --check fails unless
# every run ended ok with figures computed and consistent and every output file written.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the avoid_benchmark_ci test is not registered")
  return()
endif()
get_property(_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR _next "${_domain} + 1")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${_next})
add_test(NAME avoid_benchmark_ci
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/deploy/experiments/run_experiment.py
                 avoid --preset ci --fresh --out ${PROJECT_BINARY_DIR}/tests/avoid_benchmark_ci
                 --domains ${_domain}-${_domain})
set_tests_properties(avoid_benchmark_ci PROPERTIES
  LABELS "integration;experiments"
  TIMEOUT 400
  ENVIRONMENT "PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin;PMESH_BUILD_DIR=${PROJECT_BINARY_DIR}")

# The regression preset: the goal-seeking controller in each kept world where a failure was found
# and fixed (deploy/experiments/presets/avoid-regression/README.md); --check with every goal
# reached.
get_property(_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR _next "${_domain} + 1")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${_next})
add_test(NAME avoid_regression
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/deploy/experiments/run_experiment.py
                 avoid --preset regression --fresh
                 --out ${PROJECT_BINARY_DIR}/tests/avoid_regression --domains ${_domain}-${_domain})
set_tests_properties(avoid_regression PROPERTIES
  LABELS "integration;experiments"
  TIMEOUT 300
  ENVIRONMENT "PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin;PMESH_BUILD_DIR=${PROJECT_BINARY_DIR}")

# The regression-safety preset: the published controller with --turn-clearance --back-off in each
# scene kept under presets/avoid-regression/safety/, where it collided without them; --check with
# no static collision.
get_property(_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR _next "${_domain} + 1")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${_next})
add_test(NAME avoid_regression_safety
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/deploy/experiments/run_experiment.py
                 avoid --preset regression-safety --fresh
                 --out ${PROJECT_BINARY_DIR}/tests/avoid_regression_safety
                 --domains ${_domain}-${_domain})
set_tests_properties(avoid_regression_safety PROPERTIES
  LABELS "integration;experiments"
  TIMEOUT 300
  ENVIRONMENT "PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin;PMESH_BUILD_DIR=${PROJECT_BINARY_DIR}")
