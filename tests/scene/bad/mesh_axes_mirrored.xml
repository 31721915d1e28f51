<!-- expect: 5: <mesh>: attribute 'axes': the axes must be a right-handed set -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mesh file="../data/box.obj" scale="2.2496" axes="-x y z"/>
  </vehicle>
</scene>
