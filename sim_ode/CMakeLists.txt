# sim_ode: the ODE 3D Pioneer 3-AT simulator.
#   arcos_server/   the robot's microcontroller as an ARCOS server (pmesh_arcos_server)
pmesh_add_present_subdirectories()
