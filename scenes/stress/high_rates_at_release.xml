<?xml version="1.0"?>
<!-- Riser contact: high roll and yaw rates at drogue release (estimate: 40 deg/s roll, 25 deg/s yaw,
     beyond the drogue-failure campaign's spread), so that the main pilots and the main risers leave
     a spinning, yawing capsule. -->
<scene title="stress: high roll and yaw rates at release">
  <include file="nominal.xml"/>
  <impose event="release" p="40 deg/s" r="25 deg/s"/>
</scene>
