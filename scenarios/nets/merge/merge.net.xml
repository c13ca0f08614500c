<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 07:33:47 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="merge/merge.nod.xml"/>
        <edge-files value="merge/merge.edg.xml"/>
    </input>

    <output>
        <output-file value="merge/merge.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-80.00,700.00,0.00" origBoundary="0.00,-80.00,700.00,0.00" projParameter="!"/>

    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="22.23" length="3.13" shape="228.50,-11.32 231.63,-11.20"/>
    </edge>
    <edge id=":m1_1" function="internal">
        <lane id=":m1_1_0" index="0" speed="27.78" length="3.13" shape="228.50,-8.00 231.63,-8.00"/>
        <lane id=":m1_1_1" index="1" speed="27.78" length="3.13" shape="228.50,-4.80 231.63,-4.80"/>
        <lane id=":m1_1_2" index="2" speed="27.78" length="3.13" shape="228.50,-1.60 231.63,-1.60"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="27.78" length="8.00" shape="346.00,-8.00 354.00,-8.00"/>
        <lane id=":m2_0_1" index="1" speed="27.78" length="8.00" shape="346.00,-4.80 354.00,-4.80"/>
        <lane id=":m2_0_2" index="2" speed="27.78" length="8.00" shape="346.00,-1.60 354.00,-1.60"/>
    </edge>

    <edge id="main_in" from="m0" to="m1" priority="3">
        <lane id="main_in_0" index="0" speed="27.78" length="228.50" shape="0.00,-8.00 228.50,-8.00"/>
        <lane id="main_in_1" index="1" speed="27.78" length="228.50" shape="0.00,-4.80 228.50,-4.80"/>
        <lane id="main_in_2" index="2" speed="27.78" length="228.50" shape="0.00,-1.60 228.50,-1.60"/>
    </edge>
    <edge id="main_out" from="m2" to="m3" priority="3">
        <lane id="main_out_0" index="0" speed="27.78" length="346.00" shape="354.00,-8.00 700.00,-8.00"/>
        <lane id="main_out_1" index="1" speed="27.78" length="346.00" shape="354.00,-4.80 700.00,-4.80"/>
        <lane id="main_out_2" index="2" speed="27.78" length="346.00" shape="354.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="merge" from="m1" to="m2" priority="3">
        <lane id="merge_0" index="0" speed="27.78" length="114.37" acceleration="1" shape="231.63,-11.20 346.00,-11.20"/>
        <lane id="merge_1" index="1" speed="27.78" length="114.37" shape="231.63,-8.00 346.00,-8.00"/>
        <lane id="merge_2" index="2" speed="27.78" length="114.37" shape="231.63,-4.80 346.00,-4.80"/>
        <lane id="merge_3" index="3" speed="27.78" length="114.37" shape="231.63,-1.60 346.00,-1.60"/>
    </edge>
    <edge id="ramp" from="r0" to="m1" priority="1" shape="60.00,-80.00 150.00,-40.00 200.00,-12.00 250.00,-8.00">
        <lane id="ramp_0" index="0" speed="16.67" length="183.71" shape="60.65,-81.46 150.72,-41.43 200.48,-13.57 228.50,-11.32"/>
    </edge>

    <junction id="m0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="m1" type="priority" x="250.00" y="0.00" incLanes="ramp_0 main_in_0 main_in_1 main_in_2" intLanes=":m1_0_0 :m1_1_0 :m1_1_1 :m1_1_2" shape="231.63,0.00 231.63,-12.80 228.63,-12.92 228.38,-9.73 228.50,-9.60 228.50,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="350.00" y="0.00" incLanes="merge_0 merge_1 merge_2 merge_3" intLanes=":m2_0_0 :m2_0_1 :m2_0_2" shape="354.00,0.00 354.00,-9.60 350.97,-10.43 349.03,-11.97 347.79,-12.56 346.00,-12.80 346.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m3" type="dead_end" x="700.00" y="0.00" incLanes="main_out_0 main_out_1 main_out_2" intLanes="" shape="700.00,-9.60 700.00,0.00"/>
    <junction id="r0" type="dead_end" x="60.00" y="-80.00" incLanes="" intLanes="" shape="60.00,-80.00 61.30,-82.92"/>

    <connection from="main_in" to="merge" fromLane="0" toLane="1" via=":m1_1_0" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="1" toLane="2" via=":m1_1_1" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="2" toLane="3" via=":m1_1_2" dir="s" state="M"/>
    <connection from="merge" to="main_out" fromLane="1" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="merge" to="main_out" fromLane="2" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="merge" to="main_out" fromLane="3" toLane="2" via=":m2_0_2" dir="s" state="M"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>

    <connection from=":m1_0" to="merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":m2_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="main_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="main_out" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
