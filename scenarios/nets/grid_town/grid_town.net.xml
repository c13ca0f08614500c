<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 08:27:18 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="4"/>
        <grid.length value="100"/>
        <grid.attach-length value="0"/>
    </grid_network>

    <output>
        <output-file value="grid_town/grid_town.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.set value="B1,C2"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,300.00" origBoundary="0.00,0.00,300.00,300.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="-1.75,5.50 -1.30,2.33 0.06,0.06 2.33,-1.30 5.50,-1.75"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="5.50,1.75 3.86,1.98 2.69,2.69 1.98,3.86 1.75,5.50"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="3.50,3.50 -3.50,3.50"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.47" width="4.00" shape="5.50,-3.50 5.50,-5.50 1.98,-5.23 -0.81,-4.38 -2.92,-2.92 -4.38,-0.81 -5.23,1.98 -5.50,5.50 -3.50,5.50 -3.25,2.75 -2.50,0.50 -1.25,-1.25 0.50,-2.50 2.75,-3.25"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="3.50,5.50 5.50,5.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="-1.75,107.50 -1.75,92.50"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="-1.75,107.50 -1.17,103.45 -0.96,103.10"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="-0.96,103.10 0.56,100.56 3.45,98.83 7.50,98.25"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="7.50,101.75 4.98,102.11 3.19,103.19 2.11,104.98 1.75,107.50"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="7.50,101.75 3.45,101.17 0.56,99.44 -1.17,96.55 -1.75,92.50"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="1.75,92.50 2.11,95.02 3.19,96.81 3.50,97.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="1.75,92.50 1.75,107.50"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.50,97.00 4.98,97.89 7.50,98.25"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="3.50,105.50 -3.50,105.50"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="5.50,96.50 5.50,103.50"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="-3.50,94.50 3.50,94.50"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="-3.50,96.50 -3.50,92.50 -5.50,92.50 -5.50,107.50 -3.50,107.50 -3.50,103.50"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="3.50,107.50 5.50,107.50 7.50,105.50 7.50,103.50 6.28,103.61 5.28,103.94 4.50,104.50 3.94,105.28 3.61,106.28"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="7.50,96.50 7.50,94.50 5.50,92.50 3.50,92.50 3.61,93.72 3.94,94.72 4.50,95.50 5.28,96.06 6.28,96.39"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="-1.75,207.50 -1.75,192.50"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="-1.75,207.50 -1.17,203.45 -0.96,203.10"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="-0.96,203.10 0.56,200.56 3.45,198.83 7.50,198.25"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="7.50,201.75 4.98,202.11 3.19,203.19 2.11,204.98 1.75,207.50"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="7.50,201.75 3.45,201.17 0.56,199.44 -1.17,196.55 -1.75,192.50"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="1.75,192.50 2.11,195.02 3.19,196.81 3.50,197.00"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="1.75,192.50 1.75,207.50"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.50,197.00 4.98,197.89 7.50,198.25"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="3.50,205.50 -3.50,205.50"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="5.50,196.50 5.50,203.50"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="-3.50,194.50 3.50,194.50"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="-3.50,196.50 -3.50,192.50 -5.50,192.50 -5.50,207.50 -3.50,207.50 -3.50,203.50"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="3.50,207.50 5.50,207.50 7.50,205.50 7.50,203.50 6.28,203.61 5.28,203.94 4.50,204.50 3.94,205.28 3.61,206.28"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="7.50,196.50 7.50,194.50 5.50,192.50 3.50,192.50 3.61,193.72 3.94,194.72 4.50,195.50 5.28,196.06 6.28,196.39"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="5.50,301.75 2.33,301.30 0.06,299.94 -1.30,297.67 -1.75,294.50"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="1.75,294.50 1.98,296.14 2.69,297.31 3.86,298.02 5.50,298.25"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="3.50,296.50 3.50,303.50"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.47" width="4.00" shape="-3.50,294.50 -5.50,294.50 -5.23,298.02 -4.38,300.81 -2.92,302.92 -0.81,304.38 1.98,305.23 5.50,305.50 5.50,303.50 2.75,303.25 0.50,302.50 -1.25,301.25 -2.50,299.50 -3.25,297.25"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="5.50,296.50 5.50,294.50 3.50,294.50 3.56,295.11 3.72,295.61 4.00,296.00 4.39,296.28 4.89,296.44"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="98.25,7.50 97.89,4.98 96.81,3.19 95.02,2.11 92.50,1.75"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="98.25,7.50 98.83,3.45 100.56,0.56 103.45,-1.17 107.50,-1.75"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="107.50,1.75 104.98,2.11 103.19,3.19 103.00,3.50"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="107.50,1.75 92.50,1.75"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.00,3.50 102.11,4.98 101.75,7.50"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="92.50,-1.75 107.50,-1.75"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="92.50,-1.75 96.55,-1.17 96.90,-0.96"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="96.90,-0.96 99.44,0.56 101.17,3.45 101.75,7.50"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="103.50,5.50 96.50,5.50"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="105.50,-3.50 105.50,3.50"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="94.50,3.50 94.50,-3.50"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="92.50,3.50 92.50,5.50 94.50,7.50 96.50,7.50 96.39,6.28 96.06,5.28 95.50,4.50 94.72,3.94 93.72,3.61"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="103.50,7.50 105.50,7.50 107.50,5.50 107.50,3.50 106.28,3.61 105.28,3.94 104.50,4.50 103.94,5.28 103.61,6.28"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="103.50,-3.50 107.50,-3.50 107.50,-5.50 92.50,-5.50 92.50,-3.50 96.50,-3.50"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="98.25,107.50 97.89,104.98 96.81,103.19 96.50,103.00"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="98.25,107.50 98.25,92.50"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="98.25,107.50 99.08,104.22 99.74,103.31"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="96.50,103.00 95.02,102.11 92.50,101.75"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="99.74,103.31 101.24,101.24 104.22,99.08 107.50,98.25"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="107.50,101.75 104.98,102.11 103.19,103.19 103.00,103.50"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="107.50,101.75 92.50,101.75"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="107.50,101.75 104.22,100.92 103.31,100.26"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.00,103.50 102.11,104.98 101.75,107.50"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="103.31,100.26 101.24,98.76 99.08,95.78 98.25,92.50"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="101.75,92.50 102.11,95.02 103.19,96.81 103.50,97.00"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="101.75,92.50 101.75,107.50"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="101.75,92.50 100.92,95.78 100.26,96.69"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.50,97.00 104.98,97.89 107.50,98.25"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="100.26,96.69 98.76,98.76 95.78,100.92 92.50,101.75"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="92.50,98.25 95.02,97.89 96.81,96.81 97.00,96.50"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="92.50,98.25 107.50,98.25"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="92.50,98.25 95.78,99.08 96.69,99.74"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="97.00,96.50 97.89,95.02 98.25,92.50"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="96.69,99.74 98.76,101.24 100.92,104.22 101.75,107.50"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="103.50,105.50 96.50,105.50"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="105.50,96.50 105.50,103.50"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="96.50,94.50 103.50,94.50"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="94.50,103.50 94.50,96.50"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="92.50,103.50 92.50,105.50 94.50,107.50 96.50,107.50 96.39,106.28 96.06,105.28 95.50,104.50 94.72,103.94 93.72,103.61"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="103.50,107.50 105.50,107.50 107.50,105.50 107.50,103.50 106.28,103.61 105.28,103.94 104.50,104.50 103.94,105.28 103.61,106.28"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="107.50,96.50 107.50,94.50 105.50,92.50 103.50,92.50 103.61,93.72 103.94,94.72 104.50,95.50 105.28,96.06 106.28,96.39"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="96.50,92.50 94.50,92.50 92.50,94.50 92.50,96.50 93.72,96.39 94.72,96.06 95.50,95.50 96.06,94.72 96.39,93.72"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="98.25,207.50 97.89,204.98 96.81,203.19 96.50,203.00"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="98.25,207.50 98.25,192.50"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="98.25,207.50 99.08,204.22 99.74,203.31"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="96.50,203.00 95.02,202.11 92.50,201.75"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="99.74,203.31 101.24,201.24 104.22,199.08 107.50,198.25"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="107.50,201.75 104.98,202.11 103.19,203.19 102.11,204.98 101.75,207.50"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="107.50,201.75 92.50,201.75"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="107.50,201.75 104.22,200.92 101.24,198.76 99.08,195.78 98.25,192.50"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="101.75,192.50 102.11,195.02 103.19,196.81 103.50,197.00"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="101.75,192.50 101.75,207.50"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="101.75,192.50 100.92,195.78 100.26,196.69"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="103.50,197.00 104.98,197.89 107.50,198.25"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="100.26,196.69 98.76,198.76 95.78,200.92 92.50,201.75"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="92.50,198.25 95.02,197.89 96.81,196.81 97.89,195.02 98.25,192.50"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="92.50,198.25 107.50,198.25"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="92.50,198.25 95.78,199.08 98.76,201.24 100.92,204.22 101.75,207.50"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="103.50,205.50 96.50,205.50"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="105.50,196.50 105.50,203.50"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="96.50,194.50 103.50,194.50"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="94.50,203.50 94.50,196.50"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="92.50,203.50 92.50,205.50 94.50,207.50 96.50,207.50 96.39,206.28 96.06,205.28 95.50,204.50 94.72,203.94 93.72,203.61"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="103.50,207.50 105.50,207.50 107.50,205.50 107.50,203.50 106.28,203.61 105.28,203.94 104.50,204.50 103.94,205.28 103.61,206.28"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="107.50,196.50 107.50,194.50 105.50,192.50 103.50,192.50 103.61,193.72 103.94,194.72 104.50,195.50 105.28,196.06 106.28,196.39"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="96.50,192.50 94.50,192.50 92.50,194.50 92.50,196.50 93.72,196.39 94.72,196.06 95.50,195.50 96.06,194.72 96.39,193.72"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="107.50,301.75 92.50,301.75"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="107.50,301.75 103.45,301.17 103.10,300.96"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="103.10,300.96 100.56,299.44 98.83,296.55 98.25,292.50"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="101.75,292.50 102.11,295.02 103.19,296.81 104.98,297.89 107.50,298.25"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="101.75,292.50 101.17,296.55 99.44,299.44 96.55,301.17 92.50,301.75"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="92.50,298.25 95.02,297.89 96.81,296.81 97.00,296.50"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="92.50,298.25 107.50,298.25"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="97.00,296.50 97.89,295.02 98.25,292.50"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="105.50,296.50 105.50,303.50"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="96.50,294.50 103.50,294.50"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="94.50,303.50 94.50,296.50"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="96.50,303.50 92.50,303.50 92.50,305.50 107.50,305.50 107.50,303.50 103.50,303.50"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="107.50,296.50 107.50,294.50 105.50,292.50 103.50,292.50 103.61,293.72 103.94,294.72 104.50,295.50 105.28,296.06 106.28,296.39"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="96.50,292.50 94.50,292.50 92.50,294.50 92.50,296.50 93.72,296.39 94.72,296.06 95.50,295.50 96.06,294.72 96.39,293.72"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="198.25,7.50 197.89,4.98 196.81,3.19 195.02,2.11 192.50,1.75"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="198.25,7.50 198.83,3.45 200.56,0.56 203.45,-1.17 207.50,-1.75"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="207.50,1.75 204.98,2.11 203.19,3.19 203.00,3.50"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="207.50,1.75 192.50,1.75"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="203.00,3.50 202.11,4.98 201.75,7.50"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="192.50,-1.75 207.50,-1.75"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="192.50,-1.75 196.55,-1.17 196.90,-0.96"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="196.90,-0.96 199.44,0.56 201.17,3.45 201.75,7.50"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="203.50,5.50 196.50,5.50"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="205.50,-3.50 205.50,3.50"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="194.50,3.50 194.50,-3.50"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="192.50,3.50 192.50,5.50 194.50,7.50 196.50,7.50 196.39,6.28 196.06,5.28 195.50,4.50 194.72,3.94 193.72,3.61"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="203.50,7.50 205.50,7.50 207.50,5.50 207.50,3.50 206.28,3.61 205.28,3.94 204.50,4.50 203.94,5.28 203.61,6.28"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="203.50,-3.50 207.50,-3.50 207.50,-5.50 192.50,-5.50 192.50,-3.50 196.50,-3.50"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="198.25,107.50 197.89,104.98 196.81,103.19 196.50,103.00"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="198.25,107.50 198.25,92.50"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="198.25,107.50 199.08,104.22 199.74,103.31"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="196.50,103.00 195.02,102.11 192.50,101.75"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="199.74,103.31 201.24,101.24 204.22,99.08 207.50,98.25"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="207.50,101.75 204.98,102.11 203.19,103.19 202.11,104.98 201.75,107.50"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="207.50,101.75 192.50,101.75"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="207.50,101.75 204.22,100.92 201.24,98.76 199.08,95.78 198.25,92.50"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="201.75,92.50 202.11,95.02 203.19,96.81 203.50,97.00"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="201.75,92.50 201.75,107.50"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="201.75,92.50 200.92,95.78 200.26,96.69"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="203.50,97.00 204.98,97.89 207.50,98.25"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="200.26,96.69 198.76,98.76 195.78,100.92 192.50,101.75"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="192.50,98.25 195.02,97.89 196.81,96.81 197.89,95.02 198.25,92.50"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="192.50,98.25 207.50,98.25"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="192.50,98.25 195.78,99.08 198.76,101.24 200.92,104.22 201.75,107.50"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="203.50,105.50 196.50,105.50"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="205.50,96.50 205.50,103.50"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="196.50,94.50 203.50,94.50"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="194.50,103.50 194.50,96.50"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="192.50,103.50 192.50,105.50 194.50,107.50 196.50,107.50 196.39,106.28 196.06,105.28 195.50,104.50 194.72,103.94 193.72,103.61"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="203.50,107.50 205.50,107.50 207.50,105.50 207.50,103.50 206.28,103.61 205.28,103.94 204.50,104.50 203.94,105.28 203.61,106.28"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="207.50,96.50 207.50,94.50 205.50,92.50 203.50,92.50 203.61,93.72 203.94,94.72 204.50,95.50 205.28,96.06 206.28,96.39"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="196.50,92.50 194.50,92.50 192.50,94.50 192.50,96.50 193.72,96.39 194.72,96.06 195.50,95.50 196.06,94.72 196.39,93.72"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="198.25,207.50 197.89,204.98 196.81,203.19 196.50,203.00"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="198.25,207.50 198.25,192.50"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="198.25,207.50 199.08,204.22 199.74,203.31"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="196.50,203.00 195.02,202.11 192.50,201.75"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="199.74,203.31 201.24,201.24 204.22,199.08 207.50,198.25"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="207.50,201.75 204.98,202.11 203.19,203.19 203.00,203.50"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="207.50,201.75 192.50,201.75"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="207.50,201.75 204.22,200.92 203.31,200.26"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="203.00,203.50 202.11,204.98 201.75,207.50"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="203.31,200.26 201.24,198.76 199.08,195.78 198.25,192.50"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="201.75,192.50 202.11,195.02 203.19,196.81 203.50,197.00"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="201.75,192.50 201.75,207.50"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="201.75,192.50 200.92,195.78 200.26,196.69"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="203.50,197.00 204.98,197.89 207.50,198.25"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="200.26,196.69 198.76,198.76 195.78,200.92 192.50,201.75"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="192.50,198.25 195.02,197.89 196.81,196.81 197.00,196.50"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="192.50,198.25 207.50,198.25"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="192.50,198.25 195.78,199.08 196.69,199.74"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="197.00,196.50 197.89,195.02 198.25,192.50"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="196.69,199.74 198.76,201.24 200.92,204.22 201.75,207.50"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="203.50,205.50 196.50,205.50"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="205.50,196.50 205.50,203.50"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="196.50,194.50 203.50,194.50"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="194.50,203.50 194.50,196.50"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="192.50,203.50 192.50,205.50 194.50,207.50 196.50,207.50 196.39,206.28 196.06,205.28 195.50,204.50 194.72,203.94 193.72,203.61"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="203.50,207.50 205.50,207.50 207.50,205.50 207.50,203.50 206.28,203.61 205.28,203.94 204.50,204.50 203.94,205.28 203.61,206.28"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="207.50,196.50 207.50,194.50 205.50,192.50 203.50,192.50 203.61,193.72 203.94,194.72 204.50,195.50 205.28,196.06 206.28,196.39"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="196.50,192.50 194.50,192.50 192.50,194.50 192.50,196.50 193.72,196.39 194.72,196.06 195.50,195.50 196.06,194.72 196.39,193.72"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="207.50,301.75 192.50,301.75"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="207.50,301.75 203.45,301.17 203.10,300.96"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="203.10,300.96 200.56,299.44 198.83,296.55 198.25,292.50"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="201.75,292.50 202.11,295.02 203.19,296.81 204.98,297.89 207.50,298.25"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="201.75,292.50 201.17,296.55 199.44,299.44 196.55,301.17 192.50,301.75"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="192.50,298.25 195.02,297.89 196.81,296.81 197.00,296.50"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="192.50,298.25 207.50,298.25"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="197.00,296.50 197.89,295.02 198.25,292.50"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="205.50,296.50 205.50,303.50"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="196.50,294.50 203.50,294.50"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="194.50,303.50 194.50,296.50"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="196.50,303.50 192.50,303.50 192.50,305.50 207.50,305.50 207.50,303.50 203.50,303.50"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="207.50,296.50 207.50,294.50 205.50,292.50 203.50,292.50 203.61,293.72 203.94,294.72 204.50,295.50 205.28,296.06 206.28,296.39"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="196.50,292.50 194.50,292.50 192.50,294.50 192.50,296.50 193.72,296.39 194.72,296.06 195.50,295.50 196.06,294.72 196.39,293.72"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="298.25,5.50 298.02,3.86 297.31,2.69 296.14,1.98 294.50,1.75"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="294.50,-1.75 297.67,-1.30 299.94,0.06 301.30,2.33 301.75,5.50"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="303.50,3.50 296.50,3.50"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="294.50,3.50 294.50,5.50 296.50,5.50 296.44,4.89 296.28,4.39 296.00,4.00 295.61,3.72 295.11,3.56"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.47" width="4.00" shape="303.50,5.50 305.50,5.50 305.23,1.98 304.38,-0.81 302.92,-2.92 300.81,-4.38 298.02,-5.23 294.50,-5.50 294.50,-3.50 297.25,-3.25 299.50,-2.50 301.25,-1.25 302.50,0.50 303.25,2.75"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="298.25,107.50 297.89,104.98 296.81,103.19 296.50,103.00"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="298.25,107.50 298.25,92.50"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="296.50,103.00 295.02,102.11 292.50,101.75"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="301.75,92.50 301.75,107.50"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="301.75,92.50 301.17,96.55 300.96,96.90"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="300.96,96.90 299.44,99.44 296.55,101.17 292.50,101.75"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="292.50,98.25 295.02,97.89 296.81,96.81 297.89,95.02 298.25,92.50"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="292.50,98.25 296.55,98.83 299.44,100.56 301.17,103.45 301.75,107.50"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="303.50,105.50 296.50,105.50"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="296.50,94.50 303.50,94.50"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="294.50,103.50 294.50,96.50"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="292.50,103.50 292.50,105.50 294.50,107.50 296.50,107.50 296.39,106.28 296.06,105.28 295.50,104.50 294.72,103.94 293.72,103.61"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="303.50,103.50 303.50,107.50 305.50,107.50 305.50,92.50 303.50,92.50 303.50,96.50"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="296.50,92.50 294.50,92.50 292.50,94.50 292.50,96.50 293.72,96.39 294.72,96.06 295.50,95.50 296.06,94.72 296.39,93.72"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="298.25,207.50 297.89,204.98 296.81,203.19 296.50,203.00"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="298.25,207.50 298.25,192.50"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="296.50,203.00 295.02,202.11 292.50,201.75"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="301.75,192.50 301.75,207.50"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="301.75,192.50 301.17,196.55 300.96,196.90"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="300.96,196.90 299.44,199.44 296.55,201.17 292.50,201.75"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="292.50,198.25 295.02,197.89 296.81,196.81 297.89,195.02 298.25,192.50"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="292.50,198.25 296.55,198.83 299.44,200.56 301.17,203.45 301.75,207.50"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="303.50,205.50 296.50,205.50"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="296.50,194.50 303.50,194.50"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="294.50,203.50 294.50,196.50"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="292.50,203.50 292.50,205.50 294.50,207.50 296.50,207.50 296.39,206.28 296.06,205.28 295.50,204.50 294.72,203.94 293.72,203.61"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.42" width="4.00" shape="303.50,203.50 303.50,207.50 305.50,207.50 305.50,192.50 303.50,192.50 303.50,196.50"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="296.50,192.50 294.50,192.50 292.50,194.50 292.50,196.50 293.72,196.39 294.72,196.06 295.50,195.50 296.06,194.72 296.39,193.72"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="301.75,294.50 301.30,297.67 299.94,299.94 297.67,301.30 294.50,301.75"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="294.50,298.25 296.14,298.02 297.31,297.31 298.02,296.14 298.25,294.50"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="1.00" length="7.00" width="4.00" shape="296.50,296.50 303.50,296.50"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.47" width="4.00" shape="294.50,303.50 294.50,305.50 298.02,305.23 300.81,304.38 302.92,302.92 304.38,300.81 305.23,298.02 305.50,294.50 303.50,294.50 303.25,297.25 302.50,299.50 301.25,301.25 299.50,302.50 297.25,303.25"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="296.50,294.50 294.50,294.50 294.50,296.50 295.11,296.44 295.61,296.28 296.00,296.00 296.28,295.61 296.44,295.11"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="4.50,5.50 4.50,92.50"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="1.75,5.50 1.75,92.50"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="5.50,-4.50 92.50,-4.50"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="5.50,-1.75 92.50,-1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="-4.50,92.50 -4.50,5.50"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="-1.75,92.50 -1.75,5.50"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="4.50,107.50 4.50,192.50"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="1.75,107.50 1.75,192.50"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="7.50,95.50 92.50,95.50"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="7.50,98.25 92.50,98.25"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="-4.50,192.50 -4.50,107.50"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="-1.75,192.50 -1.75,107.50"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="4.50,207.50 4.50,294.50"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="1.75,207.50 1.75,294.50"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="7.50,195.50 92.50,195.50"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="7.50,198.25 92.50,198.25"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="-4.50,294.50 -4.50,207.50"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="-1.75,294.50 -1.75,207.50"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="5.50,295.50 92.50,295.50"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="5.50,298.25 92.50,298.25"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="92.50,4.50 5.50,4.50"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="92.50,1.75 5.50,1.75"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="104.50,7.50 104.50,92.50"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="101.75,7.50 101.75,92.50"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="107.50,-4.50 192.50,-4.50"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="107.50,-1.75 192.50,-1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="92.50,104.50 7.50,104.50"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="92.50,101.75 7.50,101.75"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="95.50,92.50 95.50,7.50"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="98.25,92.50 98.25,7.50"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="104.50,107.50 104.50,192.50"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="101.75,107.50 101.75,192.50"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="107.50,95.50 192.50,95.50"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="107.50,98.25 192.50,98.25"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="92.50,204.50 7.50,204.50"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="92.50,201.75 7.50,201.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="95.50,192.50 95.50,107.50"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="98.25,192.50 98.25,107.50"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="104.50,207.50 104.50,292.50"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="101.75,207.50 101.75,292.50"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="107.50,195.50 192.50,195.50"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="107.50,198.25 192.50,198.25"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="92.50,304.50 5.50,304.50"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="92.50,301.75 5.50,301.75"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="95.50,292.50 95.50,207.50"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="98.25,292.50 98.25,207.50"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="107.50,295.50 192.50,295.50"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="107.50,298.25 192.50,298.25"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="192.50,4.50 107.50,4.50"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="192.50,1.75 107.50,1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="204.50,7.50 204.50,92.50"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="201.75,7.50 201.75,92.50"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="207.50,-4.50 294.50,-4.50"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="207.50,-1.75 294.50,-1.75"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="192.50,104.50 107.50,104.50"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="192.50,101.75 107.50,101.75"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="195.50,92.50 195.50,7.50"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="198.25,92.50 198.25,7.50"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="204.50,107.50 204.50,192.50"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="201.75,107.50 201.75,192.50"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="207.50,95.50 292.50,95.50"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="207.50,98.25 292.50,98.25"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="192.50,204.50 107.50,204.50"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="192.50,201.75 107.50,201.75"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="195.50,192.50 195.50,107.50"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="198.25,192.50 198.25,107.50"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="204.50,207.50 204.50,292.50"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="201.75,207.50 201.75,292.50"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="207.50,195.50 292.50,195.50"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="207.50,198.25 292.50,198.25"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="192.50,304.50 107.50,304.50"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="192.50,301.75 107.50,301.75"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="195.50,292.50 195.50,207.50"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="198.25,292.50 198.25,207.50"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="207.50,295.50 294.50,295.50"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="207.50,298.25 294.50,298.25"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="294.50,4.50 207.50,4.50"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="294.50,1.75 207.50,1.75"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="304.50,5.50 304.50,92.50"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="301.75,5.50 301.75,92.50"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="292.50,104.50 207.50,104.50"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="292.50,101.75 207.50,101.75"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="295.50,92.50 295.50,5.50"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="298.25,92.50 298.25,5.50"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="304.50,107.50 304.50,192.50"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="301.75,107.50 301.75,192.50"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="292.50,204.50 207.50,204.50"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="292.50,201.75 207.50,201.75"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="85.00" width="2.00" shape="295.50,192.50 295.50,107.50"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="85.00" width="3.50" shape="298.25,192.50 298.25,107.50"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="304.50,207.50 304.50,294.50"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="301.75,207.50 301.75,294.50"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="294.50,304.50 207.50,304.50"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="294.50,301.75 207.50,301.75"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="87.00" width="2.00" shape="295.50,294.50 295.50,207.50"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="87.00" width="3.50" shape="298.25,294.50 298.25,207.50"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="-5.50,5.50 5.50,5.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="100.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_6_0 :A1_2_0 :A1_3_0 :A1_7_0 :A1_5_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-5.50,107.50 5.50,107.50 5.72,106.39 6.00,106.00 6.39,105.72 6.89,105.56 7.50,105.50 7.50,94.50 6.39,94.28 6.00,94.00 5.72,93.61 5.56,93.11 5.50,92.50 -5.50,92.50">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="200.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 :A2_w1_0 :A2_w2_0 :A2_w0_0" intLanes=":A2_0_0 :A2_6_0 :A2_2_0 :A2_3_0 :A2_7_0 :A2_5_0 :A2_c0_0 :A2_c1_0 :A2_c2_0" shape="-5.50,207.50 5.50,207.50 5.72,206.39 6.00,206.00 6.39,205.72 6.89,205.56 7.50,205.50 7.50,194.50 6.39,194.28 6.00,194.00 5.72,193.61 5.56,193.11 5.50,192.50 -5.50,192.50">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="300.00" incLanes="B3A3_0 B3A3_1 A2A3_0 A2A3_1 :A3_w1_0" intLanes=":A3_0_0 :A3_1_0 :A3_c0_0" shape="5.50,305.50 5.50,294.50 -5.50,294.50 -5.19,297.86 -4.28,300.61 -2.75,302.75 -0.61,304.28 2.14,305.19">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="100.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_6_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="94.50,7.50 105.50,7.50 105.72,6.39 106.00,6.00 106.39,5.72 106.89,5.56 107.50,5.50 107.50,-5.50 92.50,-5.50 92.50,5.50 93.61,5.72 94.00,6.00 94.28,6.39 94.44,6.89">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="100.00" y="100.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_12_0 :B1_1_0 :B1_13_0 :B1_14_0 :B1_4_0 :B1_15_0 :B1_16_0 :B1_7_0 :B1_17_0 :B1_18_0 :B1_10_0 :B1_19_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="94.50,107.50 105.50,107.50 105.72,106.39 106.00,106.00 106.39,105.72 106.89,105.56 107.50,105.50 107.50,94.50 106.39,94.28 106.00,94.00 105.72,93.61 105.56,93.11 105.50,92.50 94.50,92.50 94.28,93.61 94.00,94.00 93.61,94.28 93.11,94.44 92.50,94.50 92.50,105.50 93.61,105.72 94.00,106.00 94.28,106.39 94.44,106.89">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="100.00" y="200.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_12_0 :B2_1_0 :B2_13_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_14_0 :B2_7_0 :B2_15_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="94.50,207.50 105.50,207.50 105.72,206.39 106.00,206.00 106.39,205.72 106.89,205.56 107.50,205.50 107.50,194.50 106.39,194.28 106.00,194.00 105.72,193.61 105.56,193.11 105.50,192.50 94.50,192.50 94.28,193.61 94.00,194.00 93.61,194.28 93.11,194.44 92.50,194.50 92.50,205.50 93.61,205.72 94.00,206.00 94.28,206.39 94.44,206.89">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="100.00" y="300.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1 :B3_w1_0 :B3_w2_0 :B3_w0_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_7_0 :B3_5_0 :B3_c0_0 :B3_c1_0 :B3_c2_0" shape="107.50,305.50 107.50,294.50 106.39,294.28 106.00,294.00 105.72,293.61 105.56,293.11 105.50,292.50 94.50,292.50 94.28,293.61 94.00,294.00 93.61,294.28 93.11,294.44 92.50,294.50 92.50,305.50">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="200.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_0_0 :C0_1_0 :C0_6_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="194.50,7.50 205.50,7.50 205.72,6.39 206.00,6.00 206.39,5.72 206.89,5.56 207.50,5.50 207.50,-5.50 192.50,-5.50 192.50,5.50 193.61,5.72 194.00,6.00 194.28,6.39 194.44,6.89">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="200.00" y="100.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_12_0 :C1_1_0 :C1_13_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_14_0 :C1_7_0 :C1_15_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="194.50,107.50 205.50,107.50 205.72,106.39 206.00,106.00 206.39,105.72 206.89,105.56 207.50,105.50 207.50,94.50 206.39,94.28 206.00,94.00 205.72,93.61 205.56,93.11 205.50,92.50 194.50,92.50 194.28,93.61 194.00,94.00 193.61,94.28 193.11,94.44 192.50,94.50 192.50,105.50 193.61,105.72 194.00,106.00 194.28,106.39 194.44,106.89">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="200.00" y="200.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_12_0 :C2_1_0 :C2_13_0 :C2_14_0 :C2_4_0 :C2_15_0 :C2_16_0 :C2_7_0 :C2_17_0 :C2_18_0 :C2_10_0 :C2_19_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="194.50,207.50 205.50,207.50 205.72,206.39 206.00,206.00 206.39,205.72 206.89,205.56 207.50,205.50 207.50,194.50 206.39,194.28 206.00,194.00 205.72,193.61 205.56,193.11 205.50,192.50 194.50,192.50 194.28,193.61 194.00,194.00 193.61,194.28 193.11,194.44 192.50,194.50 192.50,205.50 193.61,205.72 194.00,206.00 194.28,206.39 194.44,206.89">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="200.00" y="300.00" incLanes="D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1 :C3_w1_0 :C3_w2_0 :C3_w0_0" intLanes=":C3_0_0 :C3_6_0 :C3_2_0 :C3_3_0 :C3_7_0 :C3_5_0 :C3_c0_0 :C3_c1_0 :C3_c2_0" shape="207.50,305.50 207.50,294.50 206.39,294.28 206.00,294.00 205.72,293.61 205.56,293.11 205.50,292.50 194.50,292.50 194.28,293.61 194.00,294.00 193.61,294.28 193.11,294.44 192.50,294.50 192.50,305.50">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="300.00" y="0.00" incLanes="D1D0_0 D1D0_1 C0D0_0 C0D0_1 :D0_w1_0" intLanes=":D0_0_0 :D0_1_0 :D0_c0_0" shape="294.50,5.50 305.50,5.50 305.19,2.14 304.28,-0.61 302.75,-2.75 300.61,-4.28 297.86,-5.19 294.50,-5.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="300.00" y="100.00" incLanes="D2D1_0 D2D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1 :D1_w1_0 :D1_w2_0 :D1_w0_0" intLanes=":D1_6_0 :D1_1_0 :D1_2_0 :D1_7_0 :D1_4_0 :D1_5_0 :D1_c0_0 :D1_c1_0 :D1_c2_0" shape="294.50,107.50 305.50,107.50 305.50,92.50 294.50,92.50 294.28,93.61 294.00,94.00 293.61,94.28 293.11,94.44 292.50,94.50 292.50,105.50 293.61,105.72 294.00,106.00 294.28,106.39 294.44,106.89">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="300.00" y="200.00" incLanes="D3D2_0 D3D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1 :D2_w1_0 :D2_w2_0 :D2_w0_0" intLanes=":D2_6_0 :D2_1_0 :D2_2_0 :D2_7_0 :D2_4_0 :D2_5_0 :D2_c0_0 :D2_c1_0 :D2_c2_0" shape="294.50,207.50 305.50,207.50 305.50,192.50 294.50,192.50 294.28,193.61 294.00,194.00 293.61,194.28 293.11,194.44 292.50,194.50 292.50,205.50 293.61,205.72 294.00,206.00 294.28,206.39 294.44,206.89">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="300.00" y="300.00" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 :D3_w1_0" intLanes=":D3_0_0 :D3_1_0 :D3_c0_0" shape="305.50,294.50 294.50,294.50 294.50,305.50 297.86,305.19 300.61,304.28 302.75,302.75 304.28,300.61 305.19,297.86">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.96" y="103.10" incLanes=":A1_1_0 A0A1_1" intLanes=":A1_3_0 :A1_4_0 :A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_7_0" type="internal" x="3.50" y="97.00" incLanes=":A1_4_0" intLanes=":A1_1_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A2_6_0" type="internal" x="-0.96" y="203.10" incLanes=":A2_1_0 A1A2_1" intLanes=":A2_3_0 :A2_4_0 :A2_5_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_7_0" type="internal" x="3.50" y="197.00" incLanes=":A2_4_0" intLanes=":A2_1_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":B0_6_0" type="internal" x="103.00" y="3.50" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_7_0" type="internal" x="96.90" y="-0.96" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_12_0" type="internal" x="96.50" y="103.00" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_13_0" type="internal" x="99.74" y="103.31" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_14_0" type="internal" x="103.00" y="103.50" incLanes=":B1_3_0" intLanes=":B1_7_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_15_0" type="internal" x="103.31" y="100.26" incLanes=":B1_5_0 A1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_16_0" type="internal" x="103.50" y="97.00" incLanes=":B1_6_0" intLanes=":B1_2_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_17_0" type="internal" x="100.26" y="96.69" incLanes=":B1_8_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_18_0" type="internal" x="97.00" y="96.50" incLanes=":B1_9_0" intLanes=":B1_1_0 :B1_5_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_19_0" type="internal" x="96.69" y="99.74" incLanes=":B1_11_0 C1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_12_0" type="internal" x="96.50" y="203.00" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_13_0" type="internal" x="99.74" y="203.31" incLanes=":B2_2_0 B1B2_1" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="103.50" y="197.00" incLanes=":B2_6_0" intLanes=":B2_2_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_15_0" type="internal" x="100.26" y="196.69" incLanes=":B2_8_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B3_6_0" type="internal" x="103.10" y="300.96" incLanes=":B3_1_0 A3B3_1" intLanes=":B3_3_0 :B3_4_0 :B3_5_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_7_0" type="internal" x="97.00" y="296.50" incLanes=":B3_4_0" intLanes=":B3_1_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":C0_6_0" type="internal" x="203.00" y="3.50" incLanes=":C0_2_0" intLanes=":C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_7_0" type="internal" x="196.90" y="-0.96" incLanes=":C0_5_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_12_0" type="internal" x="196.50" y="103.00" incLanes=":C1_0_0" intLanes=":C1_4_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_13_0" type="internal" x="199.74" y="103.31" incLanes=":C1_2_0 C0C1_1" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_14_0" type="internal" x="203.50" y="97.00" incLanes=":C1_6_0" intLanes=":C1_2_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_15_0" type="internal" x="200.26" y="96.69" incLanes=":C1_8_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C2_12_0" type="internal" x="196.50" y="203.00" incLanes=":C2_0_0" intLanes=":C2_4_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_13_0" type="internal" x="199.74" y="203.31" incLanes=":C2_2_0 C1C2_1" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_14_0" type="internal" x="203.00" y="203.50" incLanes=":C2_3_0" intLanes=":C2_7_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_15_0" type="internal" x="203.31" y="200.26" incLanes=":C2_5_0 B2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_16_0" type="internal" x="203.50" y="197.00" incLanes=":C2_6_0" intLanes=":C2_2_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_17_0" type="internal" x="200.26" y="196.69" incLanes=":C2_8_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_18_0" type="internal" x="197.00" y="196.50" incLanes=":C2_9_0" intLanes=":C2_1_0 :C2_5_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_19_0" type="internal" x="196.69" y="199.74" incLanes=":C2_11_0 D2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_6_0" type="internal" x="203.10" y="300.96" incLanes=":C3_1_0 B3C3_1" intLanes=":C3_3_0 :C3_4_0 :C3_5_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_7_0" type="internal" x="197.00" y="296.50" incLanes=":C3_4_0" intLanes=":C3_1_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":D1_6_0" type="internal" x="296.50" y="103.00" incLanes=":D1_0_0" intLanes=":D1_3_0 :D1_c0_0 :D1_c2_0"/>
    <junction id=":D1_7_0" type="internal" x="300.96" y="96.90" incLanes=":D1_3_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_5_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D2_6_0" type="internal" x="296.50" y="203.00" incLanes=":D2_0_0" intLanes=":D2_3_0 :D2_c0_0 :D2_c2_0"/>
    <junction id=":D2_7_0" type="internal" x="300.96" y="196.90" incLanes=":D2_3_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_5_0 :D2_c1_0 :D2_c2_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" dir="r" state="m"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_4_0" dir="r" state="m"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_5_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_1_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_1_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_9_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_10_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_1_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_4_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_4_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_2_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_3_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_7_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_9_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_10_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_2_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_3_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_2_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_4_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_5_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_6_0" dir="r" state="m"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_8_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_1_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_4_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_5_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_3_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_5_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_2_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_3_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_4_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_5_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_2_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_3_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_4_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_2_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_3_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" dir="r" state="m"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" dir="l" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" dir="r" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="1" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_7_0" dir="r" state="m"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="1" via=":A2_6_0" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_2" to="A2A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2B2" fromLane="0" toLane="1" via=":A2_7_0" dir="r" state="m"/>
    <connection from=":A2_7" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_12_0" dir="r" state="m"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from=":B2_12" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from=":B2_14" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_3" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="1" via=":B3_7_0" dir="r" state="m"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" via=":C0_6_0" dir="r" state="m"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_12_0" dir="r" state="m"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="1" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="1" via=":C1_14_0" dir="r" state="m"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_12_0" dir="r" state="m"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="1" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="1" via=":C2_14_0" dir="r" state="m"/>
    <connection from=":C2_14" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" via=":C3_6_0" dir="l" state="m"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="1" via=":C3_7_0" dir="r" state="m"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_1" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_6_0" dir="r" state="m"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_2" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1C1" fromLane="0" toLane="1" via=":D1_7_0" dir="l" state="m"/>
    <connection from=":D1_7" to="D1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_4" to="D1D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" via=":D2_6_0" dir="r" state="m"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_2" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2C2" fromLane="0" toLane="1" via=":D2_7_0" dir="l" state="m"/>
    <connection from=":D2_7" to="D2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_4" to="D2D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w1" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="15" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="12" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="13" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="14" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w1" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w2" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="15" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="12" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="13" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="14" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w1" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w2" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w2" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w2" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
