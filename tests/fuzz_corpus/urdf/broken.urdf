<robot name="x"><link name="a"></robot>
