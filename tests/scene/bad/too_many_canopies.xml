<!-- expect: 21: more than 16 <attach> elements here; that is the limit -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="drogue">
    <attach x="3.5" y="0.00" z="-1.6"/>
    <attach x="3.5" y="0.01" z="-1.6"/>
    <attach x="3.5" y="0.02" z="-1.6"/>
    <attach x="3.5" y="0.03" z="-1.6"/>
    <attach x="3.5" y="0.04" z="-1.6"/>
    <attach x="3.5" y="0.05" z="-1.6"/>
    <attach x="3.5" y="0.06" z="-1.6"/>
    <attach x="3.5" y="0.07" z="-1.6"/>
    <attach x="3.5" y="0.08" z="-1.6"/>
    <attach x="3.5" y="0.09" z="-1.6"/>
    <attach x="3.5" y="0.10" z="-1.6"/>
    <attach x="3.5" y="0.11" z="-1.6"/>
    <attach x="3.5" y="0.12" z="-1.6"/>
    <attach x="3.5" y="0.13" z="-1.6"/>
    <attach x="3.5" y="0.14" z="-1.6"/>
    <attach x="3.5" y="0.15" z="-1.6"/>
    <attach x="3.5" y="0.16" z="-1.6"/>
  </parachute>
</scene>
