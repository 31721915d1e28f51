<!-- expect: 5: attribute 'length': unit 'kg' is of mass, not length -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue">
    <riser length="30 kg"/>
  </parachute>
</scene>
