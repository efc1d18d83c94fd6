<?xml version="1.0"?>
<!-- A PUMA-560-like 6R arm (Craig's modified DH numbers) with a three-finger gripper: test data for app/urdf and the 6R IK. -->
<robot name="puma_gripper">
  <link name="base">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><mesh filename="package://test_robots/meshes/base.stl" scale="1 1 2"/></geometry></visual>
    <collision><geometry><cylinder radius="0.1" length="0.6"/></geometry></collision>
  </link>
  <link name="link1"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.05 0.06 0.1"/></geometry></collision></link>
  <link name="link2"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.05 0.06 0.1"/></geometry></collision></link>
  <link name="link3"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.05 0.06 0.1"/></geometry></collision></link>
  <link name="link4"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.05 0.06 0.1"/></geometry></collision></link>
  <link name="link5"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.05 0.06 0.1"/></geometry></collision></link>
  <link name="link6"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.05 0.06 0.1"/></geometry></collision></link>
  <link name="flange"/>
  <link name="finger1"><visual><geometry><sphere radius="0.01"/></geometry></visual></link>
  <link name="finger2"><visual><geometry><sphere radius="0.01"/></geometry></visual></link>
  <link name="finger3"><visual><geometry><sphere radius="0.01"/></geometry></visual></link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0 -0 0.6604" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.7925268031909272" upper="2.7925268031909272" effort="50" velocity="2.0"/></joint>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-3.9269908169872414" upper="0.78539816339744828" effort="50" velocity="2.0"/></joint>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.4318 -0 0.15" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-0.78539816339744828" upper="3.9269908169872414" effort="50" velocity="2.0"/></joint>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="-0.0203 0.4318 2.64401e-17" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="50" velocity="2.0"/></joint>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0 -0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="50" velocity="2.0"/></joint>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-4.6425758103049164" upper="4.6425758103049164" effort="50" velocity="2.0"/></joint>
  <joint name="flange_mount" type="fixed"><parent link="link6"/><child link="flange"/><origin xyz="0 0 0.0563"/></joint>
  <joint name="finger1_joint" type="revolute"><parent link="flange"/><child link="finger1"/><origin xyz="0.03 0 0.02" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="1.2" effort="5" velocity="1.5"/></joint>
  <joint name="finger2_joint" type="revolute"><parent link="flange"/><child link="finger2"/><origin xyz="-0.015 0.0259808 0.02" rpy="0 0 2.0944"/><axis xyz="0 1 0"/><limit lower="0" upper="1.2" effort="5" velocity="1.5"/></joint>
  <joint name="finger3_joint" type="revolute"><parent link="flange"/><child link="finger3"/><origin xyz="-0.015 -0.0259808 0.02" rpy="0 0 4.18879"/><axis xyz="0 1 0"/><limit lower="0" upper="1.2" effort="5" velocity="1.5"/></joint>
</robot>
