# The ARCOS codec's libFuzzer targets as a project of their own, so that a normal (GCC) build can
# still build and run them with clang: configured by ../run_fuzzers.cmake with
# -DCMAKE_CXX_COMPILER=clang++ -DPMESH_ROOT=<source tree>.
cmake_minimum_required(VERSION 3.25)
project(pmesh_arcos_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the ARCOS fuzzers need clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()
set(ARCOS ${PMESH_ROOT}/services/arcos)
set(FLAGS -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
# The codec once, instrumented, shared by both fuzzers.
add_library(arcos_fuzz_codec OBJECT ${ARCOS}/packet.cc ${ARCOS}/packet_parser.cc ${ARCOS}/command.cc
                                    ${ARCOS}/sip.cc)
target_include_directories(arcos_fuzz_codec PUBLIC ${PMESH_ROOT})
target_compile_options(arcos_fuzz_codec PUBLIC ${FLAGS})
foreach(target parser sip)
  add_executable(arcos_${target}_fuzzer ${ARCOS}/fuzz/${target}_fuzz.cc $<TARGET_OBJECTS:arcos_fuzz_codec>)
  target_link_libraries(arcos_${target}_fuzzer PRIVATE arcos_fuzz_codec)
  target_link_options(arcos_${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
