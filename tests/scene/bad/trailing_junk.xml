<!-- expect: 5: attribute 'value': trailing junk 'kg5' after the number in '9300kg5' -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mass value="9300kg5"/>
  </vehicle>
</scene>
