<!-- expect: 5: attribute 'value' = -5 kg is out of range (must be > 0 kg) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <mass value="-5"/>
  </vehicle>
</scene>
