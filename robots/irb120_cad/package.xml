<?xml version="1.0"?>
<!-- Lets ROS tools resolve package://irb120_cad/... (add robots/ to ROS_PACKAGE_PATH). -->
<package format="3">
  <name>irb120_cad</name>
  <version>0.1.0</version>
  <description>ABB IRB 120-3/0.58 with the manufacturer's CAD meshes (armsight)</description>
  <maintainer email="armsight@localhost">armsight</maintainer>
  <license>Apache-2.0</license>
</package>
