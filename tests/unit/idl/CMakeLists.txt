# Fixtures for the topic types (a distinctive sample of each, a field-by-field comparison), shared
# with the integration tests of the mesh runtime and of pmesh-topic.
add_library(pmesh_topic_samples STATIC topic_samples.cc)
target_link_libraries(pmesh_topic_samples PUBLIC pmesh_runtime pmesh_test_headers GTest::gtest)

pmesh_add_unit_test(idl_json_test
  SOURCES json_round_trip_test.cc json_errors_test.cc base64_test.cc field_list_test.cc
          json_limits_test.cc
  LIBS pmesh_json pmesh_topic_samples)

pmesh_add_unit_test(idl_data_files_test
  SOURCES data_files_test.cc
  LIBS pmesh_service)

pmesh_add_unit_test(idl_qos_test
  SOURCES qos_override_test.cc qos_limits_test.cc
  LIBS pmesh_runtime)

pmesh_add_unit_test(pmesh_topic_tool_test
  SOURCES rate_meter_test.cc tool_qos_test.cc
  LIBS pmesh_topic_tool)

# The JSON tests again under valgrind: decoding (also decoding that fails half-way) must free every
# sequence it allocated. No DDS in them, so no suppressions.
find_program(PMESH_VALGRIND valgrind)
# valgrind cannot run sanitizer builds; those have ASan/UBSan instead.
if(PMESH_VALGRIND AND NOT PMESH_SANITIZE)
  add_test(NAME idl_json_leak_check
           COMMAND ${PMESH_VALGRIND} --leak-check=full --errors-for-leak-kinds=definite,indirect,possible
                   --error-exitcode=1 --quiet $<TARGET_FILE:idl_json_test>)
  set_tests_properties(idl_json_leak_check PROPERTIES LABELS "unit;valgrind" TIMEOUT 120)
endif()

pmesh_add_unit_test(idl_event_loop_test
  SOURCES event_loop_test.cc
  LIBS pmesh_service_loop)
