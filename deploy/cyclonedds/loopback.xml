<?xml version="1.0" encoding="UTF-8"?>
<!--
  pioneer-mesh loopback profile: the default for the demo, the tests and the benchmarks.
  All traffic stays on the loopback interface: no multicast, discovery by unicast to 127.0.0.1.
  Compiled into every mesh binary as the default; see idl/runtime/cyclone_config.h.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- Loopback carries large datagrams cheaply: fewer fragments for camera frames. -->
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <!-- Unicast discovery: each participant takes a port index and probes indices 0..N on
           127.0.0.1. 60 leaves room for the demo, the tests running two at a time and the
           tools (the rule asks for at least 30 participants on one host). -->
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default"/>
    </Internal>
  </Domain>
</CycloneDDS>
