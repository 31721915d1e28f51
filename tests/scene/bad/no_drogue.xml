<!-- expect: 2: the scene needs at least one parachute of kind="drogue" -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue" kind="main_pilot"/>
</scene>
