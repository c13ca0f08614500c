<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15 11:41:27 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout/roundabout.nod.xml"/>
        <edge-files value="roundabout/roundabout.edg.xml"/>
    </input>

    <output>
        <output-file value="roundabout/roundabout.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
        <roundabouts.guess value="true"/>
    </processing>

    <building_defaults>
        <default.lanewidth value="3.5"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,150.00,150.00" origBoundary="-150.00,-150.00,150.00,150.00" projParameter="!"/>

    <edge id=":r0_0" function="internal">
        <lane id=":r0_0_0" index="0" speed="7.36" length="9.12" width="5.00" shape="33.31,1.75 30.92,2.07 29.00,3.01 27.55,4.59 26.55,6.81"/>
    </edge>
    <edge id=":r0_1" function="internal">
        <lane id=":r0_1_0" index="0" speed="7.50" length="9.12" width="3.50" shape="26.55,-6.81 27.55,-4.59 29.00,-3.01 30.92,-2.07 33.31,-1.75"/>
    </edge>
    <edge id=":r0_2" function="internal">
        <lane id=":r0_2_0" index="0" speed="8.33" length="13.82" width="5.00" shape="26.55,-6.81 27.36,-3.33 27.64,-0.00 27.36,3.33 26.55,6.81"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" speed="8.33" length="0.49" width="5.00" shape="19.61,19.27 19.52,19.38 19.45,19.45 19.38,19.52 19.27,19.61"/>
    </edge>
    <edge id=":r2_0" function="internal">
        <lane id=":r2_0_0" index="0" speed="7.36" length="9.12" width="5.00" shape="-1.75,33.31 -2.07,30.92 -3.01,29.00 -4.59,27.55 -6.81,26.55"/>
    </edge>
    <edge id=":r2_1" function="internal">
        <lane id=":r2_1_0" index="0" speed="7.50" length="9.12" width="3.50" shape="6.81,26.55 4.59,27.55 3.01,29.00 2.07,30.92 1.75,33.31"/>
    </edge>
    <edge id=":r2_2" function="internal">
        <lane id=":r2_2_0" index="0" speed="8.33" length="13.82" width="5.00" shape="6.81,26.55 3.33,27.36 0.00,27.64 -3.33,27.36 -6.81,26.55"/>
    </edge>
    <edge id=":r3_0" function="internal">
        <lane id=":r3_0_0" index="0" speed="8.33" length="0.49" width="5.00" shape="-19.27,19.61 -19.38,19.52 -19.45,19.45 -19.52,19.38 -19.61,19.27"/>
    </edge>
    <edge id=":r4_0" function="internal">
        <lane id=":r4_0_0" index="0" speed="7.50" length="9.12" width="3.50" shape="-26.55,6.81 -27.55,4.59 -29.00,3.01 -30.92,2.07 -33.31,1.75"/>
    </edge>
    <edge id=":r4_1" function="internal">
        <lane id=":r4_1_0" index="0" speed="8.33" length="13.82" width="5.00" shape="-26.55,6.81 -27.36,3.33 -27.64,0.00 -27.36,-3.33 -26.55,-6.81"/>
    </edge>
    <edge id=":r4_2" function="internal">
        <lane id=":r4_2_0" index="0" speed="7.36" length="9.12" width="5.00" shape="-33.31,-1.75 -30.92,-2.07 -29.00,-3.01 -27.55,-4.59 -26.55,-6.81"/>
    </edge>
    <edge id=":r5_0" function="internal">
        <lane id=":r5_0_0" index="0" speed="8.33" length="0.49" width="5.00" shape="-19.61,-19.27 -19.52,-19.38 -19.45,-19.45 -19.38,-19.52 -19.27,-19.61"/>
    </edge>
    <edge id=":r6_0" function="internal">
        <lane id=":r6_0_0" index="0" speed="7.36" length="9.12" width="5.00" shape="1.75,-33.31 2.07,-30.92 3.01,-29.00 4.59,-27.55 6.81,-26.55"/>
    </edge>
    <edge id=":r6_1" function="internal">
        <lane id=":r6_1_0" index="0" speed="7.50" length="9.12" width="3.50" shape="-6.81,-26.55 -4.59,-27.55 -3.01,-29.00 -2.07,-30.92 -1.75,-33.31"/>
    </edge>
    <edge id=":r6_2" function="internal">
        <lane id=":r6_2_0" index="0" speed="8.33" length="13.82" width="5.00" shape="-6.81,-26.55 -3.33,-27.36 -0.00,-27.64 3.33,-27.36 6.81,-26.55"/>
    </edge>
    <edge id=":r7_0" function="internal">
        <lane id=":r7_0_0" index="0" speed="8.33" length="0.49" width="5.00" shape="19.27,-19.61 19.38,-19.52 19.45,-19.45 19.52,-19.38 19.61,-19.27"/>
    </edge>

    <edge id="e_in" from="e" to="r0" priority="1">
        <lane id="e_in_0" index="0" speed="13.89" length="116.69" width="3.50" shape="150.00,1.75 33.31,1.75"/>
    </edge>
    <edge id="e_out" from="r0" to="e" priority="1">
        <lane id="e_out_0" index="0" speed="13.89" length="116.69" width="3.50" shape="33.31,-1.75 150.00,-1.75"/>
    </edge>
    <edge id="n_in" from="n" to="r2" priority="1">
        <lane id="n_in_0" index="0" speed="13.89" length="116.69" width="3.50" shape="-1.75,150.00 -1.75,33.31"/>
    </edge>
    <edge id="n_out" from="r2" to="n" priority="1">
        <lane id="n_out_0" index="0" speed="13.89" length="116.69" width="3.50" shape="1.75,33.31 1.75,150.00"/>
    </edge>
    <edge id="ring0" from="r0" to="r1" priority="3" shape="25.00,0.00 24.52,4.88 23.10,9.57 20.79,13.89 17.68,17.68">
        <lane id="ring0_0" index="0" speed="8.33" length="14.43" width="5.00" shape="26.55,6.81 25.42,10.53 22.88,15.29 19.61,19.27"/>
    </edge>
    <edge id="ring1" from="r1" to="r2" priority="3" shape="17.68,17.68 13.89,20.79 9.57,23.10 4.88,24.52 0.00,25.00">
        <lane id="ring1_0" index="0" speed="8.33" length="14.43" width="5.00" shape="19.27,19.61 15.29,22.88 10.53,25.42 6.81,26.55"/>
    </edge>
    <edge id="ring2" from="r2" to="r3" priority="3" shape="0.00,25.00 -4.88,24.52 -9.57,23.10 -13.89,20.79 -17.68,17.68">
        <lane id="ring2_0" index="0" speed="8.33" length="14.43" width="5.00" shape="-6.81,26.55 -10.53,25.42 -15.29,22.88 -19.27,19.61"/>
    </edge>
    <edge id="ring3" from="r3" to="r4" priority="3" shape="-17.68,17.68 -20.79,13.89 -23.10,9.57 -24.52,4.88 -25.00,0.00">
        <lane id="ring3_0" index="0" speed="8.33" length="14.43" width="5.00" shape="-19.61,19.27 -22.88,15.29 -25.42,10.53 -26.55,6.81"/>
    </edge>
    <edge id="ring4" from="r4" to="r5" priority="3" shape="-25.00,0.00 -24.52,-4.88 -23.10,-9.57 -20.79,-13.89 -17.68,-17.68">
        <lane id="ring4_0" index="0" speed="8.33" length="14.43" width="5.00" shape="-26.55,-6.81 -25.42,-10.53 -22.88,-15.29 -19.61,-19.27"/>
    </edge>
    <edge id="ring5" from="r5" to="r6" priority="3" shape="-17.68,-17.68 -13.89,-20.79 -9.57,-23.10 -4.88,-24.52 0.00,-25.00">
        <lane id="ring5_0" index="0" speed="8.33" length="14.43" width="5.00" shape="-19.27,-19.61 -15.29,-22.88 -10.53,-25.42 -6.81,-26.55"/>
    </edge>
    <edge id="ring6" from="r6" to="r7" priority="3" shape="0.00,-25.00 4.88,-24.52 9.57,-23.10 13.89,-20.79 17.68,-17.68">
        <lane id="ring6_0" index="0" speed="8.33" length="14.43" width="5.00" shape="6.81,-26.55 10.53,-25.42 15.29,-22.88 19.27,-19.61"/>
    </edge>
    <edge id="ring7" from="r7" to="r0" priority="3" shape="17.68,-17.68 20.79,-13.89 23.10,-9.57 24.52,-4.88 25.00,0.00">
        <lane id="ring7_0" index="0" speed="8.33" length="14.43" width="5.00" shape="19.61,-19.27 22.88,-15.29 25.42,-10.53 26.55,-6.81"/>
    </edge>
    <edge id="s_in" from="s" to="r6" priority="1">
        <lane id="s_in_0" index="0" speed="13.89" length="116.69" width="3.50" shape="1.75,-150.00 1.75,-33.31"/>
    </edge>
    <edge id="s_out" from="r6" to="s" priority="1">
        <lane id="s_out_0" index="0" speed="13.89" length="116.69" width="3.50" shape="-1.75,-33.31 -1.75,-150.00"/>
    </edge>
    <edge id="w_in" from="w" to="r4" priority="1">
        <lane id="w_in_0" index="0" speed="13.89" length="116.69" width="3.50" shape="-150.00,-1.75 -33.31,-1.75"/>
    </edge>
    <edge id="w_out" from="r4" to="w" priority="1">
        <lane id="w_out_0" index="0" speed="13.89" length="116.69" width="3.50" shape="-33.31,1.75 -150.00,1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="150.00" y="0.00" incLanes="e_out_0" intLanes="" shape="150.00,0.00 150.00,-3.50 150.00,0.00"/>
    <junction id="n" type="dead_end" x="0.00" y="150.00" incLanes="n_out_0" intLanes="" shape="0.00,150.00 3.50,150.00 0.00,150.00"/>
    <junction id="r0" type="priority" x="25.00" y="0.00" incLanes="e_in_0 ring7_0" intLanes=":r0_0_0 :r0_1_0 :r0_2_0" shape="33.31,3.50 33.31,-3.50 31.44,-3.90 30.68,-4.39 30.03,-5.08 29.50,-5.97 29.08,-7.06 24.01,-6.55 24.80,-3.84 25.28,-1.76 25.44,-0.00 25.28,1.76 24.80,3.84 24.01,6.55 29.08,7.06 30.03,5.08 30.68,4.39 31.44,3.90 32.32,3.60">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r1" type="priority" x="17.68" y="17.68" incLanes="ring0_0" intLanes=":r1_0_0" shape="21.55,20.85 17.68,17.68 20.85,21.55 21.13,21.31 21.22,21.22 21.31,21.13 21.41,21.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r2" type="priority" x="0.00" y="25.00" incLanes="n_in_0 ring1_0" intLanes=":r2_0_0 :r2_1_0 :r2_2_0" shape="-3.50,33.31 3.50,33.31 3.90,31.44 4.39,30.68 5.08,30.03 5.97,29.50 7.06,29.08 6.55,24.01 3.84,24.80 1.76,25.28 0.00,25.44 -1.76,25.28 -3.84,24.80 -6.55,24.01 -7.06,29.08 -5.08,30.03 -4.39,30.68 -3.90,31.44 -3.60,32.32">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r3" type="priority" x="-17.68" y="17.68" incLanes="ring2_0" intLanes=":r3_0_0" shape="-20.85,21.55 -17.68,17.68 -21.55,20.85 -21.31,21.13 -21.22,21.22 -21.13,21.31 -21.01,21.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r4" type="priority" x="-25.00" y="0.00" incLanes="ring3_0 w_in_0" intLanes=":r4_0_0 :r4_1_0 :r4_2_0" shape="-29.08,7.06 -24.01,6.55 -24.80,3.84 -25.28,1.76 -25.44,0.00 -25.28,-1.76 -24.80,-3.84 -24.01,-6.55 -29.08,-7.06 -30.03,-5.08 -30.68,-4.39 -31.44,-3.90 -32.32,-3.60 -33.31,-3.50 -33.31,3.50 -31.44,3.90 -30.68,4.39 -30.03,5.08 -29.50,5.97">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="r5" type="priority" x="-17.68" y="-17.68" incLanes="ring4_0" intLanes=":r5_0_0" shape="-17.68,-17.68 -20.85,-21.55 -21.13,-21.31 -21.22,-21.22 -21.31,-21.13 -21.41,-21.01 -21.55,-20.85">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r6" type="priority" x="0.00" y="-25.00" incLanes="s_in_0 ring5_0" intLanes=":r6_0_0 :r6_1_0 :r6_2_0" shape="6.55,-24.01 7.06,-29.08 5.08,-30.03 4.39,-30.68 3.90,-31.44 3.60,-32.32 3.50,-33.31 -3.50,-33.31 -3.90,-31.44 -4.39,-30.68 -5.08,-30.03 -5.97,-29.50 -7.06,-29.08 -6.55,-24.01 -3.84,-24.80 -1.76,-25.28 -0.00,-25.44 1.76,-25.28 3.84,-24.80">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r7" type="priority" x="17.68" y="-17.68" incLanes="ring6_0" intLanes=":r7_0_0" shape="17.68,-17.68 21.55,-20.85 21.31,-21.13 21.22,-21.22 21.13,-21.31 21.01,-21.41 20.85,-21.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s" type="dead_end" x="0.00" y="-150.00" incLanes="s_out_0" intLanes="" shape="0.00,-150.00 -3.50,-150.00 0.00,-150.00"/>
    <junction id="w" type="dead_end" x="-150.00" y="0.00" incLanes="w_out_0" intLanes="" shape="-150.00,0.00 -150.00,3.50 -150.00,0.00"/>

    <connection from="e_in" to="ring0" fromLane="0" toLane="0" via=":r0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="n_in" to="ring2" fromLane="0" toLane="0" via=":r2_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="ring0" to="ring1" fromLane="0" toLane="0" via=":r1_0_0" dir="s" state="M"/>
    <connection from="ring1" to="n_out" fromLane="0" toLane="0" via=":r2_1_0" dir="r" state="M"/>
    <connection from="ring1" to="ring2" fromLane="0" toLane="0" via=":r2_2_0" dir="s" state="M"/>
    <connection from="ring2" to="ring3" fromLane="0" toLane="0" via=":r3_0_0" dir="s" state="M"/>
    <connection from="ring3" to="w_out" fromLane="0" toLane="0" via=":r4_0_0" dir="r" state="M"/>
    <connection from="ring3" to="ring4" fromLane="0" toLane="0" via=":r4_1_0" dir="s" state="M"/>
    <connection from="ring4" to="ring5" fromLane="0" toLane="0" via=":r5_0_0" dir="s" state="M"/>
    <connection from="ring5" to="s_out" fromLane="0" toLane="0" via=":r6_1_0" dir="r" state="M"/>
    <connection from="ring5" to="ring6" fromLane="0" toLane="0" via=":r6_2_0" dir="s" state="M"/>
    <connection from="ring6" to="ring7" fromLane="0" toLane="0" via=":r7_0_0" dir="s" state="M"/>
    <connection from="ring7" to="e_out" fromLane="0" toLane="0" via=":r0_1_0" dir="r" state="M"/>
    <connection from="ring7" to="ring0" fromLane="0" toLane="0" via=":r0_2_0" dir="s" state="M"/>
    <connection from="s_in" to="ring6" fromLane="0" toLane="0" via=":r6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="w_in" to="ring4" fromLane="0" toLane="0" via=":r4_2_0" dir="r" state="m" visibility="9.00"/>

    <connection from=":r0_0" to="ring0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r0_1" to="e_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r0_2" to="ring0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_0" to="ring1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_0" to="ring2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2_1" to="n_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2_2" to="ring2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3_0" to="ring3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4_0" to="w_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4_1" to="ring4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4_2" to="ring4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5_0" to="ring5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6_0" to="ring6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r6_1" to="s_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r6_2" to="ring6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r7_0" to="ring7" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="r0 r1 r2 r3 r4 r5 r6 r7" edges="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7"/>

</net>
