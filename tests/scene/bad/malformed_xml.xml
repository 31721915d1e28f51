<!-- expect: 4: malformed XML -->
<scene>
  <vehicle>
    <mass value="9300"/
  </vehicle>
</scene>
