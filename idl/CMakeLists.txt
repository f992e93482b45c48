# idl/: the mesh's topic types and the runtime over them.
#
#   pmesh_types    the C types idlc generates from types/*.idl (Cyclone's C API only: Debian has
#                  no C++ binding)
#   pmesh_runtime  the one typed C++ layer over Cyclone: Participant, Topic<T>, Writer<T>,
#                  Reader<T>, QoS profiles, status counters
#   pmesh_service_loop  the service loop without DDS: EventLoop (poll on fds, timers, wakes) and
#                  the shutdown signal
#   pmesh_security a DDS Security set's files and Cyclone's <Security> section (no DDS)
#   pmesh_service  the service skeleton: common flags, heartbeat, logging, the Executor (readers
#                  on the service loop)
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
target_include_directories(pmesh_runtime PRIVATE ${PMESH_GENERATED_DIR})
pmesh_export_headers(pmesh_runtime HEADERS runtime/entity.h runtime/enum_names.h runtime/idl_fields.h runtime/loaned_samples.h
                     runtime/owned_sample.h runtime/reader.h runtime/topic.h runtime/topic_traits.h
                     runtime/writer.h)
target_link_libraries(pmesh_runtime PUBLIC pmesh_types CycloneDDS::ddsc Threads::Threads
                                     PRIVATE pmesh_security ${CMAKE_DL_LIBS})
# Cyclone's DDS Security plugins: Debian ships them beside libddsc, in libddsc0debian/.
get_target_property(PMESH_DDSC_LOCATION CycloneDDS::ddsc LOCATION)
get_filename_component(PMESH_DDSC_DIR "${PMESH_DDSC_LOCATION}" DIRECTORY)
find_path(PMESH_DDS_SECURITY_PLUGIN_DIR libdds_security_auth.so
          HINTS ${PMESH_DDSC_DIR}/libddsc0debian ${PMESH_DDSC_DIR} NO_DEFAULT_PATH)
if(PMESH_DDS_SECURITY_PLUGIN_DIR)
  target_compile_definitions(pmesh_runtime PRIVATE
                             PMESH_DDS_SECURITY_PLUGIN_DIR="${PMESH_DDS_SECURITY_PLUGIN_DIR}")
else()
  message(WARNING "Cyclone DDS security plugins not found: --security will look at run time")
endif()

# No DDS: unit-tested on its own (tests/unit/idl).
add_library(pmesh_service_loop
  service/event_loop.cc
  service/shutdown_signal.cc)
target_link_libraries(pmesh_service_loop PUBLIC pmesh_posix Threads::Threads)
pmesh_export_headers(pmesh_service_loop CORE)

add_library(pmesh_service
  service/common_options.cc
  service/data_files.cc
  service/heartbeat.cc
  service/logging.cc
  service/service_context.cc)
target_link_libraries(pmesh_service PUBLIC pmesh_runtime pmesh_service_loop pmesh_validation
                                           CLI11::CLI11 spdlog::spdlog)
target_include_directories(pmesh_service PRIVATE ${PMESH_GENERATED_DIR})
pmesh_export_headers(pmesh_service HEADERS service/executor.h)

pmesh_add_present_subdirectories()
