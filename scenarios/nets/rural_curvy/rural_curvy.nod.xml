<!-- A 900 m two-lane rural road with S-bends (one lane per direction). -->
<nodes>
    <node id="a" x="0" y="0" type="priority"/>
    <node id="b" x="900" y="-0.00" type="priority"/>
</nodes>
