<edges>
    <edge id="main_in" from="m0" to="m1" numLanes="3" speed="27.78" priority="3"/>
    <edge id="ramp" from="r0" to="m1" numLanes="1" speed="16.67" priority="1" shape="60.00,-80.00 70.92,-74.59 81.70,-69.38 92.32,-64.36 102.80,-59.52 113.12,-54.88 123.30,-50.42 133.32,-46.16 143.20,-42.08 152.93,-38.20 162.50,-34.50 171.93,-30.99 181.20,-27.68 190.32,-24.55 199.30,-21.62 208.12,-18.88 216.80,-16.32 225.32,-13.96 233.70,-11.78 241.93,-9.80 250.00,-8.00"/>
    <edge id="merge" from="m1" to="m2" numLanes="4" speed="27.78" priority="3"/>
    <edge id="main_out" from="m2" to="m3" numLanes="3" speed="27.78" priority="3"/>
</edges>
