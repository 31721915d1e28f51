<!-- expect: 5: extracted_by 'pilot' names no parachute (parachutes: drogue, main_pilot, main) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="main">
    <deploy extracted_by="pilot"/>
  </parachute>
</scene>
