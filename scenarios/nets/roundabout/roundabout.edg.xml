<edges>
    <edge id="ring0" from="r0" to="r1" numLanes="1" speed="8.33" priority="3" width="5.0" shape="25.00,0.00 24.52,4.88 23.10,9.57 20.79,13.89 17.68,17.68"/>
    <edge id="ring1" from="r1" to="r2" numLanes="1" speed="8.33" priority="3" width="5.0" shape="17.68,17.68 13.89,20.79 9.57,23.10 4.88,24.52 0.00,25.00"/>
    <edge id="ring2" from="r2" to="r3" numLanes="1" speed="8.33" priority="3" width="5.0" shape="0.00,25.00 -4.88,24.52 -9.57,23.10 -13.89,20.79 -17.68,17.68"/>
    <edge id="ring3" from="r3" to="r4" numLanes="1" speed="8.33" priority="3" width="5.0" shape="-17.68,17.68 -20.79,13.89 -23.10,9.57 -24.52,4.88 -25.00,0.00"/>
    <edge id="ring4" from="r4" to="r5" numLanes="1" speed="8.33" priority="3" width="5.0" shape="-25.00,0.00 -24.52,-4.88 -23.10,-9.57 -20.79,-13.89 -17.68,-17.68"/>
    <edge id="ring5" from="r5" to="r6" numLanes="1" speed="8.33" priority="3" width="5.0" shape="-17.68,-17.68 -13.89,-20.79 -9.57,-23.10 -4.88,-24.52 -0.00,-25.00"/>
    <edge id="ring6" from="r6" to="r7" numLanes="1" speed="8.33" priority="3" width="5.0" shape="-0.00,-25.00 4.88,-24.52 9.57,-23.10 13.89,-20.79 17.68,-17.68"/>
    <edge id="ring7" from="r7" to="r0" numLanes="1" speed="8.33" priority="3" width="5.0" shape="17.68,-17.68 20.79,-13.89 23.10,-9.57 24.52,-4.88 25.00,-0.00"/>
    <edge id="e_in" from="e" to="r0" numLanes="1" speed="13.89" priority="1"/>
    <edge id="e_out" from="r0" to="e" numLanes="1" speed="13.89" priority="1"/>
    <edge id="n_in" from="n" to="r2" numLanes="1" speed="13.89" priority="1"/>
    <edge id="n_out" from="r2" to="n" numLanes="1" speed="13.89" priority="1"/>
    <edge id="w_in" from="w" to="r4" numLanes="1" speed="13.89" priority="1"/>
    <edge id="w_out" from="r4" to="w" numLanes="1" speed="13.89" priority="1"/>
    <edge id="s_in" from="s" to="r6" numLanes="1" speed="13.89" priority="1"/>
    <edge id="s_out" from="r6" to="s" numLanes="1" speed="13.89" priority="1"/>
</edges>
