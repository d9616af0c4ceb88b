<?xml version="1.0" encoding="UTF-8"?>
<!-- The project's Cyclone DDS configuration: one machine, loopback only (the scripts set
     CYCLONEDDS_URI to this file unless it is already set). For several hosts see
     cyclonedds_hosts.xml.
     - Unicast discovery on 127.0.0.1, no multicast: how ROS 2's localhost modes set up a node
       (Humble ROS_LOCALHOST_ONLY=1, Jazzy ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST), so ROS 2
       nodes and tools in that mode, on either RMW, find every process of a run; it also works
       whether or not lo has the multicast flag.
     - MaxAutoParticipantIndex 120: each process on the machine takes one index (the simulator,
       the learner, one per agent, every topic tool), so the largest preset (pp9: 11 processes)
       and many tools fit; Cyclone's default range (0..9) would fail at the 11th process with
       "Failed to find a free participant index".
     - SPDPInterval 1 s: a process that starts later is found by the others within about a
       second (with unicast peers the default, 30 s, left some of pp9's agents undiscovered for
       minutes).
     - LeaseDuration 2 s: a crashed process disappears from discovery in ~2 s (default 10 s).
     - MaxMessageSize 65500 B: about twice the large-sample throughput of the default here.
     - WhcHigh and WhcHighInit 64 MB: how much unacknowledged data a reliable writer holds
       before its writes block. A reader that stops acknowledging (a suspended `ros2 topic
       echo`, a host asleep) holds it until its participant lease ends (ROS 2: 10-20 s); with
       Cyclone's default (500 kB) the transitions writer blocked after a second or two and
       skipped a write after 10 s (Dds.stalled_reader). Only keep-all writers (transitions,
       evaluations) fill it; 64 MB is over a minute of the largest preset's transitions (pp9:
       7 KB per step at 100 steps/s). WhcHighInit too, because the mark otherwise starts at
       1 kB and grows only when a write finds it full and the writer is not retransmitting:
       a write that finds it full while a retransmission is under way (the learner asked for
       a lost packet again) waits for the stalled reader instead, and 10 s later is skipped
       (2 runs in 5 of Dds.stalled_reader with two training runs on the same cores).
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
    <Internal>
      <Watermarks>
        <WhcHigh>64MB</WhcHigh>
        <WhcHighInit>64MB</WhcHighInit>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
