<robot name="r">
  <link name="base_link"><visual><geometry><box size="0.1 0 0.1"/></geometry></visual></link>
  <link name="l1"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
