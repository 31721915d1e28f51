<?xml version="1.0"?>
<!-- The paper's IV.B campaign: the drogue-failure campaign with the Cmq dispersion fixed at its most
     undamped value, the upper bound of drogue_failure.xml's calibrated range. Every other dispersion is
     drawn as there, so case k of both campaigns differs only in the Cmq factor (paired across campaigns). -->
<scene title="most-undamped aerodynamics campaign (paper IV.B)">
  <include file="drogue_failure.xml"/>
  <dispersion path="vehicle.aero.cmq_factor" distribution="choice" mode="set" values="1.56"/>
</scene>
