<!-- expect: 42: <sequence> needs a <window> element -->
<!-- The test base without its <window>: a vehicle-specific figure is never a silent default (issue 18). -->
<scene title="test base">
  <vehicle name="capsule">
    <mass value="9300"/>
    <inertia xx="24000" yy="21000" zz="20500"/>
    <cg x="1.10" y="0" z="-0.10"/>
    <moment_reference x="1.00" y="0" z="0"/>
    <reference area="19.87" length="5.03"/>
    <aero static_alpha="../data/static_alpha.csv" static_beta="../data/static_beta.csv" damping="../data/damping.csv"/>
    <mesh file="../data/box.obj" scale="2.2496"/>   <!-- 2.236 m across (its apex 1.118 m off +x): scaled to the 5.03 m reference length -->
  </vehicle>
  <parachute name="drogue" kind="drogue">
    <attach x="3.53" y="0.30" z="-1.85"/>
    <attach x="3.53" y="-0.30" z="-1.85"/>
    <riser length="30.5" stiffness="40000" damping="2000"/>
    <canopy mass="36" diameter="7.0104"/>
    <stage drag_area="7.4"/>
    <stage drag_area="21.0" delay="8"/>
    <deploy trigger="altitude" altitude="7620" mortar_speed="40"/>
    <mortar_direction x="0.83" y="0" z="-0.56"/>
  </parachute>
  <parachute name="main_pilot" kind="main_pilot">
    <attach x="3.2" y="0" z="0.9"/>
    <attach x="3.2" y="-0.78" z="-0.45"/>
    <riser length="15" stiffness="20000" damping="300"/>
    <canopy mass="5" diameter="3.35"/>
    <stage drag_area="4.85" fill_time="0.3"/>
    <deploy trigger="release" mortar_speed="35"/>
    <mortar_direction x="1" y="0" z="0"/>
  </parachute>
  <parachute name="main" kind="main">
    <attach x="3.2" y="0" z="0.9"/>
    <attach x="3.2" y="-0.78" z="-0.45"/>
    <riser length="80" stiffness="30000" damping="3000"/>
    <canopy mass="140" diameter="35.4"/>
    <stage drag_area="233" fill_time="1"/>
    <stage drag_area="800" delay="4" fill_time="2.5"/>
    <deploy trigger="extraction" extracted_by="main_pilot"/>
    <mortar_direction x="1" y="0" z="0"/>
  </parachute>
  <sequence>
  </sequence>
  <wind>
    <point altitude="0" speed="5" direction="270"/>
    <point altitude="3000" speed="10" direction="280"/>
  </wind>
  <initial altitude="7700" speed="187" flight_path="-60" alpha="165"/>
  <integration step="0.0025" record_every="4"/>
</scene>
