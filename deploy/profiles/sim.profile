# sim: the whole mesh on one host, the simulator standing in for the robot (the default profile).
# Loopback only. Override with --set, e.g. `up sim --set world={worlds}/narrow_gap.yaml`.
cyclonedds builtin
set port 8101                       # the simulator's ARCOS TCP port (a free one is taken if busy)
set world {worlds}/corridor.yaml
set sim_extra                       # more pioneer-sim flags (the demo adds --duration here)

# With a simulated camera (pioneer-sim --help lists --write-camera-calibration) the simulator
# first writes its rig's true calibration and stereo-depth runs on it; without one, sonar only.
when pioneer-sim:--write-camera-calibration prepare pioneer-sim --world {world} --write-camera-calibration {run}/camera.yaml
service pioneer-sim --headless --world {world} --port {port} {sim_extra}
service sip-bridge --tcp 127.0.0.1:{port}
when pioneer-sim:--write-camera-calibration service stereo-depth --calibration {run}/camera.yaml --camera-height 0.45 --camera-forward 0.2 --camera-lateral 0.06 --camera-pitch 4
unless pioneer-sim:--write-camera-calibration service fuzzy-controller --no-stereo
when pioneer-sim:--write-camera-calibration service fuzzy-controller
