# idl/: the mesh's topic types and the runtime over them.
#
#   pmesh_types    the C types idlc generates from types/*.idl (Cyclone's C API only: Debian has
#                  no C++ binding)
#   pmesh_runtime  the one typed C++ layer over Cyclone: Participant, Topic<T>, Writer<T>,
#                  Reader<T>, QoS profiles, status counters
#   pmesh_service  the service skeleton: common flags, signals, heartbeat, logging
#   pmesh_validation  checked numbers (finite, in range) and bounded file reads, no DDS
#   pmesh_json     every topic type to and from JSON, and the registry of topics by name
#   pmesh-topic    the mesh's topic tool (list, echo, hz, pub)

file(GLOB PMESH_IDL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/types/*.idl)
# Appendable types, so later versions can add fields at the end and still talk to older peers
# (the robot's onboard computer and the host PC may not be updated together).
idlc_generate(TARGET pmesh_types_idl FILES ${PMESH_IDL_FILES}
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/types
              DEFAULT_EXTENSIBILITY appendable)
# idlc_generate makes an INTERFACE library whose sources every consumer would compile again;
# compile them once, here.
add_library(pmesh_types STATIC)
target_link_libraries(pmesh_types PRIVATE pmesh_types_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(pmesh_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# The loopback Cyclone profile, compiled in as the default configuration (network rule).
file(READ ${PROJECT_SOURCE_DIR}/deploy/cyclonedds/loopback.xml PMESH_LOOPBACK_XML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/cyclonedds/loopback.xml)
set(PMESH_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(runtime/internal/loopback_profile.h.in ${PMESH_GENERATED_DIR}/idl/runtime/internal/loopback_profile.h @ONLY)
configure_file(service/internal/version.h.in ${PMESH_GENERATED_DIR}/idl/service/internal/version.h @ONLY)

add_library(pmesh_runtime
  runtime/clock.cc
  runtime/cyclone_config.cc
  runtime/dds_error.cc
  runtime/discovery.cc
  runtime/endpoint_status.cc
  runtime/matched_writers.cc
  runtime/participant.cc
  runtime/qos_profile.cc)
target_include_directories(pmesh_runtime PUBLIC ${PROJECT_SOURCE_DIR} ${PMESH_GENERATED_DIR})
target_link_libraries(pmesh_runtime PUBLIC pmesh_types CycloneDDS::ddsc Threads::Threads)

add_library(pmesh_service
  service/common_options.cc
  service/heartbeat.cc
  service/logging.cc
  service/service_context.cc
  service/shutdown_signal.cc)
target_link_libraries(pmesh_service PUBLIC pmesh_runtime pmesh_validation CLI11::CLI11 spdlog::spdlog)

pmesh_add_present_subdirectories()
