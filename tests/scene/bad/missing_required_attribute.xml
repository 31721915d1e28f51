<!-- expect: 4: <gravity>: missing required attribute 'value' (acceleration, m/s^2, in [0, 30] m/s^2) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <gravity/>
</scene>
