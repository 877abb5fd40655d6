<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>stereo_tracker</name>
  <version>0.1.0</version>
  <description>Stereo needle tracking</description>
  <maintainer email="cell@needle-cell.invalid">Needle cell engineers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>detection,</exec_depend>
  <exec_depend>triangulation,</exec_depend>
  <exec_depend>cubic</exec_depend>
  <exec_depend>fit,</exec_depend>
  <exec_depend>Kalman</exec_depend>
  <exec_depend>filter;</exec_depend>
  <exec_depend>capture</exec_depend>
  <exec_depend>node:python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-filterpy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
