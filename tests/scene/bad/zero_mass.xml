<!-- expect: 5: attribute 'value' = 0 lb is out of range (must be > 0 lb) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mass value="0 lb"/>
  </vehicle>
</scene>
