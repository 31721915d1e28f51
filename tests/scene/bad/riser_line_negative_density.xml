<!-- expect: 5: mass_per_length -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue" kind="drogue">
    <riser><line mass_per_length="-0.1 kg/m"/></riser>
  </parachute>
</scene>
