<!-- expect: 5: inertia tensor is not positive definite -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <inertia xx="20000" yy="20000" zz="20000" xy="30000"/>
  </vehicle>
</scene>
