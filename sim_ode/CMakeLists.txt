# sim_ode: see its module README; filled in by its issue.
