<!-- expect: 5: segments -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue" kind="drogue">
    <riser><line segments="1"/></riser>
  </parachute>
</scene>
