# pmesh-topic's JSON decoding as a libFuzzer target in a project of its own, so that a normal
# (GCC) build can still build and run it with clang: configured by ../run_fuzzer.cmake with
# -DCMAKE_CXX_COMPILER=clang++ -DPMESH_ROOT=<source tree>. The topic types are generated here
# again with idlc; Cyclone itself is linked as installed (it only allocates and frees).
cmake_minimum_required(VERSION 3.25)
project(pmesh_json_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the JSON fuzzer needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(CycloneDDS REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB idl_files ${PMESH_ROOT}/idl/types/*.idl)
idlc_generate(TARGET fuzz_types FILES ${idl_files} INCLUDES ${PMESH_ROOT}/idl/types
              DEFAULT_EXTENSIBILITY appendable)
set(FLAGS -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
add_executable(json_decode_fuzzer ${PMESH_ROOT}/idl/json/fuzz/json_decode_fuzz.cc
               ${PMESH_ROOT}/idl/json/topic_json.cc ${PMESH_ROOT}/idl/json/json_limits.cc
               ${PMESH_ROOT}/idl/json/base64.cc)
target_include_directories(json_decode_fuzzer PRIVATE ${PMESH_ROOT})
target_compile_options(json_decode_fuzzer PRIVATE ${FLAGS})
target_link_options(json_decode_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(json_decode_fuzzer PRIVATE fuzz_types CycloneDDS::ddsc nlohmann_json::nlohmann_json)
