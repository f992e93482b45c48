# libFuzzer targets for the ARCOS packet parser and SIP decoder.
#
# -DPMESH_FUZZ=ON (with CMAKE_CXX_COMPILER=clang++) builds them in this build as
# arcos_parser_fuzzer and arcos_sip_fuzzer. Whatever the compiler, when clang++ is on the machine
# the CTest `arcos_fuzz` builds them with clang in a separate tree (standalone/) and runs each
# for a bounded number of inputs under AddressSanitizer and UndefinedBehaviorSanitizer.
option(PMESH_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(PMESH_FUZZ_RUNS 100000 CACHE STRING "Inputs per fuzzer in the arcos_fuzz test")

# The source tree these files sit in (services/arcos/fuzz is three levels down).
get_filename_component(_pmesh_fuzz_root ${CMAKE_CURRENT_SOURCE_DIR}/../../.. REALPATH)

if(PMESH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PMESH_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # The codec compiled again into each fuzzer, instrumented (pmesh_arcos itself stays plain so
  # that the programs linking it need no sanitizer runtime).
  set(_codec ../packet.cc ../packet_parser.cc ../command.cc ../sip.cc)
  foreach(target parser sip)
    add_executable(arcos_${target}_fuzzer ${target}_fuzz.cc ${_codec})
    target_include_directories(arcos_${target}_fuzzer PRIVATE ${_pmesh_fuzz_root})
    target_compile_options(arcos_${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(arcos_${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

find_program(PMESH_CLANGXX NAMES clang++ clang++-14)
if(PMESH_CLANGXX)
  add_test(NAME arcos_fuzz
           COMMAND ${CMAKE_COMMAND} -DPMESH_ROOT=${_pmesh_fuzz_root}
                   -DWORK=${PROJECT_BINARY_DIR}/arcos_fuzz -DCLANGXX=${PMESH_CLANGXX}
                   -DRUNS=${PMESH_FUZZ_RUNS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.cmake)
  set_tests_properties(arcos_fuzz PROPERTIES LABELS "fuzz" TIMEOUT 400)
else()
  message(STATUS "clang++ not found: the arcos_fuzz test is not registered")
endif()
