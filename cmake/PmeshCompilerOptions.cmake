# Warnings, and the sanitizer builds the tests can run under.
#
#   -DPMESH_SANITIZE=address,undefined   build everything with ASan and UBSan
#   -DPMESH_WERROR=ON                    treat warnings as errors (the default when the
#                                        environment says PMESH_WERROR=ON, as .ci/run does)
set(PMESH_SANITIZE "" CACHE STRING "Comma-separated sanitizers to build with (address, undefined, thread)")
set(_pmesh_werror_default OFF)
if("$ENV{PMESH_WERROR}" STREQUAL "ON")
  set(_pmesh_werror_default ON)
endif()
option(PMESH_WERROR "Treat compiler warnings as errors" ${_pmesh_werror_default})

# Warnings apply to our C++ only; the C that idlc generates is Cyclone's, compiled as it comes.
add_compile_options(
  "$<$<COMPILE_LANGUAGE:CXX>:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wnon-virtual-dtor;-Woverloaded-virtual;-Wcast-align;-Wnull-dereference;-Wimplicit-fallthrough>")
if(PMESH_WERROR)
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-Werror>")
endif()

if(PMESH_SANITIZE)
  add_compile_options(-fsanitize=${PMESH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC's flow analysis sees through ASan's instrumentation poorly: with it, libstdc++'s own
  # std::regex compiler (used by tests) draws -Wmaybe-uninitialized on std::function members
  # that are always set. The plain build keeps the warning, so real cases are still caught.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=${PMESH_SANITIZE})
endif()
