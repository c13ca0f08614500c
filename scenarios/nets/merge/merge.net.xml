<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 08:27:18 by Eclipse SUMO netconvert Version 1.15.0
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-80.00,700.00,0.00" origBoundary="0.00,-80.00,700.00,0.00" projParameter="!"/>

    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="22.23" length="3.38" width="3.50" shape="237.60,-12.64 238.57,-12.42 239.25,-12.30 239.93,-12.26 240.94,-12.25"/>
    </edge>
    <edge id=":m1_1" function="internal">
        <lane id=":m1_1_0" index="0" speed="27.78" length="3.42" width="3.50" shape="237.52,-8.75 240.94,-8.75"/>
        <lane id=":m1_1_1" index="1" speed="27.78" length="3.42" width="3.50" shape="237.52,-5.25 240.94,-5.25"/>
        <lane id=":m1_1_2" index="2" speed="27.78" length="3.42" width="3.50" shape="237.52,-1.75 240.94,-1.75"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="27.78" length="8.00" width="3.50" shape="346.00,-8.75 354.00,-8.75"/>
        <lane id=":m2_0_1" index="1" speed="27.78" length="8.00" width="3.50" shape="346.00,-5.25 354.00,-5.25"/>
        <lane id=":m2_0_2" index="2" speed="27.78" length="8.00" width="3.50" shape="346.00,-1.75 354.00,-1.75"/>
    </edge>

    <edge id="main_in" from="m0" to="m1" priority="3">
        <lane id="main_in_0" index="0" speed="27.78" length="237.52" width="3.50" shape="0.00,-8.75 237.52,-8.75"/>
        <lane id="main_in_1" index="1" speed="27.78" length="237.52" width="3.50" shape="0.00,-5.25 237.52,-5.25"/>
        <lane id="main_in_2" index="2" speed="27.78" length="237.52" width="3.50" shape="0.00,-1.75 237.52,-1.75"/>
    </edge>
    <edge id="main_out" from="m2" to="m3" priority="3">
        <lane id="main_out_0" index="0" speed="27.78" length="346.00" width="3.50" shape="354.00,-8.75 700.00,-8.75"/>
        <lane id="main_out_1" index="1" speed="27.78" length="346.00" width="3.50" shape="354.00,-5.25 700.00,-5.25"/>
        <lane id="main_out_2" index="2" speed="27.78" length="346.00" width="3.50" shape="354.00,-1.75 700.00,-1.75"/>
    </edge>
    <edge id="merge" from="m1" to="m2" priority="3">
        <lane id="merge_0" index="0" speed="27.78" length="105.06" width="3.50" acceleration="1" shape="240.94,-12.25 346.00,-12.25"/>
        <lane id="merge_1" index="1" speed="27.78" length="105.06" width="3.50" shape="240.94,-8.75 346.00,-8.75"/>
        <lane id="merge_2" index="2" speed="27.78" length="105.06" width="3.50" shape="240.94,-5.25 346.00,-5.25"/>
        <lane id="merge_3" index="3" speed="27.78" length="105.06" width="3.50" shape="240.94,-1.75 346.00,-1.75"/>
    </edge>
    <edge id="ramp" from="r0" to="m1" priority="1" shape="60.00,-80.00 70.92,-74.59 81.70,-69.38 92.32,-64.36 102.80,-59.52 113.12,-54.88 123.30,-50.42 133.32,-46.16 143.20,-42.08 152.93,-38.20 162.50,-34.50 171.93,-30.99 181.20,-27.68 190.32,-24.55 199.30,-21.62 208.12,-18.88 216.80,-16.32 225.32,-13.96 233.70,-11.78 241.93,-9.80 250.00,-8.00">
        <lane id="ramp_0" index="0" speed="16.67" length="190.16" width="3.50" shape="60.78,-81.57 71.69,-76.16 82.45,-70.96 93.06,-65.95 103.53,-61.11 113.83,-56.48 123.99,-52.03 134.00,-47.77 143.86,-43.70 153.57,-39.83 163.12,-36.14 172.53,-32.63 181.78,-29.33 190.88,-26.21 199.83,-23.29 208.63,-20.55 217.28,-18.00 225.77,-15.65 234.12,-13.48 237.60,-12.64"/>
    </edge>

    <junction id="m0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>
    <junction id="m1" type="priority" x="250.00" y="0.00" incLanes="ramp_0 main_in_0 main_in_1 main_in_2" intLanes=":m1_0_0 :m1_1_0 :m1_1_1 :m1_1_2" shape="240.94,0.00 240.94,-14.00 239.83,-14.01 239.44,-14.04 239.06,-14.11 238.60,-14.20 237.98,-14.35 237.22,-10.93 237.52,-10.50 237.52,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="350.00" y="0.00" incLanes="merge_0 merge_1 merge_2 merge_3" intLanes=":m2_0_0 :m2_0_1 :m2_0_2" shape="354.00,0.00 354.00,-10.50 350.96,-11.41 349.04,-13.09 347.81,-13.74 346.00,-14.00 346.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m3" type="dead_end" x="700.00" y="0.00" incLanes="main_out_0 main_out_1 main_out_2" intLanes="" shape="700.00,-10.50 700.00,0.00"/>
    <junction id="r0" type="dead_end" x="60.00" y="-80.00" incLanes="" intLanes="" shape="60.00,-80.00 61.55,-83.14"/>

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
