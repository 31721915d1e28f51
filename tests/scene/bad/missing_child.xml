<!-- expect: 2: <scene> needs a <vehicle> element -->
<scene>
  <initial altitude="7700" speed="187" flight_path="-60" alpha="165"/>
</scene>
