# onboard: the robot's own computer. The bridge on the serial port to the microcontroller and
# the fuzzy controller (stereo results arrive from the host PC over the LAN; until they do, or
# when they stop, the controller uses the forward sonars).
# Edit deploy/cyclonedds/lan.xml (interface, peers) first, or pass --cdds-config FILE.
cyclonedds {cyclonedds}/lan.xml
set serial /dev/ttyS0               # the P3-AT's serial port; a USB adapter is /dev/ttyUSB0
set baud 9600                       # the microcontroller's rate (the bridge also tries the others)
set controller_extra                # more fuzzy-controller flags, e.g. --no-stereo

service sip-bridge --serial {serial} --baud {baud}
service fuzzy-controller {controller_extra}
