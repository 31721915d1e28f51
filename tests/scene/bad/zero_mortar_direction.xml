<!-- expect: 5: mortar_direction must be a nonzero vector -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue">
    <mortar_direction x="0" y="0" z="0"/>
  </parachute>
</scene>
