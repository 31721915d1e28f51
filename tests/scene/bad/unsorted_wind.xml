<!-- expect: 7: wind point altitudes must be strictly increasing: 2000 m follows 3000 m (line 6) -->
<scene>
  <include file="../data/base_ok.xml"/>
  <wind>
    <point altitude="0" speed="5" direction="270"/>
    <point altitude="3000" speed="10" direction="280"/>
    <point altitude="2000" speed="20" direction="290"/>
  </wind>
</scene>
