<!-- expect: 4: attribute 'intensity' = 'extreme' is not allowed (allowed: none, light, moderate, severe) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <turbulence intensity="extreme"/>
</scene>
