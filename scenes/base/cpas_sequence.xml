<?xml version="1.0"?>
<!-- Deployment sequence, start state and integration for the CPAS-like system. Each number is marked
     paper, public or estimate. -->
<scene>
  <sequence latency="70 ms" run_after_release="20 s" max_time="400 s">  <!-- paper III.A: ~70 ms latency -->
    <window open_altitude="8000 ft" length="5 s"/>            <!-- paper I, III.C: opens at 8000 ft, ~5 s -->
  </sequence>
  <release strategy="time"/>
  <atmosphere model="us1976"/>
  <!-- estimate: a subsonic entry state a little above the drogue mortar altitude; paper II.A: trim 165 deg -->
  <initial altitude="7700 m" speed="187 m/s" flight_path="-60 deg" heading="0 deg"
           alpha="165 deg" beta="0 deg" bank="0 deg">
    <rates p="0" q="0" r="0" unit="deg/s"/>
  </initial>
  <integration step="2.5 ms" record_every="4"/>               <!-- estimate: 400 Hz physics (40, 10 and 5 Hz flight software divide it), 100 Hz record -->
</scene>
