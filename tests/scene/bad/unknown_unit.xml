<!-- expect: 6: unknown unit 'furlong' for length (units: m, km, cm, mm, ft, in, nmi) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue">
    <riser stiffness="40000"
           length="0.15 furlong"/>
  </parachute>
</scene>
