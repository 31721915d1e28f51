<!-- expect: 4: attribute 'record_every': '2.5' is not a whole number -->
<scene>
  <include file="../data/base_ok.xml"/>
  <integration step="0.002" record_every="2.5"/>
</scene>
