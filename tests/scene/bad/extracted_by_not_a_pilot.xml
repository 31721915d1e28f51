<!-- expect: 5: extracted_by 'drogue' is a drogue; it must name a parachute of kind="main_pilot" -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="main">
    <deploy extracted_by="drogue"/>
  </parachute>
</scene>
