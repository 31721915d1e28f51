<!-- expect: 12: more than 6 <leg> elements -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue" kind="drogue">
    <attach x="3.5" y="0" z="-1.6">
      <leg x="3.2" y="0.0" z="-1.7" length="1 m"/>
      <leg x="3.2" y="0.1" z="-1.7" length="1 m"/>
      <leg x="3.2" y="0.2" z="-1.7" length="1 m"/>
      <leg x="3.2" y="0.3" z="-1.7" length="1 m"/>
      <leg x="3.2" y="0.4" z="-1.7" length="1 m"/>
      <leg x="3.2" y="0.5" z="-1.7" length="1 m"/>
      <leg x="3.2" y="0.6" z="-1.7" length="1 m"/>
    </attach>
  </parachute>
</scene>
