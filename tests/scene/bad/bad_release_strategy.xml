<!-- expect: 4: attribute 'strategy' = 'energy' is not allowed (allowed: time, baseline, modified, predictor, robust, oracle) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <release strategy="energy"/>
</scene>
