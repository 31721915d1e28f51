<!-- expect: 4: attribute 'strategy' = 'energy' is not allowed (allowed: time) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <release strategy="energy"/>
</scene>
