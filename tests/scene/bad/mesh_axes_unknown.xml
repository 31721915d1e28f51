<!-- expect: 5: <mesh>: attribute 'axes': each axis is one of x, y, z with an optional sign, got 'up' -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mesh file="../data/box.obj" scale="2.2496" axes="x up z"/>
  </vehicle>
</scene>
