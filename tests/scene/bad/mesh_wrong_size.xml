<!-- expect: 5: its largest diameter about +x is 0.00503 m, the vehicle's reference length 5.03 m -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mesh file="../data/box.obj" unit="mm" scale="2.2496"/>
  </vehicle>
</scene>
