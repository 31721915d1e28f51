<!-- expect: 4: attribute 'value' is empty -->
<scene>
  <include file="../data/base_ok.xml"/>
  <gravity value=""/>
</scene>
