<edges>
    <edge id="main_in" from="m0" to="m1" numLanes="3" speed="27.78" priority="3"/>
    <edge id="ramp" from="r0" to="m1" numLanes="1" speed="16.67" priority="1" shape="60,-80 150,-40 200,-12 250,-8"/>
    <edge id="merge" from="m1" to="m2" numLanes="4" speed="27.78" priority="3"/>
    <edge id="main_out" from="m2" to="m3" numLanes="3" speed="27.78" priority="3"/>
</edges>
