<!-- expect: 4: failure parachute 'drouge' names no parachute (parachutes: drogue, main_pilot, main) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <failure parachute="drouge" index="0"/>
</scene>
