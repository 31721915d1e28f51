<!-- expect: 5: attribute 'unit' = 'furlong' is not allowed (allowed: m, cm, mm, in, ft) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mesh file="../data/box.obj" unit="furlong"/>
  </vehicle>
</scene>
