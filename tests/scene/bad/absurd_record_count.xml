<!-- expect: 5: would record 3.6e+07 rows, more than the limit of 5e+06 -->
<scene>
  <include file="../data/base_ok.xml"/>
  <sequence max_time="3600"/>
  <integration step="1e-4" record_every="1"/>
</scene>
