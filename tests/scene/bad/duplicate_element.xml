<!-- expect: 6: duplicate <mass> (first at line 5); at most one is allowed in <vehicle> -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mass value="9300"/>
    <mass value="9400"/>
  </vehicle>
</scene>
