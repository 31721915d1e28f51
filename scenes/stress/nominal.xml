<?xml version="1.0"?>
<!-- Riser contact, the nominal case: the nominal descent with every riser a line of segments that
     can touch the capsule. Upright under the drogues, released on time, the mains extracted along the
     apex axis: no riser is expected to touch the capsule. -->
<scene title="stress: nominal, riser lines, no contact expected">
  <include file="../nominal.xml"/>
  <parachute name="drogue" kind="drogue">
    <riser><line segments="40"/></riser>                      <!-- estimate: 0.76 m segments -->
  </parachute>
  <parachute name="main_pilot" kind="main_pilot">
    <riser><line segments="20"/></riser>
  </parachute>
  <parachute name="main" kind="main">
    <riser><line segments="80"/></riser>                      <!-- estimate: 1.0 m segments -->
  </parachute>
</scene>
