<!-- expect: 5: text is not allowed inside an element -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    mass 9300
  </vehicle>
</scene>
