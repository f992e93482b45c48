# deploy/experiments: the qos-loss runner's smoke preset end to end (a handful of short runs of
# the whole mesh under Cyclone's fault injection, through the launcher), with its checks that the
# metrics hang together (deploy/experiments/README.md). Each of its runs gets a DDS domain of
# the test range, like every other test.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the qos_loss_smoke test is not registered")
  return()
endif()
set(_smoke_runs 3)  # the smoke preset's runs, one domain each
get_property(_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR _next "${_domain} + ${_smoke_runs}")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${_next})
add_test(NAME qos_loss_smoke
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/deploy/experiments/run_experiment.py
                 qos-loss --preset smoke --fresh --out ${PROJECT_BINARY_DIR}/tests/qos_loss_smoke
                 --domain-base ${_domain} --domain-count ${_smoke_runs})
set_tests_properties(qos_loss_smoke PROPERTIES
  LABELS "integration;experiments"
  TIMEOUT 300
  ENVIRONMENT "PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin;PMESH_BUILD_DIR=${PROJECT_BINARY_DIR}")

