cmake_minimum_required(VERSION 3.25)
project(pioneer_mesh VERSION 0.1.0 DESCRIPTION "Pioneer 3-AT obstacle avoidance as a mesh of Cyclone DDS services"
        LANGUAGES C CXX)

# Release unless told otherwise: the simulator, stereo matcher and benchmarks are judged on speed.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PmeshCompilerOptions)
include(PmeshDependencies)
include(PmeshTesting)
include(PmeshModules)
include(PmeshInstall)

enable_testing()

add_subdirectory(idl)
add_subdirectory(services)
add_subdirectory(sim_ode)
add_subdirectory(dashboard)
add_subdirectory(deploy/experiments/probe)
add_subdirectory(tests)

pmesh_check_module_graph()
