<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 08:27:18 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="tjunction/tjunction.nod.xml"/>
        <edge-files value="tjunction/tjunction.edg.xml"/>
    </input>

    <output>
        <output-file value="tjunction/tjunction.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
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

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,200.00,0.00" origBoundary="-200.00,-200.00,200.00,0.00" projParameter="!"/>

    <edge id=":j_0" function="internal">
        <lane id=":j_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="7.50,1.75 -7.50,1.75"/>
    </edge>
    <edge id=":j_1" function="internal">
        <lane id=":j_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="7.50,1.75 3.45,1.17 3.10,0.96"/>
    </edge>
    <edge id=":j_6" function="internal">
        <lane id=":j_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="3.10,0.96 0.56,-0.56 -1.17,-3.45 -1.75,-7.50"/>
    </edge>
    <edge id=":j_2" function="internal">
        <lane id=":j_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,-7.50 2.11,-4.98 3.19,-3.19 4.98,-2.11 7.50,-1.75"/>
    </edge>
    <edge id=":j_3" function="internal">
        <lane id=":j_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="1.75,-7.50 1.17,-3.45 -0.56,-0.56 -3.45,1.17 -7.50,1.75"/>
    </edge>
    <edge id=":j_4" function="internal">
        <lane id=":j_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-7.50,-1.75 -4.98,-2.11 -3.19,-3.19 -2.11,-4.98 -1.75,-7.50"/>
    </edge>
    <edge id=":j_5" function="internal">
        <lane id=":j_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-7.50,-1.75 7.50,-1.75"/>
    </edge>

    <edge id="e_in" from="e" to="j" priority="2">
        <lane id="e_in_0" index="0" speed="13.89" length="192.50" width="3.50" shape="200.00,1.75 7.50,1.75"/>
    </edge>
    <edge id="e_out" from="j" to="e" priority="2">
        <lane id="e_out_0" index="0" speed="13.89" length="192.50" width="3.50" shape="7.50,-1.75 200.00,-1.75"/>
    </edge>
    <edge id="s_in" from="s" to="j" priority="1">
        <lane id="s_in_0" index="0" speed="11.11" length="192.50" width="3.50" shape="1.75,-200.00 1.75,-7.50"/>
    </edge>
    <edge id="s_out" from="j" to="s" priority="1">
        <lane id="s_out_0" index="0" speed="11.11" length="192.50" width="3.50" shape="-1.75,-7.50 -1.75,-200.00"/>
    </edge>
    <edge id="w_in" from="w" to="j" priority="2">
        <lane id="w_in_0" index="0" speed="13.89" length="192.50" width="3.50" shape="-200.00,-1.75 -7.50,-1.75"/>
    </edge>
    <edge id="w_out" from="j" to="w" priority="2">
        <lane id="w_out_0" index="0" speed="13.89" length="192.50" width="3.50" shape="-7.50,1.75 -200.00,1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="200.00" y="0.00" incLanes="e_out_0" intLanes="" shape="200.00,0.00 200.00,-3.50 200.00,0.00"/>
    <junction id="j" type="priority" x="0.00" y="0.00" incLanes="e_in_0 s_in_0 w_in_0" intLanes=":j_0_0 :j_6_0 :j_2_0 :j_3_0 :j_4_0 :j_5_0" shape="7.50,3.50 7.50,-3.50 5.28,-3.94 4.50,-4.50 3.94,-5.28 3.61,-6.28 3.50,-7.50 -3.50,-7.50 -3.94,-5.28 -4.50,-4.50 -5.28,-3.94 -6.28,-3.61 -7.50,-3.50 -7.50,3.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="s" type="dead_end" x="0.00" y="-200.00" incLanes="s_out_0" intLanes="" shape="0.00,-200.00 -3.50,-200.00 0.00,-200.00"/>
    <junction id="w" type="dead_end" x="-200.00" y="0.00" incLanes="w_out_0" intLanes="" shape="-200.00,0.00 -200.00,3.50 -200.00,0.00"/>

    <junction id=":j_6_0" type="internal" x="3.10" y="0.96" incLanes=":j_1_0 w_in_0" intLanes=":j_3_0 :j_4_0 :j_5_0"/>

    <connection from="e_in" to="w_out" fromLane="0" toLane="0" via=":j_0_0" dir="s" state="M"/>
    <connection from="e_in" to="s_out" fromLane="0" toLane="0" via=":j_1_0" dir="l" state="m"/>
    <connection from="s_in" to="e_out" fromLane="0" toLane="0" via=":j_2_0" dir="r" state="m"/>
    <connection from="s_in" to="w_out" fromLane="0" toLane="0" via=":j_3_0" dir="l" state="m"/>
    <connection from="w_in" to="s_out" fromLane="0" toLane="0" via=":j_4_0" dir="r" state="M"/>
    <connection from="w_in" to="e_out" fromLane="0" toLane="0" via=":j_5_0" dir="s" state="M"/>

    <connection from=":j_0" to="w_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j_1" to="s_out" fromLane="0" toLane="0" via=":j_6_0" dir="l" state="m"/>
    <connection from=":j_6" to="s_out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j_2" to="e_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j_3" to="w_out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j_4" to="s_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j_5" to="e_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
