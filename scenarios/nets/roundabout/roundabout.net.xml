<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 08:27:18 by Eclipse SUMO netconvert Version 1.15.0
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
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,150.00,150.00" origBoundary="-150.00,-150.00,150.00,150.00" projParameter="!"/>

    <edge id=":r0_0" function="internal">
        <lane id=":r0_0_0" index="0" speed="7.16" length="8.56" width="3.50" shape="31.80,1.75 29.73,2.07 28.03,3.03 26.71,4.63 25.75,6.87"/>
    </edge>
    <edge id=":r0_1" function="internal">
        <lane id=":r0_1_0" index="0" speed="7.16" length="8.56" width="3.50" shape="25.75,-6.87 26.71,-4.63 28.03,-3.03 29.73,-2.07 31.80,-1.75"/>
    </edge>
    <edge id=":r0_2" function="internal">
        <lane id=":r0_2_0" index="0" speed="8.33" length="13.95" width="3.50" shape="25.75,-6.87 26.56,-3.38 26.83,-0.00 26.56,3.38 25.75,6.87"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" speed="8.33" length="0.34" width="3.50" shape="19.03,18.79 18.97,18.87 18.92,18.92 18.87,18.97 18.79,19.03"/>
    </edge>
    <edge id=":r2_0" function="internal">
        <lane id=":r2_0_0" index="0" speed="7.16" length="8.56" width="3.50" shape="-1.75,31.80 -2.07,29.73 -3.03,28.03 -4.63,26.71 -6.87,25.75"/>
    </edge>
    <edge id=":r2_1" function="internal">
        <lane id=":r2_1_0" index="0" speed="7.16" length="8.56" width="3.50" shape="6.87,25.75 4.63,26.71 3.03,28.03 2.07,29.73 1.75,31.80"/>
    </edge>
    <edge id=":r2_2" function="internal">
        <lane id=":r2_2_0" index="0" speed="8.33" length="13.95" width="3.50" shape="6.87,25.75 3.38,26.56 0.00,26.83 -3.38,26.56 -6.87,25.75"/>
    </edge>
    <edge id=":r3_0" function="internal">
        <lane id=":r3_0_0" index="0" speed="8.33" length="0.34" width="3.50" shape="-18.79,19.03 -18.87,18.97 -18.92,18.92 -18.97,18.87 -19.03,18.79"/>
    </edge>
    <edge id=":r4_0" function="internal">
        <lane id=":r4_0_0" index="0" speed="7.16" length="8.56" width="3.50" shape="-25.75,6.87 -26.71,4.63 -28.03,3.03 -29.73,2.07 -31.80,1.75"/>
    </edge>
    <edge id=":r4_1" function="internal">
        <lane id=":r4_1_0" index="0" speed="8.33" length="13.95" width="3.50" shape="-25.75,6.87 -26.56,3.38 -26.83,0.00 -26.56,-3.38 -25.75,-6.87"/>
    </edge>
    <edge id=":r4_2" function="internal">
        <lane id=":r4_2_0" index="0" speed="7.16" length="8.56" width="3.50" shape="-31.80,-1.75 -29.73,-2.07 -28.03,-3.03 -26.71,-4.63 -25.75,-6.87"/>
    </edge>
    <edge id=":r5_0" function="internal">
        <lane id=":r5_0_0" index="0" speed="8.33" length="0.34" width="3.50" shape="-19.03,-18.79 -18.97,-18.87 -18.92,-18.92 -18.87,-18.97 -18.79,-19.03"/>
    </edge>
    <edge id=":r6_0" function="internal">
        <lane id=":r6_0_0" index="0" speed="7.16" length="8.56" width="3.50" shape="1.75,-31.80 2.07,-29.73 3.03,-28.03 4.63,-26.71 6.87,-25.75"/>
    </edge>
    <edge id=":r6_1" function="internal">
        <lane id=":r6_1_0" index="0" speed="7.16" length="8.56" width="3.50" shape="-6.87,-25.75 -4.63,-26.71 -3.03,-28.03 -2.07,-29.73 -1.75,-31.80"/>
    </edge>
    <edge id=":r6_2" function="internal">
        <lane id=":r6_2_0" index="0" speed="8.33" length="13.95" width="3.50" shape="-6.87,-25.75 -3.38,-26.56 -0.00,-26.83 3.38,-26.56 6.87,-25.75"/>
    </edge>
    <edge id=":r7_0" function="internal">
        <lane id=":r7_0_0" index="0" speed="8.33" length="0.34" width="3.50" shape="18.79,-19.03 18.87,-18.97 18.92,-18.92 18.97,-18.87 19.03,-18.79"/>
    </edge>

    <edge id="e_in" from="e" to="r0" priority="1">
        <lane id="e_in_0" index="0" speed="13.89" length="118.20" width="3.50" shape="150.00,1.75 31.80,1.75"/>
    </edge>
    <edge id="e_out" from="r0" to="e" priority="1">
        <lane id="e_out_0" index="0" speed="13.89" length="118.20" width="3.50" shape="31.80,-1.75 150.00,-1.75"/>
    </edge>
    <edge id="n_in" from="n" to="r2" priority="1">
        <lane id="n_in_0" index="0" speed="13.89" length="118.20" width="3.50" shape="-1.75,150.00 -1.75,31.80"/>
    </edge>
    <edge id="n_out" from="r2" to="n" priority="1">
        <lane id="n_out_0" index="0" speed="13.89" length="118.20" width="3.50" shape="1.75,31.80 1.75,150.00"/>
    </edge>
    <edge id="ring0" from="r0" to="r1" priority="3" shape="25.00,0.00 24.52,4.88 23.10,9.57 20.79,13.89 17.68,17.68">
        <lane id="ring0_0" index="0" speed="8.33" length="13.84" width="3.50" shape="25.75,6.87 24.72,10.24 22.25,14.87 19.03,18.79"/>
    </edge>
    <edge id="ring1" from="r1" to="r2" priority="3" shape="17.68,17.68 13.89,20.79 9.57,23.10 4.88,24.52 0.00,25.00">
        <lane id="ring1_0" index="0" speed="8.33" length="13.84" width="3.50" shape="18.79,19.03 14.87,22.25 10.24,24.72 6.87,25.75"/>
    </edge>
    <edge id="ring2" from="r2" to="r3" priority="3" shape="0.00,25.00 -4.88,24.52 -9.57,23.10 -13.89,20.79 -17.68,17.68">
        <lane id="ring2_0" index="0" speed="8.33" length="13.84" width="3.50" shape="-6.87,25.75 -10.24,24.72 -14.87,22.25 -18.79,19.03"/>
    </edge>
    <edge id="ring3" from="r3" to="r4" priority="3" shape="-17.68,17.68 -20.79,13.89 -23.10,9.57 -24.52,4.88 -25.00,0.00">
        <lane id="ring3_0" index="0" speed="8.33" length="13.84" width="3.50" shape="-19.03,18.79 -22.25,14.87 -24.72,10.24 -25.75,6.87"/>
    </edge>
    <edge id="ring4" from="r4" to="r5" priority="3" shape="-25.00,0.00 -24.52,-4.88 -23.10,-9.57 -20.79,-13.89 -17.68,-17.68">
        <lane id="ring4_0" index="0" speed="8.33" length="13.84" width="3.50" shape="-25.75,-6.87 -24.72,-10.24 -22.25,-14.87 -19.03,-18.79"/>
    </edge>
    <edge id="ring5" from="r5" to="r6" priority="3" shape="-17.68,-17.68 -13.89,-20.79 -9.57,-23.10 -4.88,-24.52 0.00,-25.00">
        <lane id="ring5_0" index="0" speed="8.33" length="13.84" width="3.50" shape="-18.79,-19.03 -14.87,-22.25 -10.24,-24.72 -6.87,-25.75"/>
    </edge>
    <edge id="ring6" from="r6" to="r7" priority="3" shape="0.00,-25.00 4.88,-24.52 9.57,-23.10 13.89,-20.79 17.68,-17.68">
        <lane id="ring6_0" index="0" speed="8.33" length="13.84" width="3.50" shape="6.87,-25.75 10.24,-24.72 14.87,-22.25 18.79,-19.03"/>
    </edge>
    <edge id="ring7" from="r7" to="r0" priority="3" shape="17.68,-17.68 20.79,-13.89 23.10,-9.57 24.52,-4.88 25.00,0.00">
        <lane id="ring7_0" index="0" speed="8.33" length="13.84" width="3.50" shape="19.03,-18.79 22.25,-14.87 24.72,-10.24 25.75,-6.87"/>
    </edge>
    <edge id="s_in" from="s" to="r6" priority="1">
        <lane id="s_in_0" index="0" speed="13.89" length="118.20" width="3.50" shape="1.75,-150.00 1.75,-31.80"/>
    </edge>
    <edge id="s_out" from="r6" to="s" priority="1">
        <lane id="s_out_0" index="0" speed="13.89" length="118.20" width="3.50" shape="-1.75,-31.80 -1.75,-150.00"/>
    </edge>
    <edge id="w_in" from="w" to="r4" priority="1">
        <lane id="w_in_0" index="0" speed="13.89" length="118.20" width="3.50" shape="-150.00,-1.75 -31.80,-1.75"/>
    </edge>
    <edge id="w_out" from="r4" to="w" priority="1">
        <lane id="w_out_0" index="0" speed="13.89" length="118.20" width="3.50" shape="-31.80,1.75 -150.00,1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="150.00" y="0.00" incLanes="e_out_0" intLanes="" shape="150.00,0.00 150.00,-3.50 150.00,0.00"/>
    <junction id="n" type="dead_end" x="0.00" y="150.00" incLanes="n_out_0" intLanes="" shape="0.00,150.00 3.50,150.00 0.00,150.00"/>
    <junction id="r0" type="priority" x="25.00" y="0.00" incLanes="e_in_0 ring7_0" intLanes=":r0_0_0 :r0_1_0 :r0_2_0" shape="31.80,3.50 31.80,-3.50 29.90,-3.89 29.13,-4.39 28.47,-5.08 27.94,-5.96 27.52,-7.05 23.97,-6.69 24.78,-3.92 25.26,-1.80 25.43,0.00 25.26,1.80 24.78,3.92 23.97,6.69 27.52,7.05 28.47,5.08 29.13,4.39 29.90,3.89 30.79,3.60">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r1" type="priority" x="17.68" y="17.68" incLanes="ring0_0" intLanes=":r1_0_0" shape="20.39,19.90 17.68,17.68 19.90,20.39 20.10,20.22 20.16,20.16 20.22,20.10 20.29,20.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r2" type="priority" x="0.00" y="25.00" incLanes="n_in_0 ring1_0" intLanes=":r2_0_0 :r2_1_0 :r2_2_0" shape="-3.50,31.80 3.50,31.80 3.89,29.90 4.39,29.13 5.08,28.47 5.96,27.94 7.05,27.52 6.69,23.97 3.92,24.78 1.80,25.26 -0.00,25.43 -1.80,25.26 -3.92,24.78 -6.69,23.97 -7.05,27.52 -5.08,28.47 -4.39,29.13 -3.89,29.90 -3.60,30.79">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r3" type="priority" x="-17.68" y="17.68" incLanes="ring2_0" intLanes=":r3_0_0" shape="-19.90,20.39 -17.68,17.68 -20.39,19.90 -20.22,20.10 -20.16,20.16 -20.10,20.22 -20.01,20.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r4" type="priority" x="-25.00" y="0.00" incLanes="ring3_0 w_in_0" intLanes=":r4_0_0 :r4_1_0 :r4_2_0" shape="-27.52,7.05 -23.97,6.69 -24.78,3.92 -25.26,1.80 -25.43,-0.00 -25.26,-1.80 -24.78,-3.92 -23.97,-6.69 -27.52,-7.05 -28.47,-5.08 -29.13,-4.39 -29.90,-3.89 -30.79,-3.60 -31.80,-3.50 -31.80,3.50 -29.90,3.89 -29.13,4.39 -28.47,5.08 -27.94,5.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="r5" type="priority" x="-17.68" y="-17.68" incLanes="ring4_0" intLanes=":r5_0_0" shape="-17.68,-17.68 -19.90,-20.39 -20.10,-20.22 -20.16,-20.16 -20.22,-20.10 -20.29,-20.01 -20.39,-19.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r6" type="priority" x="0.00" y="-25.00" incLanes="s_in_0 ring5_0" intLanes=":r6_0_0 :r6_1_0 :r6_2_0" shape="6.69,-23.97 7.05,-27.52 5.08,-28.47 4.39,-29.13 3.89,-29.90 3.60,-30.79 3.50,-31.80 -3.50,-31.80 -3.89,-29.90 -4.39,-29.13 -5.08,-28.47 -5.96,-27.94 -7.05,-27.52 -6.69,-23.97 -3.92,-24.78 -1.80,-25.26 0.00,-25.43 1.80,-25.26 3.92,-24.78">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r7" type="priority" x="17.68" y="-17.68" incLanes="ring6_0" intLanes=":r7_0_0" shape="17.68,-17.68 20.39,-19.90 20.22,-20.10 20.16,-20.16 20.10,-20.22 20.01,-20.29 19.90,-20.39">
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
