<!-- expect: 5: <riser>: attribute 'stifness' is not allowed (allowed: length, stiffness, damping, twist_arm, unit) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue">
    <riser stifness="40000"/>
  </parachute>
</scene>
