<!-- expect: 5: element <colour> is not allowed in <vehicle> (allowed: mass, inertia, cg, moment_reference, reference, aero, mesh) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <colour value="white"/>
  </vehicle>
</scene>
