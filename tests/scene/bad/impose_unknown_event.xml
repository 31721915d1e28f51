<!-- expect: 4: landing -->
<scene>
  <include file="../data/base_ok.xml"/>
  <impose event="landing" alpha="60 deg"/>
</scene>
