<!-- expect: 6: length -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue" kind="drogue">
    <attach x="3.5" y="0" z="-1.6">
      <leg x="3.2" y="-0.3" z="-1.7" length="-0.5 m"/>
    </attach>
  </parachute>
</scene>
