<!-- expect: 5: unknown dispersion path 'vehicle.inertia.pitch' (valid paths include vehicle.mass -->
<scene>
  <include file="../data/base_ok.xml"/>
  <dispersion path="vehicle.mass" distribution="normal" sigma="50"/>
  <dispersion path="vehicle.inertia.pitch" distribution="normal" sigma="100"/>
</scene>
