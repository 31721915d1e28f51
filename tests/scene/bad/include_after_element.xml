<!-- expect: 4: <include> must come before every other element -->
<scene title="x">
  <gravity value="9.8"/>
  <include file="../data/base_ok.xml"/>
</scene>
