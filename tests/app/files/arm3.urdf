<?xml version="1.0"?>
<!-- Two revolute joints and a prismatic one (metres), for rest-list tests. -->
<robot name="arm3">
  <link name="base"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <link name="upper"/>
  <link name="fore"/>
  <link name="slider"/>
  <link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="fore"/><child link="slider"/><origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.25" effort="1" velocity="0.1"/></joint>
  <joint name="wrist" type="fixed"><parent link="slider"/><child link="tool"/><origin xyz="0 0 0.05"/></joint>
</robot>
