<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 07:33:48 by Eclipse SUMO netgenerate Version 1.15.0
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
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.82,3.62 1.60,5.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 1.88,-4.94 -0.76,-4.14 -2.76,-2.76 -4.14,-0.76 -4.94,1.88 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="-1.60,107.20 -1.60,92.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="-1.60,107.20 -1.05,103.35 -0.96,103.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="-0.96,103.20 0.60,100.60 3.35,98.95 7.20,98.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="7.20,101.60 4.75,101.95 3.00,103.00 1.95,104.75 1.60,107.20"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="7.20,101.60 3.35,101.05 0.60,99.40 -1.05,96.65 -1.60,92.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="1.60,92.80 1.95,95.25 3.00,97.00 3.20,97.12"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="1.60,92.80 1.60,107.20"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="3.20,97.12 4.75,98.05 7.20,98.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="3.20,105.20 -3.20,105.20"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="5.20,96.80 5.20,103.20"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="-3.20,94.80 3.20,94.80"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="-3.20,96.80 -3.20,92.80 -5.20,92.80 -5.20,107.20 -3.20,107.20 -3.20,103.20"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="3.20,107.20 5.20,107.20 7.20,105.20 7.20,103.20 5.98,103.31 4.98,103.64 4.20,104.20 3.64,104.98 3.31,105.98"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="7.20,96.80 7.20,94.80 5.20,92.80 3.20,92.80 3.31,94.02 3.64,95.02 4.20,95.80 4.98,96.36 5.98,96.69"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="-1.60,207.20 -1.60,192.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="-1.60,207.20 -1.05,203.35 -0.96,203.20"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="-0.96,203.20 0.60,200.60 3.35,198.95 7.20,198.40"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="7.20,201.60 4.75,201.95 3.00,203.00 1.95,204.75 1.60,207.20"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="7.20,201.60 3.35,201.05 0.60,199.40 -1.05,196.65 -1.60,192.80"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="1.60,192.80 1.95,195.25 3.00,197.00 3.20,197.12"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="1.60,192.80 1.60,207.20"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="3.20,197.12 4.75,198.05 7.20,198.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="3.20,205.20 -3.20,205.20"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="5.20,196.80 5.20,203.20"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="-3.20,194.80 3.20,194.80"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="-3.20,196.80 -3.20,192.80 -5.20,192.80 -5.20,207.20 -3.20,207.20 -3.20,203.20"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="3.20,207.20 5.20,207.20 7.20,205.20 7.20,203.20 5.98,203.31 4.98,203.64 4.20,204.20 3.64,204.98 3.31,205.98"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="7.20,196.80 7.20,194.80 5.20,192.80 3.20,192.80 3.31,194.02 3.64,195.02 4.20,195.80 4.98,196.36 5.98,196.69"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="5.20,301.60 2.22,301.18 0.10,299.90 -1.17,297.78 -1.60,294.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="1.60,294.80 1.82,296.38 2.50,297.50 3.62,298.17 5.20,298.40"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="3.20,296.80 3.20,303.20"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.91" width="4.00" shape="-3.20,294.80 -5.20,294.80 -4.94,298.12 -4.14,300.76 -2.76,302.76 -0.76,304.14 1.88,304.94 5.20,305.20 5.20,303.20 2.63,302.97 0.53,302.27 -1.10,301.10 -2.27,299.47 -2.97,297.37"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="5.20,296.80 5.20,294.80 3.20,294.80 3.26,295.41 3.42,295.91 3.70,296.30 4.09,296.58 4.59,296.74"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="98.40,7.20 98.05,4.75 97.00,3.00 95.25,1.95 92.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="98.40,7.20 98.95,3.35 100.60,0.60 103.35,-1.05 107.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="107.20,1.60 104.75,1.95 103.00,3.00 102.88,3.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,1.60 92.80,1.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="102.88,3.20 101.95,4.75 101.60,7.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,-1.60 107.20,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="92.80,-1.60 96.65,-1.05 96.80,-0.96"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="96.80,-0.96 99.40,0.60 101.05,3.35 101.60,7.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="103.20,5.20 96.80,5.20"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="105.20,-3.20 105.20,3.20"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="94.80,3.20 94.80,-3.20"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="92.80,3.20 92.80,5.20 94.80,7.20 96.80,7.20 96.69,5.98 96.36,4.98 95.80,4.20 95.02,3.64 94.02,3.31"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="103.20,7.20 105.20,7.20 107.20,5.20 107.20,3.20 105.98,3.31 104.98,3.64 104.20,4.20 103.64,4.98 103.31,5.98"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="103.20,-3.20 107.20,-3.20 107.20,-5.20 92.80,-5.20 92.80,-3.20 96.80,-3.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="98.40,107.20 98.05,104.75 97.00,103.00 96.80,102.88"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="98.40,107.20 98.40,92.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="98.40,107.20 98.95,103.35 99.04,103.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="96.80,102.88 95.25,101.95 92.80,101.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="99.04,103.20 100.60,100.60 103.35,98.95 107.20,98.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="107.20,101.60 104.75,101.95 103.00,103.00 102.88,103.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,101.60 92.80,101.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="107.20,101.60 103.35,101.05 103.20,100.96"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="102.88,103.20 101.95,104.75 101.60,107.20"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="103.20,100.96 100.60,99.40 98.95,96.65 98.40,92.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="101.60,92.80 101.95,95.25 103.00,97.00 103.20,97.12"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="101.60,92.80 101.60,107.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="101.60,92.80 101.05,96.65 100.96,96.80"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="103.20,97.12 104.75,98.05 107.20,98.40"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="100.96,96.80 99.40,99.40 96.65,101.05 92.80,101.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="92.80,98.40 95.25,98.05 97.00,97.00 97.12,96.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,98.40 107.20,98.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="92.80,98.40 96.65,98.95 96.80,99.04"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="97.12,96.80 98.05,95.25 98.40,92.80"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="96.80,99.04 99.40,100.60 101.05,103.35 101.60,107.20"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="103.20,105.20 96.80,105.20"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="105.20,96.80 105.20,103.20"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="96.80,94.80 103.20,94.80"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="94.80,103.20 94.80,96.80"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="92.80,103.20 92.80,105.20 94.80,107.20 96.80,107.20 96.69,105.98 96.36,104.98 95.80,104.20 95.02,103.64 94.02,103.31"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="103.20,107.20 105.20,107.20 107.20,105.20 107.20,103.20 105.98,103.31 104.98,103.64 104.20,104.20 103.64,104.98 103.31,105.98"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="107.20,96.80 107.20,94.80 105.20,92.80 103.20,92.80 103.31,94.02 103.64,95.02 104.20,95.80 104.98,96.36 105.98,96.69"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="96.80,92.80 94.80,92.80 92.80,94.80 92.80,96.80 94.02,96.69 95.02,96.36 95.80,95.80 96.36,95.02 96.69,94.02"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="98.40,207.20 98.05,204.75 97.00,203.00 96.80,202.88"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="98.40,207.20 98.40,192.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="98.40,207.20 98.95,203.35 99.04,203.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="96.80,202.88 95.25,201.95 92.80,201.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="99.04,203.20 100.60,200.60 103.35,198.95 107.20,198.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="107.20,201.60 104.75,201.95 103.00,203.00 101.95,204.75 101.60,207.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,201.60 92.80,201.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="107.20,201.60 103.35,201.05 100.60,199.40 98.95,196.65 98.40,192.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="101.60,192.80 101.95,195.25 103.00,197.00 103.20,197.12"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="101.60,192.80 101.60,207.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="101.60,192.80 101.05,196.65 100.96,196.80"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="103.20,197.12 104.75,198.05 107.20,198.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="100.96,196.80 99.40,199.40 96.65,201.05 92.80,201.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="92.80,198.40 95.25,198.05 97.00,197.00 98.05,195.25 98.40,192.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,198.40 107.20,198.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="92.80,198.40 96.65,198.95 99.40,200.60 101.05,203.35 101.60,207.20"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="103.20,205.20 96.80,205.20"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="105.20,196.80 105.20,203.20"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="96.80,194.80 103.20,194.80"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="94.80,203.20 94.80,196.80"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="92.80,203.20 92.80,205.20 94.80,207.20 96.80,207.20 96.69,205.98 96.36,204.98 95.80,204.20 95.02,203.64 94.02,203.31"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="103.20,207.20 105.20,207.20 107.20,205.20 107.20,203.20 105.98,203.31 104.98,203.64 104.20,204.20 103.64,204.98 103.31,205.98"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="107.20,196.80 107.20,194.80 105.20,192.80 103.20,192.80 103.31,194.02 103.64,195.02 104.20,195.80 104.98,196.36 105.98,196.69"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="96.80,192.80 94.80,192.80 92.80,194.80 92.80,196.80 94.02,196.69 95.02,196.36 95.80,195.80 96.36,195.02 96.69,194.02"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,301.60 92.80,301.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="107.20,301.60 103.35,301.05 103.20,300.96"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="103.20,300.96 100.60,299.40 98.95,296.65 98.40,292.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="101.60,292.80 101.95,295.25 103.00,297.00 104.75,298.05 107.20,298.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="101.60,292.80 101.05,296.65 99.40,299.40 96.65,301.05 92.80,301.60"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="92.80,298.40 95.25,298.05 97.00,297.00 97.12,296.80"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,298.40 107.20,298.40"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="97.12,296.80 98.05,295.25 98.40,292.80"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="105.20,296.80 105.20,303.20"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="96.80,294.80 103.20,294.80"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="94.80,303.20 94.80,296.80"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="96.80,303.20 92.80,303.20 92.80,305.20 107.20,305.20 107.20,303.20 103.20,303.20"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="107.20,296.80 107.20,294.80 105.20,292.80 103.20,292.80 103.31,294.02 103.64,295.02 104.20,295.80 104.98,296.36 105.98,296.69"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="96.80,292.80 94.80,292.80 92.80,294.80 92.80,296.80 94.02,296.69 95.02,296.36 95.80,295.80 96.36,295.02 96.69,294.02"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="198.40,7.20 198.05,4.75 197.00,3.00 195.25,1.95 192.80,1.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="198.40,7.20 198.95,3.35 200.60,0.60 203.35,-1.05 207.20,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="207.20,1.60 204.75,1.95 203.00,3.00 202.88,3.20"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="207.20,1.60 192.80,1.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="202.88,3.20 201.95,4.75 201.60,7.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="192.80,-1.60 207.20,-1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="192.80,-1.60 196.65,-1.05 196.80,-0.96"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="196.80,-0.96 199.40,0.60 201.05,3.35 201.60,7.20"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="203.20,5.20 196.80,5.20"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="205.20,-3.20 205.20,3.20"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="194.80,3.20 194.80,-3.20"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="192.80,3.20 192.80,5.20 194.80,7.20 196.80,7.20 196.69,5.98 196.36,4.98 195.80,4.20 195.02,3.64 194.02,3.31"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="203.20,7.20 205.20,7.20 207.20,5.20 207.20,3.20 205.98,3.31 204.98,3.64 204.20,4.20 203.64,4.98 203.31,5.98"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="203.20,-3.20 207.20,-3.20 207.20,-5.20 192.80,-5.20 192.80,-3.20 196.80,-3.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="198.40,107.20 198.05,104.75 197.00,103.00 196.80,102.88"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="198.40,107.20 198.40,92.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="198.40,107.20 198.95,103.35 199.04,103.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="196.80,102.88 195.25,101.95 192.80,101.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="199.04,103.20 200.60,100.60 203.35,98.95 207.20,98.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="207.20,101.60 204.75,101.95 203.00,103.00 201.95,104.75 201.60,107.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="207.20,101.60 192.80,101.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="207.20,101.60 203.35,101.05 200.60,99.40 198.95,96.65 198.40,92.80"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="201.60,92.80 201.95,95.25 203.00,97.00 203.20,97.12"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="201.60,92.80 201.60,107.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="201.60,92.80 201.05,96.65 200.96,96.80"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="203.20,97.12 204.75,98.05 207.20,98.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="200.96,96.80 199.40,99.40 196.65,101.05 192.80,101.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="192.80,98.40 195.25,98.05 197.00,97.00 198.05,95.25 198.40,92.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="192.80,98.40 207.20,98.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="192.80,98.40 196.65,98.95 199.40,100.60 201.05,103.35 201.60,107.20"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="203.20,105.20 196.80,105.20"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="205.20,96.80 205.20,103.20"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="196.80,94.80 203.20,94.80"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="194.80,103.20 194.80,96.80"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="192.80,103.20 192.80,105.20 194.80,107.20 196.80,107.20 196.69,105.98 196.36,104.98 195.80,104.20 195.02,103.64 194.02,103.31"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="203.20,107.20 205.20,107.20 207.20,105.20 207.20,103.20 205.98,103.31 204.98,103.64 204.20,104.20 203.64,104.98 203.31,105.98"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="207.20,96.80 207.20,94.80 205.20,92.80 203.20,92.80 203.31,94.02 203.64,95.02 204.20,95.80 204.98,96.36 205.98,96.69"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="196.80,92.80 194.80,92.80 192.80,94.80 192.80,96.80 194.02,96.69 195.02,96.36 195.80,95.80 196.36,95.02 196.69,94.02"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="198.40,207.20 198.05,204.75 197.00,203.00 196.80,202.88"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="198.40,207.20 198.40,192.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="198.40,207.20 198.95,203.35 199.04,203.20"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="196.80,202.88 195.25,201.95 192.80,201.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="199.04,203.20 200.60,200.60 203.35,198.95 207.20,198.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="207.20,201.60 204.75,201.95 203.00,203.00 202.88,203.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="207.20,201.60 192.80,201.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="207.20,201.60 203.35,201.05 203.20,200.96"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="202.88,203.20 201.95,204.75 201.60,207.20"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="203.20,200.96 200.60,199.40 198.95,196.65 198.40,192.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="201.60,192.80 201.95,195.25 203.00,197.00 203.20,197.12"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="201.60,192.80 201.60,207.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="201.60,192.80 201.05,196.65 200.96,196.80"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="203.20,197.12 204.75,198.05 207.20,198.40"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="200.96,196.80 199.40,199.40 196.65,201.05 192.80,201.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="192.80,198.40 195.25,198.05 197.00,197.00 197.12,196.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="192.80,198.40 207.20,198.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="192.80,198.40 196.65,198.95 196.80,199.04"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="197.12,196.80 198.05,195.25 198.40,192.80"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="196.80,199.04 199.40,200.60 201.05,203.35 201.60,207.20"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="203.20,205.20 196.80,205.20"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="205.20,196.80 205.20,203.20"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="196.80,194.80 203.20,194.80"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="194.80,203.20 194.80,196.80"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="192.80,203.20 192.80,205.20 194.80,207.20 196.80,207.20 196.69,205.98 196.36,204.98 195.80,204.20 195.02,203.64 194.02,203.31"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="203.20,207.20 205.20,207.20 207.20,205.20 207.20,203.20 205.98,203.31 204.98,203.64 204.20,204.20 203.64,204.98 203.31,205.98"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="207.20,196.80 207.20,194.80 205.20,192.80 203.20,192.80 203.31,194.02 203.64,195.02 204.20,195.80 204.98,196.36 205.98,196.69"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="196.80,192.80 194.80,192.80 192.80,194.80 192.80,196.80 194.02,196.69 195.02,196.36 195.80,195.80 196.36,195.02 196.69,194.02"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="207.20,301.60 192.80,301.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="207.20,301.60 203.35,301.05 203.20,300.96"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="203.20,300.96 200.60,299.40 198.95,296.65 198.40,292.80"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="201.60,292.80 201.95,295.25 203.00,297.00 204.75,298.05 207.20,298.40"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="201.60,292.80 201.05,296.65 199.40,299.40 196.65,301.05 192.80,301.60"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="192.80,298.40 195.25,298.05 197.00,297.00 197.12,296.80"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="192.80,298.40 207.20,298.40"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="197.12,296.80 198.05,295.25 198.40,292.80"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="205.20,296.80 205.20,303.20"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="196.80,294.80 203.20,294.80"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="194.80,303.20 194.80,296.80"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="196.80,303.20 192.80,303.20 192.80,305.20 207.20,305.20 207.20,303.20 203.20,303.20"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="207.20,296.80 207.20,294.80 205.20,292.80 203.20,292.80 203.31,294.02 203.64,295.02 204.20,295.80 204.98,296.36 205.98,296.69"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="196.80,292.80 194.80,292.80 192.80,294.80 192.80,296.80 194.02,296.69 195.02,296.36 195.80,295.80 196.36,295.02 196.69,294.02"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="298.40,5.20 298.18,3.62 297.50,2.50 296.38,1.82 294.80,1.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="294.80,-1.60 297.78,-1.18 299.90,0.10 301.18,2.22 301.60,5.20"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="303.20,3.20 296.80,3.20"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="294.80,3.20 294.80,5.20 296.80,5.20 296.74,4.59 296.58,4.09 296.30,3.70 295.91,3.42 295.41,3.26"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="1.00" length="8.91" width="4.00" shape="303.20,5.20 305.20,5.20 304.94,1.88 304.14,-0.76 302.76,-2.76 300.76,-4.14 298.12,-4.94 294.80,-5.20 294.80,-3.20 297.37,-2.97 299.47,-2.27 301.10,-1.10 302.27,0.53 302.97,2.63"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="298.40,107.20 298.05,104.75 297.00,103.00 296.80,102.88"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="298.40,107.20 298.40,92.80"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="296.80,102.88 295.25,101.95 292.80,101.60"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="301.60,92.80 301.60,107.20"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="301.60,92.80 301.05,96.65 300.96,96.80"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="300.96,96.80 299.40,99.40 296.65,101.05 292.80,101.60"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="292.80,98.40 295.25,98.05 297.00,97.00 298.05,95.25 298.40,92.80"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="292.80,98.40 296.65,98.95 299.40,100.60 301.05,103.35 301.60,107.20"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="303.20,105.20 296.80,105.20"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="296.80,94.80 303.20,94.80"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="294.80,103.20 294.80,96.80"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="292.80,103.20 292.80,105.20 294.80,107.20 296.80,107.20 296.69,105.98 296.36,104.98 295.80,104.20 295.02,103.64 294.02,103.31"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="303.20,103.20 303.20,107.20 305.20,107.20 305.20,92.80 303.20,92.80 303.20,96.80"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="296.80,92.80 294.80,92.80 292.80,94.80 292.80,96.80 294.02,96.69 295.02,96.36 295.80,95.80 296.36,95.02 296.69,94.02"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="298.40,207.20 298.05,204.75 297.00,203.00 296.80,202.88"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="298.40,207.20 298.40,192.80"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="296.80,202.88 295.25,201.95 292.80,201.60"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="301.60,192.80 301.60,207.20"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="301.60,192.80 301.05,196.65 300.96,196.80"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="300.96,196.80 299.40,199.40 296.65,201.05 292.80,201.60"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="292.80,198.40 295.25,198.05 297.00,197.00 298.05,195.25 298.40,192.80"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="292.80,198.40 296.65,198.95 299.40,200.60 301.05,203.35 301.60,207.20"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="303.20,205.20 296.80,205.20"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="296.80,194.80 303.20,194.80"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="294.80,203.20 294.80,196.80"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="292.80,203.20 292.80,205.20 294.80,207.20 296.80,207.20 296.69,205.98 296.36,204.98 295.80,204.20 295.02,203.64 294.02,203.31"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="303.20,203.20 303.20,207.20 305.20,207.20 305.20,192.80 303.20,192.80 303.20,196.80"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="296.80,192.80 294.80,192.80 292.80,194.80 292.80,196.80 294.02,196.69 295.02,196.36 295.80,195.80 296.36,195.02 296.69,194.02"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="301.60,294.80 301.18,297.78 299.90,299.90 297.78,301.18 294.80,301.60"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="294.80,298.40 296.38,298.18 297.50,297.50 298.17,296.38 298.40,294.80"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="296.80,296.80 303.20,296.80"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.91" width="4.00" shape="294.80,303.20 294.80,305.20 298.12,304.94 300.76,304.14 302.76,302.76 304.14,300.76 304.94,298.12 305.20,294.80 303.20,294.80 302.97,297.37 302.27,299.47 301.10,301.10 299.47,302.27 297.37,302.97"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="296.80,294.80 294.80,294.80 294.80,296.80 295.41,296.74 295.91,296.58 296.30,296.30 296.58,295.91 296.74,295.41"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="4.20,5.20 4.20,92.80"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="1.60,5.20 1.60,92.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="5.20,-4.20 92.80,-4.20"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="5.20,-1.60 92.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="-4.20,92.80 -4.20,5.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="-1.60,92.80 -1.60,5.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="4.20,107.20 4.20,192.80"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="1.60,107.20 1.60,192.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="7.20,95.80 92.80,95.80"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="7.20,98.40 92.80,98.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="-4.20,192.80 -4.20,107.20"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="-1.60,192.80 -1.60,107.20"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="4.20,207.20 4.20,294.80"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="1.60,207.20 1.60,294.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="7.20,195.80 92.80,195.80"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="7.20,198.40 92.80,198.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="-4.20,294.80 -4.20,207.20"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="-1.60,294.80 -1.60,207.20"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="5.20,295.80 92.80,295.80"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="5.20,298.40 92.80,298.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="92.80,4.20 5.20,4.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="92.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="104.20,7.20 104.20,92.80"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="101.60,7.20 101.60,92.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="107.20,-4.20 192.80,-4.20"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="107.20,-1.60 192.80,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="92.80,104.20 7.20,104.20"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="92.80,101.60 7.20,101.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="95.80,92.80 95.80,7.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="98.40,92.80 98.40,7.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="104.20,107.20 104.20,192.80"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="101.60,107.20 101.60,192.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="107.20,95.80 192.80,95.80"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="107.20,98.40 192.80,98.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="92.80,204.20 7.20,204.20"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="92.80,201.60 7.20,201.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="95.80,192.80 95.80,107.20"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="98.40,192.80 98.40,107.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="104.20,207.20 104.20,292.80"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="101.60,207.20 101.60,292.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="107.20,195.80 192.80,195.80"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="107.20,198.40 192.80,198.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="92.80,304.20 5.20,304.20"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="92.80,301.60 5.20,301.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="95.80,292.80 95.80,207.20"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="98.40,292.80 98.40,207.20"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="107.20,295.80 192.80,295.80"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="107.20,298.40 192.80,298.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="192.80,4.20 107.20,4.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="192.80,1.60 107.20,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="204.20,7.20 204.20,92.80"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="201.60,7.20 201.60,92.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="207.20,-4.20 294.80,-4.20"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="207.20,-1.60 294.80,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="192.80,104.20 107.20,104.20"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="192.80,101.60 107.20,101.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="195.80,92.80 195.80,7.20"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="198.40,92.80 198.40,7.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="204.20,107.20 204.20,192.80"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="201.60,107.20 201.60,192.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="207.20,95.80 292.80,95.80"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="207.20,98.40 292.80,98.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="192.80,204.20 107.20,204.20"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="192.80,201.60 107.20,201.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="195.80,192.80 195.80,107.20"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="198.40,192.80 198.40,107.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="204.20,207.20 204.20,292.80"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="201.60,207.20 201.60,292.80"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="207.20,195.80 292.80,195.80"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="207.20,198.40 292.80,198.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="192.80,304.20 107.20,304.20"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="192.80,301.60 107.20,301.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="195.80,292.80 195.80,207.20"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="198.40,292.80 198.40,207.20"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="207.20,295.80 294.80,295.80"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="207.20,298.40 294.80,298.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="294.80,4.20 207.20,4.20"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="294.80,1.60 207.20,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="304.20,5.20 304.20,92.80"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="301.60,5.20 301.60,92.80"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="292.80,104.20 207.20,104.20"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="292.80,101.60 207.20,101.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="295.80,92.80 295.80,5.20"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="298.40,92.80 298.40,5.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="304.20,107.20 304.20,192.80"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="301.60,107.20 301.60,192.80"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="292.80,204.20 207.20,204.20"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="292.80,201.60 207.20,201.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="295.80,192.80 295.80,107.20"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" shape="298.40,192.80 298.40,107.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="304.20,207.20 304.20,294.80"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="301.60,207.20 301.60,294.80"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="294.80,304.20 207.20,304.20"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="294.80,301.60 207.20,301.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="295.80,294.80 295.80,207.20"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" shape="298.40,294.80 298.40,207.20"/>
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

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="100.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_6_0 :A1_2_0 :A1_3_0 :A1_7_0 :A1_5_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-5.20,107.20 5.20,107.20 5.42,106.09 5.70,105.70 6.09,105.42 6.59,105.26 7.20,105.20 7.20,94.80 6.09,94.58 5.70,94.30 5.42,93.91 5.26,93.41 5.20,92.80 -5.20,92.80">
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
    <junction id="A2" type="priority" x="0.00" y="200.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 :A2_w1_0 :A2_w2_0 :A2_w0_0" intLanes=":A2_0_0 :A2_6_0 :A2_2_0 :A2_3_0 :A2_7_0 :A2_5_0 :A2_c0_0 :A2_c1_0 :A2_c2_0" shape="-5.20,207.20 5.20,207.20 5.42,206.09 5.70,205.70 6.09,205.42 6.59,205.26 7.20,205.20 7.20,194.80 6.09,194.58 5.70,194.30 5.42,193.91 5.26,193.41 5.20,192.80 -5.20,192.80">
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
    <junction id="A3" type="priority" x="0.00" y="300.00" incLanes="B3A3_0 B3A3_1 A2A3_0 A2A3_1 :A3_w1_0" intLanes=":A3_0_0 :A3_1_0 :A3_c0_0" shape="5.20,305.20 5.20,294.80 -5.20,294.80 -4.91,297.98 -4.04,300.58 -2.60,302.60 -0.58,304.04 2.02,304.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="100.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_6_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="94.80,7.20 105.20,7.20 105.42,6.09 105.70,5.70 106.09,5.42 106.59,5.26 107.20,5.20 107.20,-5.20 92.80,-5.20 92.80,5.20 93.91,5.42 94.30,5.70 94.58,6.09 94.74,6.59">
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
    <junction id="B1" type="traffic_light" x="100.00" y="100.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_12_0 :B1_1_0 :B1_13_0 :B1_14_0 :B1_4_0 :B1_15_0 :B1_16_0 :B1_7_0 :B1_17_0 :B1_18_0 :B1_10_0 :B1_19_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="94.80,107.20 105.20,107.20 105.42,106.09 105.70,105.70 106.09,105.42 106.59,105.26 107.20,105.20 107.20,94.80 106.09,94.58 105.70,94.30 105.42,93.91 105.26,93.41 105.20,92.80 94.80,92.80 94.58,93.91 94.30,94.30 93.91,94.58 93.41,94.74 92.80,94.80 92.80,105.20 93.91,105.42 94.30,105.70 94.58,106.09 94.74,106.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="100.00" y="200.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_12_0 :B2_1_0 :B2_13_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_14_0 :B2_7_0 :B2_15_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="94.80,207.20 105.20,207.20 105.42,206.09 105.70,205.70 106.09,205.42 106.59,205.26 107.20,205.20 107.20,194.80 106.09,194.58 105.70,194.30 105.42,193.91 105.26,193.41 105.20,192.80 94.80,192.80 94.58,193.91 94.30,194.30 93.91,194.58 93.41,194.74 92.80,194.80 92.80,205.20 93.91,205.42 94.30,205.70 94.58,206.09 94.74,206.59">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="100.00" y="300.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1 :B3_w1_0 :B3_w2_0 :B3_w0_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_7_0 :B3_5_0 :B3_c0_0 :B3_c1_0 :B3_c2_0" shape="107.20,305.20 107.20,294.80 106.09,294.58 105.70,294.30 105.42,293.91 105.26,293.41 105.20,292.80 94.80,292.80 94.58,293.91 94.30,294.30 93.91,294.58 93.41,294.74 92.80,294.80 92.80,305.20">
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
    <junction id="C0" type="priority" x="200.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_0_0 :C0_1_0 :C0_6_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="194.80,7.20 205.20,7.20 205.42,6.09 205.70,5.70 206.09,5.42 206.59,5.26 207.20,5.20 207.20,-5.20 192.80,-5.20 192.80,5.20 193.91,5.42 194.30,5.70 194.58,6.09 194.74,6.59">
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
    <junction id="C1" type="priority" x="200.00" y="100.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_12_0 :C1_1_0 :C1_13_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_14_0 :C1_7_0 :C1_15_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="194.80,107.20 205.20,107.20 205.42,106.09 205.70,105.70 206.09,105.42 206.59,105.26 207.20,105.20 207.20,94.80 206.09,94.58 205.70,94.30 205.42,93.91 205.26,93.41 205.20,92.80 194.80,92.80 194.58,93.91 194.30,94.30 193.91,94.58 193.41,94.74 192.80,94.80 192.80,105.20 193.91,105.42 194.30,105.70 194.58,106.09 194.74,106.59">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="200.00" y="200.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_12_0 :C2_1_0 :C2_13_0 :C2_14_0 :C2_4_0 :C2_15_0 :C2_16_0 :C2_7_0 :C2_17_0 :C2_18_0 :C2_10_0 :C2_19_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="194.80,207.20 205.20,207.20 205.42,206.09 205.70,205.70 206.09,205.42 206.59,205.26 207.20,205.20 207.20,194.80 206.09,194.58 205.70,194.30 205.42,193.91 205.26,193.41 205.20,192.80 194.80,192.80 194.58,193.91 194.30,194.30 193.91,194.58 193.41,194.74 192.80,194.80 192.80,205.20 193.91,205.42 194.30,205.70 194.58,206.09 194.74,206.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="200.00" y="300.00" incLanes="D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1 :C3_w1_0 :C3_w2_0 :C3_w0_0" intLanes=":C3_0_0 :C3_6_0 :C3_2_0 :C3_3_0 :C3_7_0 :C3_5_0 :C3_c0_0 :C3_c1_0 :C3_c2_0" shape="207.20,305.20 207.20,294.80 206.09,294.58 205.70,294.30 205.42,293.91 205.26,293.41 205.20,292.80 194.80,292.80 194.58,293.91 194.30,294.30 193.91,294.58 193.41,294.74 192.80,294.80 192.80,305.20">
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
    <junction id="D0" type="priority" x="300.00" y="0.00" incLanes="D1D0_0 D1D0_1 C0D0_0 C0D0_1 :D0_w1_0" intLanes=":D0_0_0 :D0_1_0 :D0_c0_0" shape="294.80,5.20 305.20,5.20 304.91,2.02 304.04,-0.58 302.60,-2.60 300.58,-4.04 297.98,-4.91 294.80,-5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="300.00" y="100.00" incLanes="D2D1_0 D2D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1 :D1_w1_0 :D1_w2_0 :D1_w0_0" intLanes=":D1_6_0 :D1_1_0 :D1_2_0 :D1_7_0 :D1_4_0 :D1_5_0 :D1_c0_0 :D1_c1_0 :D1_c2_0" shape="294.80,107.20 305.20,107.20 305.20,92.80 294.80,92.80 294.58,93.91 294.30,94.30 293.91,94.58 293.41,94.74 292.80,94.80 292.80,105.20 293.91,105.42 294.30,105.70 294.58,106.09 294.74,106.59">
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
    <junction id="D2" type="priority" x="300.00" y="200.00" incLanes="D3D2_0 D3D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1 :D2_w1_0 :D2_w2_0 :D2_w0_0" intLanes=":D2_6_0 :D2_1_0 :D2_2_0 :D2_7_0 :D2_4_0 :D2_5_0 :D2_c0_0 :D2_c1_0 :D2_c2_0" shape="294.80,207.20 305.20,207.20 305.20,192.80 294.80,192.80 294.58,193.91 294.30,194.30 293.91,194.58 293.41,194.74 292.80,194.80 292.80,205.20 293.91,205.42 294.30,205.70 294.58,206.09 294.74,206.59">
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
    <junction id="D3" type="priority" x="300.00" y="300.00" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 :D3_w1_0" intLanes=":D3_0_0 :D3_1_0 :D3_c0_0" shape="305.20,294.80 294.80,294.80 294.80,305.20 297.98,304.91 300.58,304.04 302.60,302.60 304.04,300.58 304.91,297.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.96" y="103.20" incLanes=":A1_1_0 A0A1_1" intLanes=":A1_3_0 :A1_4_0 :A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_7_0" type="internal" x="3.20" y="97.12" incLanes=":A1_4_0" intLanes=":A1_1_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A2_6_0" type="internal" x="-0.96" y="203.20" incLanes=":A2_1_0 A1A2_1" intLanes=":A2_3_0 :A2_4_0 :A2_5_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_7_0" type="internal" x="3.20" y="197.12" incLanes=":A2_4_0" intLanes=":A2_1_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":B0_6_0" type="internal" x="102.88" y="3.20" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_7_0" type="internal" x="96.80" y="-0.96" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_12_0" type="internal" x="96.80" y="102.88" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_13_0" type="internal" x="99.04" y="103.20" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_14_0" type="internal" x="102.88" y="103.20" incLanes=":B1_3_0" intLanes=":B1_7_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_15_0" type="internal" x="103.20" y="100.96" incLanes=":B1_5_0 A1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_16_0" type="internal" x="103.20" y="97.12" incLanes=":B1_6_0" intLanes=":B1_2_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_17_0" type="internal" x="100.96" y="96.80" incLanes=":B1_8_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_18_0" type="internal" x="97.12" y="96.80" incLanes=":B1_9_0" intLanes=":B1_1_0 :B1_5_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_19_0" type="internal" x="96.80" y="99.04" incLanes=":B1_11_0 C1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_12_0" type="internal" x="96.80" y="202.88" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_13_0" type="internal" x="99.04" y="203.20" incLanes=":B2_2_0 B1B2_1" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="103.20" y="197.12" incLanes=":B2_6_0" intLanes=":B2_2_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_15_0" type="internal" x="100.96" y="196.80" incLanes=":B2_8_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B3_6_0" type="internal" x="103.20" y="300.96" incLanes=":B3_1_0 A3B3_1" intLanes=":B3_3_0 :B3_4_0 :B3_5_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_7_0" type="internal" x="97.12" y="296.80" incLanes=":B3_4_0" intLanes=":B3_1_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":C0_6_0" type="internal" x="202.88" y="3.20" incLanes=":C0_2_0" intLanes=":C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_7_0" type="internal" x="196.80" y="-0.96" incLanes=":C0_5_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_12_0" type="internal" x="196.80" y="102.88" incLanes=":C1_0_0" intLanes=":C1_4_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_13_0" type="internal" x="199.04" y="103.20" incLanes=":C1_2_0 C0C1_1" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_14_0" type="internal" x="203.20" y="97.12" incLanes=":C1_6_0" intLanes=":C1_2_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_15_0" type="internal" x="200.96" y="96.80" incLanes=":C1_8_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C2_12_0" type="internal" x="196.80" y="202.88" incLanes=":C2_0_0" intLanes=":C2_4_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_13_0" type="internal" x="199.04" y="203.20" incLanes=":C2_2_0 C1C2_1" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_14_0" type="internal" x="202.88" y="203.20" incLanes=":C2_3_0" intLanes=":C2_7_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_15_0" type="internal" x="203.20" y="200.96" incLanes=":C2_5_0 B2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_16_0" type="internal" x="203.20" y="197.12" incLanes=":C2_6_0" intLanes=":C2_2_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_17_0" type="internal" x="200.96" y="196.80" incLanes=":C2_8_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_18_0" type="internal" x="197.12" y="196.80" incLanes=":C2_9_0" intLanes=":C2_1_0 :C2_5_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_19_0" type="internal" x="196.80" y="199.04" incLanes=":C2_11_0 D2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_6_0" type="internal" x="203.20" y="300.96" incLanes=":C3_1_0 B3C3_1" intLanes=":C3_3_0 :C3_4_0 :C3_5_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_7_0" type="internal" x="197.12" y="296.80" incLanes=":C3_4_0" intLanes=":C3_1_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":D1_6_0" type="internal" x="296.80" y="102.88" incLanes=":D1_0_0" intLanes=":D1_3_0 :D1_c0_0 :D1_c2_0"/>
    <junction id=":D1_7_0" type="internal" x="300.96" y="96.80" incLanes=":D1_3_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_5_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D2_6_0" type="internal" x="296.80" y="202.88" incLanes=":D2_0_0" intLanes=":D2_3_0 :D2_c0_0 :D2_c2_0"/>
    <junction id=":D2_7_0" type="internal" x="300.96" y="196.80" incLanes=":D2_3_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_5_0 :D2_c1_0 :D2_c2_0"/>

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
