<!-- expect: 5: attribute 'scale' = 0 is out of range (must be > 0) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mesh file="../data/box.obj" scale="0"/>
  </vehicle>
</scene>
