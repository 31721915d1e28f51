<!-- expect: 5: unit 'ft' is of length, which fits no attribute of <mass> (mass: kg, g, lb, lbm, slug) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mass value="9300" unit="ft"/>
  </vehicle>
</scene>
