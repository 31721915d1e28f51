<!-- expect: 3: included file -->
<scene>
  <include file="no_such_base.xml"/>
</scene>
