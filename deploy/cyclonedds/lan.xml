<?xml version="1.0" encoding="UTF-8"?>
<!--
  pioneer-mesh LAN profile, for a real robot: the host PC and the robot's onboard computer on
  one wireless network. Opt-in only: pass it with  - -cdds-config deploy/cyclonedds/lan.xml  or
  PMESH_CDDS_CONFIG. Never used by the tests or the demo.

  Edit before use: set the interface to the one facing the robot network, and list the peers
  (or turn multicast back on if your network carries it well; many Wi-Fi networks do not).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <!-- The interface on the robot network, e.g. wlan0 or eth0. -->
        <NetworkInterface name="wlan0"/>
      </Interfaces>
      <!-- Wi-Fi multicast is slow and lossy; unicast discovery to listed peers is more robust. -->
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <!-- The other host(s) of the mesh: replace with the robot's and the host PC's addresses.
        <Peer address="robot-onboard.local"/>
        <Peer address="host-pc.local"/>
        -->
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
