<?xml version="1.0"?>
<!-- Riser contact: a CDT-2-like case (reference/vehicle.md: in CDT-2 the test vehicle was apex forward
     at drogue line stretch, the drogue risers wrapped the vehicle, and two of three mains separated).
     The nominal descent with riser lines, the capsule tumbling in pitch when the drogues are fired
     (estimate: alpha 140 deg, q -300 deg/s), so that it is apex forward at drogue line stretch (total
     AoA about 10 deg at 1.0 s) and the drogue risers snap taut across it and wrap the heat shield,
     the backshell and the forward bay. -->
<scene title="stress: CDT-2-like, apex forward at drogue line stretch">
  <include file="nominal.xml"/>
  <impose event="drogue_mortar" alpha="140 deg" beta="0 deg" q="-300 deg/s"/>
</scene>
