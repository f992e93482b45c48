# Warnings, and the sanitizer builds the tests can run under.
#
#   -DPMESH_SANITIZE=address,undefined   build everything with ASan and UBSan
#   -DPMESH_WERROR=ON                    treat warnings as errors
set(PMESH_SANITIZE "" CACHE STRING "Comma-separated sanitizers to build with (address, undefined, thread)")
option(PMESH_WERROR "Treat compiler warnings as errors" OFF)

# Warnings apply to our C++ only; the C that idlc generates is Cyclone's, compiled as it comes.
add_compile_options(
  "$<$<COMPILE_LANGUAGE:CXX>:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wnon-virtual-dtor;-Woverloaded-virtual;-Wcast-align;-Wnull-dereference;-Wimplicit-fallthrough>")
if(PMESH_WERROR)
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-Werror>")
endif()

if(PMESH_SANITIZE)
  add_compile_options(-fsanitize=${PMESH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PMESH_SANITIZE})
endif()
