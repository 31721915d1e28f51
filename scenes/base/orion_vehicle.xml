<?xml version="1.0"?>
<!-- An Orion-like crew module (reference/vehicle.md). Each number is marked paper, public or estimate. -->
<scene>
  <vehicle name="capsule">
    <mass value="9300 kg"/>                                   <!-- public: mass at parachute deploy -->
    <inertia xx="24000" yy="21000" zz="20500" unit="kg*m^2"/> <!-- estimate: Apollo scaled by m D^2 -->
    <cg x="1.10" y="0.002738" z="0.15" unit="m"/>             <!-- estimate: the offset that trims the axisymmetric tables at 165 deg (assets/aero/README.md) -->
    <moment_reference x="1.00" y="0" z="0" unit="m"/>         <!-- estimate: the aero tables' MRP -->
    <reference area="19.87 m^2" length="5.03 m"/>             <!-- public: pi D^2 / 4 and D, D = 5.03 m -->
    <!-- estimate: tables shaped to the paper's trim (165 deg) and slopes (II.A); see assets/aero -->
    <aero static_alpha="../../assets/aero/static_alpha.csv"
          static_beta="../../assets/aero/static_beta.csv"
          damping="../../assets/aero/damping.csv"/>
    <mesh file="../../assets/mesh/capsule.obj"/>             <!-- public: 5.02 m, 57.5 deg cone -->
  </vehicle>
</scene>
