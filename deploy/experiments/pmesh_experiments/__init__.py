"""pioneer-mesh experiments: run the whole mesh in the simulator many times and measure it.

The core (used by every experiment): cyclone (per-process Cyclone XML with fault injection),
mesh_run (one run through the service manager, measured by pmesh-probe), sweep (many runs with
progress, failures accounted, --resume), results (CSV and JSON summary), plots (gnuplot),
report (the Markdown/HTML page). Experiments: qos_loss.
"""
