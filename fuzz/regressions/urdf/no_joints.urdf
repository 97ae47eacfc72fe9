<robot name="r">
  <link name="base_link"/>
</robot>
