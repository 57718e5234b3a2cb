<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>etcc_agent</name>
  <version>0.1.0</version>
  <description>The per-robot etcc agent node and the ROS-free algorithm core (grouping, trigger, consensus, observation, reward, metrics, policy inference, numpy only). No simulator, no torch: the trainer is etcc_training.</description>
  <maintainer email="etcc-dev@example.org">etcc developers</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>etcc_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
