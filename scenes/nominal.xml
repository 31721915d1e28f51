<?xml version="1.0"?>
<!-- Nominal descent on two drogues, a mild wind (estimate) and light turbulence. -->
<scene title="nominal: two drogues, mild wind, light turbulence">
  <include file="base/orion_vehicle.xml"/>
  <include file="base/cpas_parachutes.xml"/>
  <include file="base/cpas_sequence.xml"/>
  <wind>                                                      <!-- estimate: mild westerly profile -->
    <point altitude="0 m" speed="5 m/s" direction="270 deg"/>
    <point altitude="3000 m" speed="10 m/s" direction="280 deg"/>
    <point altitude="8000 m" speed="20 m/s" direction="290 deg"/>
  </wind>
  <turbulence intensity="light"/>
</scene>
