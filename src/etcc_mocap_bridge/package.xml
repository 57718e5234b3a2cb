<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>etcc_mocap_bridge</name>
  <version>0.1.0</version>
  <description>OptiTrack NatNet 3.x/4.x client, emulator and the ROS 2 bridge node.</description>
  <maintainer email="etcc-dev@example.org">etcc developers</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>etcc_msgs</exec_depend>
  <exec_depend>etcc_agent</exec_depend>
  <!-- estimator_eval runs the simulator; loop.py starts processes with etcc_tools' launcher -->
  <exec_depend>etcc_sim</exec_depend>
  <exec_depend>etcc_tools</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
