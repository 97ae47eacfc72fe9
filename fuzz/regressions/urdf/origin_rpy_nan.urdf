<robot name="r">
  <link name="base_link"><collision><origin rpy="0 0 nan"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="l1"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
