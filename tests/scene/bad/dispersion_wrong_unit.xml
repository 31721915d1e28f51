<!-- expect: 5: unit 'deg' is of angle, but path 'initial.speed' in add mode takes a velocity (units: -->
<scene>
  <include file="../data/base_ok.xml"/>
  <dispersion path="initial.speed"
              distribution="uniform" min="-5" max="5" unit="deg"/>
</scene>
