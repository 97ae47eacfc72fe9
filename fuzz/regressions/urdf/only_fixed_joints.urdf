<robot name="r">
  <link name="base_link"/>
  <link name="tool0"/>
  <joint name="j" type="fixed"><parent link="base_link"/><child link="tool0"/></joint>
</robot>
