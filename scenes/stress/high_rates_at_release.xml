<?xml version="1.0"?>
<!-- Riser contact: high roll and yaw rates at drogue release (estimate: 40 deg/s roll, 75 deg/s yaw),
     so that the main pilots and the main risers leave a spinning, yawing capsule. A sweep at release
     (chutesim stress with p 0-120 deg/s, r 0-75 deg/s) found loaded riser contact only at 75 deg/s of
     yaw; at 25 deg/s the mains' risers only brush the bay. -->
<scene title="stress: high roll and yaw rates at release">
  <include file="nominal.xml"/>
  <impose event="release" p="40 deg/s" r="75 deg/s"/>
</scene>
