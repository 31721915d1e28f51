<?xml version="1.0"?>
<!-- Riser contact: an apex-forward main bag extraction (paper, introduction: the main risers dragged
     across the forward bay, the pitch RCS thrusters and the structure). The nominal descent with
     riser lines, and at the first bag extraction the capsule turned apex forward (total AoA 60 deg,
     estimate) and pitching: the pilots pull the bags, and the main risers, across the forward bay. -->
<scene title="stress: apex-forward main bag extraction">
  <include file="nominal.xml"/>
  <impose event="bag_extraction" alpha="60 deg" beta="0 deg" q="10 deg/s"/>
</scene>
