<!-- Three-lane motorway with a one-lane on-ramp joining through a 100 m acceleration lane. -->
<nodes>
    <node id="m0" x="0" y="0" type="priority"/>
    <node id="m1" x="250" y="0" type="priority"/>
    <node id="m2" x="350" y="0" type="priority"/>
    <node id="m3" x="700" y="0" type="priority"/>
    <node id="r0" x="60" y="-80" type="priority"/>
</nodes>
