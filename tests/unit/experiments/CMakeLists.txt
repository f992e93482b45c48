pmesh_add_unit_test(probe_metrics_test
  SOURCES link_stats_test.cc run_metrics_test.cc
  LIBS pmesh_probe_core)

# The experiment runner's own logic (deploy/experiments, Python): configs, Cyclone files,
# profiles, the loss check, the CSV, the smoke checks; no mesh, no DDS.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME experiments_runner_test
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}
                   -p "test_*.py" -v)
  set_tests_properties(experiments_runner_test PROPERTIES LABELS "unit;experiments" TIMEOUT 60
    ENVIRONMENT "PMESH_EXPERIMENTS_DIR=${PROJECT_SOURCE_DIR}/deploy/experiments")
endif()
