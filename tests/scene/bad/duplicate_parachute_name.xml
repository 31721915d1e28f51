<!-- expect: 6: <parachute> name 'extra' is not unique (first at line 4) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <parachute name="extra" kind="drogue">
  </parachute>
  <parachute name="extra" kind="main">
  </parachute>
</scene>
