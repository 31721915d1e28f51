<!-- expect: 5: stiffnes -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue" kind="drogue">
    <riser><line segments="20" stiffnes="3"/></riser>
  </parachute>
</scene>
