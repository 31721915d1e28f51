<!-- expect: 3: is not a regular file -->
<scene>
  <include file="/dev/zero"/>
</scene>
