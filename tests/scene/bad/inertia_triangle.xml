<!-- expect: 5: violate the triangle inequality I1 + I2 >= I3 -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <inertia xx="5000" yy="6000" zz="20500"/>
  </vehicle>
</scene>
