<!-- expect: 4: attribute 'sigma' must be -1 (use the intensity's sigma) or > 0 m/s -->
<scene>
  <include file="../data/base_ok.xml"/>
  <turbulence intensity="light" sigma="-0.5"/>
</scene>
