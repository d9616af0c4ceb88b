<?xml version="1.0" encoding="UTF-8"?>
<!-- Template for running the simulator, agents and learner on several machines. Copy it, set the
     interface each machine talks on (or its address), and point CYCLONEDDS_URI at the copy on
     every machine (launch_scripts/*.sh keep a CYCLONEDDS_URI that is already set):
       export CYCLONEDDS_URI=file:///path/to/my_cyclonedds.xml
     Use the same ROS_DOMAIN_ID everywhere. Where multicast does not cross the network (many
     Wi-Fi and cloud networks), disable it and list the peers instead (the commented block). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0"/>  <!-- or address="192.168.1.10" -->
      </Interfaces>
      <MaxMessageSize>65500B</MaxMessageSize>
      <!-- <AllowMulticast>false</AllowMulticast> -->
    </General>
    <Discovery>
      <LeaseDuration>2s</LeaseDuration>
      <!--
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.168.1.10"/>
        <Peer address="192.168.1.11"/>
      </Peers>
      -->
    </Discovery>
    <Internal>
      <Watermarks>
        <WhcHigh>64MB</WhcHigh>  <!-- as in cyclonedds.xml: a stalled reader does not block writes -->
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
