pmesh_add_integration_test(mesh_runtime_test
  SOURCES qos_behaviour_test.cc all_types_round_trip_test.cc executor_test.cc
  LIBS pmesh_runtime pmesh_service pmesh_json pmesh_topic_samples)
add_dependencies(mesh_runtime_test pmesh-topic)

# The leak check: a small workout of the runtime under valgrind. Leaks (definite, indirect,
# possible) and memory errors fail it; memory Cyclone still holds at exit (still reachable) is not
# an error. cyclone.supp suppresses one uninitialised-value report inside Cyclone itself (see it).
add_executable(mesh_runtime_leak_check leak_check_main.cc)
target_link_libraries(mesh_runtime_leak_check PRIVATE pmesh_runtime pmesh_json)
set_target_properties(mesh_runtime_leak_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
find_program(PMESH_VALGRIND valgrind)
# valgrind cannot run sanitizer builds; those have ASan/UBSan instead.
if(PMESH_VALGRIND AND NOT PMESH_SANITIZE)
  # A DDS domain of its own, from the same counter the test functions use.
  get_property(leak_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
  math(EXPR next_domain "${leak_domain} + 1")
  set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${next_domain})
  add_test(NAME mesh_runtime_leak_check
           COMMAND ${PMESH_VALGRIND} --leak-check=full --errors-for-leak-kinds=definite,indirect,possible
                   --error-exitcode=1 --quiet
                   --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/cyclone.supp $<TARGET_FILE:mesh_runtime_leak_check>)
  set_tests_properties(mesh_runtime_leak_check PROPERTIES LABELS "integration;valgrind" TIMEOUT 180
                       ENVIRONMENT "PMESH_TEST_DOMAIN=${leak_domain}")
else()
  message(STATUS "valgrind not found, or a sanitizer build: the mesh runtime leak check is not registered")
endif()
