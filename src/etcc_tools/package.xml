<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>etcc_tools</name>
  <version>0.1.0</version>
  <description>The etcc command line: process launcher, bag recorder, analysis, demo.</description>
  <maintainer email="etcc-dev@example.org">etcc developers</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>etcc_msgs</exec_depend>
  <exec_depend>etcc_agent</exec_depend>
  <exec_depend>etcc_sim</exec_depend>
  <!-- `etcc train`, `etcc sweep`, `etcc evaluate` run etcc_training (cli.py, imported on use) -->
  <exec_depend>etcc_training</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
