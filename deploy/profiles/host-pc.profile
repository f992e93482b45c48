# host-pc: the computer that does the vision and the monitoring, on the LAN with the robot.
# stereo-depth reads StereoFrame from the mesh (or the cameras: --set stereo_source="--camera-left
# 0 --camera-right 1") and needs the rig's calibration from stereo-calibrate; the dashboard runs
# in a terminal session of its own (pioneer-mesh attach).
cyclonedds {cyclonedds}/lan.xml
set calibration {run}/camera.yaml   # the stereo rig's calibration (stereo-calibrate writes it)
set stereo_source                   # empty: StereoFrame from the mesh

when exists:{calibration} service stereo-depth --calibration {calibration} {stereo_source}
service pioneer-dashboard
