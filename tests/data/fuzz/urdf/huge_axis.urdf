<?xml version="1.0"?>
<!-- an axis whose length overflows (inf) passed the zero-axis check and normalised to 0 -->
<robot name="huge_axis">
  <link name="base"/>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="arm"/><axis xyz="1e308 1e308 0"/>
  </joint>
  <link name="arm"/>
</robot>
