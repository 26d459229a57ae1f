<?xml version="1.0"?>
<!-- a collision cylinder of 1e300 m -->
<robot name="huge_cylinder">
  <link name="base">
    <collision><geometry><cylinder radius="0.1" length="1e300"/></geometry></collision>
  </link>
</robot>
