# services/sip_bridge: the ARCOS/SIP client between the robot (or simulator) and the mesh.
#   arcos/   the ARCOS codec library (pmesh_arcos), shared with sim_ode's ARCOS server
pmesh_add_present_subdirectories()
