<?xml version="1.0"?>
<!-- Riser contact with multi-leg risers (issue 18): the apex-forward main bag extraction with each
     main's riser run from a confluence that three legs hold to the forward deck, in place of a
     single attach point. The bridle's geometry is an estimate (anchors 0.36-0.46 m around each
     bag, legs 0.7 m); summary.json gives each leg's peak tension (riser_loads, legs_peak_N). -->
<scene title="stress: apex-forward main bag extraction, mains on three-leg bridles">
  <include file="apex_forward_bag_extraction.xml"/>
  <parachute name="main" kind="main">
    <!-- estimate: two anchors at 0.95 m radius 20 deg either side of the bag, one at 0.45 m radius inboard -->
    <attach x="3.20" y="0.00000" z="0.90000" unit="m">
      <leg x="3.05" y="0.32492" z="0.89271" length="0.7 m"/>
      <leg x="3.05" y="-0.32492" z="0.89271" length="0.7 m"/>
      <leg x="3.10" y="0.00000" z="0.45000" length="0.7 m"/>
    </attach>
    <attach x="3.20" y="-0.77942" z="-0.45000" unit="m">
      <leg x="3.05" y="-0.93557" z="-0.16497" length="0.7 m"/>
      <leg x="3.05" y="-0.61065" z="-0.72774" length="0.7 m"/>
      <leg x="3.10" y="-0.38971" z="-0.22500" length="0.7 m"/>
    </attach>
    <attach x="3.20" y="0.77942" z="-0.45000" unit="m">
      <leg x="3.05" y="0.61065" z="-0.72774" length="0.7 m"/>
      <leg x="3.05" y="0.93557" z="-0.16497" length="0.7 m"/>
      <leg x="3.10" y="0.38971" z="-0.22500" length="0.7 m"/>
    </attach>
  </parachute>
</scene>
