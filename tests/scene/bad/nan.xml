<!-- expect: 5: attribute 'value': 'nan' is not a finite number -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mass value="nan"/>
  </vehicle>
</scene>
