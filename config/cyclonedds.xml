<?xml version="1.0" encoding="UTF-8"?>
<!-- The project's Cyclone DDS configuration: one machine, loopback only (the scripts set
     CYCLONEDDS_URI to this file unless it is already set).
     - lo has no multicast flag on many machines; without it Cyclone falls back to unicast
       discovery with participant indices 0..9 and an 11th process fails. Forcing multicast on
       loopback keeps discovery working for any number of processes.
     - LeaseDuration 2 s: a crashed process disappears from discovery in ~2 s (default 10 s).
     - MaxMessageSize 65500 B: about twice the large-sample throughput of the default here.
     The domain id comes from the process ($ROS_DOMAIN_ID, as in ROS 2). For several hosts see
     cyclonedds_hosts.xml. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
