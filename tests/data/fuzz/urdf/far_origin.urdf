<?xml version="1.0"?>
<!-- a joint origin beyond the workspace bound (FCL's broad phase overflowed on such bodies) -->
<robot name="far_origin">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 1e308 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="arm"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
</robot>
