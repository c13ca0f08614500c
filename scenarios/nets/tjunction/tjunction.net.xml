<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 07:33:48 by Eclipse SUMO netconvert Version 1.15.0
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
        <lane id=":j_0_0" index="0" speed="13.89" length="14.40" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":j_1" function="internal">
        <lane id=":j_1_0" index="0" speed="8.00" length="4.07" shape="7.20,1.60 3.35,1.05 3.20,0.96"/>
    </edge>
    <edge id=":j_6" function="internal">
        <lane id=":j_6_0" index="0" speed="8.00" length="10.13" shape="3.20,0.96 0.60,-0.60 -1.05,-3.35 -1.60,-7.20"/>
    </edge>
    <edge id=":j_2" function="internal">
        <lane id=":j_2_0" index="0" speed="6.51" length="9.03" shape="1.60,-7.20 1.95,-4.75 3.00,-3.00 4.75,-1.95 7.20,-1.60"/>
    </edge>
    <edge id=":j_3" function="internal">
        <lane id=":j_3_0" index="0" speed="8.00" length="14.19" shape="1.60,-7.20 1.05,-3.35 -0.60,-0.60 -3.35,1.05 -7.20,1.60"/>
    </edge>
    <edge id=":j_4" function="internal">
        <lane id=":j_4_0" index="0" speed="6.51" length="9.03" shape="-7.20,-1.60 -4.75,-1.95 -3.00,-3.00 -1.95,-4.75 -1.60,-7.20"/>
    </edge>
    <edge id=":j_5" function="internal">
        <lane id=":j_5_0" index="0" speed="13.89" length="14.40" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>

    <edge id="e_in" from="e" to="j" priority="2">
        <lane id="e_in_0" index="0" speed="13.89" length="192.80" shape="200.00,1.60 7.20,1.60"/>
    </edge>
    <edge id="e_out" from="j" to="e" priority="2">
        <lane id="e_out_0" index="0" speed="13.89" length="192.80" shape="7.20,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="s_in" from="s" to="j" priority="1">
        <lane id="s_in_0" index="0" speed="11.11" length="192.80" shape="1.60,-200.00 1.60,-7.20"/>
    </edge>
    <edge id="s_out" from="j" to="s" priority="1">
        <lane id="s_out_0" index="0" speed="11.11" length="192.80" shape="-1.60,-7.20 -1.60,-200.00"/>
    </edge>
    <edge id="w_in" from="w" to="j" priority="2">
        <lane id="w_in_0" index="0" speed="13.89" length="192.80" shape="-200.00,-1.60 -7.20,-1.60"/>
    </edge>
    <edge id="w_out" from="j" to="w" priority="2">
        <lane id="w_out_0" index="0" speed="13.89" length="192.80" shape="-7.20,1.60 -200.00,1.60"/>
    </edge>

    <junction id="e" type="dead_end" x="200.00" y="0.00" incLanes="e_out_0" intLanes="" shape="200.00,0.00 200.00,-3.20 200.00,0.00"/>
    <junction id="j" type="priority" x="0.00" y="0.00" incLanes="e_in_0 s_in_0 w_in_0" intLanes=":j_0_0 :j_6_0 :j_2_0 :j_3_0 :j_4_0 :j_5_0" shape="7.20,3.20 7.20,-3.20 4.98,-3.64 4.20,-4.20 3.64,-4.98 3.31,-5.98 3.20,-7.20 -3.20,-7.20 -3.64,-4.98 -4.20,-4.20 -4.98,-3.64 -5.98,-3.31 -7.20,-3.20 -7.20,3.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="s" type="dead_end" x="0.00" y="-200.00" incLanes="s_out_0" intLanes="" shape="0.00,-200.00 -3.20,-200.00 0.00,-200.00"/>
    <junction id="w" type="dead_end" x="-200.00" y="0.00" incLanes="w_out_0" intLanes="" shape="-200.00,0.00 -200.00,3.20 -200.00,0.00"/>

    <junction id=":j_6_0" type="internal" x="3.20" y="0.96" incLanes=":j_1_0 w_in_0" intLanes=":j_3_0 :j_4_0 :j_5_0"/>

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
