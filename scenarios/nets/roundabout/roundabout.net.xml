<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 07:33:48 by Eclipse SUMO netconvert Version 1.15.0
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
        <lane id=":r0_0_0" index="0" speed="7.03" length="8.31" shape="31.53,1.60 29.53,1.91 27.89,2.85 26.61,4.41 25.67,6.60"/>
    </edge>
    <edge id=":r0_1" function="internal">
        <lane id=":r0_1_0" index="0" speed="7.03" length="8.31" shape="25.67,-6.60 26.61,-4.41 27.89,-2.85 29.53,-1.91 31.53,-1.60"/>
    </edge>
    <edge id=":r0_2" function="internal">
        <lane id=":r0_2_0" index="0" speed="8.33" length="13.41" shape="25.67,-6.60 26.49,-3.19 26.76,-0.00 26.49,3.19 25.67,6.60"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" speed="8.33" length="0.31" shape="18.92,18.69 18.86,18.77 18.81,18.81 18.77,18.86 18.69,18.92"/>
    </edge>
    <edge id=":r2_0" function="internal">
        <lane id=":r2_0_0" index="0" speed="7.03" length="8.31" shape="-1.60,31.53 -1.91,29.53 -2.85,27.89 -4.41,26.61 -6.60,25.67"/>
    </edge>
    <edge id=":r2_1" function="internal">
        <lane id=":r2_1_0" index="0" speed="7.03" length="8.31" shape="6.60,25.67 4.41,26.61 2.85,27.89 1.91,29.53 1.60,31.53"/>
    </edge>
    <edge id=":r2_2" function="internal">
        <lane id=":r2_2_0" index="0" speed="8.33" length="13.41" shape="6.60,25.67 3.19,26.49 0.00,26.76 -3.19,26.49 -6.60,25.67"/>
    </edge>
    <edge id=":r3_0" function="internal">
        <lane id=":r3_0_0" index="0" speed="8.33" length="0.31" shape="-18.69,18.92 -18.77,18.86 -18.81,18.81 -18.86,18.77 -18.92,18.69"/>
    </edge>
    <edge id=":r4_0" function="internal">
        <lane id=":r4_0_0" index="0" speed="7.03" length="8.31" shape="-25.67,6.60 -26.61,4.41 -27.89,2.85 -29.53,1.91 -31.53,1.60"/>
    </edge>
    <edge id=":r4_1" function="internal">
        <lane id=":r4_1_0" index="0" speed="8.33" length="13.41" shape="-25.67,6.60 -26.49,3.19 -26.76,0.00 -26.49,-3.19 -25.67,-6.60"/>
    </edge>
    <edge id=":r4_2" function="internal">
        <lane id=":r4_2_0" index="0" speed="7.03" length="8.31" shape="-31.53,-1.60 -29.53,-1.91 -27.89,-2.85 -26.61,-4.41 -25.67,-6.60"/>
    </edge>
    <edge id=":r5_0" function="internal">
        <lane id=":r5_0_0" index="0" speed="8.33" length="0.31" shape="-18.92,-18.69 -18.86,-18.77 -18.81,-18.81 -18.77,-18.86 -18.69,-18.92"/>
    </edge>
    <edge id=":r6_0" function="internal">
        <lane id=":r6_0_0" index="0" speed="7.03" length="8.31" shape="1.60,-31.53 1.91,-29.53 2.85,-27.89 4.41,-26.61 6.60,-25.67"/>
    </edge>
    <edge id=":r6_1" function="internal">
        <lane id=":r6_1_0" index="0" speed="7.03" length="8.31" shape="-6.60,-25.67 -4.41,-26.61 -2.85,-27.89 -1.91,-29.53 -1.60,-31.53"/>
    </edge>
    <edge id=":r6_2" function="internal">
        <lane id=":r6_2_0" index="0" speed="8.33" length="13.41" shape="-6.60,-25.67 -3.19,-26.49 -0.00,-26.76 3.19,-26.49 6.60,-25.67"/>
    </edge>
    <edge id=":r7_0" function="internal">
        <lane id=":r7_0_0" index="0" speed="8.33" length="0.31" shape="18.69,-18.92 18.77,-18.86 18.81,-18.81 18.86,-18.77 18.92,-18.69"/>
    </edge>

    <edge id="e_in" from="e" to="r0" priority="1">
        <lane id="e_in_0" index="0" speed="13.89" length="118.47" shape="150.00,1.60 31.53,1.60"/>
    </edge>
    <edge id="e_out" from="r0" to="e" priority="1">
        <lane id="e_out_0" index="0" speed="13.89" length="118.47" shape="31.53,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="n_in" from="n" to="r2" priority="1">
        <lane id="n_in_0" index="0" speed="13.89" length="118.47" shape="-1.60,150.00 -1.60,31.53"/>
    </edge>
    <edge id="n_out" from="r2" to="n" priority="1">
        <lane id="n_out_0" index="0" speed="13.89" length="118.47" shape="1.60,31.53 1.60,150.00"/>
    </edge>
    <edge id="ring0" from="r0" to="r1" priority="3" shape="25.00,0.00 24.52,4.88 23.10,9.57 20.79,13.89 17.68,17.68">
        <lane id="ring0_0" index="0" speed="8.33" length="14.02" shape="25.67,6.60 24.59,10.19 22.13,14.78 18.92,18.69"/>
    </edge>
    <edge id="ring1" from="r1" to="r2" priority="3" shape="17.68,17.68 13.89,20.79 9.57,23.10 4.88,24.52 0.00,25.00">
        <lane id="ring1_0" index="0" speed="8.33" length="14.02" shape="18.69,18.92 14.78,22.13 10.19,24.59 6.60,25.67"/>
    </edge>
    <edge id="ring2" from="r2" to="r3" priority="3" shape="0.00,25.00 -4.88,24.52 -9.57,23.10 -13.89,20.79 -17.68,17.68">
        <lane id="ring2_0" index="0" speed="8.33" length="14.02" shape="-6.60,25.67 -10.19,24.59 -14.78,22.13 -18.69,18.92"/>
    </edge>
    <edge id="ring3" from="r3" to="r4" priority="3" shape="-17.68,17.68 -20.79,13.89 -23.10,9.57 -24.52,4.88 -25.00,0.00">
        <lane id="ring3_0" index="0" speed="8.33" length="14.02" shape="-18.92,18.69 -22.13,14.78 -24.59,10.19 -25.67,6.60"/>
    </edge>
    <edge id="ring4" from="r4" to="r5" priority="3" shape="-25.00,0.00 -24.52,-4.88 -23.10,-9.57 -20.79,-13.89 -17.68,-17.68">
        <lane id="ring4_0" index="0" speed="8.33" length="14.02" shape="-25.67,-6.60 -24.59,-10.19 -22.13,-14.78 -18.92,-18.69"/>
    </edge>
    <edge id="ring5" from="r5" to="r6" priority="3" shape="-17.68,-17.68 -13.89,-20.79 -9.57,-23.10 -4.88,-24.52 0.00,-25.00">
        <lane id="ring5_0" index="0" speed="8.33" length="14.02" shape="-18.69,-18.92 -14.78,-22.13 -10.19,-24.59 -6.60,-25.67"/>
    </edge>
    <edge id="ring6" from="r6" to="r7" priority="3" shape="0.00,-25.00 4.88,-24.52 9.57,-23.10 13.89,-20.79 17.68,-17.68">
        <lane id="ring6_0" index="0" speed="8.33" length="14.02" shape="6.60,-25.67 10.19,-24.59 14.78,-22.13 18.69,-18.92"/>
    </edge>
    <edge id="ring7" from="r7" to="r0" priority="3" shape="17.68,-17.68 20.79,-13.89 23.10,-9.57 24.52,-4.88 25.00,0.00">
        <lane id="ring7_0" index="0" speed="8.33" length="14.02" shape="18.92,-18.69 22.13,-14.78 24.59,-10.19 25.67,-6.60"/>
    </edge>
    <edge id="s_in" from="s" to="r6" priority="1">
        <lane id="s_in_0" index="0" speed="13.89" length="118.47" shape="1.60,-150.00 1.60,-31.53"/>
    </edge>
    <edge id="s_out" from="r6" to="s" priority="1">
        <lane id="s_out_0" index="0" speed="13.89" length="118.47" shape="-1.60,-31.53 -1.60,-150.00"/>
    </edge>
    <edge id="w_in" from="w" to="r4" priority="1">
        <lane id="w_in_0" index="0" speed="13.89" length="118.47" shape="-150.00,-1.60 -31.53,-1.60"/>
    </edge>
    <edge id="w_out" from="r4" to="w" priority="1">
        <lane id="w_out_0" index="0" speed="13.89" length="118.47" shape="-31.53,1.60 -150.00,1.60"/>
    </edge>

    <junction id="e" type="dead_end" x="150.00" y="0.00" incLanes="e_out_0" intLanes="" shape="150.00,0.00 150.00,-3.20 150.00,0.00"/>
    <junction id="n" type="dead_end" x="0.00" y="150.00" incLanes="n_out_0" intLanes="" shape="0.00,150.00 3.20,150.00 0.00,150.00"/>
    <junction id="r0" type="priority" x="25.00" y="0.00" incLanes="e_in_0 ring7_0" intLanes=":r0_0_0 :r0_1_0 :r0_2_0" shape="31.53,3.20 31.53,-3.20 29.65,-3.60 28.89,-4.09 28.24,-4.78 27.71,-5.67 27.29,-6.76 24.05,-6.43 24.83,-3.77 25.29,-1.73 25.45,-0.00 25.29,1.73 24.83,3.77 24.05,6.43 27.29,6.76 28.24,4.78 28.89,4.09 29.65,3.60 30.53,3.30">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r1" type="priority" x="17.68" y="17.68" incLanes="ring0_0" intLanes=":r1_0_0" shape="20.15,19.71 17.68,17.68 19.71,20.15 19.89,20.00 19.95,19.95 20.00,19.89 20.07,19.81">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r2" type="priority" x="0.00" y="25.00" incLanes="n_in_0 ring1_0" intLanes=":r2_0_0 :r2_1_0 :r2_2_0" shape="-3.20,31.53 3.20,31.53 3.60,29.65 4.09,28.89 4.78,28.24 5.67,27.71 6.76,27.29 6.43,24.05 3.77,24.83 1.73,25.29 0.00,25.45 -1.73,25.29 -3.77,24.83 -6.43,24.05 -6.76,27.29 -4.78,28.24 -4.09,28.89 -3.60,29.65 -3.30,30.53">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r3" type="priority" x="-17.68" y="17.68" incLanes="ring2_0" intLanes=":r3_0_0" shape="-19.71,20.15 -17.68,17.68 -20.15,19.71 -20.00,19.89 -19.95,19.95 -19.89,20.00 -19.81,20.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r4" type="priority" x="-25.00" y="0.00" incLanes="ring3_0 w_in_0" intLanes=":r4_0_0 :r4_1_0 :r4_2_0" shape="-27.29,6.76 -24.05,6.43 -24.83,3.77 -25.29,1.73 -25.45,0.00 -25.29,-1.73 -24.83,-3.77 -24.05,-6.43 -27.29,-6.76 -28.24,-4.78 -28.89,-4.09 -29.65,-3.60 -30.53,-3.30 -31.53,-3.20 -31.53,3.20 -29.65,3.60 -28.89,4.09 -28.24,4.78 -27.71,5.67">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="r5" type="priority" x="-17.68" y="-17.68" incLanes="ring4_0" intLanes=":r5_0_0" shape="-17.68,-17.68 -19.71,-20.15 -19.89,-20.00 -19.95,-19.95 -20.00,-19.89 -20.07,-19.81 -20.15,-19.71">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="r6" type="priority" x="0.00" y="-25.00" incLanes="s_in_0 ring5_0" intLanes=":r6_0_0 :r6_1_0 :r6_2_0" shape="6.43,-24.05 6.76,-27.29 4.78,-28.24 4.09,-28.89 3.60,-29.65 3.30,-30.53 3.20,-31.53 -3.20,-31.53 -3.60,-29.65 -4.09,-28.89 -4.78,-28.24 -5.67,-27.71 -6.76,-27.29 -6.43,-24.05 -3.77,-24.83 -1.73,-25.29 -0.00,-25.45 1.73,-25.29 3.77,-24.83">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="r7" type="priority" x="17.68" y="-17.68" incLanes="ring6_0" intLanes=":r7_0_0" shape="17.68,-17.68 20.15,-19.71 20.00,-19.89 19.95,-19.95 19.89,-20.00 19.81,-20.07 19.71,-20.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s" type="dead_end" x="0.00" y="-150.00" incLanes="s_out_0" intLanes="" shape="0.00,-150.00 -3.20,-150.00 0.00,-150.00"/>
    <junction id="w" type="dead_end" x="-150.00" y="0.00" incLanes="w_out_0" intLanes="" shape="-150.00,0.00 -150.00,3.20 -150.00,0.00"/>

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
