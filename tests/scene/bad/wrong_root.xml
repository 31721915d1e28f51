<!-- expect: 2: the root element must be <scene>, not <scenario> -->
<scenario>
</scenario>
