<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback with unicast discovery, for meeting ROS 2 or Fast DDS participants on one machine:
       export CYCLONEDDS_URI=file://$PWD/config/cyclonedds_unicast.xml   (before the scripts)
     Not yet the default (config/cyclonedds.xml forces multicast on lo): on a loaded 2-core
     machine a train.sh run under it hung once in three before its first step (README "ROS 2").
     - Unicast discovery on 127.0.0.1, as ROS 2's localhost modes configure a node (Humble
       ROS_LOCALHOST_ONLY=1, Jazzy ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST): no multicast, the
       peer 127.0.0.1, automatic participant indices. A Fast DDS or ROS 2 participant set up that
       way is expected to find every process of a run; multicast forced on lo hides them.
     - MaxAutoParticipantIndex 120: each process on the machine takes one index (the simulator,
       the learner, one per agent, every topic tool), so the largest preset (pp9: 11 processes)
       and many tools fit; the 121st process fails with "Failed to find a free participant index".
     - LeaseDuration 2 s: a crashed process disappears from discovery in ~2 s (default 10 s);
       SPDPInterval 1 s: with unicast, a process that starts later is found by the others within
       about a second (the default, 30 s, left some of pp9's agents undiscovered for minutes).
     - MaxMessageSize 65500 B: about twice the large-sample throughput of the default here.
     The domain id comes from the process ($ROS_DOMAIN_ID, as in ROS 2). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <SPDPInterval>1s</SPDPInterval>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
