<!-- expect: 4: failure index 2 is out of range: 'drogue' has 2 canopies (index 0 to 1) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <failure parachute="drogue" index="2"/>
</scene>
