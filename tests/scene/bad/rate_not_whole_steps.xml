<!-- expect: 4: rate 30 Hz: its period 33.333333333333336 ms is not a whole number of 2.5 ms steps -->
<scene>
  <include file="../data/base_ok.xml"/>
  <release strategy="baseline" rate="30 Hz"/>
</scene>
