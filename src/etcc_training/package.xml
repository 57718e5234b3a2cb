<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>etcc_training</name>
  <version>0.1.0</version>
  <description>Training (MADDPG, DAgger, sweeps) and evaluation of the etcc policies on the batched simulator; not installed on a robot, which runs the exported numpy policies.</description>
  <maintainer email="etcc-dev@example.org">etcc developers</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>etcc_agent</exec_depend>
  <exec_depend>etcc_sim</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- torch (CPU build) and the optional Ray come from requirements.in / requirements-ray.in -->
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
