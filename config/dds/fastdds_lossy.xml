<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile for robots on a lossy network (Wi-Fi); used by the multi-host tests and
  `etcc reliability` (docs/safety.md). Fast DDS repairs a lost sample of a reliable topic only
  after the writer's next heartbeat, every 3 s by default; the link handshake and the consensus
  rounds live in a 100 ms control period, and reliable topics deliver in order, so until the repair
  every later sample on that topic waits too. A 20 ms heartbeat repairs a loss within a round or
  two. Load it with FASTRTPS_DEFAULT_PROFILES_FILE=<this file> (Fast DDS 2.x, ROS 2 Jazzy).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <data_writer profile_name="etcc_lossy_writer" is_default_profile="true">
    <times>
      <initialHeartbeatDelay><sec>0</sec><nanosec>5000000</nanosec></initialHeartbeatDelay>
      <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
      <nackResponseDelay><sec>0</sec><nanosec>2000000</nanosec></nackResponseDelay>
    </times>
  </data_writer>
  <data_reader profile_name="etcc_lossy_reader" is_default_profile="true">
    <times>
      <heartbeatResponseDelay><sec>0</sec><nanosec>2000000</nanosec></heartbeatResponseDelay>
    </times>
  </data_reader>
</profiles>
