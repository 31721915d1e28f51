<?xml version="1.0"?>
<!-- The paper's IV.D campaign at 5 Hz, the rate of Orion's entry guidance (PredGuid): the drogue-failure
     campaign with the flight software run at 5 Hz. -->
<scene title="SDR at 5 Hz campaign (paper IV.D)">
  <include file="drogue_failure.xml"/>
  <release rate="5 Hz"/>
</scene>
