<!-- Single-lane roundabout (radius 25 m) with four two-way arms. -->
<nodes>
    <node id="r0" x="25.00" y="0.00" type="priority"/>
    <node id="r1" x="17.68" y="17.68" type="priority"/>
    <node id="r2" x="0.00" y="25.00" type="priority"/>
    <node id="r3" x="-17.68" y="17.68" type="priority"/>
    <node id="r4" x="-25.00" y="0.00" type="priority"/>
    <node id="r5" x="-17.68" y="-17.68" type="priority"/>
    <node id="r6" x="-0.00" y="-25.00" type="priority"/>
    <node id="r7" x="17.68" y="-17.68" type="priority"/>
    <node id="e" x="150.00" y="0.00" type="priority"/>
    <node id="n" x="0.00" y="150.00" type="priority"/>
    <node id="w" x="-150.00" y="0.00" type="priority"/>
    <node id="s" x="-0.00" y="-150.00" type="priority"/>
</nodes>
