<!-- expect: 4: attribute 'step' = 0.05 s is out of range (must be in [0.0001, 0.02] s) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <integration step="0.05" record_every="5"/>
</scene>
