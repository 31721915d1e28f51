<?xml version="1.0"?>
<!-- The paper's IV.D campaign at 10 Hz: the drogue-failure campaign with the flight software run at
     10 Hz instead of 40 Hz (every strategy; the predictor's opportunities to command are 0.1 s apart). -->
<scene title="SDR at 10 Hz campaign (paper IV.D)">
  <include file="drogue_failure.xml"/>
  <release rate="10 Hz"/>
</scene>
