<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T04:36:03.301668+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.x-number value="3"/>
        <grid.y-number value="4"/>
        <grid.x-length value="160"/>
        <grid.y-length value="140"/>
    </grid_network>

    <output>
        <output-file value="ped_grid.net.xml"/>
    </output>

    <processing>
        <turn-lanes value="1"/>
        <turn-lanes.length value="35"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="13.89"/>
        <default.sidewalk-width value="2.5"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
        <tls.left-green.time value="8"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

    <random_number>
        <seed value="1"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="1.75,1.75" convBoundary="0.00,0.00,323.50,423.50" origBoundary="0.00,0.00,320.00,420.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="11.24" length="28.95" width="3.50" shape="-5.25,13.00 -4.13,5.15 -0.76,-0.46 4.85,-3.83 12.70,-4.95"/>
        <lane id=":A0_0_1" index="1" disallow="pedestrian" speed="10.14" length="23.30" width="3.50" shape="-1.75,13.00 -0.85,6.68 1.86,2.16 6.38,-0.55 12.70,-1.45"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="12.70,8.75 10.95,9.00"/>
        <lane id=":A0_2_1" index="1" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="12.70,5.25 9.31,5.73 6.89,7.19 5.80,9.00"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="10.95,9.00 10.84,9.02 9.51,9.81 8.72,11.14 8.45,13.00"/>
        <lane id=":A0_4_1" index="1" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="5.80,9.00 5.43,9.61 4.95,13.00"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="0.00,11.00 -7.00,11.00" outlineShape="0.10,13.00 -7.10,13.00 -6.64,9.00 0.00,9.00 0.00,13.00 0.00,9.00"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0A1">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="10.20,11.00 3.20,11.00" outlineShape="10.30,13.00 3.20,13.00 3.20,9.00 3.20,13.00 3.20,9.00 10.20,9.00 12.34,10.53 11.94,10.57 11.31,10.78 10.83,11.12 10.48,11.61 10.27,12.24"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.77" width="4.00" shape="12.70,-6.70 12.70,-9.20 5.92,-8.58 0.37,-6.73 -3.95,-3.65 -7.03,0.67 -8.88,6.22 -9.50,13.00 -7.00,13.00 -6.45,6.98 -4.81,2.06 -2.07,-1.78 1.76,-4.51 6.68,-6.15"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="10.20,13.00 12.70,13.00 12.70,10.50 11.94,10.57 11.31,10.78 10.83,11.12 10.48,11.61 10.27,12.24"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="3.20,9.00 3.20,13.00 0.00,13.00 0.00,9.00"/>
    </edge>
    <edge id=":A0A1.105.00_0" function="internal">
        <lane id=":A0A1.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="8.45,102.75 8.75,110.75"/>
        <lane id=":A0A1.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="4.95,102.75 5.25,110.75"/>
        <lane id=":A0A1.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="4.95,102.75 4.45,105.21 3.35,106.75 2.25,108.29 1.75,110.75"/>
    </edge>
    <edge id=":A0A1.105.00_w0" function="walkingarea">
        <lane id=":A0A1.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="10.50,110.75 13.00,110.75 12.70,102.75 10.20,102.75"/>
    </edge>
    <edge id=":A0B0.125.00_0" function="internal">
        <lane id=":A0B0.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,-4.95 130.75,-5.25"/>
        <lane id=":A0B0.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,-1.45 130.75,-1.75"/>
        <lane id=":A0B0.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,-1.45 125.21,-0.95 126.75,0.15 128.29,1.25 130.75,1.75"/>
    </edge>
    <edge id=":A0B0.125.00_w0" function="walkingarea">
        <lane id=":A0B0.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="130.75,-7.00 130.75,-9.50 122.75,-9.20 122.75,-6.70"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="-5.25,154.50 -5.25,129.30"/>
        <lane id=":A1_0_1" index="1" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="-1.75,154.50 -1.75,129.30"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="10.11" length="3.11" width="3.50" shape="1.75,154.50 2.10,151.41"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="10.11" length="20.09" width="3.50" shape="2.10,151.41 2.55,147.52 4.94,142.54 8.92,139.55 14.50,138.55"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="14.50,148.75 11.85,149.11 9.96,150.19 9.77,150.50"/>
        <lane id=":A1_3_1" index="1" disallow="pedestrian" speed="8.28" length="11.07" width="3.50" shape="14.50,145.25 10.32,145.83 7.34,147.56 5.55,150.45"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="10.12" length="19.15" width="3.50" shape="14.50,141.75 7.39,140.97 2.31,138.64 -0.73,134.75 -1.00,133.30"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="9.77,150.50 8.83,151.98 8.45,154.50"/>
        <lane id=":A1_10_1" index="1" disallow="pedestrian" speed="8.28" length="4.09" width="3.50" shape="5.55,150.45 4.95,154.50"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="10.12" length="4.07" width="3.50" shape="-1.00,133.30 -1.75,129.30"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="8.75,129.30 9.11,131.82 10.19,133.61 10.50,133.80"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="13.89" length="25.47" width="3.50" shape="5.25,129.30 5.75,136.81 6.85,141.90 7.95,146.99 8.45,154.50"/>
        <lane id=":A1_7_1" index="1" disallow="pedestrian" speed="13.89" length="25.47" width="3.50" shape="1.75,129.30 2.25,136.81 3.35,141.90 4.45,146.99 4.95,154.50"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="10.50,133.80 11.98,134.69 14.50,135.05"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1.105.00">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="10.20,152.50 -7.00,152.50" outlineShape="10.30,154.50 -7.10,154.50 -7.00,154.50 -7.00,150.50 10.20,150.50 12.32,150.88 12.11,150.94 11.28,151.50 10.68,152.28 10.32,153.28"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1.125.00">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="12.50,133.30 12.50,150.50" outlineShape="14.50,133.20 14.50,150.60 13.19,150.61 12.11,150.94 11.28,151.50 10.68,152.28 10.50,152.77 10.50,129.30 10.61,130.52 10.94,131.52 11.50,132.30 12.28,132.86 13.28,133.19"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1.105.00">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="-7.00,131.30 10.50,131.30" outlineShape="-7.10,129.30 10.60,129.30 10.50,129.30 10.61,130.52 10.94,131.52 11.50,132.30 12.28,132.86 12.61,132.97 10.50,133.30 -7.00,133.30"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.26" width="4.00" shape="-7.00,133.30 -7.00,129.30 -9.50,129.30 -9.50,154.50 -7.00,154.50 -7.00,150.50"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="10.20,154.50 12.70,154.50 14.50,153.00 14.50,150.50 13.19,150.61 12.11,150.94 11.28,151.50 10.68,152.28 10.32,153.28"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="14.50,133.30 14.50,130.80 13.00,129.30 10.50,129.30 10.61,130.52 10.94,131.52 11.50,132.30 12.28,132.86 13.28,133.19"/>
    </edge>
    <edge id=":A1A2.105.00_0" function="internal">
        <lane id=":A1A2.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="8.45,242.75 8.75,250.75"/>
        <lane id=":A1A2.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="4.95,242.75 5.25,250.75"/>
        <lane id=":A1A2.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="4.95,242.75 4.45,245.21 3.35,246.75 2.25,248.29 1.75,250.75"/>
    </edge>
    <edge id=":A1A2.105.00_w0" function="walkingarea">
        <lane id=":A1A2.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="10.50,250.75 13.00,250.75 12.70,242.75 10.20,242.75"/>
    </edge>
    <edge id=":A1B1.125.00_0" function="internal">
        <lane id=":A1B1.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,135.05 130.75,134.75"/>
        <lane id=":A1B1.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,138.55 130.75,138.25"/>
        <lane id=":A1B1.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,138.55 125.21,139.05 126.75,140.15 128.29,141.25 130.75,141.75"/>
    </edge>
    <edge id=":A1B1.125.00_w0" function="walkingarea">
        <lane id=":A1B1.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="130.75,133.00 130.75,130.50 122.75,130.80 122.75,133.30"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="-5.25,294.50 -4.95,269.30"/>
        <lane id=":A2_0_1" index="1" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="-1.75,294.50 -1.45,269.30"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="10.11" length="4.62" width="3.50" shape="1.75,294.50 2.27,289.91"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="10.11" length="18.58" width="3.50" shape="2.27,289.91 2.55,287.52 4.94,282.54 8.92,279.55 14.50,278.55"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="14.50,288.75 11.98,289.11 10.19,290.19 10.00,290.50"/>
        <lane id=":A2_3_1" index="1" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="14.50,285.25 10.45,285.83 7.56,287.56 5.83,290.45"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="10.07" length="18.90" width="3.50" shape="14.50,281.75 7.52,280.97 2.54,278.64 -0.45,274.75 -0.72,273.30"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="10.00,290.50 9.11,291.98 8.75,294.50"/>
        <lane id=":A2_10_1" index="1" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="5.83,290.45 5.25,294.50"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian" speed="10.07" length="4.07" width="3.50" shape="-0.72,273.30 -1.45,269.30"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="8.75,269.30 9.11,271.82 10.19,273.61 10.50,273.80"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="5.25,269.30 5.80,276.82 7.00,281.90 8.20,286.98 8.75,294.50"/>
        <lane id=":A2_7_1" index="1" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="1.75,269.30 2.30,276.82 3.50,281.90 4.70,286.98 5.25,294.50"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="10.50,273.80 11.98,274.69 14.50,275.05"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2.105.00">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="10.50,292.50 -7.00,292.50" outlineShape="10.60,294.50 -7.10,294.50 -7.00,294.50 -7.00,290.50 10.50,290.50 12.61,290.83 12.28,290.94 11.50,291.50 10.94,292.28 10.61,293.28"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2.125.00">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="12.50,273.30 12.50,290.50" outlineShape="14.50,273.30 14.50,290.50 10.50,294.50 13.00,294.50 14.50,293.00 14.50,290.50 10.50,294.50 10.50,269.30 10.61,270.52 10.94,271.52 11.50,272.30 12.28,272.86 13.28,273.19"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2.105.00">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="-6.70,271.30 10.50,271.30" outlineShape="-6.80,269.30 10.60,269.30 10.50,269.30 10.61,270.52 10.94,271.52 11.50,272.30 12.28,272.86 12.61,272.97 10.50,273.30 -6.70,273.30"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.27" width="4.00" shape="-6.70,273.30 -6.70,269.30 -9.20,269.30 -9.50,294.50 -7.00,294.50 -7.00,290.50"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="10.50,294.50 13.00,294.50 14.50,293.00 14.50,290.50 13.28,290.61 12.28,290.94 11.50,291.50 10.94,292.28 10.61,293.28"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="14.50,273.30 14.50,270.80 13.00,269.30 10.50,269.30 10.61,270.52 10.94,271.52 11.50,272.30 12.28,272.86 13.28,273.19"/>
    </edge>
    <edge id=":A2A1.105.00_0" function="internal">
        <lane id=":A2A1.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="-4.95,180.75 -5.25,172.75"/>
        <lane id=":A2A1.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="-1.45,180.75 -1.75,172.75"/>
        <lane id=":A2A1.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="-1.45,180.75 -0.95,178.29 0.15,176.75 1.25,175.21 1.75,172.75"/>
    </edge>
    <edge id=":A2A1.105.00_w0" function="walkingarea">
        <lane id=":A2A1.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="-7.00,172.75 -9.50,172.75 -9.20,180.75 -6.70,180.75"/>
    </edge>
    <edge id=":A2B2.125.00_0" function="internal">
        <lane id=":A2B2.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,275.05 130.75,274.75"/>
        <lane id=":A2B2.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,278.55 130.75,278.25"/>
        <lane id=":A2B2.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,278.55 125.21,279.05 126.75,280.15 128.29,281.25 130.75,281.75"/>
    </edge>
    <edge id=":A2B2.125.00_w0" function="walkingarea">
        <lane id=":A2B2.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="130.75,273.00 130.75,270.50 122.75,270.80 122.75,273.30"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="11.24" length="28.95" width="3.50" shape="13.00,428.75 5.15,427.63 -0.46,424.26 -3.83,418.65 -4.95,410.80"/>
        <lane id=":A3_0_1" index="1" disallow="pedestrian" speed="10.14" length="23.30" width="3.50" shape="13.00,425.25 6.68,424.35 2.16,421.64 -0.55,417.12 -1.45,410.80"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="8.75,410.80 9.00,412.55"/>
        <lane id=":A3_2_1" index="1" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="5.25,410.80 5.73,414.19 7.19,416.61 9.00,417.70"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="9.00,412.55 9.02,412.66 9.81,413.99 11.14,414.78 13.00,415.05"/>
        <lane id=":A3_4_1" index="1" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="9.00,417.70 9.61,418.07 13.00,418.55"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="B3A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="11.00,423.50 11.00,430.50" outlineShape="13.00,423.50 13.00,430.50 9.00,430.14 9.00,423.50 13.00,423.50 9.00,423.50"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3B3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="11.00,413.30 11.00,420.30" outlineShape="13.00,413.30 13.00,420.30 9.00,420.30 13.00,420.30 9.00,420.30 9.00,413.30 10.53,411.16 10.57,411.56 10.78,412.19 11.12,412.68 11.61,413.02 12.24,413.23"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.77" width="4.00" shape="-6.70,410.80 -9.20,410.80 -8.58,417.58 -6.73,423.13 -3.65,427.45 0.67,430.53 6.22,432.38 13.00,433.00 13.00,430.50 6.98,429.95 2.06,428.31 -1.78,425.57 -4.51,421.74 -6.15,416.82"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="13.00,413.30 13.00,410.80 10.50,410.80 10.57,411.56 10.78,412.19 11.12,412.68 11.61,413.02 12.24,413.23"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="9.00,420.30 13.00,420.30 13.00,423.50 9.00,423.50"/>
    </edge>
    <edge id=":A3A2.105.00_0" function="internal">
        <lane id=":A3A2.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="-4.95,320.75 -5.25,312.75"/>
        <lane id=":A3A2.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="-1.45,320.75 -1.75,312.75"/>
        <lane id=":A3A2.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="-1.45,320.75 -0.95,318.29 0.15,316.75 1.25,315.21 1.75,312.75"/>
    </edge>
    <edge id=":A3A2.105.00_w0" function="walkingarea">
        <lane id=":A3A2.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="-7.00,312.75 -9.50,312.75 -9.20,320.75 -6.70,320.75"/>
    </edge>
    <edge id=":A3B3.125.00_0" function="internal">
        <lane id=":A3B3.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,415.05 130.75,414.75"/>
        <lane id=":A3B3.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,418.55 130.75,418.25"/>
        <lane id=":A3B3.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="122.75,418.55 125.21,419.05 126.75,420.15 128.29,421.25 130.75,421.75"/>
    </edge>
    <edge id=":A3B3.125.00_w0" function="walkingarea">
        <lane id=":A3B3.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="130.75,413.00 130.75,410.50 122.75,410.80 122.75,413.30"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="154.75,14.50 154.39,11.98 153.31,10.19 153.00,10.00"/>
        <lane id=":B0_0_1" index="1" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="158.25,14.50 157.67,10.45 155.94,7.56 153.05,5.83"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="10.12" length="19.15" width="3.50" shape="161.75,14.50 162.53,7.39 164.86,2.31 168.75,-0.73 170.20,-1.00"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="153.00,10.00 151.52,9.11 149.00,8.75"/>
        <lane id=":B0_9_1" index="1" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="153.05,5.83 149.00,5.25"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" disallow="pedestrian" speed="10.12" length="4.07" width="3.50" shape="170.20,-1.00 174.20,-1.75"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="174.20,8.75 171.68,9.11 169.89,10.19 169.70,10.50"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="174.20,5.25 166.68,5.80 161.60,7.00 156.52,8.20 149.00,8.75"/>
        <lane id=":B0_4_1" index="1" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="174.20,1.75 166.68,2.30 161.60,3.50 156.52,4.70 149.00,5.25"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="169.70,10.50 168.81,11.98 168.45,14.50"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="149.00,-5.25 174.20,-5.25"/>
        <lane id=":B0_6_1" index="1" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="149.00,-1.75 174.20,-1.75"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="10.11" length="4.62" width="3.50" shape="149.00,1.75 153.59,2.27"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="10.11" length="18.58" width="3.50" shape="153.59,2.27 155.98,2.55 160.96,4.94 163.95,8.92 164.95,14.50"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0.105.00">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="170.20,12.50 153.00,12.50" outlineShape="170.20,14.50 153.00,14.50 149.00,10.50 149.00,13.00 150.50,14.50 153.00,14.50 149.00,10.50 174.20,10.50 172.98,10.61 171.98,10.94 171.20,11.50 170.64,12.28 170.31,13.28"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0.125.00">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="172.20,-7.00 172.20,10.50" outlineShape="174.20,-7.10 174.20,10.60 170.20,14.50 172.70,14.50 174.20,13.00 174.20,10.50 170.20,14.50 170.20,-7.00"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0.125.00">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="151.00,10.50 151.00,-7.00" outlineShape="149.00,10.60 149.00,-7.10 149.00,-7.00 153.00,-7.00 153.00,10.50 152.67,12.61 152.56,12.28 152.00,11.50 151.22,10.94 150.22,10.61"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="149.00,10.50 149.00,13.00 150.50,14.50 153.00,14.50 152.89,13.28 152.56,12.28 152.00,11.50 151.22,10.94 150.22,10.61"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="170.20,14.50 172.70,14.50 174.20,13.00 174.20,10.50 172.98,10.61 171.98,10.94 171.20,11.50 170.64,12.28 170.31,13.28"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.26" width="4.00" shape="170.20,-7.00 174.20,-7.00 174.20,-9.50 149.00,-9.50 149.00,-7.00 153.00,-7.00"/>
    </edge>
    <edge id=":B0B1.105.00_0" function="internal">
        <lane id=":B0B1.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="168.45,102.75 168.75,110.75"/>
        <lane id=":B0B1.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="164.95,102.75 165.25,110.75"/>
        <lane id=":B0B1.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="164.95,102.75 164.45,105.21 163.35,106.75 162.25,108.29 161.75,110.75"/>
    </edge>
    <edge id=":B0B1.105.00_w0" function="walkingarea">
        <lane id=":B0B1.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="170.50,110.75 173.00,110.75 172.70,102.75 170.20,102.75"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="154.75,154.50 154.39,151.85 153.31,149.96 153.00,149.77"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="154.75,154.50 155.05,129.00"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="158.25,154.50 158.55,129.00"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="161.75,154.50 162.37,149.09"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="153.00,149.77 151.52,148.83 149.00,148.45"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="162.37,149.09 162.55,147.52 164.94,142.54 168.92,139.55 174.50,138.55"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="174.50,148.75 171.85,149.11 169.96,150.19 169.77,150.50"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="174.50,148.75 149.00,148.45"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="174.50,145.25 149.00,144.95"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="174.50,141.75 169.09,141.13"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="169.77,150.50 168.83,151.98 168.45,154.50"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="169.09,141.13 167.52,140.95 162.54,138.56 159.55,134.58 158.55,129.00"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="168.75,129.00 169.11,131.65 170.19,133.54 170.50,133.73"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="168.75,129.00 168.45,154.50"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="165.25,129.00 164.95,154.50"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="161.75,129.00 161.13,134.41"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="170.50,133.73 171.98,134.67 174.50,135.05"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="161.13,134.41 160.95,135.98 158.56,140.96 154.58,143.95 149.00,144.95"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="149.00,134.75 151.65,134.39 153.54,133.31 153.73,133.00"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="149.00,134.75 174.50,135.05"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="149.00,138.25 174.50,138.55"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="149.00,141.75 154.41,142.37"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="153.73,133.00 154.67,131.52 155.05,129.00"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="154.41,142.37 155.98,142.55 160.96,144.94 163.95,148.92 164.95,154.50"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1.105.00">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="170.20,152.50 153.00,152.50" outlineShape="170.30,154.50 152.90,154.50 152.89,153.19 152.56,152.11 152.00,151.27 151.22,150.68 150.97,150.59 153.00,150.50 170.20,150.50 172.32,150.88 172.11,150.94 171.27,151.50 170.68,152.28 170.32,153.28"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1.125.00">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="172.50,133.30 172.50,150.50" outlineShape="174.50,133.20 174.50,150.60 173.19,150.61 172.11,150.94 171.27,151.50 170.68,152.28 170.59,152.53 170.50,150.50 170.50,133.30 170.88,131.18 170.94,131.39 171.50,132.23 172.28,132.82 173.28,133.18"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1.105.00">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="153.30,131.00 170.50,131.00" outlineShape="153.20,129.00 170.60,129.00 170.61,130.31 170.94,131.39 171.50,132.23 172.28,132.82 172.53,132.91 170.50,133.00 153.30,133.00 151.18,132.62 151.39,132.56 152.23,132.00 152.82,131.22 153.18,130.22"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1.125.00">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="151.00,150.20 151.00,133.00" outlineShape="149.00,150.30 149.00,132.90 150.31,132.89 151.39,132.56 152.23,132.00 152.82,131.22 152.91,130.97 153.00,133.00 153.00,150.20 152.62,152.32 152.56,152.11 152.00,151.27 151.22,150.68 150.22,150.32"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="149.00,150.20 149.00,152.70 150.50,154.50 153.00,154.50 152.89,153.19 152.56,152.11 152.00,151.27 151.22,150.68 150.22,150.32"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="170.20,154.50 172.70,154.50 174.50,153.00 174.50,150.50 173.19,150.61 172.11,150.94 171.27,151.50 170.68,152.28 170.32,153.28"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="174.50,133.30 174.50,130.80 173.00,129.00 170.50,129.00 170.61,130.31 170.94,131.39 171.50,132.23 172.28,132.82 173.28,133.18"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="153.30,129.00 150.80,129.00 149.00,130.50 149.00,133.00 150.31,132.89 151.39,132.56 152.23,132.00 152.82,131.22 153.18,130.22"/>
    </edge>
    <edge id=":B1A1.125.00_0" function="internal">
        <lane id=":B1A1.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="40.75,148.45 32.75,148.75"/>
        <lane id=":B1A1.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="40.75,144.95 32.75,145.25"/>
        <lane id=":B1A1.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="40.75,144.95 38.29,144.45 36.75,143.35 35.21,142.25 32.75,141.75"/>
    </edge>
    <edge id=":B1A1.125.00_w0" function="walkingarea">
        <lane id=":B1A1.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="32.75,150.50 32.75,153.00 40.75,152.70 40.75,150.20"/>
    </edge>
    <edge id=":B1B0.105.00_0" function="internal">
        <lane id=":B1B0.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="155.05,40.75 154.75,32.75"/>
        <lane id=":B1B0.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="158.55,40.75 158.25,32.75"/>
        <lane id=":B1B0.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="158.55,40.75 159.05,38.29 160.15,36.75 161.25,35.21 161.75,32.75"/>
    </edge>
    <edge id=":B1B0.105.00_w0" function="walkingarea">
        <lane id=":B1B0.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="153.00,32.75 150.50,32.75 150.80,40.75 153.30,40.75"/>
    </edge>
    <edge id=":B1B2.105.00_0" function="internal">
        <lane id=":B1B2.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="168.45,242.75 168.75,250.75"/>
        <lane id=":B1B2.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="164.95,242.75 165.25,250.75"/>
        <lane id=":B1B2.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="164.95,242.75 164.45,245.21 163.35,246.75 162.25,248.29 161.75,250.75"/>
    </edge>
    <edge id=":B1B2.105.00_w0" function="walkingarea">
        <lane id=":B1B2.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="170.50,250.75 173.00,250.75 172.70,242.75 170.20,242.75"/>
    </edge>
    <edge id=":B1C1.125.00_0" function="internal">
        <lane id=":B1C1.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="282.75,135.05 290.75,134.75"/>
        <lane id=":B1C1.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="282.75,138.55 290.75,138.25"/>
        <lane id=":B1C1.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="282.75,138.55 285.21,139.05 286.75,140.15 288.29,141.25 290.75,141.75"/>
    </edge>
    <edge id=":B1C1.125.00_w0" function="walkingarea">
        <lane id=":B1C1.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="290.75,133.00 290.75,130.50 282.75,130.80 282.75,133.30"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="154.75,294.50 154.39,291.85 153.31,289.96 153.00,289.77"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="154.75,294.50 155.05,269.00"/>
        <lane id=":B2_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="158.25,294.50 158.55,269.00"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="161.75,294.50 162.37,289.09"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="153.00,289.77 151.52,288.83 149.00,288.45"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="162.37,289.09 162.55,287.52 164.94,282.54 168.92,279.55 174.50,278.55"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="174.50,288.75 171.85,289.11 169.96,290.19 169.77,290.50"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="174.50,288.75 149.00,288.45"/>
        <lane id=":B2_5_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="174.50,285.25 149.00,284.95"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="174.50,281.75 169.09,281.13"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="169.77,290.50 168.83,291.98 168.45,294.50"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="169.09,281.13 167.52,280.95 162.54,278.56 159.55,274.58 158.55,269.00"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="168.75,269.00 169.11,271.65 170.19,273.54 170.50,273.73"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="168.75,269.00 168.45,294.50"/>
        <lane id=":B2_9_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="165.25,269.00 164.95,294.50"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="161.75,269.00 161.13,274.41"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="170.50,273.73 171.98,274.67 174.50,275.05"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="161.13,274.41 160.95,275.98 158.56,280.96 154.58,283.95 149.00,284.95"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="149.00,274.75 151.65,274.39 153.54,273.31 153.73,273.00"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="149.00,274.75 174.50,275.05"/>
        <lane id=":B2_13_1" index="1" disallow="pedestrian" speed="13.89" length="25.50" width="3.50" shape="149.00,278.25 174.50,278.55"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="10.11" length="5.45" width="3.50" shape="149.00,281.75 154.41,282.37"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="153.73,273.00 154.67,271.52 155.05,269.00"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" disallow="pedestrian" speed="10.11" length="17.75" width="3.50" shape="154.41,282.37 155.98,282.55 160.96,284.94 163.95,288.92 164.95,294.50"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2.105.00">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="170.20,292.50 153.00,292.50" outlineShape="170.30,294.50 152.90,294.50 152.89,293.19 152.56,292.11 152.00,291.27 151.22,290.68 150.97,290.59 153.00,290.50 170.20,290.50 172.32,290.88 172.11,290.94 171.27,291.50 170.68,292.28 170.32,293.28"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2.125.00">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="172.50,273.30 172.50,290.50" outlineShape="174.50,273.30 174.50,290.50 173.19,290.61 172.11,290.94 171.27,291.50 170.68,292.28 170.59,292.53 170.50,290.50 170.50,273.30 170.88,271.18 170.94,271.39 171.50,272.23 172.28,272.82 173.28,273.18"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2.105.00">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="153.30,271.00 170.50,271.00" outlineShape="153.20,269.00 170.60,269.00 170.61,270.31 170.94,271.39 171.50,272.23 172.28,272.82 172.53,272.91 170.50,273.00 153.30,273.00 151.18,272.62 151.39,272.56 152.23,272.00 152.82,271.22 153.18,270.22"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2.125.00">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="151.00,290.20 151.00,273.00" outlineShape="149.00,290.20 149.00,273.00 150.31,272.89 151.39,272.56 152.23,272.00 152.82,271.22 152.91,270.97 153.00,273.00 153.00,290.20 152.62,292.32 152.56,292.11 152.00,291.27 151.22,290.68 150.22,290.32"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="149.00,290.20 149.00,292.70 150.50,294.50 153.00,294.50 152.89,293.19 152.56,292.11 152.00,291.27 151.22,290.68 150.22,290.32"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="170.20,294.50 172.70,294.50 174.50,293.00 174.50,290.50 173.19,290.61 172.11,290.94 171.27,291.50 170.68,292.28 170.32,293.28"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="174.50,273.30 174.50,270.80 173.00,269.00 170.50,269.00 170.61,270.31 170.94,271.39 171.50,272.23 172.28,272.82 173.28,273.18"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="153.30,269.00 150.80,269.00 149.00,270.50 149.00,273.00 150.31,272.89 151.39,272.56 152.23,272.00 152.82,271.22 153.18,270.22"/>
    </edge>
    <edge id=":B2A2.125.00_0" function="internal">
        <lane id=":B2A2.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="40.75,288.45 32.75,288.75"/>
        <lane id=":B2A2.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="40.75,284.95 32.75,285.25"/>
        <lane id=":B2A2.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="40.75,284.95 38.29,284.45 36.75,283.35 35.21,282.25 32.75,281.75"/>
    </edge>
    <edge id=":B2A2.125.00_w0" function="walkingarea">
        <lane id=":B2A2.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="32.75,290.50 32.75,293.00 40.75,292.70 40.75,290.20"/>
    </edge>
    <edge id=":B2B1.105.00_0" function="internal">
        <lane id=":B2B1.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="155.05,180.75 154.75,172.75"/>
        <lane id=":B2B1.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="158.55,180.75 158.25,172.75"/>
        <lane id=":B2B1.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="158.55,180.75 159.05,178.29 160.15,176.75 161.25,175.21 161.75,172.75"/>
    </edge>
    <edge id=":B2B1.105.00_w0" function="walkingarea">
        <lane id=":B2B1.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="153.00,172.75 150.50,172.75 150.80,180.75 153.30,180.75"/>
    </edge>
    <edge id=":B2B3.105.00_0" function="internal">
        <lane id=":B2B3.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="168.45,382.75 168.75,390.75"/>
        <lane id=":B2B3.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="164.95,382.75 165.25,390.75"/>
        <lane id=":B2B3.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="164.95,382.75 164.45,385.21 163.35,386.75 162.25,388.29 161.75,390.75"/>
    </edge>
    <edge id=":B2B3.105.00_w0" function="walkingarea">
        <lane id=":B2B3.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="170.50,390.75 173.00,390.75 172.70,382.75 170.20,382.75"/>
    </edge>
    <edge id=":B2C2.125.00_0" function="internal">
        <lane id=":B2C2.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="282.75,275.05 290.75,274.75"/>
        <lane id=":B2C2.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="282.75,278.55 290.75,278.25"/>
        <lane id=":B2C2.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="282.75,278.55 285.21,279.05 286.75,280.15 288.29,281.25 290.75,281.75"/>
    </edge>
    <edge id=":B2C2.125.00_w0" function="walkingarea">
        <lane id=":B2C2.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="290.75,273.00 290.75,270.50 282.75,270.80 282.75,273.30"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="174.50,428.75 149.30,428.75"/>
        <lane id=":B3_0_1" index="1" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="174.50,425.25 149.30,425.25"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="10.11" length="4.62" width="3.50" shape="174.50,421.75 169.91,421.23"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="10.11" length="18.58" width="3.50" shape="169.91,421.23 167.52,420.95 162.54,418.56 159.55,414.58 158.55,409.00"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="168.75,409.00 169.11,411.52 170.19,413.31 170.50,413.50"/>
        <lane id=":B3_3_1" index="1" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="165.25,409.00 165.83,413.05 167.56,415.94 170.45,417.67"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="10.12" length="19.15" width="3.50" shape="161.75,409.00 160.97,416.11 158.64,421.19 154.75,424.23 153.30,424.50"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="170.50,413.50 171.98,414.39 174.50,414.75"/>
        <lane id=":B3_10_1" index="1" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="170.45,417.67 174.50,418.25"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="10.12" length="4.07" width="3.50" shape="153.30,424.50 149.30,425.25"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="149.30,414.75 151.82,414.39 153.61,413.31 153.80,413.00"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="149.30,418.25 156.82,417.70 161.90,416.50 166.98,415.30 174.50,414.75"/>
        <lane id=":B3_7_1" index="1" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="149.30,421.75 156.82,421.20 161.90,420.00 166.98,418.80 174.50,418.25"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="153.80,413.00 154.69,411.52 155.05,409.00"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3C3 C3B3.125.00">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="172.50,413.00 172.50,430.50" outlineShape="174.50,413.00 174.50,430.50 170.50,430.50 170.50,409.00 170.61,410.22 170.94,411.22 171.50,412.00 172.28,412.56 173.28,412.89"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3B2 B2B3.105.00">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="153.30,411.00 170.50,411.00" outlineShape="153.20,409.00 170.60,409.00 174.50,413.00 174.50,410.50 173.00,409.00 170.50,409.00 174.50,413.00 149.30,413.00 150.52,412.89 151.52,412.56 152.30,412.00 152.86,411.22 153.19,410.22"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3A3 A3B3.125.00">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="151.30,430.50 151.30,413.00" outlineShape="149.30,430.50 149.30,413.00 153.30,409.00 150.80,409.00 149.30,410.50 149.30,413.00 153.30,409.00 153.30,430.50"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.26" width="4.00" shape="153.30,430.50 149.30,430.50 149.30,433.00 174.50,433.00 174.50,430.50 170.50,430.50"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="174.50,413.00 174.50,410.50 173.00,409.00 170.50,409.00 170.61,410.22 170.94,411.22 171.50,412.00 172.28,412.56 173.28,412.89"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="153.30,409.00 150.80,409.00 149.30,410.50 149.30,413.00 150.52,412.89 151.52,412.56 152.30,412.00 152.86,411.22 153.19,410.22"/>
    </edge>
    <edge id=":B3B2.105.00_0" function="internal">
        <lane id=":B3B2.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="155.05,320.75 154.75,312.75"/>
        <lane id=":B3B2.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="158.55,320.75 158.25,312.75"/>
        <lane id=":B3B2.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="158.55,320.75 159.05,318.29 160.15,316.75 161.25,315.21 161.75,312.75"/>
    </edge>
    <edge id=":B3B2.105.00_w0" function="walkingarea">
        <lane id=":B3B2.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="153.00,312.75 150.50,312.75 150.80,320.75 153.30,320.75"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="5.80" length="6.85" width="3.50" shape="314.75,12.70 314.48,10.84 313.69,9.51 312.36,8.72 310.50,8.45"/>
        <lane id=":C0_0_1" index="1" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="318.25,12.70 317.77,9.31 316.31,6.89 313.89,5.43 310.50,4.95"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="11.24" length="28.95" width="3.50" shape="310.50,-5.25 318.35,-4.13 323.96,-0.76 327.33,4.85 328.45,12.70"/>
        <lane id=":C0_2_1" index="1" disallow="pedestrian" speed="10.14" length="23.30" width="3.50" shape="310.50,-1.75 316.82,-0.85 321.34,1.86 324.05,6.38 324.95,12.70"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="320.00,10.70 313.00,10.70" outlineShape="320.00,12.70 313.00,12.70 312.93,11.94 312.72,11.31 312.38,10.83 311.89,10.48 311.26,10.27 310.86,10.23 313.00,8.70 320.00,8.70 320.00,12.70 320.00,8.70"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0C1">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="330.20,10.70 323.20,10.70" outlineShape="330.20,12.70 323.20,12.70 323.20,8.70 323.20,12.70 323.20,8.70 329.84,8.70"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="310.50,10.20 310.50,12.70 313.00,12.70 312.93,11.94 312.72,11.31 312.38,10.83 311.89,10.48 311.26,10.27"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="19.77" width="4.00" shape="330.20,12.70 332.70,12.70 332.08,5.92 330.23,0.37 327.15,-3.95 322.83,-7.03 317.28,-8.88 310.50,-9.50 310.50,-7.00 316.52,-6.45 321.44,-4.81 325.27,-2.07 328.01,1.76 329.65,6.68"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="323.20,8.70 323.20,12.70 320.00,12.70 320.00,8.70"/>
    </edge>
    <edge id=":C0B0.125.00_0" function="internal">
        <lane id=":C0B0.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,8.45 192.75,8.75"/>
        <lane id=":C0B0.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,4.95 192.75,5.25"/>
        <lane id=":C0B0.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,4.95 198.29,4.45 196.75,3.35 195.21,2.25 192.75,1.75"/>
    </edge>
    <edge id=":C0B0.125.00_w0" function="walkingarea">
        <lane id=":C0B0.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="192.75,10.50 192.75,13.00 200.75,12.70 200.75,10.20"/>
    </edge>
    <edge id=":C0C1.105.00_0" function="internal">
        <lane id=":C0C1.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="328.45,102.75 328.75,110.75"/>
        <lane id=":C0C1.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="324.95,102.75 325.25,110.75"/>
        <lane id=":C0C1.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="324.95,102.75 324.45,105.21 323.35,106.75 322.25,108.29 321.75,110.75"/>
    </edge>
    <edge id=":C0C1.105.00_w0" function="walkingarea">
        <lane id=":C0C1.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="330.50,110.75 333.00,110.75 332.70,102.75 330.20,102.75"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="314.75,154.20 314.39,151.68 313.31,149.89 313.00,149.70"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="318.25,154.20 317.70,146.68 316.50,141.60 315.30,136.52 314.75,129.00"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.52" width="3.50" shape="321.75,154.20 321.20,146.68 320.00,141.60 318.80,136.52 318.25,129.00"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="313.00,149.70 311.52,148.81 309.00,148.45"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="328.75,129.00 328.45,154.20"/>
        <lane id=":C1_3_1" index="1" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="325.25,129.00 324.95,154.20"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="10.11" length="4.62" width="3.50" shape="321.75,129.00 321.23,133.59"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="10.11" length="18.58" width="3.50" shape="321.23,133.59 320.95,135.98 318.56,140.96 314.58,143.95 309.00,144.95"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="309.00,134.75 311.52,134.39 313.31,133.31 313.50,133.00"/>
        <lane id=":C1_6_1" index="1" disallow="pedestrian" speed="8.22" length="10.83" width="3.50" shape="309.00,138.25 313.05,137.67 315.94,135.94 317.67,133.05"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="10.07" length="18.90" width="3.50" shape="309.00,141.75 315.98,142.53 320.96,144.86 323.95,148.75 324.22,150.20"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="313.50,133.00 314.39,131.52 314.75,129.00"/>
        <lane id=":C1_11_1" index="1" disallow="pedestrian" speed="8.22" length="4.09" width="3.50" shape="317.67,133.05 318.25,129.00"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="10.07" length="4.07" width="3.50" shape="324.22,150.20 324.95,154.20"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1.105.00">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="330.20,152.20 313.00,152.20" outlineShape="330.20,154.20 313.00,154.20 309.00,150.20 309.00,152.70 310.50,154.20 313.00,154.20 309.00,150.20 330.20,150.20"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C0 C0C1.105.00">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="313.00,131.00 330.50,131.00" outlineShape="313.00,129.00 330.50,129.00 330.50,133.00 309.00,133.00 310.22,132.89 311.22,132.56 312.00,132.00 312.56,131.22 312.89,130.22"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1.125.00">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="311.00,150.20 311.00,133.00" outlineShape="309.00,150.30 309.00,132.90 313.00,129.00 310.50,129.00 309.00,130.50 309.00,133.00 313.00,129.00 313.00,154.20 312.89,152.98 312.56,151.98 312.00,151.20 311.22,150.64 310.22,150.31"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="309.00,150.20 309.00,152.70 310.50,154.20 313.00,154.20 312.89,152.98 312.56,151.98 312.00,151.20 311.22,150.64 310.22,150.31"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.27" width="4.00" shape="330.20,150.20 330.20,154.20 332.70,154.20 333.00,129.00 330.50,129.00 330.50,133.00"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="313.00,129.00 310.50,129.00 309.00,130.50 309.00,133.00 310.22,132.89 311.22,132.56 312.00,132.00 312.56,131.22 312.89,130.22"/>
    </edge>
    <edge id=":C1B1.125.00_0" function="internal">
        <lane id=":C1B1.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,148.45 192.75,148.75"/>
        <lane id=":C1B1.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,144.95 192.75,145.25"/>
        <lane id=":C1B1.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,144.95 198.29,144.45 196.75,143.35 195.21,142.25 192.75,141.75"/>
    </edge>
    <edge id=":C1B1.125.00_w0" function="walkingarea">
        <lane id=":C1B1.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="192.75,150.50 192.75,153.00 200.75,152.70 200.75,150.20"/>
    </edge>
    <edge id=":C1C2.105.00_0" function="internal">
        <lane id=":C1C2.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="328.45,242.75 328.75,250.75"/>
        <lane id=":C1C2.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="324.95,242.75 325.25,250.75"/>
        <lane id=":C1C2.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="324.95,242.75 324.45,245.21 323.35,246.75 322.25,248.29 321.75,250.75"/>
    </edge>
    <edge id=":C1C2.105.00_w0" function="walkingarea">
        <lane id=":C1C2.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="330.50,250.75 333.00,250.75 332.70,242.75 330.20,242.75"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="314.75,294.20 314.39,291.68 313.31,289.89 313.00,289.70"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.47" width="3.50" shape="318.25,294.20 317.75,286.69 316.65,281.60 315.55,276.51 315.05,269.00"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.47" width="3.50" shape="321.75,294.20 321.25,286.69 320.15,281.60 319.05,276.51 318.55,269.00"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="313.00,289.70 311.52,288.81 309.00,288.45"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="328.75,269.00 328.75,294.20"/>
        <lane id=":C2_3_1" index="1" disallow="pedestrian" speed="13.89" length="25.20" width="3.50" shape="325.25,269.00 325.25,294.20"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="10.11" length="3.11" width="3.50" shape="321.75,269.00 321.40,272.09"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="10.11" length="20.09" width="3.50" shape="321.40,272.09 320.95,275.98 318.56,280.96 314.58,283.95 309.00,284.95"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" width="3.50" shape="309.00,274.75 311.65,274.39 313.54,273.31 313.73,273.00"/>
        <lane id=":C2_6_1" index="1" disallow="pedestrian" speed="8.28" length="11.07" width="3.50" shape="309.00,278.25 313.18,277.67 316.16,275.94 317.95,273.05"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="10.12" length="19.15" width="3.50" shape="309.00,281.75 316.11,282.53 321.19,284.86 324.23,288.75 324.50,290.20"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="6.69" length="4.30" width="3.50" shape="313.73,273.00 314.67,271.52 315.05,269.00"/>
        <lane id=":C2_11_1" index="1" disallow="pedestrian" speed="8.28" length="4.09" width="3.50" shape="317.95,273.05 318.55,269.00"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="10.12" length="4.07" width="3.50" shape="324.50,290.20 325.25,294.20"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2.105.00">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="17.50" width="4.00" shape="330.50,292.20 313.00,292.20" outlineShape="330.50,294.20 313.00,294.20 309.00,290.20 309.00,292.70 310.50,294.20 313.00,294.20 309.00,290.20 330.50,290.20"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2C1 C1C2.105.00">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="313.30,271.00 330.50,271.00" outlineShape="313.30,269.00 330.50,269.00 330.50,273.00 313.30,273.00 311.18,272.62 311.39,272.56 312.23,272.00 312.82,271.22 313.18,270.22"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2B2 B2C2.125.00">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="17.20" width="4.00" shape="311.00,290.20 311.00,273.00" outlineShape="309.00,290.20 309.00,273.00 310.31,272.89 311.39,272.56 312.23,272.00 312.82,271.22 313.00,270.73 313.00,294.20 312.89,292.98 312.56,291.98 312.00,291.20 311.22,290.64 310.22,290.31"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="309.00,290.20 309.00,292.70 310.50,294.20 313.00,294.20 312.89,292.98 312.56,291.98 312.00,291.20 311.22,290.64 310.22,290.31"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.26" width="4.00" shape="330.50,290.20 330.50,294.20 333.00,294.20 333.00,269.00 330.50,269.00 330.50,273.00"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="313.30,269.00 310.80,269.00 309.00,270.50 309.00,273.00 310.31,272.89 311.39,272.56 312.23,272.00 312.82,271.22 313.18,270.22"/>
    </edge>
    <edge id=":C2B2.125.00_0" function="internal">
        <lane id=":C2B2.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,288.45 192.75,288.75"/>
        <lane id=":C2B2.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,284.95 192.75,285.25"/>
        <lane id=":C2B2.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,284.95 198.29,284.45 196.75,283.35 195.21,282.25 192.75,281.75"/>
    </edge>
    <edge id=":C2B2.125.00_w0" function="walkingarea">
        <lane id=":C2B2.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="192.75,290.50 192.75,293.00 200.75,292.70 200.75,290.20"/>
    </edge>
    <edge id=":C2C1.105.00_0" function="internal">
        <lane id=":C2C1.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="315.05,180.75 314.75,172.75"/>
        <lane id=":C2C1.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="318.55,180.75 318.25,172.75"/>
        <lane id=":C2C1.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="318.55,180.75 319.05,178.29 320.15,176.75 321.25,175.21 321.75,172.75"/>
    </edge>
    <edge id=":C2C1.105.00_w0" function="walkingarea">
        <lane id=":C2C1.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="313.00,172.75 310.50,172.75 310.80,180.75 313.30,180.75"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="11.24" length="28.95" width="3.50" shape="328.75,410.50 327.63,418.35 324.26,423.96 318.65,427.33 310.80,428.45"/>
        <lane id=":C3_0_1" index="1" disallow="pedestrian" speed="10.14" length="23.30" width="3.50" shape="325.25,410.50 324.35,416.82 321.64,421.34 317.12,424.05 310.80,424.95"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="310.80,414.75 312.55,414.50"/>
        <lane id=":C3_2_1" index="1" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="310.80,418.25 314.19,417.77 316.61,416.31 317.70,414.50"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="312.55,414.50 312.66,414.48 313.99,413.69 314.78,412.36 315.05,410.50"/>
        <lane id=":C3_4_1" index="1" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="317.70,414.50 318.07,413.89 318.55,410.50"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="323.50,412.50 330.50,412.50" outlineShape="323.50,410.50 330.50,410.50 330.14,414.50 323.50,414.50 323.50,410.50 323.50,414.50"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3C2">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="313.30,412.50 320.30,412.50" outlineShape="313.30,410.50 320.30,410.50 320.30,414.50 320.30,410.50 320.30,414.50 313.30,414.50 311.16,412.97 311.56,412.93 312.19,412.72 312.68,412.38 313.02,411.89 313.23,411.26"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.77" width="4.00" shape="310.80,430.20 310.80,432.70 317.58,432.08 323.13,430.23 327.45,427.15 330.53,422.83 332.38,417.28 333.00,410.50 330.50,410.50 329.95,416.52 328.31,421.44 325.57,425.28 321.74,428.01 316.82,429.65"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="313.30,410.50 310.80,410.50 310.80,413.00 311.56,412.93 312.19,412.72 312.68,412.38 313.02,411.89 313.23,411.26"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="320.30,414.50 320.30,410.50 323.50,410.50 323.50,414.50"/>
    </edge>
    <edge id=":C3B3.125.00_0" function="internal">
        <lane id=":C3B3.125.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,428.45 192.75,428.75"/>
        <lane id=":C3B3.125.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,424.95 192.75,425.25"/>
        <lane id=":C3B3.125.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="200.75,424.95 198.29,424.45 196.75,423.35 195.21,422.25 192.75,421.75"/>
    </edge>
    <edge id=":C3B3.125.00_w0" function="walkingarea">
        <lane id=":C3B3.125.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="192.75,430.50 192.75,433.00 200.75,432.70 200.75,430.20"/>
    </edge>
    <edge id=":C3C2.105.00_0" function="internal">
        <lane id=":C3C2.105.00_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="315.05,320.75 314.75,312.75"/>
        <lane id=":C3C2.105.00_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="318.55,320.75 318.25,312.75"/>
        <lane id=":C3C2.105.00_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.27" width="3.50" shape="318.55,320.75 319.05,318.29 320.15,316.75 321.25,315.21 321.75,312.75"/>
    </edge>
    <edge id=":C3C2.105.00_w0" function="walkingarea">
        <lane id=":C3C2.105.00_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.01" width="2.50" shape="313.00,312.75 310.50,312.75 310.80,320.75 313.30,320.75"/>
    </edge>

    <edge id="A0A1" from="A0" to="A0A1.105.00" priority="-1" shape="3.20,1.75 3.20,106.75">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="89.75" width="2.50" shape="11.45,13.00 11.45,102.75"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="89.75" width="3.50" shape="8.45,13.00 8.45,102.75"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian" speed="13.89" length="89.75" width="3.50" shape="4.95,13.00 4.95,102.75"/>
    </edge>
    <edge id="A0A1.105.00" from="A0A1.105.00" to="A1" priority="-1" shape="0.00,106.75 0.00,141.75">
        <lane id="A0A1.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.55" width="2.50" shape="11.75,110.75 11.75,129.30"/>
        <lane id="A0A1.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="8.75,110.75 8.75,129.30"/>
        <lane id="A0A1.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="5.25,110.75 5.25,129.30"/>
        <lane id="A0A1.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="1.75,110.75 1.75,129.30"/>
    </edge>
    <edge id="A0B0" from="A0" to="A0B0.125.00" priority="-1" shape="1.75,0.30 126.75,0.30">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="110.05" width="2.50" shape="12.70,-7.95 122.75,-7.95"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="110.05" width="3.50" shape="12.70,-4.95 122.75,-4.95"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian" speed="13.89" length="110.05" width="3.50" shape="12.70,-1.45 122.75,-1.45"/>
    </edge>
    <edge id="A0B0.125.00" from="A0B0.125.00" to="B0" priority="-1" shape="126.75,3.50 161.75,3.50">
        <lane id="A0B0.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="130.75,-8.25 149.00,-8.25"/>
        <lane id="A0B0.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,-5.25 149.00,-5.25"/>
        <lane id="A0B0.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,-1.75 149.00,-1.75"/>
        <lane id="A0B0.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,1.75 149.00,1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1" shape="0.00,141.75 0.00,1.75">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="116.30" width="2.50" shape="-8.25,129.30 -8.25,13.00"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="-5.25,129.30 -5.25,13.00"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="-1.75,129.30 -1.75,13.00"/>
    </edge>
    <edge id="A1A2" from="A1" to="A1A2.105.00" priority="-1" shape="3.20,141.75 3.20,246.75">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="11.45,154.50 11.45,242.75"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="8.45,154.50 8.45,242.75"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="4.95,154.50 4.95,242.75"/>
    </edge>
    <edge id="A1A2.105.00" from="A1A2.105.00" to="A2" priority="-1" shape="0.00,246.75 0.00,281.75">
        <lane id="A1A2.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.55" width="2.50" shape="11.75,250.75 11.75,269.30"/>
        <lane id="A1A2.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="8.75,250.75 8.75,269.30"/>
        <lane id="A1A2.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="5.25,250.75 5.25,269.30"/>
        <lane id="A1A2.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="1.75,250.75 1.75,269.30"/>
    </edge>
    <edge id="A1B1" from="A1" to="A1B1.125.00" priority="-1" shape="1.75,140.30 126.75,140.30">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="14.50,132.05 122.75,132.05"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="14.50,135.05 122.75,135.05"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="14.50,138.55 122.75,138.55"/>
    </edge>
    <edge id="A1B1.125.00" from="A1B1.125.00" to="B1" priority="-1" shape="126.75,143.50 161.75,143.50">
        <lane id="A1B1.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="130.75,131.75 149.00,131.75"/>
        <lane id="A1B1.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,134.75 149.00,134.75"/>
        <lane id="A1B1.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,138.25 149.00,138.25"/>
        <lane id="A1B1.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,141.75 149.00,141.75"/>
    </edge>
    <edge id="A2A1" from="A2" to="A2A1.105.00" priority="-1" shape="0.30,281.75 0.30,176.75">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="88.55" width="2.50" shape="-7.95,269.30 -7.95,180.75"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="88.55" width="3.50" shape="-4.95,269.30 -4.95,180.75"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian" speed="13.89" length="88.55" width="3.50" shape="-1.45,269.30 -1.45,180.75"/>
    </edge>
    <edge id="A2A1.105.00" from="A2A1.105.00" to="A1" priority="-1" shape="3.50,176.75 3.50,141.75">
        <lane id="A2A1.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="-8.25,172.75 -8.25,154.50"/>
        <lane id="A2A1.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="-5.25,172.75 -5.25,154.50"/>
        <lane id="A2A1.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="-1.75,172.75 -1.75,154.50"/>
        <lane id="A2A1.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="1.75,172.75 1.75,154.50"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1" shape="3.50,281.75 3.50,421.75">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="116.30" width="2.50" shape="11.75,294.50 11.75,410.80"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="8.75,294.50 8.75,410.80"/>
        <lane id="A2A3_2" index="2" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="5.25,294.50 5.25,410.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="A2B2.125.00" priority="-1" shape="1.75,280.30 126.75,280.30">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="14.50,272.05 122.75,272.05"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="14.50,275.05 122.75,275.05"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="14.50,278.55 122.75,278.55"/>
    </edge>
    <edge id="A2B2.125.00" from="A2B2.125.00" to="B2" priority="-1" shape="126.75,283.50 161.75,283.50">
        <lane id="A2B2.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="130.75,271.75 149.00,271.75"/>
        <lane id="A2B2.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,274.75 149.00,274.75"/>
        <lane id="A2B2.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,278.25 149.00,278.25"/>
        <lane id="A2B2.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="130.75,281.75 149.00,281.75"/>
    </edge>
    <edge id="A3A2" from="A3" to="A3A2.105.00" priority="-1" shape="0.30,421.75 0.30,316.75">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="90.05" width="2.50" shape="-7.95,410.80 -7.95,320.75"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="90.05" width="3.50" shape="-4.95,410.80 -4.95,320.75"/>
        <lane id="A3A2_2" index="2" disallow="pedestrian" speed="13.89" length="90.05" width="3.50" shape="-1.45,410.80 -1.45,320.75"/>
    </edge>
    <edge id="A3A2.105.00" from="A3A2.105.00" to="A2" priority="-1" shape="3.50,316.75 3.50,281.75">
        <lane id="A3A2.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="-8.25,312.75 -8.25,294.50"/>
        <lane id="A3A2.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="-5.25,312.75 -5.25,294.50"/>
        <lane id="A3A2.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="-1.75,312.75 -1.75,294.50"/>
        <lane id="A3A2.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="1.75,312.75 1.75,294.50"/>
    </edge>
    <edge id="A3B3" from="A3" to="A3B3.125.00" priority="-1" shape="1.75,420.30 126.75,420.30">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="109.75" width="2.50" shape="13.00,412.05 122.75,412.05"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="109.75" width="3.50" shape="13.00,415.05 122.75,415.05"/>
        <lane id="A3B3_2" index="2" disallow="pedestrian" speed="13.89" length="109.75" width="3.50" shape="13.00,418.55 122.75,418.55"/>
    </edge>
    <edge id="A3B3.125.00" from="A3B3.125.00" to="B3" priority="-1" shape="126.75,423.50 161.75,423.50">
        <lane id="A3B3.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.55" width="2.50" shape="130.75,411.75 149.30,411.75"/>
        <lane id="A3B3.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="130.75,414.75 149.30,414.75"/>
        <lane id="A3B3.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="130.75,418.25 149.30,418.25"/>
        <lane id="A3B3.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="130.75,421.75 149.30,421.75"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1" shape="161.75,3.50 1.75,3.50">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="136.30" width="2.50" shape="149.00,11.75 12.70,11.75"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="149.00,8.75 12.70,8.75"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="149.00,5.25 12.70,5.25"/>
    </edge>
    <edge id="B0B1" from="B0" to="B0B1.105.00" priority="-1" shape="163.20,1.75 163.20,106.75">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="171.45,14.50 171.45,102.75"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="168.45,14.50 168.45,102.75"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="164.95,14.50 164.95,102.75"/>
    </edge>
    <edge id="B0B1.105.00" from="B0B1.105.00" to="B1" priority="-1" shape="160.00,106.75 160.00,141.75">
        <lane id="B0B1.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="171.75,110.75 171.75,129.00"/>
        <lane id="B0B1.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="168.75,110.75 168.75,129.00"/>
        <lane id="B0B1.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="165.25,110.75 165.25,129.00"/>
        <lane id="B0B1.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="161.75,110.75 161.75,129.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1" shape="161.75,0.00 321.75,0.00">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="136.30" width="2.50" shape="174.20,-8.25 310.50,-8.25"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="174.20,-5.25 310.50,-5.25"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="174.20,-1.75 310.50,-1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.125.00" priority="-1" shape="161.75,143.20 36.75,143.20">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="149.00,151.45 40.75,151.45"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="149.00,148.45 40.75,148.45"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="149.00,144.95 40.75,144.95"/>
    </edge>
    <edge id="B1A1.125.00" from="B1A1.125.00" to="A1" priority="-1" shape="36.75,140.00 1.75,140.00">
        <lane id="B1A1.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="32.75,151.75 14.50,151.75"/>
        <lane id="B1A1.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="32.75,148.75 14.50,148.75"/>
        <lane id="B1A1.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="32.75,145.25 14.50,145.25"/>
        <lane id="B1A1.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="32.75,141.75 14.50,141.75"/>
    </edge>
    <edge id="B1B0" from="B1" to="B1B0.105.00" priority="-1" shape="160.30,141.75 160.30,36.75">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="152.05,129.00 152.05,40.75"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="155.05,129.00 155.05,40.75"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="158.55,129.00 158.55,40.75"/>
    </edge>
    <edge id="B1B0.105.00" from="B1B0.105.00" to="B0" priority="-1" shape="163.50,36.75 163.50,1.75">
        <lane id="B1B0.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="151.75,32.75 151.75,14.50"/>
        <lane id="B1B0.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="154.75,32.75 154.75,14.50"/>
        <lane id="B1B0.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="158.25,32.75 158.25,14.50"/>
        <lane id="B1B0.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="161.75,32.75 161.75,14.50"/>
    </edge>
    <edge id="B1B2" from="B1" to="B1B2.105.00" priority="-1" shape="163.20,141.75 163.20,246.75">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="171.45,154.50 171.45,242.75"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="168.45,154.50 168.45,242.75"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="164.95,154.50 164.95,242.75"/>
    </edge>
    <edge id="B1B2.105.00" from="B1B2.105.00" to="B2" priority="-1" shape="160.00,246.75 160.00,281.75">
        <lane id="B1B2.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="171.75,250.75 171.75,269.00"/>
        <lane id="B1B2.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="168.75,250.75 168.75,269.00"/>
        <lane id="B1B2.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="165.25,250.75 165.25,269.00"/>
        <lane id="B1B2.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="161.75,250.75 161.75,269.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="B1C1.125.00" priority="-1" shape="161.75,140.30 286.75,140.30">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="174.50,132.05 282.75,132.05"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="174.50,135.05 282.75,135.05"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="174.50,138.55 282.75,138.55"/>
    </edge>
    <edge id="B1C1.125.00" from="B1C1.125.00" to="C1" priority="-1" shape="286.75,143.50 321.75,143.50">
        <lane id="B1C1.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="290.75,131.75 309.00,131.75"/>
        <lane id="B1C1.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="290.75,134.75 309.00,134.75"/>
        <lane id="B1C1.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="290.75,138.25 309.00,138.25"/>
        <lane id="B1C1.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="290.75,141.75 309.00,141.75"/>
    </edge>
    <edge id="B2A2" from="B2" to="B2A2.125.00" priority="-1" shape="161.75,283.20 36.75,283.20">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="149.00,291.45 40.75,291.45"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="149.00,288.45 40.75,288.45"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="149.00,284.95 40.75,284.95"/>
    </edge>
    <edge id="B2A2.125.00" from="B2A2.125.00" to="A2" priority="-1" shape="36.75,280.00 1.75,280.00">
        <lane id="B2A2.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="32.75,291.75 14.50,291.75"/>
        <lane id="B2A2.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="32.75,288.75 14.50,288.75"/>
        <lane id="B2A2.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="32.75,285.25 14.50,285.25"/>
        <lane id="B2A2.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="32.75,281.75 14.50,281.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B2B1.105.00" priority="-1" shape="160.30,281.75 160.30,176.75">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="152.05,269.00 152.05,180.75"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="155.05,269.00 155.05,180.75"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="158.55,269.00 158.55,180.75"/>
    </edge>
    <edge id="B2B1.105.00" from="B2B1.105.00" to="B1" priority="-1" shape="163.50,176.75 163.50,141.75">
        <lane id="B2B1.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="151.75,172.75 151.75,154.50"/>
        <lane id="B2B1.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="154.75,172.75 154.75,154.50"/>
        <lane id="B2B1.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="158.25,172.75 158.25,154.50"/>
        <lane id="B2B1.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="161.75,172.75 161.75,154.50"/>
    </edge>
    <edge id="B2B3" from="B2" to="B2B3.105.00" priority="-1" shape="163.20,281.75 163.20,386.75">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="171.45,294.50 171.45,382.75"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="168.45,294.50 168.45,382.75"/>
        <lane id="B2B3_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="164.95,294.50 164.95,382.75"/>
    </edge>
    <edge id="B2B3.105.00" from="B2B3.105.00" to="B3" priority="-1" shape="160.00,386.75 160.00,421.75">
        <lane id="B2B3.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="171.75,390.75 171.75,409.00"/>
        <lane id="B2B3.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="168.75,390.75 168.75,409.00"/>
        <lane id="B2B3.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="165.25,390.75 165.25,409.00"/>
        <lane id="B2B3.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="161.75,390.75 161.75,409.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="B2C2.125.00" priority="-1" shape="161.75,280.30 286.75,280.30">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="174.50,272.05 282.75,272.05"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="174.50,275.05 282.75,275.05"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="174.50,278.55 282.75,278.55"/>
    </edge>
    <edge id="B2C2.125.00" from="B2C2.125.00" to="C2" priority="-1" shape="286.75,283.50 321.75,283.50">
        <lane id="B2C2.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="290.75,271.75 309.00,271.75"/>
        <lane id="B2C2.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="290.75,274.75 309.00,274.75"/>
        <lane id="B2C2.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="290.75,278.25 309.00,278.25"/>
        <lane id="B2C2.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="290.75,281.75 309.00,281.75"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1" shape="161.75,423.50 1.75,423.50">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="136.30" width="2.50" shape="149.30,431.75 13.00,431.75"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="149.30,428.75 13.00,428.75"/>
        <lane id="B3A3_2" index="2" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="149.30,425.25 13.00,425.25"/>
    </edge>
    <edge id="B3B2" from="B3" to="B3B2.105.00" priority="-1" shape="160.30,421.75 160.30,316.75">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="152.05,409.00 152.05,320.75"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="155.05,409.00 155.05,320.75"/>
        <lane id="B3B2_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="158.55,409.00 158.55,320.75"/>
    </edge>
    <edge id="B3B2.105.00" from="B3B2.105.00" to="B2" priority="-1" shape="163.50,316.75 163.50,281.75">
        <lane id="B3B2.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="151.75,312.75 151.75,294.50"/>
        <lane id="B3B2.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="154.75,312.75 154.75,294.50"/>
        <lane id="B3B2.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="158.25,312.75 158.25,294.50"/>
        <lane id="B3B2.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="161.75,312.75 161.75,294.50"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1" shape="161.75,420.00 321.75,420.00">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="136.30" width="2.50" shape="174.50,411.75 310.80,411.75"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="174.50,414.75 310.80,414.75"/>
        <lane id="B3C3_2" index="2" disallow="pedestrian" speed="13.89" length="136.30" width="3.50" shape="174.50,418.25 310.80,418.25"/>
    </edge>
    <edge id="C0B0" from="C0" to="C0B0.125.00" priority="-1" shape="321.75,3.20 196.75,3.20">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="109.75" width="2.50" shape="310.50,11.45 200.75,11.45"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="109.75" width="3.50" shape="310.50,8.45 200.75,8.45"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian" speed="13.89" length="109.75" width="3.50" shape="310.50,4.95 200.75,4.95"/>
    </edge>
    <edge id="C0B0.125.00" from="C0B0.125.00" to="B0" priority="-1" shape="196.75,0.00 161.75,0.00">
        <lane id="C0B0.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.55" width="2.50" shape="192.75,11.75 174.20,11.75"/>
        <lane id="C0B0.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="192.75,8.75 174.20,8.75"/>
        <lane id="C0B0.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="192.75,5.25 174.20,5.25"/>
        <lane id="C0B0.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="192.75,1.75 174.20,1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C0C1.105.00" priority="-1" shape="323.20,1.75 323.20,106.75">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="90.05" width="2.50" shape="331.45,12.70 331.45,102.75"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="90.05" width="3.50" shape="328.45,12.70 328.45,102.75"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="90.05" width="3.50" shape="324.95,12.70 324.95,102.75"/>
    </edge>
    <edge id="C0C1.105.00" from="C0C1.105.00" to="C1" priority="-1" shape="320.00,106.75 320.00,141.75">
        <lane id="C0C1.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="331.75,110.75 331.75,129.00"/>
        <lane id="C0C1.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="328.75,110.75 328.75,129.00"/>
        <lane id="C0C1.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="325.25,110.75 325.25,129.00"/>
        <lane id="C0C1.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="321.75,110.75 321.75,129.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="C1B1.125.00" priority="-1" shape="321.75,143.20 196.75,143.20">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="309.00,151.45 200.75,151.45"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="309.00,148.45 200.75,148.45"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="309.00,144.95 200.75,144.95"/>
    </edge>
    <edge id="C1B1.125.00" from="C1B1.125.00" to="B1" priority="-1" shape="196.75,140.00 161.75,140.00">
        <lane id="C1B1.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="192.75,151.75 174.50,151.75"/>
        <lane id="C1B1.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,148.75 174.50,148.75"/>
        <lane id="C1B1.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,145.25 174.50,145.25"/>
        <lane id="C1B1.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,141.75 174.50,141.75"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1" shape="320.00,141.75 320.00,1.75">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="116.30" width="2.50" shape="311.75,129.00 311.75,12.70"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="314.75,129.00 314.75,12.70"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="318.25,129.00 318.25,12.70"/>
    </edge>
    <edge id="C1C2" from="C1" to="C1C2.105.00" priority="-1" shape="323.20,141.75 323.20,246.75">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="88.55" width="2.50" shape="331.45,154.20 331.45,242.75"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="88.55" width="3.50" shape="328.45,154.20 328.45,242.75"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="88.55" width="3.50" shape="324.95,154.20 324.95,242.75"/>
    </edge>
    <edge id="C1C2.105.00" from="C1C2.105.00" to="C2" priority="-1" shape="320.00,246.75 320.00,281.75">
        <lane id="C1C2.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="331.75,250.75 331.75,269.00"/>
        <lane id="C1C2.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="328.75,250.75 328.75,269.00"/>
        <lane id="C1C2.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="325.25,250.75 325.25,269.00"/>
        <lane id="C1C2.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="321.75,250.75 321.75,269.00"/>
    </edge>
    <edge id="C2B2" from="C2" to="C2B2.125.00" priority="-1" shape="321.75,283.20 196.75,283.20">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="108.25" width="2.50" shape="309.00,291.45 200.75,291.45"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="309.00,288.45 200.75,288.45"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.89" length="108.25" width="3.50" shape="309.00,284.95 200.75,284.95"/>
    </edge>
    <edge id="C2B2.125.00" from="C2B2.125.00" to="B2" priority="-1" shape="196.75,280.00 161.75,280.00">
        <lane id="C2B2.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="192.75,291.75 174.50,291.75"/>
        <lane id="C2B2.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,288.75 174.50,288.75"/>
        <lane id="C2B2.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,285.25 174.50,285.25"/>
        <lane id="C2B2.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,281.75 174.50,281.75"/>
    </edge>
    <edge id="C2C1" from="C2" to="C2C1.105.00" priority="-1" shape="320.30,281.75 320.30,176.75">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="88.25" width="2.50" shape="312.05,269.00 312.05,180.75"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="315.05,269.00 315.05,180.75"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="88.25" width="3.50" shape="318.55,269.00 318.55,180.75"/>
    </edge>
    <edge id="C2C1.105.00" from="C2C1.105.00" to="C1" priority="-1" shape="323.50,176.75 323.50,141.75">
        <lane id="C2C1.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.55" width="2.50" shape="311.75,172.75 311.75,154.20"/>
        <lane id="C2C1.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="314.75,172.75 314.75,154.20"/>
        <lane id="C2C1.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="318.25,172.75 318.25,154.20"/>
        <lane id="C2C1.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="321.75,172.75 321.75,154.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1" shape="323.50,281.75 323.50,421.75">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="116.30" width="2.50" shape="331.75,294.20 331.75,410.50"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="328.75,294.20 328.75,410.50"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian" speed="13.89" length="116.30" width="3.50" shape="325.25,294.20 325.25,410.50"/>
    </edge>
    <edge id="C3B3" from="C3" to="C3B3.125.00" priority="-1" shape="321.75,423.20 196.75,423.20">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="110.05" width="2.50" shape="310.80,431.45 200.75,431.45"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="110.05" width="3.50" shape="310.80,428.45 200.75,428.45"/>
        <lane id="C3B3_2" index="2" disallow="pedestrian" speed="13.89" length="110.05" width="3.50" shape="310.80,424.95 200.75,424.95"/>
    </edge>
    <edge id="C3B3.125.00" from="C3B3.125.00" to="B3" priority="-1" shape="196.75,420.00 161.75,420.00">
        <lane id="C3B3.125.00_0" index="0" allow="pedestrian" speed="13.89" length="18.25" width="2.50" shape="192.75,431.75 174.50,431.75"/>
        <lane id="C3B3.125.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,428.75 174.50,428.75"/>
        <lane id="C3B3.125.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,425.25 174.50,425.25"/>
        <lane id="C3B3.125.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.25" width="3.50" shape="192.75,421.75 174.50,421.75"/>
    </edge>
    <edge id="C3C2" from="C3" to="C3C2.105.00" priority="-1" shape="320.30,421.75 320.30,316.75">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="89.75" width="2.50" shape="312.05,410.50 312.05,320.75"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="89.75" width="3.50" shape="315.05,410.50 315.05,320.75"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian" speed="13.89" length="89.75" width="3.50" shape="318.55,410.50 318.55,320.75"/>
    </edge>
    <edge id="C3C2.105.00" from="C3C2.105.00" to="C2" priority="-1" shape="323.50,316.75 323.50,281.75">
        <lane id="C3C2.105.00_0" index="0" allow="pedestrian" speed="13.89" length="18.55" width="2.50" shape="311.75,312.75 311.75,294.20"/>
        <lane id="C3C2.105.00_1" index="1" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="314.75,312.75 314.75,294.20"/>
        <lane id="C3C2.105.00_2" index="2" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="318.25,312.75 318.25,294.20"/>
        <lane id="C3C2.105.00_3" index="3" disallow="pedestrian" speed="13.89" length="18.55" width="3.50" shape="321.75,312.75 321.75,294.20"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="32" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="GGgrrryyyrrr"/>
        <phase duration="8"  state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="31" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="32" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="GGgrrryyyrrr"/>
        <phase duration="8"  state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="31" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="32" state="rrrgGGGGgGrr"/>
        <phase duration="5"  state="rrrgGGGGgrrr"/>
        <phase duration="3"  state="rrryyyGGgrrr"/>
        <phase duration="8"  state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="31" state="gggrrrrrrrGG"/>
        <phase duration="5"  state="gggrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="26" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="26" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="26" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="26" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="32" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="GGgrrryyyrrr"/>
        <phase duration="8"  state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="31" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="32" state="gGGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyGGgrrrrrr"/>
        <phase duration="8"  state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="31" state="rrrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="32" state="gGGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyGGgrrrrrr"/>
        <phase duration="8"  state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="31" state="rrrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="1.75" y="1.75" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 :A0_w2_0 :A0_w1_0" intLanes=":A0_0_0 :A0_0_1 :A0_4_0 :A0_4_1 :A0_c0_0 :A0_c1_0" shape="-9.50,13.00 12.70,13.00 12.70,-9.20 5.92,-8.58 0.37,-6.73 -3.95,-3.65 -7.03,0.67 -8.88,6.22">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="010000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="1"/>
        <request index="3" response="100000" foes="100000" cont="1"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="001100" cont="0"/>
    </junction>
    <junction id="A0A1.105.00" type="priority" x="1.75" y="106.75" incLanes="A0A1_0 A0A1_1 A0A1_2" intLanes=":A0A1.105.00_0_0 :A0A1.105.00_0_1 :A0A1.105.00_0_2" shape="0.00,110.75 13.00,110.75 12.70,102.75 3.20,102.75 2.37,105.78 0.83,107.72 0.24,108.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A0B0.125.00" type="priority" x="126.75" y="1.75" incLanes="A0B0_0 A0B0_1 A0B0_2" intLanes=":A0B0.125.00_0_0 :A0B0.125.00_0_1 :A0B0.125.00_0_2" shape="130.75,3.50 130.75,-9.50 122.75,-9.20 122.75,0.30 125.78,1.13 127.72,2.67 128.96,3.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="1.75" y="141.75" incLanes="A2A1.105.00_0 A2A1.105.00_1 A2A1.105.00_2 A2A1.105.00_3 B1A1.125.00_0 B1A1.125.00_1 B1A1.125.00_2 B1A1.125.00_3 A0A1.105.00_0 A0A1.105.00_1 A0A1.105.00_2 A0A1.105.00_3 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_0_1 :A1_9_0 :A1_10_0 :A1_10_1 :A1_11_0 :A1_12_0 :A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-9.50,154.50 12.70,154.50 12.90,153.67 13.15,153.38 13.50,153.17 13.95,153.04 14.50,153.00 14.50,130.80 13.67,130.63 13.37,130.43 13.17,130.13 13.04,129.76 13.00,129.30 -9.50,129.30">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="A1A2.105.00" type="priority" x="1.75" y="246.75" incLanes="A1A2_0 A1A2_1 A1A2_2" intLanes=":A1A2.105.00_0_0 :A1A2.105.00_0_1 :A1A2.105.00_0_2" shape="0.00,250.75 13.00,250.75 12.70,242.75 3.20,242.75 2.37,245.78 0.83,247.72 0.24,248.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B1.125.00" type="priority" x="126.75" y="141.75" incLanes="A1B1_0 A1B1_1 A1B1_2" intLanes=":A1B1.125.00_0_0 :A1B1.125.00_0_1 :A1B1.125.00_0_2" shape="130.75,143.50 130.75,130.50 122.75,130.80 122.75,140.30 125.78,141.13 127.72,142.67 128.96,143.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="1.75" y="281.75" incLanes="A3A2.105.00_0 A3A2.105.00_1 A3A2.105.00_2 A3A2.105.00_3 B2A2.125.00_0 B2A2.125.00_1 B2A2.125.00_2 B2A2.125.00_3 A1A2.105.00_0 A1A2.105.00_1 A1A2.105.00_2 A1A2.105.00_3 :A2_w1_0 :A2_w2_0 :A2_w0_0" intLanes=":A2_0_0 :A2_0_1 :A2_9_0 :A2_10_0 :A2_10_1 :A2_11_0 :A2_12_0 :A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0 :A2_c2_0" shape="-9.50,294.50 13.00,294.50 13.17,293.67 13.38,293.38 13.67,293.17 14.04,293.04 14.50,293.00 14.50,270.80 13.67,270.63 13.37,270.43 13.17,270.13 13.04,269.76 13.00,269.30 -9.20,269.30">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="A2A1.105.00" type="priority" x="1.75" y="176.75" incLanes="A2A1_0 A2A1_1 A2A1_2" intLanes=":A2A1.105.00_0_0 :A2A1.105.00_0_1 :A2A1.105.00_0_2" shape="-9.20,180.75 0.30,180.75 1.13,177.72 2.67,175.78 3.26,174.54 3.50,172.75 -9.50,172.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2B2.125.00" type="priority" x="126.75" y="281.75" incLanes="A2B2_0 A2B2_1 A2B2_2" intLanes=":A2B2.125.00_0_0 :A2B2.125.00_0_1 :A2B2.125.00_0_2" shape="130.75,283.50 130.75,270.50 122.75,270.80 122.75,280.30 125.78,281.13 127.72,282.67 128.96,283.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="1.75" y="421.75" incLanes="B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 A2A3_2 :A3_w2_0 :A3_w1_0" intLanes=":A3_0_0 :A3_0_1 :A3_4_0 :A3_4_1 :A3_c0_0 :A3_c1_0" shape="13.00,433.00 13.00,410.80 -9.20,410.80 -8.58,417.58 -6.73,423.13 -3.65,427.45 0.67,430.53 6.22,432.38">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="010000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="1"/>
        <request index="3" response="100000" foes="100000" cont="1"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="001100" cont="0"/>
    </junction>
    <junction id="A3A2.105.00" type="priority" x="1.75" y="316.75" incLanes="A3A2_0 A3A2_1 A3A2_2" intLanes=":A3A2.105.00_0_0 :A3A2.105.00_0_1 :A3A2.105.00_0_2" shape="-9.20,320.75 0.30,320.75 1.13,317.72 2.67,315.78 3.26,314.54 3.50,312.75 -9.50,312.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3B3.125.00" type="priority" x="126.75" y="421.75" incLanes="A3B3_0 A3B3_1 A3B3_2" intLanes=":A3B3.125.00_0_0 :A3B3.125.00_0_1 :A3B3.125.00_0_2" shape="130.75,423.50 130.75,410.50 122.75,410.80 122.75,420.30 125.78,421.13 127.72,422.67 128.96,423.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="161.75" y="1.75" incLanes="B1B0.105.00_0 B1B0.105.00_1 B1B0.105.00_2 B1B0.105.00_3 C0B0.125.00_0 C0B0.125.00_1 C0B0.125.00_2 C0B0.125.00_3 A0B0.125.00_0 A0B0.125.00_1 A0B0.125.00_2 A0B0.125.00_3 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_9_0 :B0_9_1 :B0_10_0 :B0_11_0 :B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_12_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="150.50,14.50 172.70,14.50 172.87,13.67 173.07,13.38 173.37,13.17 173.74,13.04 174.20,13.00 174.20,-9.50 149.00,-9.50 149.00,13.00 149.83,13.17 150.12,13.38 150.33,13.67 150.46,14.04">
        <request index="0"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="1"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="2"  response="011111110000" foes="011111110000" cont="1"/>
        <request index="3"  response="011000000000" foes="011000000000" cont="1"/>
        <request index="4"  response="110000000111" foes="110100000111" cont="0"/>
        <request index="5"  response="110000000110" foes="110100000111" cont="0"/>
        <request index="6"  response="110000000000" foes="110000000100" cont="0"/>
        <request index="7"  response="110000000100" foes="110000000100" cont="0"/>
        <request index="8"  response="101000110100" foes="101000110100" cont="1"/>
        <request index="9"  response="000000000000" foes="000100001111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111110011" cont="0"/>
    </junction>
    <junction id="B0B1.105.00" type="priority" x="161.75" y="106.75" incLanes="B0B1_0 B0B1_1 B0B1_2" intLanes=":B0B1.105.00_0_0 :B0B1.105.00_0_1 :B0B1.105.00_0_2" shape="160.00,110.75 173.00,110.75 172.70,102.75 163.20,102.75 162.37,105.78 160.83,107.72 160.24,108.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="161.75" y="141.75" incLanes="B2B1.105.00_0 B2B1.105.00_1 B2B1.105.00_2 B2B1.105.00_3 C1B1.125.00_0 C1B1.125.00_1 C1B1.125.00_2 C1B1.125.00_3 B0B1.105.00_0 B0B1.105.00_1 B0B1.105.00_2 B0B1.105.00_3 A1B1.125.00_0 A1B1.125.00_1 A1B1.125.00_2 A1B1.125.00_3 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_16_0 :B1_1_0 :B1_1_1 :B1_17_0 :B1_18_0 :B1_5_0 :B1_5_1 :B1_19_0 :B1_20_0 :B1_9_0 :B1_9_1 :B1_21_0 :B1_22_0 :B1_13_0 :B1_13_1 :B1_23_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="150.50,154.50 172.70,154.50 172.90,153.67 173.15,153.38 173.50,153.17 173.95,153.04 174.50,153.00 174.50,130.80 173.67,130.60 173.38,130.35 173.17,130.00 173.04,129.55 173.00,129.00 150.80,129.00 150.60,129.83 150.35,130.12 150.00,130.33 149.55,130.46 149.00,130.50 149.00,152.70 149.83,152.90 150.12,153.15 150.33,153.50 150.46,153.95">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B1A1.125.00" type="priority" x="36.75" y="141.75" incLanes="B1A1_0 B1A1_1 B1A1_2" intLanes=":B1A1.125.00_0_0 :B1A1.125.00_0_1 :B1A1.125.00_0_2" shape="40.75,152.70 40.75,143.20 37.72,142.37 35.78,140.83 34.54,140.24 32.75,140.00 32.75,153.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B0.105.00" type="priority" x="161.75" y="36.75" incLanes="B1B0_0 B1B0_1 B1B0_2" intLanes=":B1B0.105.00_0_0 :B1B0.105.00_0_1 :B1B0.105.00_0_2" shape="150.80,40.75 160.30,40.75 161.13,37.72 162.67,35.78 163.26,34.54 163.50,32.75 150.50,32.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B2.105.00" type="priority" x="161.75" y="246.75" incLanes="B1B2_0 B1B2_1 B1B2_2" intLanes=":B1B2.105.00_0_0 :B1B2.105.00_0_1 :B1B2.105.00_0_2" shape="160.00,250.75 173.00,250.75 172.70,242.75 163.20,242.75 162.37,245.78 160.83,247.72 160.24,248.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1C1.125.00" type="priority" x="286.75" y="141.75" incLanes="B1C1_0 B1C1_1 B1C1_2" intLanes=":B1C1.125.00_0_0 :B1C1.125.00_0_1 :B1C1.125.00_0_2" shape="290.75,143.50 290.75,130.50 282.75,130.80 282.75,140.30 285.78,141.13 287.72,142.67 288.96,143.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="161.75" y="281.75" incLanes="B3B2.105.00_0 B3B2.105.00_1 B3B2.105.00_2 B3B2.105.00_3 C2B2.125.00_0 C2B2.125.00_1 C2B2.125.00_2 C2B2.125.00_3 B1B2.105.00_0 B1B2.105.00_1 B1B2.105.00_2 B1B2.105.00_3 A2B2.125.00_0 A2B2.125.00_1 A2B2.125.00_2 A2B2.125.00_3 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_16_0 :B2_1_0 :B2_1_1 :B2_17_0 :B2_18_0 :B2_5_0 :B2_5_1 :B2_19_0 :B2_20_0 :B2_9_0 :B2_9_1 :B2_21_0 :B2_22_0 :B2_13_0 :B2_13_1 :B2_23_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="150.50,294.50 172.70,294.50 172.90,293.67 173.15,293.38 173.50,293.17 173.95,293.04 174.50,293.00 174.50,270.80 173.67,270.60 173.38,270.35 173.17,270.00 173.04,269.55 173.00,269.00 150.80,269.00 150.60,269.83 150.35,270.12 150.00,270.33 149.55,270.46 149.00,270.50 149.00,292.70 149.83,292.90 150.12,293.15 150.33,293.50 150.46,293.95">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B2A2.125.00" type="priority" x="36.75" y="281.75" incLanes="B2A2_0 B2A2_1 B2A2_2" intLanes=":B2A2.125.00_0_0 :B2A2.125.00_0_1 :B2A2.125.00_0_2" shape="40.75,292.70 40.75,283.20 37.72,282.37 35.78,280.83 34.54,280.24 32.75,280.00 32.75,293.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B1.105.00" type="priority" x="161.75" y="176.75" incLanes="B2B1_0 B2B1_1 B2B1_2" intLanes=":B2B1.105.00_0_0 :B2B1.105.00_0_1 :B2B1.105.00_0_2" shape="150.80,180.75 160.30,180.75 161.13,177.72 162.67,175.78 163.26,174.54 163.50,172.75 150.50,172.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B3.105.00" type="priority" x="161.75" y="386.75" incLanes="B2B3_0 B2B3_1 B2B3_2" intLanes=":B2B3.105.00_0_0 :B2B3.105.00_0_1 :B2B3.105.00_0_2" shape="160.00,390.75 173.00,390.75 172.70,382.75 163.20,382.75 162.37,385.78 160.83,387.72 160.24,388.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2C2.125.00" type="priority" x="286.75" y="281.75" incLanes="B2C2_0 B2C2_1 B2C2_2" intLanes=":B2C2.125.00_0_0 :B2C2.125.00_0_1 :B2C2.125.00_0_2" shape="290.75,283.50 290.75,270.50 282.75,270.80 282.75,280.30 285.78,281.13 287.72,282.67 288.96,283.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="161.75" y="421.75" incLanes="C3B3.125.00_0 C3B3.125.00_1 C3B3.125.00_2 C3B3.125.00_3 B2B3.105.00_0 B2B3.105.00_1 B2B3.105.00_2 B2B3.105.00_3 A3B3.125.00_0 A3B3.125.00_1 A3B3.125.00_2 A3B3.125.00_3 :B3_w1_0 :B3_w2_0 :B3_w0_0" intLanes=":B3_0_0 :B3_0_1 :B3_9_0 :B3_10_0 :B3_10_1 :B3_11_0 :B3_12_0 :B3_7_0 :B3_7_1 :B3_c0_0 :B3_c1_0 :B3_c2_0" shape="174.50,433.00 174.50,410.50 173.67,410.33 173.38,410.12 173.17,409.83 173.04,409.46 173.00,409.00 150.80,409.00 150.63,409.83 150.43,410.12 150.13,410.33 149.76,410.46 149.30,410.50 149.30,433.00">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="B3B2.105.00" type="priority" x="161.75" y="316.75" incLanes="B3B2_0 B3B2_1 B3B2_2" intLanes=":B3B2.105.00_0_0 :B3B2.105.00_0_1 :B3B2.105.00_0_2" shape="150.80,320.75 160.30,320.75 161.13,317.72 162.67,315.78 163.26,314.54 163.50,312.75 150.50,312.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="321.75" y="1.75" incLanes="C1C0_0 C1C0_1 C1C0_2 B0C0_0 B0C0_1 B0C0_2 :C0_w2_0 :C0_w1_0" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_2_1 :C0_c0_0 :C0_c1_0" shape="310.50,12.70 332.70,12.70 332.08,5.92 330.23,0.37 327.15,-3.95 322.83,-7.03 317.28,-8.88 310.50,-9.50">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="010000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100000" foes="100000" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="001100" cont="0"/>
    </junction>
    <junction id="C0B0.125.00" type="priority" x="196.75" y="1.75" incLanes="C0B0_0 C0B0_1 C0B0_2" intLanes=":C0B0.125.00_0_0 :C0B0.125.00_0_1 :C0B0.125.00_0_2" shape="200.75,12.70 200.75,3.20 197.72,2.37 195.78,0.83 194.54,0.24 192.75,0.00 192.75,13.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0C1.105.00" type="priority" x="321.75" y="106.75" incLanes="C0C1_0 C0C1_1 C0C1_2" intLanes=":C0C1.105.00_0_0 :C0C1.105.00_0_1 :C0C1.105.00_0_2" shape="320.00,110.75 333.00,110.75 332.70,102.75 323.20,102.75 322.37,105.78 320.83,107.72 320.24,108.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="321.75" y="141.75" incLanes="C2C1.105.00_0 C2C1.105.00_1 C2C1.105.00_2 C2C1.105.00_3 C0C1.105.00_0 C0C1.105.00_1 C0C1.105.00_2 C0C1.105.00_3 B1C1.125.00_0 B1C1.125.00_1 B1C1.125.00_2 B1C1.125.00_3 :C1_w1_0 :C1_w2_0 :C1_w0_0" intLanes=":C1_9_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_10_0 :C1_11_0 :C1_11_1 :C1_12_0 :C1_c0_0 :C1_c1_0 :C1_c2_0" shape="310.50,154.20 332.70,154.20 333.00,129.00 310.50,129.00 310.33,129.83 310.12,130.12 309.83,130.33 309.46,130.46 309.00,130.50 309.00,152.70 309.83,152.87 310.12,153.07 310.33,153.37 310.46,153.74">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="C1B1.125.00" type="priority" x="196.75" y="141.75" incLanes="C1B1_0 C1B1_1 C1B1_2" intLanes=":C1B1.125.00_0_0 :C1B1.125.00_0_1 :C1B1.125.00_0_2" shape="200.75,152.70 200.75,143.20 197.72,142.37 195.78,140.83 194.54,140.24 192.75,140.00 192.75,153.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C2.105.00" type="priority" x="321.75" y="246.75" incLanes="C1C2_0 C1C2_1 C1C2_2" intLanes=":C1C2.105.00_0_0 :C1C2.105.00_0_1 :C1C2.105.00_0_2" shape="320.00,250.75 333.00,250.75 332.70,242.75 323.20,242.75 322.37,245.78 320.83,247.72 320.24,248.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="321.75" y="281.75" incLanes="C3C2.105.00_0 C3C2.105.00_1 C3C2.105.00_2 C3C2.105.00_3 C1C2.105.00_0 C1C2.105.00_1 C1C2.105.00_2 C1C2.105.00_3 B2C2.125.00_0 B2C2.125.00_1 B2C2.125.00_2 B2C2.125.00_3 :C2_w1_0 :C2_w2_0 :C2_w0_0" intLanes=":C2_9_0 :C2_1_0 :C2_1_1 :C2_3_0 :C2_3_1 :C2_10_0 :C2_11_0 :C2_11_1 :C2_12_0 :C2_c0_0 :C2_c1_0 :C2_c2_0" shape="310.50,294.20 333.00,294.20 333.00,269.00 310.80,269.00 310.60,269.83 310.35,270.12 310.00,270.33 309.55,270.46 309.00,270.50 309.00,292.70 309.83,292.87 310.12,293.07 310.33,293.37 310.46,293.74">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="C2B2.125.00" type="priority" x="196.75" y="281.75" incLanes="C2B2_0 C2B2_1 C2B2_2" intLanes=":C2B2.125.00_0_0 :C2B2.125.00_0_1 :C2B2.125.00_0_2" shape="200.75,292.70 200.75,283.20 197.72,282.37 195.78,280.83 194.54,280.24 192.75,280.00 192.75,293.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C1.105.00" type="priority" x="321.75" y="176.75" incLanes="C2C1_0 C2C1_1 C2C1_2" intLanes=":C2C1.105.00_0_0 :C2C1.105.00_0_1 :C2C1.105.00_0_2" shape="310.80,180.75 320.30,180.75 321.13,177.72 322.67,175.78 323.26,174.54 323.50,172.75 310.50,172.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="321.75" y="421.75" incLanes="C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 :C3_w2_0 :C3_w1_0" intLanes=":C3_0_0 :C3_0_1 :C3_4_0 :C3_4_1 :C3_c0_0 :C3_c1_0" shape="333.00,410.50 310.80,410.50 310.80,432.70 317.58,432.08 323.13,430.23 327.45,427.15 330.53,422.83 332.38,417.28">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="010000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="1"/>
        <request index="3" response="100000" foes="100000" cont="1"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="001100" cont="0"/>
    </junction>
    <junction id="C3B3.125.00" type="priority" x="196.75" y="421.75" incLanes="C3B3_0 C3B3_1 C3B3_2" intLanes=":C3B3.125.00_0_0 :C3B3.125.00_0_1 :C3B3.125.00_0_2" shape="200.75,432.70 200.75,423.20 197.72,422.37 195.78,420.83 194.54,420.24 192.75,420.00 192.75,433.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3C2.105.00" type="priority" x="321.75" y="316.75" incLanes="C3C2_0 C3C2_1 C3C2_2" intLanes=":C3C2.105.00_0_0 :C3C2.105.00_0_1 :C3C2.105.00_0_2" shape="310.80,320.75 320.30,320.75 321.13,317.72 322.67,315.78 323.26,314.54 323.50,312.75 310.50,312.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":A0_4_0" type="internal" x="10.95" y="9.00" incLanes=":A0_2_0" intLanes=":A0_c1_0"/>
    <junction id=":A0_4_1" type="internal" x="5.80" y="9.00" incLanes=":A0_2_1" intLanes=":A0_c1_0"/>
    <junction id=":A1_9_0" type="internal" x="2.10" y="151.41" incLanes=":A1_2_0 A0A1.105.00_2 A0A1.105.00_3" intLanes=":A1_5_0 :A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_10_0" type="internal" x="9.77" y="150.50" incLanes=":A1_3_0" intLanes=":A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_10_1" type="internal" x="5.55" y="150.45" incLanes=":A1_3_1" intLanes=":A1_7_0 :A1_7_1 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_11_0" type="internal" x="-1.00" y="133.30" incLanes=":A1_5_0" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_7_0 :A1_7_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_12_0" type="internal" x="10.50" y="133.80" incLanes=":A1_6_0" intLanes=":A1_c1_0 :A1_c2_0"/>
    <junction id=":A2_9_0" type="internal" x="2.27" y="289.91" incLanes=":A2_2_0 A1A2.105.00_2 A1A2.105.00_3" intLanes=":A2_5_0 :A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_10_0" type="internal" x="10.00" y="290.50" incLanes=":A2_3_0" intLanes=":A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_10_1" type="internal" x="5.83" y="290.45" incLanes=":A2_3_1" intLanes=":A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_11_0" type="internal" x="-0.72" y="273.30" incLanes=":A2_5_0" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_7_0 :A2_7_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_12_0" type="internal" x="10.50" y="273.80" incLanes=":A2_6_0" intLanes=":A2_c1_0 :A2_c2_0"/>
    <junction id=":A3_4_0" type="internal" x="9.00" y="412.55" incLanes=":A3_2_0" intLanes=":A3_c1_0"/>
    <junction id=":A3_4_1" type="internal" x="9.00" y="417.70" incLanes=":A3_2_1" intLanes=":A3_c1_0"/>
    <junction id=":B0_9_0" type="internal" x="153.00" y="10.00" incLanes=":B0_0_0" intLanes=":B0_4_0 :B0_4_1 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B0_9_1" type="internal" x="153.05" y="5.83" incLanes=":B0_0_1" intLanes=":B0_4_0 :B0_4_1 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B0_10_0" type="internal" x="170.20" y="-1.00" incLanes=":B0_2_0" intLanes=":B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_8_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_11_0" type="internal" x="169.70" y="10.50" incLanes=":B0_3_0" intLanes=":B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_12_0" type="internal" x="153.59" y="2.27" incLanes=":B0_8_0 C0B0.125.00_2 C0B0.125.00_3" intLanes=":B0_2_0 :B0_4_0 :B0_4_1 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_16_0" type="internal" x="153.00" y="149.77" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_5_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_17_0" type="internal" x="162.37" y="149.09" incLanes=":B1_3_0 B0B1.105.00_1 B0B1.105.00_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_18_0" type="internal" x="169.77" y="150.50" incLanes=":B1_4_0" intLanes=":B1_9_0 :B1_9_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_19_0" type="internal" x="169.09" y="141.13" incLanes=":B1_7_0 A1B1.125.00_1 A1B1.125.00_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_20_0" type="internal" x="170.50" y="133.73" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_21_0" type="internal" x="161.13" y="134.41" incLanes=":B1_11_0 B2B1.105.00_1 B2B1.105.00_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_22_0" type="internal" x="153.73" y="133.00" incLanes=":B1_12_0" intLanes=":B1_1_0 :B1_1_1 :B1_7_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_23_0" type="internal" x="154.41" y="142.37" incLanes=":B1_15_0 C1B1.125.00_1 C1B1.125.00_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="153.00" y="289.77" incLanes=":B2_0_0" intLanes=":B2_5_0 :B2_5_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_17_0" type="internal" x="162.37" y="289.09" incLanes=":B2_3_0 B1B2.105.00_1 B1B2.105.00_2" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_18_0" type="internal" x="169.77" y="290.50" incLanes=":B2_4_0" intLanes=":B2_9_0 :B2_9_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_19_0" type="internal" x="169.09" y="281.13" incLanes=":B2_7_0 A2B2.125.00_1 A2B2.125.00_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_20_0" type="internal" x="170.50" y="273.73" incLanes=":B2_8_0" intLanes=":B2_3_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_21_0" type="internal" x="161.13" y="274.41" incLanes=":B2_11_0 B3B2.105.00_1 B3B2.105.00_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_22_0" type="internal" x="153.73" y="273.00" incLanes=":B2_12_0" intLanes=":B2_1_0 :B2_1_1 :B2_7_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_23_0" type="internal" x="154.41" y="282.37" incLanes=":B2_15_0 C2B2.125.00_1 C2B2.125.00_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_9_0" type="internal" x="169.91" y="421.23" incLanes=":B3_2_0 A3B3.125.00_2 A3B3.125.00_3" intLanes=":B3_5_0 :B3_7_0 :B3_7_1 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_10_0" type="internal" x="170.50" y="413.50" incLanes=":B3_3_0" intLanes=":B3_7_0 :B3_7_1 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_10_1" type="internal" x="170.45" y="417.67" incLanes=":B3_3_1" intLanes=":B3_7_0 :B3_7_1 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_11_0" type="internal" x="153.30" y="424.50" incLanes=":B3_5_0" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_7_0 :B3_7_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_12_0" type="internal" x="153.80" y="413.00" incLanes=":B3_6_0" intLanes=":B3_c1_0 :B3_c2_0"/>
    <junction id=":C1_9_0" type="internal" x="313.00" y="149.70" incLanes=":C1_0_0" intLanes=":C1_c0_0 :C1_c2_0"/>
    <junction id=":C1_10_0" type="internal" x="321.23" y="133.59" incLanes=":C1_5_0 C2C1.105.00_2 C2C1.105.00_3" intLanes=":C1_1_0 :C1_1_1 :C1_8_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_11_0" type="internal" x="313.50" y="133.00" incLanes=":C1_6_0" intLanes=":C1_1_0 :C1_1_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_11_1" type="internal" x="317.67" y="133.05" incLanes=":C1_6_1" intLanes=":C1_1_0 :C1_1_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_12_0" type="internal" x="324.22" y="150.20" incLanes=":C1_8_0" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_5_0 :C1_c0_0 :C1_c2_0"/>
    <junction id=":C2_9_0" type="internal" x="313.00" y="289.70" incLanes=":C2_0_0" intLanes=":C2_c0_0 :C2_c2_0"/>
    <junction id=":C2_10_0" type="internal" x="321.40" y="272.09" incLanes=":C2_5_0 C3C2.105.00_2 C3C2.105.00_3" intLanes=":C2_1_0 :C2_1_1 :C2_8_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_11_0" type="internal" x="313.73" y="273.00" incLanes=":C2_6_0" intLanes=":C2_1_0 :C2_1_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_11_1" type="internal" x="317.95" y="273.05" incLanes=":C2_6_1" intLanes=":C2_1_0 :C2_1_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_12_0" type="internal" x="324.50" y="290.20" incLanes=":C2_8_0" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_3_1 :C2_5_0 :C2_c0_0 :C2_c2_0"/>
    <junction id=":C3_4_0" type="internal" x="312.55" y="414.50" incLanes=":C3_2_0" intLanes=":C3_c1_0"/>
    <junction id=":C3_4_1" type="internal" x="317.70" y="414.50" incLanes=":C3_2_1" intLanes=":C3_c1_0"/>

    <connection from="A0A1" to="A0A1.105.00" fromLane="1" toLane="1" via=":A0A1.105.00_0_0" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.105.00" fromLane="2" toLane="2" via=":A0A1.105.00_0_1" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.105.00" fromLane="2" toLane="3" via=":A0A1.105.00_0_2" dir="s" state="M"/>
    <connection from="A0A1.105.00" to="A1B1" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="A0A1.105.00" to="A1A2" fromLane="2" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="A0A1.105.00" to="A1A2" fromLane="3" toLane="2" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="o"/>
    <connection from="A0B0" to="A0B0.125.00" fromLane="1" toLane="1" via=":A0B0.125.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.125.00" fromLane="2" toLane="2" via=":A0B0.125.00_0_1" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.125.00" fromLane="2" toLane="3" via=":A0B0.125.00_0_2" dir="s" state="M"/>
    <connection from="A0B0.125.00" to="B0C0" fromLane="1" toLane="1" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="A0B0.125.00" to="B0C0" fromLane="2" toLane="2" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="o"/>
    <connection from="A0B0.125.00" to="B0B1" fromLane="3" toLane="2" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A1A2.105.00" fromLane="1" toLane="1" via=":A1A2.105.00_0_0" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.105.00" fromLane="2" toLane="2" via=":A1A2.105.00_0_1" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.105.00" fromLane="2" toLane="3" via=":A1A2.105.00_0_2" dir="s" state="M"/>
    <connection from="A1A2.105.00" to="A2B2" fromLane="1" toLane="1" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="o"/>
    <connection from="A1A2.105.00" to="A2A3" fromLane="2" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="o"/>
    <connection from="A1A2.105.00" to="A2A3" fromLane="3" toLane="2" via=":A2_7_1" tl="A2" linkIndex="8" dir="s" state="o"/>
    <connection from="A1B1" to="A1B1.125.00" fromLane="1" toLane="1" via=":A1B1.125.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.125.00" fromLane="2" toLane="2" via=":A1B1.125.00_0_1" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.125.00" fromLane="2" toLane="3" via=":A1B1.125.00_0_2" dir="s" state="M"/>
    <connection from="A1B1.125.00" to="B1B0" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1.125.00" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1.125.00" to="B1C1" fromLane="2" toLane="2" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1.125.00" to="B1B2" fromLane="3" toLane="2" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A2A1.105.00" fromLane="1" toLane="1" via=":A2A1.105.00_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.105.00" fromLane="2" toLane="2" via=":A2A1.105.00_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.105.00" fromLane="2" toLane="3" via=":A2A1.105.00_0_2" dir="s" state="M"/>
    <connection from="A2A1.105.00" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="o"/>
    <connection from="A2A1.105.00" to="A1A0" fromLane="2" toLane="2" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1.105.00" to="A1B1" fromLane="3" toLane="2" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" dir="r" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="2" toLane="2" via=":A3_2_1" dir="r" state="m"/>
    <connection from="A2B2" to="A2B2.125.00" fromLane="1" toLane="1" via=":A2B2.125.00_0_0" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.125.00" fromLane="2" toLane="2" via=":A2B2.125.00_0_1" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.125.00" fromLane="2" toLane="3" via=":A2B2.125.00_0_2" dir="s" state="M"/>
    <connection from="A2B2.125.00" to="B2B1" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2.125.00" to="B2C2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2.125.00" to="B2C2" fromLane="2" toLane="2" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2.125.00" to="B2B3" fromLane="3" toLane="2" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A3A2.105.00" fromLane="1" toLane="1" via=":A3A2.105.00_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A3A2.105.00" fromLane="2" toLane="2" via=":A3A2.105.00_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A3A2.105.00" fromLane="2" toLane="3" via=":A3A2.105.00_0_2" dir="s" state="M"/>
    <connection from="A3A2.105.00" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="o"/>
    <connection from="A3A2.105.00" to="A2A1" fromLane="2" toLane="2" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A3A2.105.00" to="A2B2" fromLane="3" toLane="2" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3B3" to="A3B3.125.00" fromLane="1" toLane="1" via=":A3B3.125.00_0_0" dir="s" state="M"/>
    <connection from="A3B3" to="A3B3.125.00" fromLane="2" toLane="2" via=":A3B3.125.00_0_1" dir="s" state="M"/>
    <connection from="A3B3" to="A3B3.125.00" fromLane="2" toLane="3" via=":A3B3.125.00_0_2" dir="s" state="M"/>
    <connection from="A3B3.125.00" to="B3B2" fromLane="1" toLane="1" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="o"/>
    <connection from="A3B3.125.00" to="B3C3" fromLane="2" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="o"/>
    <connection from="A3B3.125.00" to="B3C3" fromLane="3" toLane="2" via=":B3_7_1" tl="B3" linkIndex="8" dir="s" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_2_1" dir="r" state="m"/>
    <connection from="B0B1" to="B0B1.105.00" fromLane="1" toLane="1" via=":B0B1.105.00_0_0" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.105.00" fromLane="2" toLane="2" via=":B0B1.105.00_0_1" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.105.00" fromLane="2" toLane="3" via=":B0B1.105.00_0_2" dir="s" state="M"/>
    <connection from="B0B1.105.00" to="B1C1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="o"/>
    <connection from="B0B1.105.00" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="o"/>
    <connection from="B0B1.105.00" to="B1B2" fromLane="2" toLane="2" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="B0B1.105.00" to="B1A1" fromLane="3" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_2_1" dir="l" state="m"/>
    <connection from="B1A1" to="B1A1.125.00" fromLane="1" toLane="1" via=":B1A1.125.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.125.00" fromLane="2" toLane="2" via=":B1A1.125.00_0_1" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.125.00" fromLane="2" toLane="3" via=":B1A1.125.00_0_2" dir="s" state="M"/>
    <connection from="B1A1.125.00" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1.125.00" to="A1A2" fromLane="2" toLane="2" via=":A1_3_1" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1.125.00" to="A1A0" fromLane="3" toLane="2" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B1B0.105.00" fromLane="1" toLane="1" via=":B1B0.105.00_0_0" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.105.00" fromLane="2" toLane="2" via=":B1B0.105.00_0_1" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.105.00" fromLane="2" toLane="3" via=":B1B0.105.00_0_2" dir="s" state="M"/>
    <connection from="B1B0.105.00" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0.105.00" to="B0A0" fromLane="2" toLane="2" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B0.105.00" to="B0C0" fromLane="3" toLane="2" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B1B2.105.00" fromLane="1" toLane="1" via=":B1B2.105.00_0_0" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.105.00" fromLane="2" toLane="2" via=":B1B2.105.00_0_1" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.105.00" fromLane="2" toLane="3" via=":B1B2.105.00_0_2" dir="s" state="M"/>
    <connection from="B1B2.105.00" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="o"/>
    <connection from="B1B2.105.00" to="B2B3" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="o"/>
    <connection from="B1B2.105.00" to="B2B3" fromLane="2" toLane="2" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="B1B2.105.00" to="B2A2" fromLane="3" toLane="2" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="B1C1.125.00" fromLane="1" toLane="1" via=":B1C1.125.00_0_0" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.125.00" fromLane="2" toLane="2" via=":B1C1.125.00_0_1" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.125.00" fromLane="2" toLane="3" via=":B1C1.125.00_0_2" dir="s" state="M"/>
    <connection from="B1C1.125.00" to="C1C0" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="o"/>
    <connection from="B1C1.125.00" to="C1C0" fromLane="2" toLane="2" via=":C1_6_1" tl="C1" linkIndex="7" dir="r" state="o"/>
    <connection from="B1C1.125.00" to="C1C2" fromLane="3" toLane="2" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2A2" to="B2A2.125.00" fromLane="1" toLane="1" via=":B2A2.125.00_0_0" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.125.00" fromLane="2" toLane="2" via=":B2A2.125.00_0_1" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.125.00" fromLane="2" toLane="3" via=":B2A2.125.00_0_2" dir="s" state="M"/>
    <connection from="B2A2.125.00" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2.125.00" to="A2A3" fromLane="2" toLane="2" via=":A2_3_1" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2.125.00" to="A2A1" fromLane="3" toLane="2" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B2B1.105.00" fromLane="1" toLane="1" via=":B2B1.105.00_0_0" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.105.00" fromLane="2" toLane="2" via=":B2B1.105.00_0_1" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.105.00" fromLane="2" toLane="3" via=":B2B1.105.00_0_2" dir="s" state="M"/>
    <connection from="B2B1.105.00" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1.105.00" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1.105.00" to="B1B0" fromLane="2" toLane="2" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2B1.105.00" to="B1C1" fromLane="3" toLane="2" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B2B3.105.00" fromLane="1" toLane="1" via=":B2B3.105.00_0_0" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.105.00" fromLane="2" toLane="2" via=":B2B3.105.00_0_1" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.105.00" fromLane="2" toLane="3" via=":B2B3.105.00_0_2" dir="s" state="M"/>
    <connection from="B2B3.105.00" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="B2B3.105.00" to="B3C3" fromLane="2" toLane="2" via=":B3_3_1" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="B2B3.105.00" to="B3A3" fromLane="3" toLane="2" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="B2C2" to="B2C2.125.00" fromLane="1" toLane="1" via=":B2C2.125.00_0_0" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.125.00" fromLane="2" toLane="2" via=":B2C2.125.00_0_1" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.125.00" fromLane="2" toLane="3" via=":B2C2.125.00_0_2" dir="s" state="M"/>
    <connection from="B2C2.125.00" to="C2C1" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="o"/>
    <connection from="B2C2.125.00" to="C2C1" fromLane="2" toLane="2" via=":C2_6_1" tl="C2" linkIndex="7" dir="r" state="o"/>
    <connection from="B2C2.125.00" to="C2C3" fromLane="3" toLane="2" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="2" via=":A3_0_1" dir="l" state="M"/>
    <connection from="B3B2" to="B3B2.105.00" fromLane="1" toLane="1" via=":B3B2.105.00_0_0" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.105.00" fromLane="2" toLane="2" via=":B3B2.105.00_0_1" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.105.00" fromLane="2" toLane="3" via=":B3B2.105.00_0_2" dir="s" state="M"/>
    <connection from="B3B2.105.00" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2.105.00" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2.105.00" to="B2B1" fromLane="2" toLane="2" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="o"/>
    <connection from="B3B2.105.00" to="B2C2" fromLane="3" toLane="2" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_2_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_2_1" dir="r" state="m"/>
    <connection from="C0B0" to="C0B0.125.00" fromLane="1" toLane="1" via=":C0B0.125.00_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.125.00" fromLane="2" toLane="2" via=":C0B0.125.00_0_1" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.125.00" fromLane="2" toLane="3" via=":C0B0.125.00_0_2" dir="s" state="M"/>
    <connection from="C0B0.125.00" to="B0B1" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="o"/>
    <connection from="C0B0.125.00" to="B0A0" fromLane="2" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0B0.125.00" to="B0A0" fromLane="3" toLane="2" via=":B0_4_1" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0C1" to="C0C1.105.00" fromLane="1" toLane="1" via=":C0C1.105.00_0_0" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.105.00" fromLane="2" toLane="2" via=":C0C1.105.00_0_1" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.105.00" fromLane="2" toLane="3" via=":C0C1.105.00_0_2" dir="s" state="M"/>
    <connection from="C0C1.105.00" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="s" state="o"/>
    <connection from="C0C1.105.00" to="C1C2" fromLane="2" toLane="2" via=":C1_3_1" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="C0C1.105.00" to="C1B1" fromLane="3" toLane="2" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1B1" to="C1B1.125.00" fromLane="1" toLane="1" via=":C1B1.125.00_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.125.00" fromLane="2" toLane="2" via=":C1B1.125.00_0_1" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.125.00" fromLane="2" toLane="3" via=":C1B1.125.00_0_2" dir="s" state="M"/>
    <connection from="C1B1.125.00" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1.125.00" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1.125.00" to="B1A1" fromLane="2" toLane="2" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1.125.00" to="B1B0" fromLane="3" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="2" toLane="2" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C1C2.105.00" fromLane="1" toLane="1" via=":C1C2.105.00_0_0" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.105.00" fromLane="2" toLane="2" via=":C1C2.105.00_0_1" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.105.00" fromLane="2" toLane="3" via=":C1C2.105.00_0_2" dir="s" state="M"/>
    <connection from="C1C2.105.00" to="C2C3" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="s" state="o"/>
    <connection from="C1C2.105.00" to="C2C3" fromLane="2" toLane="2" via=":C2_3_1" tl="C2" linkIndex="4" dir="s" state="o"/>
    <connection from="C1C2.105.00" to="C2B2" fromLane="3" toLane="2" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2B2" to="C2B2.125.00" fromLane="1" toLane="1" via=":C2B2.125.00_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.125.00" fromLane="2" toLane="2" via=":C2B2.125.00_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.125.00" fromLane="2" toLane="3" via=":C2B2.125.00_0_2" dir="s" state="M"/>
    <connection from="C2B2.125.00" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2.125.00" to="B2A2" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2.125.00" to="B2A2" fromLane="2" toLane="2" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2.125.00" to="B2B1" fromLane="3" toLane="2" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C2C1.105.00" fromLane="1" toLane="1" via=":C2C1.105.00_0_0" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.105.00" fromLane="2" toLane="2" via=":C2C1.105.00_0_1" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.105.00" fromLane="2" toLane="3" via=":C2C1.105.00_0_2" dir="s" state="M"/>
    <connection from="C2C1.105.00" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1.105.00" to="C1C0" fromLane="2" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1.105.00" to="C1C0" fromLane="3" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" dir="l" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_0_1" dir="l" state="M"/>
    <connection from="C3B3" to="C3B3.125.00" fromLane="1" toLane="1" via=":C3B3.125.00_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.125.00" fromLane="2" toLane="2" via=":C3B3.125.00_0_1" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.125.00" fromLane="2" toLane="3" via=":C3B3.125.00_0_2" dir="s" state="M"/>
    <connection from="C3B3.125.00" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="s" state="o"/>
    <connection from="C3B3.125.00" to="B3A3" fromLane="2" toLane="2" via=":B3_0_1" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="C3B3.125.00" to="B3B2" fromLane="3" toLane="2" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="C3C2" to="C3C2.105.00" fromLane="1" toLane="1" via=":C3C2.105.00_0_0" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.105.00" fromLane="2" toLane="2" via=":C3C2.105.00_0_1" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.105.00" fromLane="2" toLane="3" via=":C3C2.105.00_0_2" dir="s" state="M"/>
    <connection from="C3C2.105.00" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2.105.00" to="C2C1" fromLane="2" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2.105.00" to="C2C1" fromLane="3" toLane="2" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="o"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="1" via=":A0_4_0" dir="r" state="m"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="2" via=":A0_4_1" dir="r" state="m"/>
    <connection from=":A0_4" to="A0A1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A0A1.105.00_0" to="A0A1.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0A1.105.00_0" to="A0A1.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0A1.105.00_0" to="A0A1.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A0B0.125.00_0" to="A0B0.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0B0.125.00_0" to="A0B0.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0B0.125.00_0" to="A0B0.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="2" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" via=":A1_10_0" dir="r" state="m"/>
    <connection from=":A1_10" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_3" to="A1A2" fromLane="1" toLane="2" via=":A1_10_1" dir="r" state="m"/>
    <connection from=":A1_10" to="A1A2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="2" via=":A1_11_0" dir="l" state="m"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" via=":A1_12_0" dir="r" state="m"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1A2.105.00_0" to="A1A2.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1A2.105.00_0" to="A1A2.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1A2.105.00_0" to="A1A2.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A1B1.125.00_0" to="A1B1.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.125.00_0" to="A1B1.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1B1.125.00_0" to="A1B1.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="2" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" via=":A2_10_0" dir="r" state="m"/>
    <connection from=":A2_10" to="A2A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_3" to="A2A3" fromLane="1" toLane="2" via=":A2_10_1" dir="r" state="m"/>
    <connection from=":A2_10" to="A2A3" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="2" via=":A2_11_0" dir="l" state="m"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" via=":A2_12_0" dir="r" state="m"/>
    <connection from=":A2_12" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2A1.105.00_0" to="A2A1.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2A1.105.00_0" to="A2A1.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2A1.105.00_0" to="A2A1.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A2B2.125.00_0" to="A2B2.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2B2.125.00_0" to="A2B2.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2B2.125.00_0" to="A2B2.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_4_0" dir="r" state="m"/>
    <connection from=":A3_4" to="A3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_2" to="A3B3" fromLane="1" toLane="2" via=":A3_4_1" dir="r" state="m"/>
    <connection from=":A3_4" to="A3B3" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A3A2.105.00_0" to="A3A2.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3A2.105.00_0" to="A3A2.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3A2.105.00_0" to="A3A2.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A3B3.125.00_0" to="A3B3.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3B3.125.00_0" to="A3B3.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3B3.125.00_0" to="A3B3.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_9_0" dir="r" state="m"/>
    <connection from=":B0_9" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="2" via=":B0_9_1" dir="r" state="m"/>
    <connection from=":B0_9" to="B0A0" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="2" via=":B0_10_0" dir="l" state="m"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="1" via=":B0_11_0" dir="r" state="m"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="2" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0B1.105.00_0" to="B0B1.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0B1.105.00_0" to="B0B1.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0B1.105.00_0" to="B0B1.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="r" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="2" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="r" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="2" via=":B1_23_0" dir="l" state="m"/>
    <connection from=":B1_23" to="B1B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1A1.125.00_0" to="B1A1.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1A1.125.00_0" to="B1A1.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1A1.125.00_0" to="B1A1.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B1B0.105.00_0" to="B1B0.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1B0.105.00_0" to="B1B0.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1B0.105.00_0" to="B1B0.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B1B2.105.00_0" to="B1B2.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1B2.105.00_0" to="B1B2.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1B2.105.00_0" to="B1B2.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B1C1.125.00_0" to="B1C1.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1C1.125.00_0" to="B1C1.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1C1.125.00_0" to="B1C1.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="2" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="r" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="2" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="r" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="2" via=":B2_23_0" dir="l" state="m"/>
    <connection from=":B2_23" to="B2B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2A2.125.00_0" to="B2A2.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2A2.125.00_0" to="B2A2.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2A2.125.00_0" to="B2A2.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B2B1.105.00_0" to="B2B1.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2B1.105.00_0" to="B2B1.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2B1.105.00_0" to="B2B1.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B2B3.105.00_0" to="B2B3.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2B3.105.00_0" to="B2B3.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2B3.105.00_0" to="B2B3.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B2C2.125.00_0" to="B2C2.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2C2.125.00_0" to="B2C2.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2C2.125.00_0" to="B2C2.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="2" via=":B3_9_0" dir="l" state="m"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_10_0" dir="r" state="m"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_3" to="B3C3" fromLane="1" toLane="2" via=":B3_10_1" dir="r" state="m"/>
    <connection from=":B3_10" to="B3C3" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="2" via=":B3_11_0" dir="l" state="m"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" via=":B3_12_0" dir="r" state="m"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_7" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3B2.105.00_0" to="B3B2.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3B2.105.00_0" to="B3B2.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3B2.105.00_0" to="B3B2.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C0B0.125.00_0" to="C0B0.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0B0.125.00_0" to="C0B0.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0B0.125.00_0" to="C0B0.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C0C1.105.00_0" to="C0C1.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0C1.105.00_0" to="C0C1.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0C1.105.00_0" to="C0C1.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_9_0" dir="r" state="m"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="2" via=":C1_10_0" dir="l" state="m"/>
    <connection from=":C1_10" to="C1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="1" via=":C1_11_0" dir="r" state="m"/>
    <connection from=":C1_11" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_6" to="C1C0" fromLane="1" toLane="2" via=":C1_11_1" dir="r" state="m"/>
    <connection from=":C1_11" to="C1C0" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="2" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1B1.125.00_0" to="C1B1.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1B1.125.00_0" to="C1B1.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1B1.125.00_0" to="C1B1.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C1C2.105.00_0" to="C1C2.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1C2.105.00_0" to="C1C2.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1C2.105.00_0" to="C1C2.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_9_0" dir="r" state="m"/>
    <connection from=":C2_9" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="2" via=":C2_10_0" dir="l" state="m"/>
    <connection from=":C2_10" to="C2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="1" via=":C2_11_0" dir="r" state="m"/>
    <connection from=":C2_11" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_6" to="C2C1" fromLane="1" toLane="2" via=":C2_11_1" dir="r" state="m"/>
    <connection from=":C2_11" to="C2C1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":C2_8" to="C2C3" fromLane="0" toLane="2" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2B2.125.00_0" to="C2B2.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2B2.125.00_0" to="C2B2.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2B2.125.00_0" to="C2B2.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C2C1.105.00_0" to="C2C1.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2C1.105.00_0" to="C2C1.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2C1.105.00_0" to="C2C1.105.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="1" via=":C3_4_0" dir="r" state="m"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_2" to="C3C2" fromLane="1" toLane="2" via=":C3_4_1" dir="r" state="m"/>
    <connection from=":C3_4" to="C3C2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":C3B3.125.00_0" to="C3B3.125.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3B3.125.00_0" to="C3B3.125.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3B3.125.00_0" to="C3B3.125.00" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C3C2.105.00_0" to="C3C2.105.00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3C2.105.00_0" to="C3C2.105.00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3C2.105.00_0" to="C3C2.105.00" fromLane="2" toLane="3" dir="s" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c1" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w2" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0A1.105.00_w0" to="A0A1.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A0A1.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.125.00_w0" to="A0B0.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":A0B0.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="11" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1.105.00" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="9" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1.125.00" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="10" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1.105.00" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A2.105.00_w0" to="A1A2.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A1A2.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.125.00_w0" to="A1B1.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":A1B1.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="11" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2.105.00" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="9" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2.125.00" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="10" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2.105.00" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2A1.105.00_w0" to="A2A1.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A2A1.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2B2.125.00_w0" to="A2B2.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":A2B2.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w1" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3A2.105.00_w0" to="A3A2.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A3A2.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3B3.125.00_w0" to="A3B3.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":A3B3.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="11" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0.105.00" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="9" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0.125.00" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="10" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0.125.00" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0B1.105.00_w0" to="B0B1.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B0B1.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="19" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1.105.00" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="16" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1.125.00" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="17" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1.105.00" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="18" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1.125.00" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.125.00_w0" to="B1A1.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":B1A1.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B0.105.00_w0" to="B1B0.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B1B0.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B2.105.00_w0" to="B1B2.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B1B2.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1C1.125.00_w0" to="B1C1.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":B1C1.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="19" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2.105.00" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="16" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2.125.00" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="17" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2.105.00" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="18" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2.125.00" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2A2.125.00_w0" to="B2A2.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":B2A2.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B1.105.00_w0" to="B2B1.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B2B1.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B3.105.00_w0" to="B2B3.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B2B3.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2C2.125.00_w0" to="B2C2.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":B2C2.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="11" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3.125.00" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="9" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3.105.00" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="10" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3.125.00" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3B2.105.00_w0" to="B3B2.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B3B2.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0B0.125.00_w0" to="C0B0.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":C0B0.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0C1.105.00_w0" to="C0C1.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C0C1.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="11" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1.105.00" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="9" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1.105.00" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="10" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1.125.00" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1B1.125.00_w0" to="C1B1.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":C1B1.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C2.105.00_w0" to="C1C2.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C1C2.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="11" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2.105.00" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="9" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2.105.00" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="10" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2.125.00" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2B2.125.00_w0" to="C2B2.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":C2B2.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C1.105.00_w0" to="C2C1.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C2C1.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3B3.125.00_w0" to="C3B3.125.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":C3B3.125.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3C2.105.00_w0" to="C3C2.105.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C3C2.105.00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
