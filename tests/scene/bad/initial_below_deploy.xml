<!-- expect: 4: initial altitude 7000 m is below the deploy altitude 7620 m of 'drogue' -->
<scene>
  <include file="../data/base_ok.xml"/>
  <initial altitude="7 km"/>
</scene>
