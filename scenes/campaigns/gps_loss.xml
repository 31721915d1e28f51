<?xml version="1.0"?>
<!-- The paper's IV.C campaign: the drogue-failure campaign flown with the navigation errors of a GPS
     lock lost before entry interface and never reacquired: constant, uncorrelated inertial position and
     velocity errors, on top of the wind-unaware air data. The paper gives their maximum magnitudes
     (1500, 1500, 1000 m; 4, 5, 4 m/s); here each is a truncated normal with 3 sigma at that maximum
     (estimate: the paper does not give the distribution). Only the predictor reads them. -->
<scene title="GPS-loss navigation errors campaign (paper IV.C)">
  <include file="drogue_failure.xml"/>
  <dispersion path="navigation.position_error_x" distribution="truncated_normal" sigma="500 m" min="-1500 m" max="1500 m"/>
  <dispersion path="navigation.position_error_y" distribution="truncated_normal" sigma="500 m" min="-1500 m" max="1500 m"/>
  <dispersion path="navigation.position_error_z" distribution="truncated_normal" sigma="333.3 m" min="-1000 m" max="1000 m"/>
  <dispersion path="navigation.velocity_error_x" distribution="truncated_normal" sigma="1.333 m/s" min="-4 m/s" max="4 m/s"/>
  <dispersion path="navigation.velocity_error_y" distribution="truncated_normal" sigma="1.667 m/s" min="-5 m/s" max="5 m/s"/>
  <dispersion path="navigation.velocity_error_z" distribution="truncated_normal" sigma="1.333 m/s" min="-4 m/s" max="4 m/s"/>
</scene>
