<?xml version="1.0"?>
<!-- The paper's stress case: one drogue fails to deploy; the capsule flies on the other. -->
<scene title="drogue failure: one drogue does not deploy">
  <include file="nominal.xml"/>
  <failure parachute="drogue" index="1"/>
</scene>
