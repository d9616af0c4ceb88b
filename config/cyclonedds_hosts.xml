<?xml version="1.0" encoding="UTF-8"?>
<!-- Several machines: the simulator, the agents (robots) and the learner on one network. Copy it,
     set your network's address below, and point CYCLONEDDS_URI at the copy on every machine
     (launch_scripts/*.sh keep a CYCLONEDDS_URI that is already set):
       export CYCLONEDDS_URI=file:///path/to/my_cyclonedds_hosts.xml
     Use the same ROS_DOMAIN_ID everywhere. Tested by Dds.multi_host (three network namespaces
     on a bridge, each with a differently named interface, one copy of this file).
     - NetworkInterface address = the network's address (192.168.1.0 for 192.168.1.x/24): each
       host takes its interface on that network, whatever it is called (eth0, wlan0, enp3s0), so
       one file fits every host; a name that a host lacks would stop Cyclone there.
     - LeaseDuration 10 s: a participant survives a Wi-Fi stall of a few seconds (a 5 s link cut
       in the test: the simulator gives the cut-off agents a zero force, 1 s after their last
       action, and takes them back when the link returns). On one machine the project uses 2 s.
     - ParticipantIndex auto, MaxAutoParticipantIndex 120: room for every process of a host
       when discovery is unicast (the Peers block, for networks that do not carry multicast:
       many Wi-Fi and cloud networks).
     - SocketReceiveBufferSize min 2 MB: above one weights chunk (512 KiB) with room for a few;
       Cyclone refuses to start if it cannot get it. Linux caps it at net.core.rmem_max (Debian:
       208 KiB): `sudo sysctl -w net.core.rmem_max=4194304` (and in /etc/sysctl.d/ to keep it).
     - WhcHigh and WhcHighInit 64 MB: as in cyclonedds.xml, a reader that stops acknowledging
       does not block the transitions writer until its lease ends. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="192.168.1.0"/>
      </Interfaces>
      <MaxMessageSize>65500B</MaxMessageSize>
      <!-- <AllowMulticast>false</AllowMulticast>   with the Peers block -->
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <SPDPInterval>1s</SPDPInterval>
      <LeaseDuration>10s</LeaseDuration>
      <!--
      <Peers>
        <Peer address="192.168.1.10"/>
        <Peer address="192.168.1.11"/>
      </Peers>
      -->
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="2MB"/>
      <Watermarks>
        <WhcHigh>64MB</WhcHigh>
        <WhcHighInit>64MB</WhcHighInit>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
