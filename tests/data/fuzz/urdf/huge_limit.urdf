<?xml version="1.0"?>
<!-- a limit of 1e300 m: sampling and clamping between such limits overflow -->
<robot name="huge_limit">
  <link name="base"/>
  <joint name="j1" type="prismatic">
    <parent link="base"/><child link="arm"/><axis xyz="1 0 0"/>
    <limit lower="-1e300" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="arm"/>
</robot>
