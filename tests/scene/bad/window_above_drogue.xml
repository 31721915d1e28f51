<!-- expect: 5: window open_altitude 8000 m must be below the deploy altitude 7620 m of 'drogue' -->
<scene>
  <include file="../data/base_ok.xml"/>
  <sequence>
    <window open_altitude="8000"/>
  </sequence>
</scene>
