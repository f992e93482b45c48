# Install rules (FHS under CMAKE_INSTALL_PREFIX) and the build tree's mirror of them.
#
#   <prefix>/bin/                               the programs and the pioneer-mesh launcher
#   <prefix>/share/pioneer-mesh/worlds/         simulator worlds (YAML)
#   <prefix>/share/pioneer-mesh/rules/          fuzzy rule bases (FLL)
#   <prefix>/share/pioneer-mesh/cyclonedds/     Cyclone DDS profiles (XML)
#   <prefix>/share/pioneer-mesh/{lib,profiles,systemd,...}   the rest of deploy/, which the
#                                               launcher reads (it finds them beside its bin/)
#
# Programs find their data relative to their own location (idl/service/data_files.h), never by a
# path compiled in; build/share/pioneer-mesh links the source folders, so build/bin/* find it too.
include(GNUInstallDirs)

set(PMESH_DATA_FOLDERS
  "worlds=sim_ode/worlds"
  "rules=services/fuzzy_controller/rules")

set(PMESH_BUILD_DATA_DIR ${PROJECT_BINARY_DIR}/share/pioneer-mesh)
file(MAKE_DIRECTORY ${PMESH_BUILD_DATA_DIR})
foreach(entry ${PMESH_DATA_FOLDERS})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 folder)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${PMESH_BUILD_DATA_DIR}/${name} SYMBOLIC)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/
          DESTINATION ${CMAKE_INSTALL_DATADIR}/pioneer-mesh/${name})
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/deploy/cyclonedds ${PMESH_BUILD_DATA_DIR}/cyclonedds SYMBOLIC)

# The launcher, and the deploy folder it reads (profiles, units, scripts).
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/pioneer-mesh DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pioneer-mesh
        USE_SOURCE_PERMISSIONS PATTERN "pioneer-mesh" EXCLUDE)

# pmesh_install_programs(TARGET...): a program of the mesh, installed into <prefix>/bin.
function(pmesh_install_programs)
  install(TARGETS ${ARGN} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
