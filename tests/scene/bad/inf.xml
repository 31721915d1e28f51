<!-- expect: 5: attribute 'area': 'inf m^2' is not a finite number -->
<scene>
  <include file="../data/base_ok.xml"/>
  <vehicle>
    <reference area="inf m^2"/>
  </vehicle>
</scene>
