# Shared by the integration tests: the test's DDS domain, and child processes that are always
# cleaned up.
add_library(pmesh_test_support test_environment.cc child_process.cc)
target_link_libraries(pmesh_test_support PUBLIC pmesh_runtime pmesh_test_headers)
target_compile_definitions(pmesh_test_support PRIVATE PMESH_BINARY_DIR="${PROJECT_BINARY_DIR}")
