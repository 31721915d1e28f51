<!-- expect: 5: attribute 'length': trailing junk in '30 m long' -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue">
    <riser length="30 m long"/>
  </parachute>
</scene>
