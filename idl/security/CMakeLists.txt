# pmesh_security: a DDS Security set's files for one identity and the Cyclone <Security> section
# that uses them. Plain C++ without DDS; pmesh_runtime puts the section into the configuration.
add_library(pmesh_security security_set.cc)
pmesh_export_headers(pmesh_security CORE)
