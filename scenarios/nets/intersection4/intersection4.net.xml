<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 08:27:18 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="intersection4/intersection4.nod.xml"/>
        <edge-files value="intersection4/intersection4.edg.xml"/>
    </input>

    <output>
        <output-file value="intersection4/intersection4.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-200.00,-200.00,200.00,200.00" origBoundary="-200.00,-200.00,200.00,200.00" projParameter="!"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-5.25,11.00 -5.61,8.48 -6.69,6.69 -8.48,5.61 -11.00,5.25"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,11.00 -5.25,-11.00"/>
        <lane id=":c_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,11.00 -1.75,-11.00"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-1.75,11.00 -0.95,5.42"/>
    </edge>
    <edge id=":c_16" function="internal">
        <lane id=":c_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-0.95,5.42 1.44,1.44 5.42,-0.95 11.00,-1.75"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="11.00,5.25 8.48,5.61 6.69,6.69 5.61,8.48 5.25,11.00"/>
    </edge>
    <edge id=":c_5" function="internal">
        <lane id=":c_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="11.00,5.25 -11.00,5.25"/>
        <lane id=":c_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="11.00,1.75 -11.00,1.75"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="11.00,1.75 5.42,0.95"/>
    </edge>
    <edge id=":c_17" function="internal">
        <lane id=":c_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="5.42,0.95 1.44,-1.44 -0.95,-5.42 -1.75,-11.00"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="5.25,-11.00 5.61,-8.48 6.69,-6.69 8.48,-5.61 11.00,-5.25"/>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,-11.00 5.25,11.00"/>
        <lane id=":c_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,-11.00 1.75,11.00"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="1.75,-11.00 0.95,-5.42"/>
    </edge>
    <edge id=":c_18" function="internal">
        <lane id=":c_18_0" index="0" speed="9.55" length="14.93" width="3.50" shape="0.95,-5.42 -1.44,-1.44 -5.42,0.95 -11.00,1.75"/>
    </edge>
    <edge id=":c_12" function="internal">
        <lane id=":c_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-11.00,-5.25 -8.48,-5.61 -6.69,-6.69 -5.61,-8.48 -5.25,-11.00"/>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-11.00,-5.25 11.00,-5.25"/>
        <lane id=":c_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-11.00,-1.75 11.00,-1.75"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-11.00,-1.75 -5.42,-0.95"/>
    </edge>
    <edge id=":c_19" function="internal">
        <lane id=":c_19_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-5.42,-0.95 -1.44,1.44 0.95,5.42 1.75,11.00"/>
    </edge>

    <edge id="e_in" from="e" to="c" priority="-1">
        <lane id="e_in_0" index="0" speed="13.89" length="189.00" width="3.50" shape="200.00,5.25 11.00,5.25"/>
        <lane id="e_in_1" index="1" speed="13.89" length="189.00" width="3.50" shape="200.00,1.75 11.00,1.75"/>
    </edge>
    <edge id="e_out" from="c" to="e" priority="-1">
        <lane id="e_out_0" index="0" speed="13.89" length="189.00" width="3.50" shape="11.00,-5.25 200.00,-5.25"/>
        <lane id="e_out_1" index="1" speed="13.89" length="189.00" width="3.50" shape="11.00,-1.75 200.00,-1.75"/>
    </edge>
    <edge id="n_in" from="n" to="c" priority="-1">
        <lane id="n_in_0" index="0" speed="13.89" length="189.00" width="3.50" shape="-5.25,200.00 -5.25,11.00"/>
        <lane id="n_in_1" index="1" speed="13.89" length="189.00" width="3.50" shape="-1.75,200.00 -1.75,11.00"/>
    </edge>
    <edge id="n_out" from="c" to="n" priority="-1">
        <lane id="n_out_0" index="0" speed="13.89" length="189.00" width="3.50" shape="5.25,11.00 5.25,200.00"/>
        <lane id="n_out_1" index="1" speed="13.89" length="189.00" width="3.50" shape="1.75,11.00 1.75,200.00"/>
    </edge>
    <edge id="s_in" from="s" to="c" priority="-1">
        <lane id="s_in_0" index="0" speed="13.89" length="189.00" width="3.50" shape="5.25,-200.00 5.25,-11.00"/>
        <lane id="s_in_1" index="1" speed="13.89" length="189.00" width="3.50" shape="1.75,-200.00 1.75,-11.00"/>
    </edge>
    <edge id="s_out" from="c" to="s" priority="-1">
        <lane id="s_out_0" index="0" speed="13.89" length="189.00" width="3.50" shape="-5.25,-11.00 -5.25,-200.00"/>
        <lane id="s_out_1" index="1" speed="13.89" length="189.00" width="3.50" shape="-1.75,-11.00 -1.75,-200.00"/>
    </edge>
    <edge id="w_in" from="w" to="c" priority="-1">
        <lane id="w_in_0" index="0" speed="13.89" length="189.00" width="3.50" shape="-200.00,-5.25 -11.00,-5.25"/>
        <lane id="w_in_1" index="1" speed="13.89" length="189.00" width="3.50" shape="-200.00,-1.75 -11.00,-1.75"/>
    </edge>
    <edge id="w_out" from="c" to="w" priority="-1">
        <lane id="w_out_0" index="0" speed="13.89" length="189.00" width="3.50" shape="-11.00,5.25 -200.00,5.25"/>
        <lane id="w_out_1" index="1" speed="13.89" length="189.00" width="3.50" shape="-11.00,1.75 -200.00,1.75"/>
    </edge>

    <tlLogic id="c" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="c" type="traffic_light" x="0.00" y="0.00" incLanes="n_in_0 n_in_1 e_in_0 e_in_1 s_in_0 s_in_1 w_in_0 w_in_1" intLanes=":c_0_0 :c_1_0 :c_1_1 :c_16_0 :c_4_0 :c_5_0 :c_5_1 :c_17_0 :c_8_0 :c_9_0 :c_9_1 :c_18_0 :c_12_0 :c_13_0 :c_13_1 :c_19_0" shape="-7.00,11.00 7.00,11.00 7.44,8.78 8.00,8.00 8.78,7.44 9.78,7.11 11.00,7.00 11.00,-7.00 8.78,-7.44 8.00,-8.00 7.44,-8.78 7.11,-9.78 7.00,-11.00 -7.00,-11.00 -7.44,-8.78 -8.00,-8.00 -8.78,-7.44 -9.78,-7.11 -11.00,-7.00 -11.00,7.00 -8.78,7.44 -8.00,8.00 -7.44,8.78 -7.11,9.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="e" type="dead_end" x="200.00" y="0.00" incLanes="e_out_0 e_out_1" intLanes="" shape="200.00,0.00 200.00,-7.00 200.00,0.00"/>
    <junction id="n" type="dead_end" x="0.00" y="200.00" incLanes="n_out_0 n_out_1" intLanes="" shape="0.00,200.00 7.00,200.00 0.00,200.00"/>
    <junction id="s" type="dead_end" x="0.00" y="-200.00" incLanes="s_out_0 s_out_1" intLanes="" shape="0.00,-200.00 -7.00,-200.00 0.00,-200.00"/>
    <junction id="w" type="dead_end" x="-200.00" y="0.00" incLanes="w_out_0 w_out_1" intLanes="" shape="-200.00,0.00 -200.00,7.00 -200.00,0.00"/>

    <junction id=":c_16_0" type="internal" x="-0.95" y="5.42" incLanes=":c_3_0 s_in_0 s_in_1" intLanes=":c_5_0 :c_5_1 :c_7_0 :c_8_0 :c_9_0 :c_9_1 :c_13_0 :c_13_1 :c_15_0"/>
    <junction id=":c_17_0" type="internal" x="5.42" y="0.95" incLanes=":c_7_0 w_in_0 w_in_1" intLanes=":c_1_0 :c_1_1 :c_3_0 :c_9_0 :c_9_1 :c_11_0 :c_12_0 :c_13_0 :c_13_1"/>
    <junction id=":c_18_0" type="internal" x="0.95" y="-5.42" incLanes=":c_11_0 n_in_0 n_in_1" intLanes=":c_0_0 :c_1_0 :c_1_1 :c_5_0 :c_5_1 :c_7_0 :c_13_0 :c_13_1 :c_15_0"/>
    <junction id=":c_19_0" type="internal" x="-5.42" y="-0.95" incLanes=":c_15_0 e_in_0 e_in_1" intLanes=":c_1_0 :c_1_1 :c_3_0 :c_4_0 :c_5_0 :c_5_1 :c_9_0 :c_9_1 :c_11_0"/>

    <connection from="e_in" to="n_out" fromLane="0" toLane="0" via=":c_4_0" tl="c" linkIndex="4" dir="r" state="o"/>
    <connection from="e_in" to="w_out" fromLane="0" toLane="0" via=":c_5_0" tl="c" linkIndex="5" dir="s" state="o"/>
    <connection from="e_in" to="w_out" fromLane="1" toLane="1" via=":c_5_1" tl="c" linkIndex="6" dir="s" state="o"/>
    <connection from="e_in" to="s_out" fromLane="1" toLane="1" via=":c_7_0" tl="c" linkIndex="7" dir="l" state="o"/>
    <connection from="n_in" to="w_out" fromLane="0" toLane="0" via=":c_0_0" tl="c" linkIndex="0" dir="r" state="O"/>
    <connection from="n_in" to="s_out" fromLane="0" toLane="0" via=":c_1_0" tl="c" linkIndex="1" dir="s" state="O"/>
    <connection from="n_in" to="s_out" fromLane="1" toLane="1" via=":c_1_1" tl="c" linkIndex="2" dir="s" state="O"/>
    <connection from="n_in" to="e_out" fromLane="1" toLane="1" via=":c_3_0" tl="c" linkIndex="3" dir="l" state="o"/>
    <connection from="s_in" to="e_out" fromLane="0" toLane="0" via=":c_8_0" tl="c" linkIndex="8" dir="r" state="O"/>
    <connection from="s_in" to="n_out" fromLane="0" toLane="0" via=":c_9_0" tl="c" linkIndex="9" dir="s" state="O"/>
    <connection from="s_in" to="n_out" fromLane="1" toLane="1" via=":c_9_1" tl="c" linkIndex="10" dir="s" state="O"/>
    <connection from="s_in" to="w_out" fromLane="1" toLane="1" via=":c_11_0" tl="c" linkIndex="11" dir="l" state="o"/>
    <connection from="w_in" to="s_out" fromLane="0" toLane="0" via=":c_12_0" tl="c" linkIndex="12" dir="r" state="o"/>
    <connection from="w_in" to="e_out" fromLane="0" toLane="0" via=":c_13_0" tl="c" linkIndex="13" dir="s" state="o"/>
    <connection from="w_in" to="e_out" fromLane="1" toLane="1" via=":c_13_1" tl="c" linkIndex="14" dir="s" state="o"/>
    <connection from="w_in" to="n_out" fromLane="1" toLane="1" via=":c_15_0" tl="c" linkIndex="15" dir="l" state="o"/>

    <connection from=":c_0" to="w_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_1" to="s_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_1" to="s_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_3" to="e_out" fromLane="0" toLane="1" via=":c_16_0" dir="l" state="m"/>
    <connection from=":c_16" to="e_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c_4" to="n_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_5" to="w_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_5" to="w_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_7" to="s_out" fromLane="0" toLane="1" via=":c_17_0" dir="l" state="m"/>
    <connection from=":c_17" to="s_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c_8" to="e_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_9" to="n_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_9" to="n_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_11" to="w_out" fromLane="0" toLane="1" via=":c_18_0" dir="l" state="m"/>
    <connection from=":c_18" to="w_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c_12" to="s_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c_13" to="e_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_13" to="e_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_15" to="n_out" fromLane="0" toLane="1" via=":c_19_0" dir="l" state="m"/>
    <connection from=":c_19" to="n_out" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
