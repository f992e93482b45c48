# The mesh's command-line tools.
pmesh_add_present_subdirectories()
