<!-- expect: 4: include cycle: include_cycle.xml -> include_cycle.xml -->
<scene>
  <include file="../data/base_ok.xml"/>
  <include file="include_cycle.xml"/>
</scene>
