<!-- expect: 6: cannot read aero table damping -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <aero static_alpha="../data/static_alpha.csv"
          damping="no_such_damping.csv"/>
  </vehicle>
</scene>
