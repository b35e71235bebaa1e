<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T04:36:03.116503+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.length value="150"/>
        <grid.x-number value="4"/>
        <grid.y-number value="4"/>
    </grid_network>

    <output>
        <output-file value="grid_tls.net.xml"/>
    </output>

    <processing>
        <turn-lanes value="1"/>
        <turn-lanes.length value="40"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
        <tls.left-green.time value="8"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <random_number>
        <seed value="1"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="1.75,1.75" convBoundary="0.00,0.00,453.50,453.50" origBoundary="0.00,0.00,450.00,450.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="10.46" length="24.92" width="3.50" shape="-5.25,10.50 -4.28,3.74 -1.39,-1.09 3.44,-3.98 10.20,-4.95"/>
        <lane id=":A0_0_1" index="1" speed="9.26" length="19.27" width="3.50" shape="-1.75,10.50 -1.00,5.27 1.24,1.54 4.97,-0.70 10.20,-1.45"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="10.20,8.75 9.43,8.86 8.89,9.19 8.56,9.73 8.45,10.50"/>
        <lane id=":A0_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="10.20,5.25 7.90,5.58 6.26,6.56 5.28,8.20 4.95,10.50"/>
    </edge>
    <edge id=":A0A1.110.00_0" function="internal">
        <lane id=":A0A1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="8.45,107.75 8.75,115.75"/>
        <lane id=":A0A1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="4.95,107.75 5.25,115.75"/>
        <lane id=":A0A1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="4.95,107.75 4.45,110.21 3.35,111.75 2.25,113.29 1.75,115.75"/>
    </edge>
    <edge id=":A0B0.110.00_0" function="internal">
        <lane id=":A0B0.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="107.75,-4.95 115.75,-5.25"/>
        <lane id=":A0B0.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="107.75,-1.45 115.75,-1.75"/>
        <lane id=":A0B0.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="107.75,-1.45 110.21,-0.95 111.75,0.15 113.29,1.25 115.75,1.75"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="25.20" width="3.50" shape="-5.25,164.50 -5.25,139.30"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="25.20" width="3.50" shape="-1.75,164.50 -1.75,139.30"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="10.11" length="2.92" width="3.50" shape="1.75,164.50 2.08,161.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="10.11" length="20.28" width="3.50" shape="2.08,161.60 2.55,157.52 4.94,152.54 8.92,149.55 14.50,148.55"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.69" length="9.52" width="3.50" shape="14.50,158.75 11.85,159.11 9.96,160.19 8.83,161.98 8.45,164.50"/>
        <lane id=":A1_3_1" index="1" speed="8.28" length="15.16" width="3.50" shape="14.50,155.25 10.32,155.83 7.34,157.56 5.55,160.45 4.95,164.50"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="10.12" length="23.22" width="3.50" shape="14.50,151.75 7.39,150.97 2.31,148.64 -0.73,144.75 -1.75,139.30"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="8.75,139.30 9.11,141.82 10.19,143.61 11.98,144.69 14.50,145.05"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="25.45" width="3.50" shape="5.25,139.30 5.75,147.19 6.85,152.91 7.95,158.13 8.45,164.50"/>
        <lane id=":A1_7_1" index="1" speed="13.89" length="25.45" width="3.50" shape="1.75,139.30 2.25,147.19 3.35,152.91 4.45,158.13 4.95,164.50"/>
    </edge>
    <edge id=":A1A2.110.00_0" function="internal">
        <lane id=":A1A2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="8.45,257.75 8.75,265.75"/>
        <lane id=":A1A2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="4.95,257.75 5.25,265.75"/>
        <lane id=":A1A2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="4.95,257.75 4.45,260.21 3.35,261.75 2.25,263.29 1.75,265.75"/>
    </edge>
    <edge id=":A1B1.110.00_0" function="internal">
        <lane id=":A1B1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="107.75,145.05 115.75,144.75"/>
        <lane id=":A1B1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="107.75,148.55 115.75,148.25"/>
        <lane id=":A1B1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="107.75,148.55 110.21,149.05 111.75,150.15 113.29,151.25 115.75,151.75"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="25.20" width="3.50" shape="-5.25,314.50 -4.95,289.30"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="25.20" width="3.50" shape="-1.75,314.50 -1.45,289.30"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="10.11" length="4.32" width="3.50" shape="1.75,314.50 2.24,310.21"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="10.11" length="18.88" width="3.50" shape="2.24,310.21 2.55,307.52 4.94,302.54 8.92,299.55 14.50,298.55"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="14.50,308.75 11.98,309.11 10.19,310.19 9.11,311.98 8.75,314.50"/>
        <lane id=":A2_3_1" index="1" speed="8.22" length="14.92" width="3.50" shape="14.50,305.25 10.45,305.83 7.56,307.56 5.83,310.45 5.25,314.50"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="10.07" length="22.97" width="3.50" shape="14.50,301.75 7.52,300.97 2.54,298.64 -0.45,294.75 -1.45,289.30"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="8.75,289.30 9.11,291.82 10.19,293.61 11.98,294.69 14.50,295.05"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="25.50" width="3.50" shape="5.25,289.30 5.80,297.20 7.00,302.92 8.20,308.13 8.75,314.50"/>
        <lane id=":A2_7_1" index="1" speed="13.89" length="25.50" width="3.50" shape="1.75,289.30 2.30,297.20 3.50,302.92 4.70,308.13 5.25,314.50"/>
    </edge>
    <edge id=":A2A1.110.00_0" function="internal">
        <lane id=":A2A1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="-4.95,195.75 -5.25,187.75"/>
        <lane id=":A2A1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="-1.45,195.75 -1.75,187.75"/>
        <lane id=":A2A1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="-1.45,195.75 -0.95,193.29 0.15,191.75 1.25,190.21 1.75,187.75"/>
    </edge>
    <edge id=":A2B2.110.00_0" function="internal">
        <lane id=":A2B2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="107.75,295.05 115.75,294.75"/>
        <lane id=":A2B2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="107.75,298.55 115.75,298.25"/>
        <lane id=":A2B2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="107.75,298.55 110.21,299.05 111.75,300.15 113.29,301.25 115.75,301.75"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="10.46" length="24.92" width="3.50" shape="10.50,458.75 3.74,457.78 -1.09,454.89 -3.98,450.06 -4.95,443.30"/>
        <lane id=":A3_0_1" index="1" speed="9.26" length="19.27" width="3.50" shape="10.50,455.25 5.27,454.50 1.54,452.26 -0.70,448.53 -1.45,443.30"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="8.75,443.30 8.86,444.07 9.19,444.61 9.73,444.94 10.50,445.05"/>
        <lane id=":A3_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="5.25,443.30 5.58,445.60 6.56,447.24 8.20,448.22 10.50,448.55"/>
    </edge>
    <edge id=":A3A2.110.00_0" function="internal">
        <lane id=":A3A2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="-4.95,345.75 -5.25,337.75"/>
        <lane id=":A3A2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="-1.45,345.75 -1.75,337.75"/>
        <lane id=":A3A2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="-1.45,345.75 -0.95,343.29 0.15,341.75 1.25,340.21 1.75,337.75"/>
    </edge>
    <edge id=":A3B3.110.00_0" function="internal">
        <lane id=":A3B3.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="107.75,445.05 115.75,444.75"/>
        <lane id=":A3B3.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="107.75,448.55 115.75,448.25"/>
        <lane id=":A3B3.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="107.75,448.55 110.21,449.05 111.75,450.15 113.29,451.25 115.75,451.75"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="144.75,14.50 144.39,11.98 143.31,10.19 141.52,9.11 139.00,8.75"/>
        <lane id=":B0_0_1" index="1" speed="8.22" length="14.92" width="3.50" shape="148.25,14.50 147.67,10.45 145.94,7.56 143.05,5.83 139.00,5.25"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="10.07" length="22.97" width="3.50" shape="151.75,14.50 152.53,7.52 154.86,2.54 158.75,-0.45 164.20,-1.45"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="164.20,8.75 161.68,9.11 159.89,10.19 158.81,11.98 158.45,14.50"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="25.50" width="3.50" shape="164.20,5.25 156.30,5.80 150.58,7.00 145.37,8.20 139.00,8.75"/>
        <lane id=":B0_4_1" index="1" speed="13.89" length="25.50" width="3.50" shape="164.20,1.75 156.30,2.30 150.58,3.50 145.37,4.70 139.00,5.25"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="13.89" length="25.20" width="3.50" shape="139.00,-5.25 164.20,-4.95"/>
        <lane id=":B0_6_1" index="1" speed="13.89" length="25.20" width="3.50" shape="139.00,-1.75 164.20,-1.45"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="10.11" length="4.32" width="3.50" shape="139.00,1.75 143.29,2.24"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="10.11" length="18.88" width="3.50" shape="143.29,2.24 145.98,2.55 150.96,4.94 153.95,8.92 154.95,14.50"/>
    </edge>
    <edge id=":B0B1.110.00_0" function="internal">
        <lane id=":B0B1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="158.45,107.75 158.75,115.75"/>
        <lane id=":B0B1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="154.95,107.75 155.25,115.75"/>
        <lane id=":B0B1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="154.95,107.75 154.45,110.21 153.35,111.75 152.25,113.29 151.75,115.75"/>
    </edge>
    <edge id=":B0C0.110.00_0" function="internal">
        <lane id=":B0C0.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="257.75,-4.95 265.75,-5.25"/>
        <lane id=":B0C0.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="257.75,-1.45 265.75,-1.75"/>
        <lane id=":B0C0.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="257.75,-1.45 260.21,-0.95 261.75,0.15 263.29,1.25 265.75,1.75"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.69" length="9.52" width="3.50" shape="144.75,164.50 144.39,161.85 143.31,159.96 141.52,158.83 139.00,158.45"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="25.50" width="3.50" shape="144.75,164.50 145.05,139.00"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="25.50" width="3.50" shape="148.25,164.50 148.55,139.00"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="10.11" length="5.45" width="3.50" shape="151.75,164.50 152.37,159.09"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="10.11" length="17.75" width="3.50" shape="152.37,159.09 152.55,157.52 154.94,152.54 158.92,149.55 164.50,148.55"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.69" length="9.52" width="3.50" shape="164.50,158.75 161.85,159.11 159.96,160.19 158.83,161.98 158.45,164.50"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="25.50" width="3.50" shape="164.50,158.75 139.00,158.45"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="25.50" width="3.50" shape="164.50,155.25 139.00,154.95"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="10.11" length="5.45" width="3.50" shape="164.50,151.75 159.09,151.13"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="10.11" length="17.75" width="3.50" shape="159.09,151.13 157.52,150.95 152.54,148.56 149.55,144.58 148.55,139.00"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.69" length="9.52" width="3.50" shape="158.75,139.00 159.11,141.65 160.19,143.54 161.98,144.67 164.50,145.05"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="25.50" width="3.50" shape="158.75,139.00 158.45,164.50"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="25.50" width="3.50" shape="155.25,139.00 154.95,164.50"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="10.11" length="5.45" width="3.50" shape="151.75,139.00 151.13,144.41"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="10.11" length="17.75" width="3.50" shape="151.13,144.41 150.95,145.98 148.56,150.96 144.58,153.95 139.00,154.95"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.69" length="9.52" width="3.50" shape="139.00,144.75 141.65,144.39 143.54,143.31 144.67,141.52 145.05,139.00"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="25.50" width="3.50" shape="139.00,144.75 164.50,145.05"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="25.50" width="3.50" shape="139.00,148.25 164.50,148.55"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="10.11" length="5.45" width="3.50" shape="139.00,151.75 144.41,152.37"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="10.11" length="17.75" width="3.50" shape="144.41,152.37 145.98,152.55 150.96,154.94 153.95,158.92 154.95,164.50"/>
    </edge>
    <edge id=":B1A1.110.00_0" function="internal">
        <lane id=":B1A1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="45.75,158.45 37.75,158.75"/>
        <lane id=":B1A1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="45.75,154.95 37.75,155.25"/>
        <lane id=":B1A1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="45.75,154.95 43.29,154.45 41.75,153.35 40.21,152.25 37.75,151.75"/>
    </edge>
    <edge id=":B1B0.110.00_0" function="internal">
        <lane id=":B1B0.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="145.05,45.75 144.75,37.75"/>
        <lane id=":B1B0.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="148.55,45.75 148.25,37.75"/>
        <lane id=":B1B0.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="148.55,45.75 149.05,43.29 150.15,41.75 151.25,40.21 151.75,37.75"/>
    </edge>
    <edge id=":B1B2.110.00_0" function="internal">
        <lane id=":B1B2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="158.45,257.75 158.75,265.75"/>
        <lane id=":B1B2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="154.95,257.75 155.25,265.75"/>
        <lane id=":B1B2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="154.95,257.75 154.45,260.21 153.35,261.75 152.25,263.29 151.75,265.75"/>
    </edge>
    <edge id=":B1C1.110.00_0" function="internal">
        <lane id=":B1C1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="257.75,145.05 265.75,144.75"/>
        <lane id=":B1C1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="257.75,148.55 265.75,148.25"/>
        <lane id=":B1C1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="257.75,148.55 260.21,149.05 261.75,150.15 263.29,151.25 265.75,151.75"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.69" length="9.52" width="3.50" shape="144.75,314.50 144.39,311.85 143.31,309.96 141.52,308.83 139.00,308.45"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="25.50" width="3.50" shape="144.75,314.50 145.05,289.00"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="25.50" width="3.50" shape="148.25,314.50 148.55,289.00"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="10.11" length="5.45" width="3.50" shape="151.75,314.50 152.37,309.09"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="10.11" length="17.75" width="3.50" shape="152.37,309.09 152.55,307.52 154.94,302.54 158.92,299.55 164.50,298.55"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.69" length="9.52" width="3.50" shape="164.50,308.75 161.85,309.11 159.96,310.19 158.83,311.98 158.45,314.50"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="25.50" width="3.50" shape="164.50,308.75 139.00,308.45"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="25.50" width="3.50" shape="164.50,305.25 139.00,304.95"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="10.11" length="5.45" width="3.50" shape="164.50,301.75 159.09,301.13"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="10.11" length="17.75" width="3.50" shape="159.09,301.13 157.52,300.95 152.54,298.56 149.55,294.58 148.55,289.00"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.69" length="9.52" width="3.50" shape="158.75,289.00 159.11,291.65 160.19,293.54 161.98,294.67 164.50,295.05"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="25.50" width="3.50" shape="158.75,289.00 158.45,314.50"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="25.50" width="3.50" shape="155.25,289.00 154.95,314.50"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="10.11" length="5.45" width="3.50" shape="151.75,289.00 151.13,294.41"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="10.11" length="17.75" width="3.50" shape="151.13,294.41 150.95,295.98 148.56,300.96 144.58,303.95 139.00,304.95"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.69" length="9.52" width="3.50" shape="139.00,294.75 141.65,294.39 143.54,293.31 144.67,291.52 145.05,289.00"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="25.50" width="3.50" shape="139.00,294.75 164.50,295.05"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="25.50" width="3.50" shape="139.00,298.25 164.50,298.55"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="10.11" length="5.45" width="3.50" shape="139.00,301.75 144.41,302.37"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="10.11" length="17.75" width="3.50" shape="144.41,302.37 145.98,302.55 150.96,304.94 153.95,308.92 154.95,314.50"/>
    </edge>
    <edge id=":B2A2.110.00_0" function="internal">
        <lane id=":B2A2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="45.75,308.45 37.75,308.75"/>
        <lane id=":B2A2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="45.75,304.95 37.75,305.25"/>
        <lane id=":B2A2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="45.75,304.95 43.29,304.45 41.75,303.35 40.21,302.25 37.75,301.75"/>
    </edge>
    <edge id=":B2B1.110.00_0" function="internal">
        <lane id=":B2B1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="145.05,195.75 144.75,187.75"/>
        <lane id=":B2B1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="148.55,195.75 148.25,187.75"/>
        <lane id=":B2B1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="148.55,195.75 149.05,193.29 150.15,191.75 151.25,190.21 151.75,187.75"/>
    </edge>
    <edge id=":B2B3.110.00_0" function="internal">
        <lane id=":B2B3.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="158.45,407.75 158.75,415.75"/>
        <lane id=":B2B3.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="154.95,407.75 155.25,415.75"/>
        <lane id=":B2B3.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="154.95,407.75 154.45,410.21 153.35,411.75 152.25,413.29 151.75,415.75"/>
    </edge>
    <edge id=":B2C2.110.00_0" function="internal">
        <lane id=":B2C2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="257.75,295.05 265.75,294.75"/>
        <lane id=":B2C2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="257.75,298.55 265.75,298.25"/>
        <lane id=":B2C2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="257.75,298.55 260.21,299.05 261.75,300.15 263.29,301.25 265.75,301.75"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="13.89" length="25.20" width="3.50" shape="164.50,458.75 139.30,458.75"/>
        <lane id=":B3_0_1" index="1" speed="13.89" length="25.20" width="3.50" shape="164.50,455.25 139.30,455.25"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="10.11" length="2.92" width="3.50" shape="164.50,451.75 161.60,451.42"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="10.11" length="20.28" width="3.50" shape="161.60,451.42 157.52,450.95 152.54,448.56 149.55,444.58 148.55,439.00"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.69" length="9.52" width="3.50" shape="158.75,439.00 159.11,441.65 160.19,443.54 161.98,444.67 164.50,445.05"/>
        <lane id=":B3_3_1" index="1" speed="8.28" length="15.16" width="3.50" shape="155.25,439.00 155.83,443.18 157.56,446.16 160.45,447.95 164.50,448.55"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="10.12" length="23.22" width="3.50" shape="151.75,439.00 150.97,446.11 148.64,451.19 144.75,454.23 139.30,455.25"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="139.30,444.75 141.82,444.39 143.61,443.31 144.69,441.52 145.05,439.00"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="13.89" length="25.45" width="3.50" shape="139.30,448.25 147.19,447.75 152.91,446.65 158.13,445.55 164.50,445.05"/>
        <lane id=":B3_7_1" index="1" speed="13.89" length="25.45" width="3.50" shape="139.30,451.75 147.19,451.25 152.91,450.15 158.13,449.05 164.50,448.55"/>
    </edge>
    <edge id=":B3B2.110.00_0" function="internal">
        <lane id=":B3B2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="145.05,345.75 144.75,337.75"/>
        <lane id=":B3B2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="148.55,345.75 148.25,337.75"/>
        <lane id=":B3B2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="148.55,345.75 149.05,343.29 150.15,341.75 151.25,340.21 151.75,337.75"/>
    </edge>
    <edge id=":B3C3.110.00_0" function="internal">
        <lane id=":B3C3.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="257.75,445.05 265.75,444.75"/>
        <lane id=":B3C3.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="257.75,448.55 265.75,448.25"/>
        <lane id=":B3C3.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="257.75,448.55 260.21,449.05 261.75,450.15 263.29,451.25 265.75,451.75"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.69" length="9.52" width="3.50" shape="294.75,14.50 294.39,11.85 293.31,9.96 291.52,8.83 289.00,8.45"/>
        <lane id=":C0_0_1" index="1" speed="8.28" length="15.16" width="3.50" shape="298.25,14.50 297.67,10.32 295.94,7.34 293.05,5.55 289.00,4.95"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="10.12" length="23.22" width="3.50" shape="301.75,14.50 302.53,7.39 304.86,2.31 308.75,-0.73 314.20,-1.75"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="314.20,8.75 311.68,9.11 309.89,10.19 308.81,11.98 308.45,14.50"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="25.45" width="3.50" shape="314.20,5.25 306.31,5.75 300.59,6.85 295.37,7.95 289.00,8.45"/>
        <lane id=":C0_4_1" index="1" speed="13.89" length="25.45" width="3.50" shape="314.20,1.75 306.31,2.25 300.59,3.35 295.37,4.45 289.00,4.95"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="13.89" length="25.20" width="3.50" shape="289.00,-5.25 314.20,-5.25"/>
        <lane id=":C0_6_1" index="1" speed="13.89" length="25.20" width="3.50" shape="289.00,-1.75 314.20,-1.75"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="10.11" length="2.92" width="3.50" shape="289.00,1.75 291.90,2.08"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="10.11" length="20.28" width="3.50" shape="291.90,2.08 295.98,2.55 300.96,4.94 303.95,8.92 304.95,14.50"/>
    </edge>
    <edge id=":C0B0.110.00_0" function="internal">
        <lane id=":C0B0.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="195.75,8.45 187.75,8.75"/>
        <lane id=":C0B0.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="195.75,4.95 187.75,5.25"/>
        <lane id=":C0B0.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="195.75,4.95 193.29,4.45 191.75,3.35 190.21,2.25 187.75,1.75"/>
    </edge>
    <edge id=":C0C1.110.00_0" function="internal">
        <lane id=":C0C1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="308.45,107.75 308.75,115.75"/>
        <lane id=":C0C1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="304.95,107.75 305.25,115.75"/>
        <lane id=":C0C1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="304.95,107.75 304.45,110.21 303.35,111.75 302.25,113.29 301.75,115.75"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.69" length="9.52" width="3.50" shape="294.75,164.50 294.39,161.85 293.31,159.96 291.52,158.83 289.00,158.45"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="25.50" width="3.50" shape="294.75,164.50 295.05,139.00"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="25.50" width="3.50" shape="298.25,164.50 298.55,139.00"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="10.11" length="5.45" width="3.50" shape="301.75,164.50 302.37,159.09"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="10.11" length="17.75" width="3.50" shape="302.37,159.09 302.55,157.52 304.94,152.54 308.92,149.55 314.50,148.55"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.69" length="9.52" width="3.50" shape="314.50,158.75 311.85,159.11 309.96,160.19 308.83,161.98 308.45,164.50"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="25.50" width="3.50" shape="314.50,158.75 289.00,158.45"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="25.50" width="3.50" shape="314.50,155.25 289.00,154.95"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="10.11" length="5.45" width="3.50" shape="314.50,151.75 309.09,151.13"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="10.11" length="17.75" width="3.50" shape="309.09,151.13 307.52,150.95 302.54,148.56 299.55,144.58 298.55,139.00"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.69" length="9.52" width="3.50" shape="308.75,139.00 309.11,141.65 310.19,143.54 311.98,144.67 314.50,145.05"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="25.50" width="3.50" shape="308.75,139.00 308.45,164.50"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="25.50" width="3.50" shape="305.25,139.00 304.95,164.50"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="10.11" length="5.45" width="3.50" shape="301.75,139.00 301.13,144.41"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="10.11" length="17.75" width="3.50" shape="301.13,144.41 300.95,145.98 298.56,150.96 294.58,153.95 289.00,154.95"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.69" length="9.52" width="3.50" shape="289.00,144.75 291.65,144.39 293.54,143.31 294.67,141.52 295.05,139.00"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="25.50" width="3.50" shape="289.00,144.75 314.50,145.05"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="25.50" width="3.50" shape="289.00,148.25 314.50,148.55"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="10.11" length="5.45" width="3.50" shape="289.00,151.75 294.41,152.37"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="10.11" length="17.75" width="3.50" shape="294.41,152.37 295.98,152.55 300.96,154.94 303.95,158.92 304.95,164.50"/>
    </edge>
    <edge id=":C1B1.110.00_0" function="internal">
        <lane id=":C1B1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="195.75,158.45 187.75,158.75"/>
        <lane id=":C1B1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="195.75,154.95 187.75,155.25"/>
        <lane id=":C1B1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="195.75,154.95 193.29,154.45 191.75,153.35 190.21,152.25 187.75,151.75"/>
    </edge>
    <edge id=":C1C0.110.00_0" function="internal">
        <lane id=":C1C0.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="295.05,45.75 294.75,37.75"/>
        <lane id=":C1C0.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="298.55,45.75 298.25,37.75"/>
        <lane id=":C1C0.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="298.55,45.75 299.05,43.29 300.15,41.75 301.25,40.21 301.75,37.75"/>
    </edge>
    <edge id=":C1C2.110.00_0" function="internal">
        <lane id=":C1C2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="308.45,257.75 308.75,265.75"/>
        <lane id=":C1C2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="304.95,257.75 305.25,265.75"/>
        <lane id=":C1C2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="304.95,257.75 304.45,260.21 303.35,261.75 302.25,263.29 301.75,265.75"/>
    </edge>
    <edge id=":C1D1.110.00_0" function="internal">
        <lane id=":C1D1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="407.75,145.05 415.75,144.75"/>
        <lane id=":C1D1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="407.75,148.55 415.75,148.25"/>
        <lane id=":C1D1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="407.75,148.55 410.21,149.05 411.75,150.15 413.29,151.25 415.75,151.75"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.69" length="9.52" width="3.50" shape="294.75,314.50 294.39,311.85 293.31,309.96 291.52,308.83 289.00,308.45"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="25.50" width="3.50" shape="294.75,314.50 295.05,289.00"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="25.50" width="3.50" shape="298.25,314.50 298.55,289.00"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="10.11" length="5.45" width="3.50" shape="301.75,314.50 302.37,309.09"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="10.11" length="17.75" width="3.50" shape="302.37,309.09 302.55,307.52 304.94,302.54 308.92,299.55 314.50,298.55"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.69" length="9.52" width="3.50" shape="314.50,308.75 311.85,309.11 309.96,310.19 308.83,311.98 308.45,314.50"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="25.50" width="3.50" shape="314.50,308.75 289.00,308.45"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="25.50" width="3.50" shape="314.50,305.25 289.00,304.95"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="10.11" length="5.45" width="3.50" shape="314.50,301.75 309.09,301.13"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="10.11" length="17.75" width="3.50" shape="309.09,301.13 307.52,300.95 302.54,298.56 299.55,294.58 298.55,289.00"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.69" length="9.52" width="3.50" shape="308.75,289.00 309.11,291.65 310.19,293.54 311.98,294.67 314.50,295.05"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="25.50" width="3.50" shape="308.75,289.00 308.45,314.50"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="25.50" width="3.50" shape="305.25,289.00 304.95,314.50"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="10.11" length="5.45" width="3.50" shape="301.75,289.00 301.13,294.41"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="10.11" length="17.75" width="3.50" shape="301.13,294.41 300.95,295.98 298.56,300.96 294.58,303.95 289.00,304.95"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.69" length="9.52" width="3.50" shape="289.00,294.75 291.65,294.39 293.54,293.31 294.67,291.52 295.05,289.00"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="25.50" width="3.50" shape="289.00,294.75 314.50,295.05"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="25.50" width="3.50" shape="289.00,298.25 314.50,298.55"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="10.11" length="5.45" width="3.50" shape="289.00,301.75 294.41,302.37"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="10.11" length="17.75" width="3.50" shape="294.41,302.37 295.98,302.55 300.96,304.94 303.95,308.92 304.95,314.50"/>
    </edge>
    <edge id=":C2B2.110.00_0" function="internal">
        <lane id=":C2B2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="195.75,308.45 187.75,308.75"/>
        <lane id=":C2B2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="195.75,304.95 187.75,305.25"/>
        <lane id=":C2B2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="195.75,304.95 193.29,304.45 191.75,303.35 190.21,302.25 187.75,301.75"/>
    </edge>
    <edge id=":C2C1.110.00_0" function="internal">
        <lane id=":C2C1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="295.05,195.75 294.75,187.75"/>
        <lane id=":C2C1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="298.55,195.75 298.25,187.75"/>
        <lane id=":C2C1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="298.55,195.75 299.05,193.29 300.15,191.75 301.25,190.21 301.75,187.75"/>
    </edge>
    <edge id=":C2C3.110.00_0" function="internal">
        <lane id=":C2C3.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="308.45,407.75 308.75,415.75"/>
        <lane id=":C2C3.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="304.95,407.75 305.25,415.75"/>
        <lane id=":C2C3.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="304.95,407.75 304.45,410.21 303.35,411.75 302.25,413.29 301.75,415.75"/>
    </edge>
    <edge id=":C2D2.110.00_0" function="internal">
        <lane id=":C2D2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="407.75,295.05 415.75,294.75"/>
        <lane id=":C2D2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="407.75,298.55 415.75,298.25"/>
        <lane id=":C2D2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="407.75,298.55 410.21,299.05 411.75,300.15 413.29,301.25 415.75,301.75"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="13.89" length="25.20" width="3.50" shape="314.50,458.75 289.30,458.45"/>
        <lane id=":C3_0_1" index="1" speed="13.89" length="25.20" width="3.50" shape="314.50,455.25 289.30,454.95"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="10.11" length="4.32" width="3.50" shape="314.50,451.75 310.21,451.26"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="10.11" length="18.88" width="3.50" shape="310.21,451.26 307.52,450.95 302.54,448.56 299.55,444.58 298.55,439.00"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="308.75,439.00 309.11,441.52 310.19,443.31 311.98,444.39 314.50,444.75"/>
        <lane id=":C3_3_1" index="1" speed="8.22" length="14.92" width="3.50" shape="305.25,439.00 305.83,443.05 307.56,445.94 310.45,447.67 314.50,448.25"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="10.07" length="22.97" width="3.50" shape="301.75,439.00 300.97,445.98 298.64,450.96 294.75,453.95 289.30,454.95"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="289.30,444.75 291.82,444.39 293.61,443.31 294.69,441.52 295.05,439.00"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="13.89" length="25.50" width="3.50" shape="289.30,448.25 297.20,447.70 302.92,446.50 308.13,445.30 314.50,444.75"/>
        <lane id=":C3_7_1" index="1" speed="13.89" length="25.50" width="3.50" shape="289.30,451.75 297.20,451.20 302.92,450.00 308.13,448.80 314.50,448.25"/>
    </edge>
    <edge id=":C3B3.110.00_0" function="internal">
        <lane id=":C3B3.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="195.75,458.45 187.75,458.75"/>
        <lane id=":C3B3.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="195.75,454.95 187.75,455.25"/>
        <lane id=":C3B3.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="195.75,454.95 193.29,454.45 191.75,453.35 190.21,452.25 187.75,451.75"/>
    </edge>
    <edge id=":C3C2.110.00_0" function="internal">
        <lane id=":C3C2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="295.05,345.75 294.75,337.75"/>
        <lane id=":C3C2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="298.55,345.75 298.25,337.75"/>
        <lane id=":C3C2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="298.55,345.75 299.05,343.29 300.15,341.75 301.25,340.21 301.75,337.75"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="444.75,10.20 444.64,9.43 444.31,8.89 443.77,8.56 443.00,8.45"/>
        <lane id=":D0_0_1" index="1" speed="6.36" length="8.47" width="3.50" shape="448.25,10.20 447.92,7.90 446.94,6.26 445.30,5.28 443.00,4.95"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="10.46" length="24.92" width="3.50" shape="443.00,-5.25 449.76,-4.28 454.59,-1.39 457.48,3.44 458.45,10.20"/>
        <lane id=":D0_2_1" index="1" speed="9.26" length="19.27" width="3.50" shape="443.00,-1.75 448.23,-1.00 451.96,1.24 454.20,4.97 454.95,10.20"/>
    </edge>
    <edge id=":D0C0.110.00_0" function="internal">
        <lane id=":D0C0.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="345.75,8.45 337.75,8.75"/>
        <lane id=":D0C0.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="345.75,4.95 337.75,5.25"/>
        <lane id=":D0C0.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="345.75,4.95 343.29,4.45 341.75,3.35 340.21,2.25 337.75,1.75"/>
    </edge>
    <edge id=":D0D1.110.00_0" function="internal">
        <lane id=":D0D1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="458.45,107.75 458.75,115.75"/>
        <lane id=":D0D1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="454.95,107.75 455.25,115.75"/>
        <lane id=":D0D1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="454.95,107.75 454.45,110.21 453.35,111.75 452.25,113.29 451.75,115.75"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="444.75,164.20 444.39,161.68 443.31,159.89 441.52,158.81 439.00,158.45"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="25.50" width="3.50" shape="448.25,164.20 447.70,156.30 446.50,150.58 445.30,145.37 444.75,139.00"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="25.50" width="3.50" shape="451.75,164.20 451.20,156.30 450.00,150.58 448.80,145.37 448.25,139.00"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="13.89" length="25.20" width="3.50" shape="458.75,139.00 458.45,164.20"/>
        <lane id=":D1_3_1" index="1" speed="13.89" length="25.20" width="3.50" shape="455.25,139.00 454.95,164.20"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="10.11" length="4.32" width="3.50" shape="451.75,139.00 451.26,143.29"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="10.11" length="18.88" width="3.50" shape="451.26,143.29 450.95,145.98 448.56,150.96 444.58,153.95 439.00,154.95"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="439.00,144.75 441.52,144.39 443.31,143.31 444.39,141.52 444.75,139.00"/>
        <lane id=":D1_6_1" index="1" speed="8.22" length="14.92" width="3.50" shape="439.00,148.25 443.05,147.67 445.94,145.94 447.67,143.05 448.25,139.00"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="10.07" length="22.97" width="3.50" shape="439.00,151.75 445.98,152.53 450.96,154.86 453.95,158.75 454.95,164.20"/>
    </edge>
    <edge id=":D1C1.110.00_0" function="internal">
        <lane id=":D1C1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="345.75,158.45 337.75,158.75"/>
        <lane id=":D1C1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="345.75,154.95 337.75,155.25"/>
        <lane id=":D1C1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="345.75,154.95 343.29,154.45 341.75,153.35 340.21,152.25 337.75,151.75"/>
    </edge>
    <edge id=":D1D2.110.00_0" function="internal">
        <lane id=":D1D2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="458.45,257.75 458.75,265.75"/>
        <lane id=":D1D2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="454.95,257.75 455.25,265.75"/>
        <lane id=":D1D2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="454.95,257.75 454.45,260.21 453.35,261.75 452.25,263.29 451.75,265.75"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="444.75,314.20 444.39,311.68 443.31,309.89 441.52,308.81 439.00,308.45"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="25.45" width="3.50" shape="448.25,314.20 447.75,306.31 446.65,300.59 445.55,295.37 445.05,289.00"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="25.45" width="3.50" shape="451.75,314.20 451.25,306.31 450.15,300.59 449.05,295.37 448.55,289.00"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="13.89" length="25.20" width="3.50" shape="458.75,289.00 458.75,314.20"/>
        <lane id=":D2_3_1" index="1" speed="13.89" length="25.20" width="3.50" shape="455.25,289.00 455.25,314.20"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="10.11" length="2.92" width="3.50" shape="451.75,289.00 451.42,291.90"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="10.11" length="20.28" width="3.50" shape="451.42,291.90 450.95,295.98 448.56,300.96 444.58,303.95 439.00,304.95"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.69" length="9.52" width="3.50" shape="439.00,294.75 441.65,294.39 443.54,293.31 444.67,291.52 445.05,289.00"/>
        <lane id=":D2_6_1" index="1" speed="8.28" length="15.16" width="3.50" shape="439.00,298.25 443.18,297.67 446.16,295.94 447.95,293.05 448.55,289.00"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="10.12" length="23.22" width="3.50" shape="439.00,301.75 446.11,302.53 451.19,304.86 454.23,308.75 455.25,314.20"/>
    </edge>
    <edge id=":D2C2.110.00_0" function="internal">
        <lane id=":D2C2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="345.75,308.45 337.75,308.75"/>
        <lane id=":D2C2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="345.75,304.95 337.75,305.25"/>
        <lane id=":D2C2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="345.75,304.95 343.29,304.45 341.75,303.35 340.21,302.25 337.75,301.75"/>
    </edge>
    <edge id=":D2D1.110.00_0" function="internal">
        <lane id=":D2D1.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="445.05,195.75 444.75,187.75"/>
        <lane id=":D2D1.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="448.55,195.75 448.25,187.75"/>
        <lane id=":D2D1.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="448.55,195.75 449.05,193.29 450.15,191.75 451.25,190.21 451.75,187.75"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="10.46" length="24.92" width="3.50" shape="458.75,443.00 457.78,449.76 454.89,454.59 450.06,457.48 443.30,458.45"/>
        <lane id=":D3_0_1" index="1" speed="9.26" length="19.27" width="3.50" shape="455.25,443.00 454.50,448.23 452.26,451.96 448.53,454.20 443.30,454.95"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="443.30,444.75 444.07,444.64 444.61,444.31 444.94,443.77 445.05,443.00"/>
        <lane id=":D3_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="443.30,448.25 445.60,447.92 447.24,446.94 448.22,445.30 448.55,443.00"/>
    </edge>
    <edge id=":D3C3.110.00_0" function="internal">
        <lane id=":D3C3.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="345.75,458.45 337.75,458.75"/>
        <lane id=":D3C3.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="345.75,454.95 337.75,455.25"/>
        <lane id=":D3C3.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="345.75,454.95 343.29,454.45 341.75,453.35 340.21,452.25 337.75,451.75"/>
    </edge>
    <edge id=":D3D2.110.00_0" function="internal">
        <lane id=":D3D2.110.00_0_0" index="0" speed="13.89" length="8.27" width="3.50" shape="445.05,345.75 444.75,337.75"/>
        <lane id=":D3D2.110.00_0_1" index="1" speed="13.89" length="8.27" width="3.50" shape="448.55,345.75 448.25,337.75"/>
        <lane id=":D3D2.110.00_0_2" index="2" speed="13.89" length="8.27" width="3.50" shape="448.55,345.75 449.05,343.29 450.15,341.75 451.25,340.21 451.75,337.75"/>
    </edge>

    <edge id="A0A1" from="A0" to="A0A1.110.00" priority="-1" shape="3.20,1.75 3.20,111.75">
        <lane id="A0A1_0" index="0" speed="13.89" length="97.25" width="3.50" shape="8.45,10.50 8.45,107.75"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="97.25" width="3.50" shape="4.95,10.50 4.95,107.75"/>
    </edge>
    <edge id="A0A1.110.00" from="A0A1.110.00" to="A1" priority="-1" shape="0.00,111.75 0.00,151.75">
        <lane id="A0A1.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="8.75,115.75 8.75,139.30"/>
        <lane id="A0A1.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="5.25,115.75 5.25,139.30"/>
        <lane id="A0A1.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="1.75,115.75 1.75,139.30"/>
    </edge>
    <edge id="A0B0" from="A0" to="A0B0.110.00" priority="-1" shape="1.75,0.30 111.75,0.30">
        <lane id="A0B0_0" index="0" speed="13.89" length="97.55" width="3.50" shape="10.20,-4.95 107.75,-4.95"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="97.55" width="3.50" shape="10.20,-1.45 107.75,-1.45"/>
    </edge>
    <edge id="A0B0.110.00" from="A0B0.110.00" to="B0" priority="-1" shape="111.75,3.50 151.75,3.50">
        <lane id="A0B0.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="115.75,-5.25 139.00,-5.25"/>
        <lane id="A0B0.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="115.75,-1.75 139.00,-1.75"/>
        <lane id="A0B0.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="115.75,1.75 139.00,1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1" shape="0.00,151.75 0.00,1.75">
        <lane id="A1A0_0" index="0" speed="13.89" length="128.80" width="3.50" shape="-5.25,139.30 -5.25,10.50"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="128.80" width="3.50" shape="-1.75,139.30 -1.75,10.50"/>
    </edge>
    <edge id="A1A2" from="A1" to="A1A2.110.00" priority="-1" shape="3.20,151.75 3.20,261.75">
        <lane id="A1A2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="8.45,164.50 8.45,257.75"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="4.95,164.50 4.95,257.75"/>
    </edge>
    <edge id="A1A2.110.00" from="A1A2.110.00" to="A2" priority="-1" shape="0.00,261.75 0.00,301.75">
        <lane id="A1A2.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="8.75,265.75 8.75,289.30"/>
        <lane id="A1A2.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="5.25,265.75 5.25,289.30"/>
        <lane id="A1A2.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="1.75,265.75 1.75,289.30"/>
    </edge>
    <edge id="A1B1" from="A1" to="A1B1.110.00" priority="-1" shape="1.75,150.30 111.75,150.30">
        <lane id="A1B1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="14.50,145.05 107.75,145.05"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="14.50,148.55 107.75,148.55"/>
    </edge>
    <edge id="A1B1.110.00" from="A1B1.110.00" to="B1" priority="-1" shape="111.75,153.50 151.75,153.50">
        <lane id="A1B1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="115.75,144.75 139.00,144.75"/>
        <lane id="A1B1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="115.75,148.25 139.00,148.25"/>
        <lane id="A1B1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="115.75,151.75 139.00,151.75"/>
    </edge>
    <edge id="A2A1" from="A2" to="A2A1.110.00" priority="-1" shape="0.30,301.75 0.30,191.75">
        <lane id="A2A1_0" index="0" speed="13.89" length="93.55" width="3.50" shape="-4.95,289.30 -4.95,195.75"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="93.55" width="3.50" shape="-1.45,289.30 -1.45,195.75"/>
    </edge>
    <edge id="A2A1.110.00" from="A2A1.110.00" to="A1" priority="-1" shape="3.50,191.75 3.50,151.75">
        <lane id="A2A1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="-5.25,187.75 -5.25,164.50"/>
        <lane id="A2A1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="-1.75,187.75 -1.75,164.50"/>
        <lane id="A2A1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="1.75,187.75 1.75,164.50"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1" shape="3.50,301.75 3.50,451.75">
        <lane id="A2A3_0" index="0" speed="13.89" length="128.80" width="3.50" shape="8.75,314.50 8.75,443.30"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="128.80" width="3.50" shape="5.25,314.50 5.25,443.30"/>
    </edge>
    <edge id="A2B2" from="A2" to="A2B2.110.00" priority="-1" shape="1.75,300.30 111.75,300.30">
        <lane id="A2B2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="14.50,295.05 107.75,295.05"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="14.50,298.55 107.75,298.55"/>
    </edge>
    <edge id="A2B2.110.00" from="A2B2.110.00" to="B2" priority="-1" shape="111.75,303.50 151.75,303.50">
        <lane id="A2B2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="115.75,294.75 139.00,294.75"/>
        <lane id="A2B2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="115.75,298.25 139.00,298.25"/>
        <lane id="A2B2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="115.75,301.75 139.00,301.75"/>
    </edge>
    <edge id="A3A2" from="A3" to="A3A2.110.00" priority="-1" shape="0.30,451.75 0.30,341.75">
        <lane id="A3A2_0" index="0" speed="13.89" length="97.55" width="3.50" shape="-4.95,443.30 -4.95,345.75"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="97.55" width="3.50" shape="-1.45,443.30 -1.45,345.75"/>
    </edge>
    <edge id="A3A2.110.00" from="A3A2.110.00" to="A2" priority="-1" shape="3.50,341.75 3.50,301.75">
        <lane id="A3A2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="-5.25,337.75 -5.25,314.50"/>
        <lane id="A3A2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="-1.75,337.75 -1.75,314.50"/>
        <lane id="A3A2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="1.75,337.75 1.75,314.50"/>
    </edge>
    <edge id="A3B3" from="A3" to="A3B3.110.00" priority="-1" shape="1.75,450.30 111.75,450.30">
        <lane id="A3B3_0" index="0" speed="13.89" length="97.25" width="3.50" shape="10.50,445.05 107.75,445.05"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="97.25" width="3.50" shape="10.50,448.55 107.75,448.55"/>
    </edge>
    <edge id="A3B3.110.00" from="A3B3.110.00" to="B3" priority="-1" shape="111.75,453.50 151.75,453.50">
        <lane id="A3B3.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="115.75,444.75 139.30,444.75"/>
        <lane id="A3B3.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="115.75,448.25 139.30,448.25"/>
        <lane id="A3B3.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="115.75,451.75 139.30,451.75"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1" shape="151.75,3.50 1.75,3.50">
        <lane id="B0A0_0" index="0" speed="13.89" length="128.80" width="3.50" shape="139.00,8.75 10.20,8.75"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="128.80" width="3.50" shape="139.00,5.25 10.20,5.25"/>
    </edge>
    <edge id="B0B1" from="B0" to="B0B1.110.00" priority="-1" shape="153.20,1.75 153.20,111.75">
        <lane id="B0B1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="158.45,14.50 158.45,107.75"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="154.95,14.50 154.95,107.75"/>
    </edge>
    <edge id="B0B1.110.00" from="B0B1.110.00" to="B1" priority="-1" shape="150.00,111.75 150.00,151.75">
        <lane id="B0B1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="158.75,115.75 158.75,139.00"/>
        <lane id="B0B1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="155.25,115.75 155.25,139.00"/>
        <lane id="B0B1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="151.75,115.75 151.75,139.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="B0C0.110.00" priority="-1" shape="151.75,0.30 261.75,0.30">
        <lane id="B0C0_0" index="0" speed="13.89" length="93.55" width="3.50" shape="164.20,-4.95 257.75,-4.95"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="93.55" width="3.50" shape="164.20,-1.45 257.75,-1.45"/>
    </edge>
    <edge id="B0C0.110.00" from="B0C0.110.00" to="C0" priority="-1" shape="261.75,3.50 301.75,3.50">
        <lane id="B0C0.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="265.75,-5.25 289.00,-5.25"/>
        <lane id="B0C0.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="265.75,-1.75 289.00,-1.75"/>
        <lane id="B0C0.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="265.75,1.75 289.00,1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.110.00" priority="-1" shape="151.75,153.20 41.75,153.20">
        <lane id="B1A1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="139.00,158.45 45.75,158.45"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="139.00,154.95 45.75,154.95"/>
    </edge>
    <edge id="B1A1.110.00" from="B1A1.110.00" to="A1" priority="-1" shape="41.75,150.00 1.75,150.00">
        <lane id="B1A1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="37.75,158.75 14.50,158.75"/>
        <lane id="B1A1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="37.75,155.25 14.50,155.25"/>
        <lane id="B1A1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="37.75,151.75 14.50,151.75"/>
    </edge>
    <edge id="B1B0" from="B1" to="B1B0.110.00" priority="-1" shape="150.30,151.75 150.30,41.75">
        <lane id="B1B0_0" index="0" speed="13.89" length="93.25" width="3.50" shape="145.05,139.00 145.05,45.75"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="93.25" width="3.50" shape="148.55,139.00 148.55,45.75"/>
    </edge>
    <edge id="B1B0.110.00" from="B1B0.110.00" to="B0" priority="-1" shape="153.50,41.75 153.50,1.75">
        <lane id="B1B0.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="144.75,37.75 144.75,14.50"/>
        <lane id="B1B0.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="148.25,37.75 148.25,14.50"/>
        <lane id="B1B0.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="151.75,37.75 151.75,14.50"/>
    </edge>
    <edge id="B1B2" from="B1" to="B1B2.110.00" priority="-1" shape="153.20,151.75 153.20,261.75">
        <lane id="B1B2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="158.45,164.50 158.45,257.75"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="154.95,164.50 154.95,257.75"/>
    </edge>
    <edge id="B1B2.110.00" from="B1B2.110.00" to="B2" priority="-1" shape="150.00,261.75 150.00,301.75">
        <lane id="B1B2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="158.75,265.75 158.75,289.00"/>
        <lane id="B1B2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="155.25,265.75 155.25,289.00"/>
        <lane id="B1B2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="151.75,265.75 151.75,289.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="B1C1.110.00" priority="-1" shape="151.75,150.30 261.75,150.30">
        <lane id="B1C1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="164.50,145.05 257.75,145.05"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="164.50,148.55 257.75,148.55"/>
    </edge>
    <edge id="B1C1.110.00" from="B1C1.110.00" to="C1" priority="-1" shape="261.75,153.50 301.75,153.50">
        <lane id="B1C1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="265.75,144.75 289.00,144.75"/>
        <lane id="B1C1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="265.75,148.25 289.00,148.25"/>
        <lane id="B1C1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="265.75,151.75 289.00,151.75"/>
    </edge>
    <edge id="B2A2" from="B2" to="B2A2.110.00" priority="-1" shape="151.75,303.20 41.75,303.20">
        <lane id="B2A2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="139.00,308.45 45.75,308.45"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="139.00,304.95 45.75,304.95"/>
    </edge>
    <edge id="B2A2.110.00" from="B2A2.110.00" to="A2" priority="-1" shape="41.75,300.00 1.75,300.00">
        <lane id="B2A2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="37.75,308.75 14.50,308.75"/>
        <lane id="B2A2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="37.75,305.25 14.50,305.25"/>
        <lane id="B2A2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="37.75,301.75 14.50,301.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B2B1.110.00" priority="-1" shape="150.30,301.75 150.30,191.75">
        <lane id="B2B1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="145.05,289.00 145.05,195.75"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="148.55,289.00 148.55,195.75"/>
    </edge>
    <edge id="B2B1.110.00" from="B2B1.110.00" to="B1" priority="-1" shape="153.50,191.75 153.50,151.75">
        <lane id="B2B1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="144.75,187.75 144.75,164.50"/>
        <lane id="B2B1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="148.25,187.75 148.25,164.50"/>
        <lane id="B2B1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="151.75,187.75 151.75,164.50"/>
    </edge>
    <edge id="B2B3" from="B2" to="B2B3.110.00" priority="-1" shape="153.20,301.75 153.20,411.75">
        <lane id="B2B3_0" index="0" speed="13.89" length="93.25" width="3.50" shape="158.45,314.50 158.45,407.75"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="93.25" width="3.50" shape="154.95,314.50 154.95,407.75"/>
    </edge>
    <edge id="B2B3.110.00" from="B2B3.110.00" to="B3" priority="-1" shape="150.00,411.75 150.00,451.75">
        <lane id="B2B3.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="158.75,415.75 158.75,439.00"/>
        <lane id="B2B3.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="155.25,415.75 155.25,439.00"/>
        <lane id="B2B3.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="151.75,415.75 151.75,439.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="B2C2.110.00" priority="-1" shape="151.75,300.30 261.75,300.30">
        <lane id="B2C2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="164.50,295.05 257.75,295.05"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="164.50,298.55 257.75,298.55"/>
    </edge>
    <edge id="B2C2.110.00" from="B2C2.110.00" to="C2" priority="-1" shape="261.75,303.50 301.75,303.50">
        <lane id="B2C2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="265.75,294.75 289.00,294.75"/>
        <lane id="B2C2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="265.75,298.25 289.00,298.25"/>
        <lane id="B2C2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="265.75,301.75 289.00,301.75"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1" shape="151.75,453.50 1.75,453.50">
        <lane id="B3A3_0" index="0" speed="13.89" length="128.80" width="3.50" shape="139.30,458.75 10.50,458.75"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="128.80" width="3.50" shape="139.30,455.25 10.50,455.25"/>
    </edge>
    <edge id="B3B2" from="B3" to="B3B2.110.00" priority="-1" shape="150.30,451.75 150.30,341.75">
        <lane id="B3B2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="145.05,439.00 145.05,345.75"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="148.55,439.00 148.55,345.75"/>
    </edge>
    <edge id="B3B2.110.00" from="B3B2.110.00" to="B2" priority="-1" shape="153.50,341.75 153.50,301.75">
        <lane id="B3B2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="144.75,337.75 144.75,314.50"/>
        <lane id="B3B2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="148.25,337.75 148.25,314.50"/>
        <lane id="B3B2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="151.75,337.75 151.75,314.50"/>
    </edge>
    <edge id="B3C3" from="B3" to="B3C3.110.00" priority="-1" shape="151.75,450.30 261.75,450.30">
        <lane id="B3C3_0" index="0" speed="13.89" length="93.25" width="3.50" shape="164.50,445.05 257.75,445.05"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="93.25" width="3.50" shape="164.50,448.55 257.75,448.55"/>
    </edge>
    <edge id="B3C3.110.00" from="B3C3.110.00" to="C3" priority="-1" shape="261.75,453.50 301.75,453.50">
        <lane id="B3C3.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="265.75,444.75 289.30,444.75"/>
        <lane id="B3C3.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="265.75,448.25 289.30,448.25"/>
        <lane id="B3C3.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="265.75,451.75 289.30,451.75"/>
    </edge>
    <edge id="C0B0" from="C0" to="C0B0.110.00" priority="-1" shape="301.75,3.20 191.75,3.20">
        <lane id="C0B0_0" index="0" speed="13.89" length="93.25" width="3.50" shape="289.00,8.45 195.75,8.45"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="93.25" width="3.50" shape="289.00,4.95 195.75,4.95"/>
    </edge>
    <edge id="C0B0.110.00" from="C0B0.110.00" to="B0" priority="-1" shape="191.75,0.00 151.75,0.00">
        <lane id="C0B0.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="187.75,8.75 164.20,8.75"/>
        <lane id="C0B0.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="187.75,5.25 164.20,5.25"/>
        <lane id="C0B0.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="187.75,1.75 164.20,1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C0C1.110.00" priority="-1" shape="303.20,1.75 303.20,111.75">
        <lane id="C0C1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="308.45,14.50 308.45,107.75"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="304.95,14.50 304.95,107.75"/>
    </edge>
    <edge id="C0C1.110.00" from="C0C1.110.00" to="C1" priority="-1" shape="300.00,111.75 300.00,151.75">
        <lane id="C0C1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="308.75,115.75 308.75,139.00"/>
        <lane id="C0C1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="305.25,115.75 305.25,139.00"/>
        <lane id="C0C1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="301.75,115.75 301.75,139.00"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1" shape="301.75,0.00 451.75,0.00">
        <lane id="C0D0_0" index="0" speed="13.89" length="128.80" width="3.50" shape="314.20,-5.25 443.00,-5.25"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="128.80" width="3.50" shape="314.20,-1.75 443.00,-1.75"/>
    </edge>
    <edge id="C1B1" from="C1" to="C1B1.110.00" priority="-1" shape="301.75,153.20 191.75,153.20">
        <lane id="C1B1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="289.00,158.45 195.75,158.45"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="289.00,154.95 195.75,154.95"/>
    </edge>
    <edge id="C1B1.110.00" from="C1B1.110.00" to="B1" priority="-1" shape="191.75,150.00 151.75,150.00">
        <lane id="C1B1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="187.75,158.75 164.50,158.75"/>
        <lane id="C1B1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="187.75,155.25 164.50,155.25"/>
        <lane id="C1B1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="187.75,151.75 164.50,151.75"/>
    </edge>
    <edge id="C1C0" from="C1" to="C1C0.110.00" priority="-1" shape="300.30,151.75 300.30,41.75">
        <lane id="C1C0_0" index="0" speed="13.89" length="93.25" width="3.50" shape="295.05,139.00 295.05,45.75"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="93.25" width="3.50" shape="298.55,139.00 298.55,45.75"/>
    </edge>
    <edge id="C1C0.110.00" from="C1C0.110.00" to="C0" priority="-1" shape="303.50,41.75 303.50,1.75">
        <lane id="C1C0.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="294.75,37.75 294.75,14.50"/>
        <lane id="C1C0.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="298.25,37.75 298.25,14.50"/>
        <lane id="C1C0.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="301.75,37.75 301.75,14.50"/>
    </edge>
    <edge id="C1C2" from="C1" to="C1C2.110.00" priority="-1" shape="303.20,151.75 303.20,261.75">
        <lane id="C1C2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="308.45,164.50 308.45,257.75"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="304.95,164.50 304.95,257.75"/>
    </edge>
    <edge id="C1C2.110.00" from="C1C2.110.00" to="C2" priority="-1" shape="300.00,261.75 300.00,301.75">
        <lane id="C1C2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="308.75,265.75 308.75,289.00"/>
        <lane id="C1C2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="305.25,265.75 305.25,289.00"/>
        <lane id="C1C2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="301.75,265.75 301.75,289.00"/>
    </edge>
    <edge id="C1D1" from="C1" to="C1D1.110.00" priority="-1" shape="301.75,150.30 411.75,150.30">
        <lane id="C1D1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="314.50,145.05 407.75,145.05"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="314.50,148.55 407.75,148.55"/>
    </edge>
    <edge id="C1D1.110.00" from="C1D1.110.00" to="D1" priority="-1" shape="411.75,153.50 451.75,153.50">
        <lane id="C1D1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="415.75,144.75 439.00,144.75"/>
        <lane id="C1D1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="415.75,148.25 439.00,148.25"/>
        <lane id="C1D1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="415.75,151.75 439.00,151.75"/>
    </edge>
    <edge id="C2B2" from="C2" to="C2B2.110.00" priority="-1" shape="301.75,303.20 191.75,303.20">
        <lane id="C2B2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="289.00,308.45 195.75,308.45"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="289.00,304.95 195.75,304.95"/>
    </edge>
    <edge id="C2B2.110.00" from="C2B2.110.00" to="B2" priority="-1" shape="191.75,300.00 151.75,300.00">
        <lane id="C2B2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="187.75,308.75 164.50,308.75"/>
        <lane id="C2B2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="187.75,305.25 164.50,305.25"/>
        <lane id="C2B2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="187.75,301.75 164.50,301.75"/>
    </edge>
    <edge id="C2C1" from="C2" to="C2C1.110.00" priority="-1" shape="300.30,301.75 300.30,191.75">
        <lane id="C2C1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="295.05,289.00 295.05,195.75"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="298.55,289.00 298.55,195.75"/>
    </edge>
    <edge id="C2C1.110.00" from="C2C1.110.00" to="C1" priority="-1" shape="303.50,191.75 303.50,151.75">
        <lane id="C2C1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="294.75,187.75 294.75,164.50"/>
        <lane id="C2C1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="298.25,187.75 298.25,164.50"/>
        <lane id="C2C1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="301.75,187.75 301.75,164.50"/>
    </edge>
    <edge id="C2C3" from="C2" to="C2C3.110.00" priority="-1" shape="303.20,301.75 303.20,411.75">
        <lane id="C2C3_0" index="0" speed="13.89" length="93.25" width="3.50" shape="308.45,314.50 308.45,407.75"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="93.25" width="3.50" shape="304.95,314.50 304.95,407.75"/>
    </edge>
    <edge id="C2C3.110.00" from="C2C3.110.00" to="C3" priority="-1" shape="300.00,411.75 300.00,451.75">
        <lane id="C2C3.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="308.75,415.75 308.75,439.00"/>
        <lane id="C2C3.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="305.25,415.75 305.25,439.00"/>
        <lane id="C2C3.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="301.75,415.75 301.75,439.00"/>
    </edge>
    <edge id="C2D2" from="C2" to="C2D2.110.00" priority="-1" shape="301.75,300.30 411.75,300.30">
        <lane id="C2D2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="314.50,295.05 407.75,295.05"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="314.50,298.55 407.75,298.55"/>
    </edge>
    <edge id="C2D2.110.00" from="C2D2.110.00" to="D2" priority="-1" shape="411.75,303.50 451.75,303.50">
        <lane id="C2D2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="415.75,294.75 439.00,294.75"/>
        <lane id="C2D2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="415.75,298.25 439.00,298.25"/>
        <lane id="C2D2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="415.75,301.75 439.00,301.75"/>
    </edge>
    <edge id="C3B3" from="C3" to="C3B3.110.00" priority="-1" shape="301.75,453.20 191.75,453.20">
        <lane id="C3B3_0" index="0" speed="13.89" length="93.55" width="3.50" shape="289.30,458.45 195.75,458.45"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="93.55" width="3.50" shape="289.30,454.95 195.75,454.95"/>
    </edge>
    <edge id="C3B3.110.00" from="C3B3.110.00" to="B3" priority="-1" shape="191.75,450.00 151.75,450.00">
        <lane id="C3B3.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="187.75,458.75 164.50,458.75"/>
        <lane id="C3B3.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="187.75,455.25 164.50,455.25"/>
        <lane id="C3B3.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="187.75,451.75 164.50,451.75"/>
    </edge>
    <edge id="C3C2" from="C3" to="C3C2.110.00" priority="-1" shape="300.30,451.75 300.30,341.75">
        <lane id="C3C2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="295.05,439.00 295.05,345.75"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="298.55,439.00 298.55,345.75"/>
    </edge>
    <edge id="C3C2.110.00" from="C3C2.110.00" to="C2" priority="-1" shape="303.50,341.75 303.50,301.75">
        <lane id="C3C2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="294.75,337.75 294.75,314.50"/>
        <lane id="C3C2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="298.25,337.75 298.25,314.50"/>
        <lane id="C3C2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="301.75,337.75 301.75,314.50"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1" shape="301.75,450.00 451.75,450.00">
        <lane id="C3D3_0" index="0" speed="13.89" length="128.80" width="3.50" shape="314.50,444.75 443.30,444.75"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="128.80" width="3.50" shape="314.50,448.25 443.30,448.25"/>
    </edge>
    <edge id="D0C0" from="D0" to="D0C0.110.00" priority="-1" shape="451.75,3.20 341.75,3.20">
        <lane id="D0C0_0" index="0" speed="13.89" length="97.25" width="3.50" shape="443.00,8.45 345.75,8.45"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="97.25" width="3.50" shape="443.00,4.95 345.75,4.95"/>
    </edge>
    <edge id="D0C0.110.00" from="D0C0.110.00" to="C0" priority="-1" shape="341.75,0.00 301.75,0.00">
        <lane id="D0C0.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="337.75,8.75 314.20,8.75"/>
        <lane id="D0C0.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="337.75,5.25 314.20,5.25"/>
        <lane id="D0C0.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="337.75,1.75 314.20,1.75"/>
    </edge>
    <edge id="D0D1" from="D0" to="D0D1.110.00" priority="-1" shape="453.20,1.75 453.20,111.75">
        <lane id="D0D1_0" index="0" speed="13.89" length="97.55" width="3.50" shape="458.45,10.20 458.45,107.75"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="97.55" width="3.50" shape="454.95,10.20 454.95,107.75"/>
    </edge>
    <edge id="D0D1.110.00" from="D0D1.110.00" to="D1" priority="-1" shape="450.00,111.75 450.00,151.75">
        <lane id="D0D1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="458.75,115.75 458.75,139.00"/>
        <lane id="D0D1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="455.25,115.75 455.25,139.00"/>
        <lane id="D0D1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="451.75,115.75 451.75,139.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="D1C1.110.00" priority="-1" shape="451.75,153.20 341.75,153.20">
        <lane id="D1C1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="439.00,158.45 345.75,158.45"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="439.00,154.95 345.75,154.95"/>
    </edge>
    <edge id="D1C1.110.00" from="D1C1.110.00" to="C1" priority="-1" shape="341.75,150.00 301.75,150.00">
        <lane id="D1C1.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="337.75,158.75 314.50,158.75"/>
        <lane id="D1C1.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="337.75,155.25 314.50,155.25"/>
        <lane id="D1C1.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="337.75,151.75 314.50,151.75"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1" shape="450.00,151.75 450.00,1.75">
        <lane id="D1D0_0" index="0" speed="13.89" length="128.80" width="3.50" shape="444.75,139.00 444.75,10.20"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="128.80" width="3.50" shape="448.25,139.00 448.25,10.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D1D2.110.00" priority="-1" shape="453.20,151.75 453.20,261.75">
        <lane id="D1D2_0" index="0" speed="13.89" length="93.55" width="3.50" shape="458.45,164.20 458.45,257.75"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="93.55" width="3.50" shape="454.95,164.20 454.95,257.75"/>
    </edge>
    <edge id="D1D2.110.00" from="D1D2.110.00" to="D2" priority="-1" shape="450.00,261.75 450.00,301.75">
        <lane id="D1D2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="458.75,265.75 458.75,289.00"/>
        <lane id="D1D2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="455.25,265.75 455.25,289.00"/>
        <lane id="D1D2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="451.75,265.75 451.75,289.00"/>
    </edge>
    <edge id="D2C2" from="D2" to="D2C2.110.00" priority="-1" shape="451.75,303.20 341.75,303.20">
        <lane id="D2C2_0" index="0" speed="13.89" length="93.25" width="3.50" shape="439.00,308.45 345.75,308.45"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="93.25" width="3.50" shape="439.00,304.95 345.75,304.95"/>
    </edge>
    <edge id="D2C2.110.00" from="D2C2.110.00" to="C2" priority="-1" shape="341.75,300.00 301.75,300.00">
        <lane id="D2C2.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="337.75,308.75 314.50,308.75"/>
        <lane id="D2C2.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="337.75,305.25 314.50,305.25"/>
        <lane id="D2C2.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="337.75,301.75 314.50,301.75"/>
    </edge>
    <edge id="D2D1" from="D2" to="D2D1.110.00" priority="-1" shape="450.30,301.75 450.30,191.75">
        <lane id="D2D1_0" index="0" speed="13.89" length="93.25" width="3.50" shape="445.05,289.00 445.05,195.75"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="93.25" width="3.50" shape="448.55,289.00 448.55,195.75"/>
    </edge>
    <edge id="D2D1.110.00" from="D2D1.110.00" to="D1" priority="-1" shape="453.50,191.75 453.50,151.75">
        <lane id="D2D1.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="444.75,187.75 444.75,164.20"/>
        <lane id="D2D1.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="448.25,187.75 448.25,164.20"/>
        <lane id="D2D1.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="451.75,187.75 451.75,164.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1" shape="453.50,301.75 453.50,451.75">
        <lane id="D2D3_0" index="0" speed="13.89" length="128.80" width="3.50" shape="458.75,314.20 458.75,443.00"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="128.80" width="3.50" shape="455.25,314.20 455.25,443.00"/>
    </edge>
    <edge id="D3C3" from="D3" to="D3C3.110.00" priority="-1" shape="451.75,453.20 341.75,453.20">
        <lane id="D3C3_0" index="0" speed="13.89" length="97.55" width="3.50" shape="443.30,458.45 345.75,458.45"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="97.55" width="3.50" shape="443.30,454.95 345.75,454.95"/>
    </edge>
    <edge id="D3C3.110.00" from="D3C3.110.00" to="C3" priority="-1" shape="341.75,450.00 301.75,450.00">
        <lane id="D3C3.110.00_0" index="0" speed="13.89" length="23.25" width="3.50" shape="337.75,458.75 314.50,458.75"/>
        <lane id="D3C3.110.00_1" index="1" speed="13.89" length="23.25" width="3.50" shape="337.75,455.25 314.50,455.25"/>
        <lane id="D3C3.110.00_2" index="2" speed="13.89" length="23.25" width="3.50" shape="337.75,451.75 314.50,451.75"/>
    </edge>
    <edge id="D3D2" from="D3" to="D3D2.110.00" priority="-1" shape="450.30,451.75 450.30,341.75">
        <lane id="D3D2_0" index="0" speed="13.89" length="97.25" width="3.50" shape="445.05,443.00 445.05,345.75"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="97.25" width="3.50" shape="448.55,443.00 448.55,345.75"/>
    </edge>
    <edge id="D3D2.110.00" from="D3D2.110.00" to="D2" priority="-1" shape="453.50,341.75 453.50,301.75">
        <lane id="D3D2.110.00_0" index="0" speed="13.89" length="23.55" width="3.50" shape="444.75,337.75 444.75,314.20"/>
        <lane id="D3D2.110.00_1" index="1" speed="13.89" length="23.55" width="3.50" shape="448.25,337.75 448.25,314.20"/>
        <lane id="D3D2.110.00_2" index="2" speed="13.89" length="23.55" width="3.50" shape="451.75,337.75 451.75,314.20"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrGGG"/>
        <phase duration="3"  state="GGgrrryyy"/>
        <phase duration="8"  state="GGGrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrr"/>
        <phase duration="36" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrGGG"/>
        <phase duration="3"  state="GGgrrryyy"/>
        <phase duration="8"  state="GGGrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrr"/>
        <phase duration="36" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyGGg"/>
        <phase duration="8"  state="rrrrrrGGG"/>
        <phase duration="3"  state="rrrrrryyy"/>
        <phase duration="36" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrGGG"/>
        <phase duration="3"  state="GGgrrryyy"/>
        <phase duration="8"  state="GGGrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrr"/>
        <phase duration="36" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrryyyGGg"/>
        <phase duration="8"  state="rrrrrrGGG"/>
        <phase duration="3"  state="rrrrrryyy"/>
        <phase duration="36" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrGGG"/>
        <phase duration="3"  state="GGgrrryyy"/>
        <phase duration="8"  state="GGGrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrr"/>
        <phase duration="36" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyGGgrrr"/>
        <phase duration="8"  state="rrrGGGrrr"/>
        <phase duration="3"  state="rrryyyrrr"/>
        <phase duration="36" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="37" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyGGgrrr"/>
        <phase duration="8"  state="rrrGGGrrr"/>
        <phase duration="3"  state="rrryyyrrr"/>
        <phase duration="36" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="1.75" y="1.75" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-7.00,10.50 10.20,10.50 10.20,-6.70 4.94,-6.22 0.64,-4.79 -2.70,-2.40 -5.09,0.94 -6.52,5.24">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A0A1.110.00" type="priority" x="1.75" y="111.75" incLanes="A0A1_0 A0A1_1" intLanes=":A0A1.110.00_0_0 :A0A1.110.00_0_1 :A0A1.110.00_0_2" shape="0.00,115.75 10.50,115.75 10.20,107.75 3.20,107.75 2.37,110.78 0.83,112.72 0.24,113.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A0B0.110.00" type="priority" x="111.75" y="1.75" incLanes="A0B0_0 A0B0_1" intLanes=":A0B0.110.00_0_0 :A0B0.110.00_0_1 :A0B0.110.00_0_2" shape="115.75,3.50 115.75,-7.00 107.75,-6.70 107.75,0.30 110.78,1.13 112.72,2.67 113.96,3.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="1.75" y="151.75" incLanes="A2A1.110.00_0 A2A1.110.00_1 A2A1.110.00_2 B1A1.110.00_0 B1A1.110.00_1 B1A1.110.00_2 A0A1.110.00_0 A0A1.110.00_1 A0A1.110.00_2" intLanes=":A1_0_0 :A1_0_1 :A1_9_0 :A1_3_0 :A1_3_1 :A1_5_0 :A1_6_0 :A1_7_0 :A1_7_1" shape="-7.00,164.50 10.20,164.50 10.68,162.28 11.27,161.50 12.11,160.94 13.19,160.61 14.50,160.50 14.50,143.30 12.28,142.86 11.50,142.30 10.94,141.52 10.61,140.52 10.50,139.30 -7.00,139.30">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A1A2.110.00" type="priority" x="1.75" y="261.75" incLanes="A1A2_0 A1A2_1" intLanes=":A1A2.110.00_0_0 :A1A2.110.00_0_1 :A1A2.110.00_0_2" shape="0.00,265.75 10.50,265.75 10.20,257.75 3.20,257.75 2.37,260.78 0.83,262.72 0.24,263.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B1.110.00" type="priority" x="111.75" y="151.75" incLanes="A1B1_0 A1B1_1" intLanes=":A1B1.110.00_0_0 :A1B1.110.00_0_1 :A1B1.110.00_0_2" shape="115.75,153.50 115.75,143.00 107.75,143.30 107.75,150.30 110.78,151.13 112.72,152.67 113.96,153.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="1.75" y="301.75" incLanes="A3A2.110.00_0 A3A2.110.00_1 A3A2.110.00_2 B2A2.110.00_0 B2A2.110.00_1 B2A2.110.00_2 A1A2.110.00_0 A1A2.110.00_1 A1A2.110.00_2" intLanes=":A2_0_0 :A2_0_1 :A2_9_0 :A2_3_0 :A2_3_1 :A2_5_0 :A2_6_0 :A2_7_0 :A2_7_1" shape="-7.00,314.50 10.50,314.50 10.94,312.28 11.50,311.50 12.28,310.94 13.28,310.61 14.50,310.50 14.50,293.30 12.28,292.86 11.50,292.30 10.94,291.52 10.61,290.52 10.50,289.30 -6.70,289.30">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="A2A1.110.00" type="priority" x="1.75" y="191.75" incLanes="A2A1_0 A2A1_1" intLanes=":A2A1.110.00_0_0 :A2A1.110.00_0_1 :A2A1.110.00_0_2" shape="-6.70,195.75 0.30,195.75 1.13,192.72 2.67,190.78 3.26,189.54 3.50,187.75 -7.00,187.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2B2.110.00" type="priority" x="111.75" y="301.75" incLanes="A2B2_0 A2B2_1" intLanes=":A2B2.110.00_0_0 :A2B2.110.00_0_1 :A2B2.110.00_0_2" shape="115.75,303.50 115.75,293.00 107.75,293.30 107.75,300.30 110.78,301.13 112.72,302.67 113.96,303.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="1.75" y="451.75" incLanes="B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_2_0 :A3_2_1" shape="10.50,460.50 10.50,443.30 -6.70,443.30 -6.22,448.56 -4.79,452.86 -2.40,456.20 0.94,458.59 5.24,460.02">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A3A2.110.00" type="priority" x="1.75" y="341.75" incLanes="A3A2_0 A3A2_1" intLanes=":A3A2.110.00_0_0 :A3A2.110.00_0_1 :A3A2.110.00_0_2" shape="-6.70,345.75 0.30,345.75 1.13,342.72 2.67,340.78 3.26,339.54 3.50,337.75 -7.00,337.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A3B3.110.00" type="priority" x="111.75" y="451.75" incLanes="A3B3_0 A3B3_1" intLanes=":A3B3.110.00_0_0 :A3B3.110.00_0_1 :A3B3.110.00_0_2" shape="115.75,453.50 115.75,443.00 107.75,443.30 107.75,450.30 110.78,451.13 112.72,452.67 113.96,453.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="151.75" y="1.75" incLanes="B1B0.110.00_0 B1B0.110.00_1 B1B0.110.00_2 C0B0.110.00_0 C0B0.110.00_1 C0B0.110.00_2 A0B0.110.00_0 A0B0.110.00_1 A0B0.110.00_2" intLanes=":B0_0_0 :B0_0_1 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1 :B0_6_0 :B0_6_1 :B0_9_0" shape="143.00,14.50 160.20,14.50 160.64,12.28 161.20,11.50 161.98,10.94 162.98,10.61 164.20,10.50 164.20,-6.70 139.00,-7.00 139.00,10.50 141.22,10.94 142.00,11.50 142.56,12.28 142.89,13.28">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="B0B1.110.00" type="priority" x="151.75" y="111.75" incLanes="B0B1_0 B0B1_1" intLanes=":B0B1.110.00_0_0 :B0B1.110.00_0_1 :B0B1.110.00_0_2" shape="150.00,115.75 160.50,115.75 160.20,107.75 153.20,107.75 152.37,110.78 150.83,112.72 150.24,113.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0C0.110.00" type="priority" x="261.75" y="1.75" incLanes="B0C0_0 B0C0_1" intLanes=":B0C0.110.00_0_0 :B0C0.110.00_0_1 :B0C0.110.00_0_2" shape="265.75,3.50 265.75,-7.00 257.75,-6.70 257.75,0.30 260.78,1.13 262.72,2.67 263.96,3.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="151.75" y="151.75" incLanes="B2B1.110.00_0 B2B1.110.00_1 B2B1.110.00_2 C1B1.110.00_0 C1B1.110.00_1 C1B1.110.00_2 B0B1.110.00_0 B0B1.110.00_1 B0B1.110.00_2 A1B1.110.00_0 A1B1.110.00_1 A1B1.110.00_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="143.00,164.50 160.20,164.50 160.68,162.28 161.27,161.50 162.11,160.94 163.19,160.61 164.50,160.50 164.50,143.30 162.28,142.82 161.50,142.23 160.94,141.39 160.61,140.31 160.50,139.00 143.30,139.00 142.82,141.22 142.23,142.00 141.39,142.56 140.31,142.89 139.00,143.00 139.00,160.20 141.22,160.68 142.00,161.27 142.56,162.11 142.89,163.19">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B1A1.110.00" type="priority" x="41.75" y="151.75" incLanes="B1A1_0 B1A1_1" intLanes=":B1A1.110.00_0_0 :B1A1.110.00_0_1 :B1A1.110.00_0_2" shape="45.75,160.20 45.75,153.20 42.72,152.37 40.78,150.83 39.54,150.24 37.75,150.00 37.75,160.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B0.110.00" type="priority" x="151.75" y="41.75" incLanes="B1B0_0 B1B0_1" intLanes=":B1B0.110.00_0_0 :B1B0.110.00_0_1 :B1B0.110.00_0_2" shape="143.30,45.75 150.30,45.75 151.13,42.72 152.67,40.78 153.26,39.54 153.50,37.75 143.00,37.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B2.110.00" type="priority" x="151.75" y="261.75" incLanes="B1B2_0 B1B2_1" intLanes=":B1B2.110.00_0_0 :B1B2.110.00_0_1 :B1B2.110.00_0_2" shape="150.00,265.75 160.50,265.75 160.20,257.75 153.20,257.75 152.37,260.78 150.83,262.72 150.24,263.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1C1.110.00" type="priority" x="261.75" y="151.75" incLanes="B1C1_0 B1C1_1" intLanes=":B1C1.110.00_0_0 :B1C1.110.00_0_1 :B1C1.110.00_0_2" shape="265.75,153.50 265.75,143.00 257.75,143.30 257.75,150.30 260.78,151.13 262.72,152.67 263.96,153.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="151.75" y="301.75" incLanes="B3B2.110.00_0 B3B2.110.00_1 B3B2.110.00_2 C2B2.110.00_0 C2B2.110.00_1 C2B2.110.00_2 B1B2.110.00_0 B1B2.110.00_1 B1B2.110.00_2 A2B2.110.00_0 A2B2.110.00_1 A2B2.110.00_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="143.00,314.50 160.20,314.50 160.68,312.28 161.27,311.50 162.11,310.94 163.19,310.61 164.50,310.50 164.50,293.30 162.28,292.82 161.50,292.23 160.94,291.39 160.61,290.31 160.50,289.00 143.30,289.00 142.82,291.22 142.23,292.00 141.39,292.56 140.31,292.89 139.00,293.00 139.00,310.20 141.22,310.68 142.00,311.27 142.56,312.11 142.89,313.19">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2A2.110.00" type="priority" x="41.75" y="301.75" incLanes="B2A2_0 B2A2_1" intLanes=":B2A2.110.00_0_0 :B2A2.110.00_0_1 :B2A2.110.00_0_2" shape="45.75,310.20 45.75,303.20 42.72,302.37 40.78,300.83 39.54,300.24 37.75,300.00 37.75,310.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B1.110.00" type="priority" x="151.75" y="191.75" incLanes="B2B1_0 B2B1_1" intLanes=":B2B1.110.00_0_0 :B2B1.110.00_0_1 :B2B1.110.00_0_2" shape="143.30,195.75 150.30,195.75 151.13,192.72 152.67,190.78 153.26,189.54 153.50,187.75 143.00,187.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B3.110.00" type="priority" x="151.75" y="411.75" incLanes="B2B3_0 B2B3_1" intLanes=":B2B3.110.00_0_0 :B2B3.110.00_0_1 :B2B3.110.00_0_2" shape="150.00,415.75 160.50,415.75 160.20,407.75 153.20,407.75 152.37,410.78 150.83,412.72 150.24,413.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2C2.110.00" type="priority" x="261.75" y="301.75" incLanes="B2C2_0 B2C2_1" intLanes=":B2C2.110.00_0_0 :B2C2.110.00_0_1 :B2C2.110.00_0_2" shape="265.75,303.50 265.75,293.00 257.75,293.30 257.75,300.30 260.78,301.13 262.72,302.67 263.96,303.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="151.75" y="451.75" incLanes="C3B3.110.00_0 C3B3.110.00_1 C3B3.110.00_2 B2B3.110.00_0 B2B3.110.00_1 B2B3.110.00_2 A3B3.110.00_0 A3B3.110.00_1 A3B3.110.00_2" intLanes=":B3_0_0 :B3_0_1 :B3_9_0 :B3_3_0 :B3_3_1 :B3_5_0 :B3_6_0 :B3_7_0 :B3_7_1" shape="164.50,460.50 164.50,443.30 162.28,442.82 161.50,442.23 160.94,441.39 160.61,440.31 160.50,439.00 143.30,439.00 142.86,441.22 142.30,442.00 141.52,442.56 140.52,442.89 139.30,443.00 139.30,460.50">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="B3B2.110.00" type="priority" x="151.75" y="341.75" incLanes="B3B2_0 B3B2_1" intLanes=":B3B2.110.00_0_0 :B3B2.110.00_0_1 :B3B2.110.00_0_2" shape="143.30,345.75 150.30,345.75 151.13,342.72 152.67,340.78 153.26,339.54 153.50,337.75 143.00,337.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3C3.110.00" type="priority" x="261.75" y="451.75" incLanes="B3C3_0 B3C3_1" intLanes=":B3C3.110.00_0_0 :B3C3.110.00_0_1 :B3C3.110.00_0_2" shape="265.75,453.50 265.75,443.00 257.75,443.30 257.75,450.30 260.78,451.13 262.72,452.67 263.96,453.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="301.75" y="1.75" incLanes="C1C0.110.00_0 C1C0.110.00_1 C1C0.110.00_2 D0C0.110.00_0 D0C0.110.00_1 D0C0.110.00_2 B0C0.110.00_0 B0C0.110.00_1 B0C0.110.00_2" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1 :C0_6_0 :C0_6_1 :C0_9_0" shape="293.00,14.50 310.20,14.50 310.64,12.28 311.20,11.50 311.98,10.94 312.98,10.61 314.20,10.50 314.20,-7.00 289.00,-7.00 289.00,10.20 291.22,10.68 292.00,11.27 292.56,12.11 292.89,13.19">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="C0B0.110.00" type="priority" x="191.75" y="1.75" incLanes="C0B0_0 C0B0_1" intLanes=":C0B0.110.00_0_0 :C0B0.110.00_0_1 :C0B0.110.00_0_2" shape="195.75,10.20 195.75,3.20 192.72,2.37 190.78,0.83 189.54,0.24 187.75,0.00 187.75,10.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0C1.110.00" type="priority" x="301.75" y="111.75" incLanes="C0C1_0 C0C1_1" intLanes=":C0C1.110.00_0_0 :C0C1.110.00_0_1 :C0C1.110.00_0_2" shape="300.00,115.75 310.50,115.75 310.20,107.75 303.20,107.75 302.37,110.78 300.83,112.72 300.24,113.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="301.75" y="151.75" incLanes="C2C1.110.00_0 C2C1.110.00_1 C2C1.110.00_2 D1C1.110.00_0 D1C1.110.00_1 D1C1.110.00_2 C0C1.110.00_0 C0C1.110.00_1 C0C1.110.00_2 B1C1.110.00_0 B1C1.110.00_1 B1C1.110.00_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="293.00,164.50 310.20,164.50 310.68,162.28 311.27,161.50 312.11,160.94 313.19,160.61 314.50,160.50 314.50,143.30 312.28,142.82 311.50,142.23 310.94,141.39 310.61,140.31 310.50,139.00 293.30,139.00 292.82,141.22 292.23,142.00 291.39,142.56 290.31,142.89 289.00,143.00 289.00,160.20 291.22,160.68 292.00,161.27 292.56,162.11 292.89,163.19">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C1B1.110.00" type="priority" x="191.75" y="151.75" incLanes="C1B1_0 C1B1_1" intLanes=":C1B1.110.00_0_0 :C1B1.110.00_0_1 :C1B1.110.00_0_2" shape="195.75,160.20 195.75,153.20 192.72,152.37 190.78,150.83 189.54,150.24 187.75,150.00 187.75,160.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C0.110.00" type="priority" x="301.75" y="41.75" incLanes="C1C0_0 C1C0_1" intLanes=":C1C0.110.00_0_0 :C1C0.110.00_0_1 :C1C0.110.00_0_2" shape="293.30,45.75 300.30,45.75 301.13,42.72 302.67,40.78 303.26,39.54 303.50,37.75 293.00,37.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C2.110.00" type="priority" x="301.75" y="261.75" incLanes="C1C2_0 C1C2_1" intLanes=":C1C2.110.00_0_0 :C1C2.110.00_0_1 :C1C2.110.00_0_2" shape="300.00,265.75 310.50,265.75 310.20,257.75 303.20,257.75 302.37,260.78 300.83,262.72 300.24,263.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1D1.110.00" type="priority" x="411.75" y="151.75" incLanes="C1D1_0 C1D1_1" intLanes=":C1D1.110.00_0_0 :C1D1.110.00_0_1 :C1D1.110.00_0_2" shape="415.75,153.50 415.75,143.00 407.75,143.30 407.75,150.30 410.78,151.13 412.72,152.67 413.96,153.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="301.75" y="301.75" incLanes="C3C2.110.00_0 C3C2.110.00_1 C3C2.110.00_2 D2C2.110.00_0 D2C2.110.00_1 D2C2.110.00_2 C1C2.110.00_0 C1C2.110.00_1 C1C2.110.00_2 B2C2.110.00_0 B2C2.110.00_1 B2C2.110.00_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="293.00,314.50 310.20,314.50 310.68,312.28 311.27,311.50 312.11,310.94 313.19,310.61 314.50,310.50 314.50,293.30 312.28,292.82 311.50,292.23 310.94,291.39 310.61,290.31 310.50,289.00 293.30,289.00 292.82,291.22 292.23,292.00 291.39,292.56 290.31,292.89 289.00,293.00 289.00,310.20 291.22,310.68 292.00,311.27 292.56,312.11 292.89,313.19">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C2B2.110.00" type="priority" x="191.75" y="301.75" incLanes="C2B2_0 C2B2_1" intLanes=":C2B2.110.00_0_0 :C2B2.110.00_0_1 :C2B2.110.00_0_2" shape="195.75,310.20 195.75,303.20 192.72,302.37 190.78,300.83 189.54,300.24 187.75,300.00 187.75,310.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C1.110.00" type="priority" x="301.75" y="191.75" incLanes="C2C1_0 C2C1_1" intLanes=":C2C1.110.00_0_0 :C2C1.110.00_0_1 :C2C1.110.00_0_2" shape="293.30,195.75 300.30,195.75 301.13,192.72 302.67,190.78 303.26,189.54 303.50,187.75 293.00,187.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C3.110.00" type="priority" x="301.75" y="411.75" incLanes="C2C3_0 C2C3_1" intLanes=":C2C3.110.00_0_0 :C2C3.110.00_0_1 :C2C3.110.00_0_2" shape="300.00,415.75 310.50,415.75 310.20,407.75 303.20,407.75 302.37,410.78 300.83,412.72 300.24,413.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2D2.110.00" type="priority" x="411.75" y="301.75" incLanes="C2D2_0 C2D2_1" intLanes=":C2D2.110.00_0_0 :C2D2.110.00_0_1 :C2D2.110.00_0_2" shape="415.75,303.50 415.75,293.00 407.75,293.30 407.75,300.30 410.78,301.13 412.72,302.67 413.96,303.26">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="301.75" y="451.75" incLanes="D3C3.110.00_0 D3C3.110.00_1 D3C3.110.00_2 C2C3.110.00_0 C2C3.110.00_1 C2C3.110.00_2 B3C3.110.00_0 B3C3.110.00_1 B3C3.110.00_2" intLanes=":C3_0_0 :C3_0_1 :C3_9_0 :C3_3_0 :C3_3_1 :C3_5_0 :C3_6_0 :C3_7_0 :C3_7_1" shape="314.50,460.50 314.50,443.00 312.28,442.56 311.50,442.00 310.94,441.22 310.61,440.22 310.50,439.00 293.30,439.00 292.86,441.22 292.30,442.00 291.52,442.56 290.52,442.89 289.30,443.00 289.30,460.20">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="C3B3.110.00" type="priority" x="191.75" y="451.75" incLanes="C3B3_0 C3B3_1" intLanes=":C3B3.110.00_0_0 :C3B3.110.00_0_1 :C3B3.110.00_0_2" shape="195.75,460.20 195.75,453.20 192.72,452.37 190.78,450.83 189.54,450.24 187.75,450.00 187.75,460.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3C2.110.00" type="priority" x="301.75" y="341.75" incLanes="C3C2_0 C3C2_1" intLanes=":C3C2.110.00_0_0 :C3C2.110.00_0_1 :C3C2.110.00_0_2" shape="293.30,345.75 300.30,345.75 301.13,342.72 302.67,340.78 303.26,339.54 303.50,337.75 293.00,337.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="451.75" y="1.75" incLanes="D1D0_0 D1D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_2_1" shape="443.00,10.20 460.20,10.20 459.72,4.94 458.29,0.64 455.90,-2.70 452.56,-5.09 448.26,-6.52 443.00,-7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="D0C0.110.00" type="priority" x="341.75" y="1.75" incLanes="D0C0_0 D0C0_1" intLanes=":D0C0.110.00_0_0 :D0C0.110.00_0_1 :D0C0.110.00_0_2" shape="345.75,10.20 345.75,3.20 342.72,2.37 340.78,0.83 339.54,0.24 337.75,0.00 337.75,10.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0D1.110.00" type="priority" x="451.75" y="111.75" incLanes="D0D1_0 D0D1_1" intLanes=":D0D1.110.00_0_0 :D0D1.110.00_0_1 :D0D1.110.00_0_2" shape="450.00,115.75 460.50,115.75 460.20,107.75 453.20,107.75 452.37,110.78 450.83,112.72 450.24,113.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="451.75" y="151.75" incLanes="D2D1.110.00_0 D2D1.110.00_1 D2D1.110.00_2 D0D1.110.00_0 D0D1.110.00_1 D0D1.110.00_2 C1D1.110.00_0 C1D1.110.00_1 C1D1.110.00_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_3_0 :D1_3_1 :D1_9_0 :D1_6_0 :D1_6_1 :D1_8_0" shape="443.00,164.20 460.20,164.20 460.50,139.00 443.00,139.00 442.56,141.22 442.00,142.00 441.22,142.56 440.22,142.89 439.00,143.00 439.00,160.20 441.22,160.64 442.00,161.20 442.56,161.98 442.89,162.98">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="D1C1.110.00" type="priority" x="341.75" y="151.75" incLanes="D1C1_0 D1C1_1" intLanes=":D1C1.110.00_0_0 :D1C1.110.00_0_1 :D1C1.110.00_0_2" shape="345.75,160.20 345.75,153.20 342.72,152.37 340.78,150.83 339.54,150.24 337.75,150.00 337.75,160.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1D2.110.00" type="priority" x="451.75" y="261.75" incLanes="D1D2_0 D1D2_1" intLanes=":D1D2.110.00_0_0 :D1D2.110.00_0_1 :D1D2.110.00_0_2" shape="450.00,265.75 460.50,265.75 460.20,257.75 453.20,257.75 452.37,260.78 450.83,262.72 450.24,263.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="451.75" y="301.75" incLanes="D3D2.110.00_0 D3D2.110.00_1 D3D2.110.00_2 D1D2.110.00_0 D1D2.110.00_1 D1D2.110.00_2 C2D2.110.00_0 C2D2.110.00_1 C2D2.110.00_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_3_0 :D2_3_1 :D2_9_0 :D2_6_0 :D2_6_1 :D2_8_0" shape="443.00,314.20 460.50,314.20 460.50,289.00 443.30,289.00 442.82,291.22 442.23,292.00 441.39,292.56 440.31,292.89 439.00,293.00 439.00,310.20 441.22,310.64 442.00,311.20 442.56,311.98 442.89,312.98">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="D2C2.110.00" type="priority" x="341.75" y="301.75" incLanes="D2C2_0 D2C2_1" intLanes=":D2C2.110.00_0_0 :D2C2.110.00_0_1 :D2C2.110.00_0_2" shape="345.75,310.20 345.75,303.20 342.72,302.37 340.78,300.83 339.54,300.24 337.75,300.00 337.75,310.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2D1.110.00" type="priority" x="451.75" y="191.75" incLanes="D2D1_0 D2D1_1" intLanes=":D2D1.110.00_0_0 :D2D1.110.00_0_1 :D2D1.110.00_0_2" shape="443.30,195.75 450.30,195.75 451.13,192.72 452.67,190.78 453.26,189.54 453.50,187.75 443.00,187.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="451.75" y="451.75" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_2_0 :D3_2_1" shape="460.50,443.00 443.30,443.00 443.30,460.20 448.56,459.72 452.86,458.29 456.20,455.90 458.59,452.56 460.02,448.26">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="D3C3.110.00" type="priority" x="341.75" y="451.75" incLanes="D3C3_0 D3C3_1" intLanes=":D3C3.110.00_0_0 :D3C3.110.00_0_1 :D3C3.110.00_0_2" shape="345.75,460.20 345.75,453.20 342.72,452.37 340.78,450.83 339.54,450.24 337.75,450.00 337.75,460.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D3D2.110.00" type="priority" x="451.75" y="341.75" incLanes="D3D2_0 D3D2_1" intLanes=":D3D2.110.00_0_0 :D3D2.110.00_0_1 :D3D2.110.00_0_2" shape="443.30,345.75 450.30,345.75 451.13,342.72 452.67,340.78 453.26,339.54 453.50,337.75 443.00,337.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":A1_9_0" type="internal" x="2.08" y="161.60" incLanes=":A1_2_0 A0A1.110.00_1 A0A1.110.00_2" intLanes=":A1_5_0 :A1_7_0 :A1_7_1"/>
    <junction id=":A2_9_0" type="internal" x="2.24" y="310.21" incLanes=":A2_2_0 A1A2.110.00_1 A1A2.110.00_2" intLanes=":A2_5_0 :A2_7_0 :A2_7_1"/>
    <junction id=":B0_9_0" type="internal" x="143.29" y="2.24" incLanes=":B0_8_0 C0B0.110.00_1 C0B0.110.00_2" intLanes=":B0_2_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B1_16_0" type="internal" x="152.37" y="159.09" incLanes=":B1_3_0 B0B1.110.00_0 B0B1.110.00_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="159.09" y="151.13" incLanes=":B1_7_0 A1B1.110.00_0 A1B1.110.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="151.13" y="144.41" incLanes=":B1_11_0 B2B1.110.00_0 B2B1.110.00_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="144.41" y="152.37" incLanes=":B1_15_0 C1B1.110.00_0 C1B1.110.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="152.37" y="309.09" incLanes=":B2_3_0 B1B2.110.00_0 B1B2.110.00_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="159.09" y="301.13" incLanes=":B2_7_0 A2B2.110.00_0 A2B2.110.00_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="151.13" y="294.41" incLanes=":B2_11_0 B3B2.110.00_0 B3B2.110.00_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="144.41" y="302.37" incLanes=":B2_15_0 C2B2.110.00_0 C2B2.110.00_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_9_0" type="internal" x="161.60" y="451.42" incLanes=":B3_2_0 A3B3.110.00_1 A3B3.110.00_2" intLanes=":B3_5_0 :B3_7_0 :B3_7_1"/>
    <junction id=":C0_9_0" type="internal" x="291.90" y="2.08" incLanes=":C0_8_0 D0C0.110.00_1 D0C0.110.00_2" intLanes=":C0_2_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C1_16_0" type="internal" x="302.37" y="159.09" incLanes=":C1_3_0 C0C1.110.00_0 C0C1.110.00_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="309.09" y="151.13" incLanes=":C1_7_0 B1C1.110.00_0 B1C1.110.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="301.13" y="144.41" incLanes=":C1_11_0 C2C1.110.00_0 C2C1.110.00_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="294.41" y="152.37" incLanes=":C1_15_0 D1C1.110.00_0 D1C1.110.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="302.37" y="309.09" incLanes=":C2_3_0 C1C2.110.00_0 C1C2.110.00_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="309.09" y="301.13" incLanes=":C2_7_0 B2C2.110.00_0 B2C2.110.00_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="301.13" y="294.41" incLanes=":C2_11_0 C3C2.110.00_0 C3C2.110.00_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="294.41" y="302.37" incLanes=":C2_15_0 D2C2.110.00_0 D2C2.110.00_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_9_0" type="internal" x="310.21" y="451.26" incLanes=":C3_2_0 B3C3.110.00_1 B3C3.110.00_2" intLanes=":C3_5_0 :C3_7_0 :C3_7_1"/>
    <junction id=":D1_9_0" type="internal" x="451.26" y="143.29" incLanes=":D1_5_0 D2D1.110.00_1 D2D1.110.00_2" intLanes=":D1_1_0 :D1_1_1 :D1_8_0"/>
    <junction id=":D2_9_0" type="internal" x="451.42" y="291.90" incLanes=":D2_5_0 D3D2.110.00_1 D3D2.110.00_2" intLanes=":D2_1_0 :D2_1_1 :D2_8_0"/>

    <connection from="A0A1" to="A0A1.110.00" fromLane="0" toLane="0" via=":A0A1.110.00_0_0" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.110.00" fromLane="1" toLane="1" via=":A0A1.110.00_0_1" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.110.00" fromLane="1" toLane="2" via=":A0A1.110.00_0_2" dir="s" state="M"/>
    <connection from="A0A1.110.00" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="A0A1.110.00" to="A1A2" fromLane="1" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="A0A1.110.00" to="A1A2" fromLane="2" toLane="1" via=":A1_7_1" tl="A1" linkIndex="8" dir="s" state="O"/>
    <connection from="A0B0" to="A0B0.110.00" fromLane="0" toLane="0" via=":A0B0.110.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.110.00" fromLane="1" toLane="1" via=":A0B0.110.00_0_1" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.110.00" fromLane="1" toLane="2" via=":A0B0.110.00_0_2" dir="s" state="M"/>
    <connection from="A0B0.110.00" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="O"/>
    <connection from="A0B0.110.00" to="B0C0" fromLane="1" toLane="1" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="O"/>
    <connection from="A0B0.110.00" to="B0B1" fromLane="2" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A1A2.110.00" fromLane="0" toLane="0" via=":A1A2.110.00_0_0" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.110.00" fromLane="1" toLane="1" via=":A1A2.110.00_0_1" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.110.00" fromLane="1" toLane="2" via=":A1A2.110.00_0_2" dir="s" state="M"/>
    <connection from="A1A2.110.00" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="O"/>
    <connection from="A1A2.110.00" to="A2A3" fromLane="1" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="O"/>
    <connection from="A1A2.110.00" to="A2A3" fromLane="2" toLane="1" via=":A2_7_1" tl="A2" linkIndex="8" dir="s" state="O"/>
    <connection from="A1B1" to="A1B1.110.00" fromLane="0" toLane="0" via=":A1B1.110.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.110.00" fromLane="1" toLane="1" via=":A1B1.110.00_0_1" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.110.00" fromLane="1" toLane="2" via=":A1B1.110.00_0_2" dir="s" state="M"/>
    <connection from="A1B1.110.00" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1.110.00" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1.110.00" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1.110.00" to="B1B2" fromLane="2" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A2A1.110.00" fromLane="0" toLane="0" via=":A2A1.110.00_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.110.00" fromLane="1" toLane="1" via=":A2A1.110.00_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.110.00" fromLane="1" toLane="2" via=":A2A1.110.00_0_2" dir="s" state="M"/>
    <connection from="A2A1.110.00" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="O"/>
    <connection from="A2A1.110.00" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1.110.00" to="A1B1" fromLane="2" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_2_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_1" dir="r" state="M"/>
    <connection from="A2B2" to="A2B2.110.00" fromLane="0" toLane="0" via=":A2B2.110.00_0_0" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.110.00" fromLane="1" toLane="1" via=":A2B2.110.00_0_1" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.110.00" fromLane="1" toLane="2" via=":A2B2.110.00_0_2" dir="s" state="M"/>
    <connection from="A2B2.110.00" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2.110.00" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2.110.00" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2.110.00" to="B2B3" fromLane="2" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A3A2.110.00" fromLane="0" toLane="0" via=":A3A2.110.00_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A3A2.110.00" fromLane="1" toLane="1" via=":A3A2.110.00_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A3A2.110.00" fromLane="1" toLane="2" via=":A3A2.110.00_0_2" dir="s" state="M"/>
    <connection from="A3A2.110.00" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="O"/>
    <connection from="A3A2.110.00" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2.110.00" to="A2B2" fromLane="2" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3B3" to="A3B3.110.00" fromLane="0" toLane="0" via=":A3B3.110.00_0_0" dir="s" state="M"/>
    <connection from="A3B3" to="A3B3.110.00" fromLane="1" toLane="1" via=":A3B3.110.00_0_1" dir="s" state="M"/>
    <connection from="A3B3" to="A3B3.110.00" fromLane="1" toLane="2" via=":A3B3.110.00_0_2" dir="s" state="M"/>
    <connection from="A3B3.110.00" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="O"/>
    <connection from="A3B3.110.00" to="B3C3" fromLane="1" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="O"/>
    <connection from="A3B3.110.00" to="B3C3" fromLane="2" toLane="1" via=":B3_7_1" tl="B3" linkIndex="8" dir="s" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B0B1.110.00" fromLane="0" toLane="0" via=":B0B1.110.00_0_0" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.110.00" fromLane="1" toLane="1" via=":B0B1.110.00_0_1" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.110.00" fromLane="1" toLane="2" via=":B0B1.110.00_0_2" dir="s" state="M"/>
    <connection from="B0B1.110.00" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1.110.00" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1.110.00" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1.110.00" to="B1A1" fromLane="2" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="B0C0.110.00" fromLane="0" toLane="0" via=":B0C0.110.00_0_0" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.110.00" fromLane="1" toLane="1" via=":B0C0.110.00_0_1" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.110.00" fromLane="1" toLane="2" via=":B0C0.110.00_0_2" dir="s" state="M"/>
    <connection from="B0C0.110.00" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="s" state="O"/>
    <connection from="B0C0.110.00" to="C0D0" fromLane="1" toLane="1" via=":C0_6_1" tl="C0" linkIndex="7" dir="s" state="O"/>
    <connection from="B0C0.110.00" to="C0C1" fromLane="2" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="B1A1" to="B1A1.110.00" fromLane="0" toLane="0" via=":B1A1.110.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.110.00" fromLane="1" toLane="1" via=":B1A1.110.00_0_1" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.110.00" fromLane="1" toLane="2" via=":B1A1.110.00_0_2" dir="s" state="M"/>
    <connection from="B1A1.110.00" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1.110.00" to="A1A2" fromLane="1" toLane="1" via=":A1_3_1" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1.110.00" to="A1A0" fromLane="2" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B1B0.110.00" fromLane="0" toLane="0" via=":B1B0.110.00_0_0" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.110.00" fromLane="1" toLane="1" via=":B1B0.110.00_0_1" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.110.00" fromLane="1" toLane="2" via=":B1B0.110.00_0_2" dir="s" state="M"/>
    <connection from="B1B0.110.00" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0.110.00" to="B0A0" fromLane="1" toLane="1" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B0.110.00" to="B0C0" fromLane="2" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B1B2.110.00" fromLane="0" toLane="0" via=":B1B2.110.00_0_0" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.110.00" fromLane="1" toLane="1" via=":B1B2.110.00_0_1" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.110.00" fromLane="1" toLane="2" via=":B1B2.110.00_0_2" dir="s" state="M"/>
    <connection from="B1B2.110.00" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2.110.00" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2.110.00" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2.110.00" to="B2A2" fromLane="2" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="B1C1.110.00" fromLane="0" toLane="0" via=":B1C1.110.00_0_0" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.110.00" fromLane="1" toLane="1" via=":B1C1.110.00_0_1" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.110.00" fromLane="1" toLane="2" via=":B1C1.110.00_0_2" dir="s" state="M"/>
    <connection from="B1C1.110.00" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1.110.00" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1.110.00" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1.110.00" to="C1C2" fromLane="2" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="B2A2.110.00" fromLane="0" toLane="0" via=":B2A2.110.00_0_0" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.110.00" fromLane="1" toLane="1" via=":B2A2.110.00_0_1" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.110.00" fromLane="1" toLane="2" via=":B2A2.110.00_0_2" dir="s" state="M"/>
    <connection from="B2A2.110.00" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2.110.00" to="A2A3" fromLane="1" toLane="1" via=":A2_3_1" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2.110.00" to="A2A1" fromLane="2" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B2B1.110.00" fromLane="0" toLane="0" via=":B2B1.110.00_0_0" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.110.00" fromLane="1" toLane="1" via=":B2B1.110.00_0_1" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.110.00" fromLane="1" toLane="2" via=":B2B1.110.00_0_2" dir="s" state="M"/>
    <connection from="B2B1.110.00" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1.110.00" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1.110.00" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1.110.00" to="B1C1" fromLane="2" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B2B3.110.00" fromLane="0" toLane="0" via=":B2B3.110.00_0_0" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.110.00" fromLane="1" toLane="1" via=":B2B3.110.00_0_1" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.110.00" fromLane="1" toLane="2" via=":B2B3.110.00_0_2" dir="s" state="M"/>
    <connection from="B2B3.110.00" to="B3C3" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="B2B3.110.00" to="B3C3" fromLane="1" toLane="1" via=":B3_3_1" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="B2B3.110.00" to="B3A3" fromLane="2" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="B2C2" to="B2C2.110.00" fromLane="0" toLane="0" via=":B2C2.110.00_0_0" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.110.00" fromLane="1" toLane="1" via=":B2C2.110.00_0_1" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.110.00" fromLane="1" toLane="2" via=":B2C2.110.00_0_2" dir="s" state="M"/>
    <connection from="B2C2.110.00" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2.110.00" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2.110.00" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2.110.00" to="C2C3" fromLane="2" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" dir="l" state="M"/>
    <connection from="B3B2" to="B3B2.110.00" fromLane="0" toLane="0" via=":B3B2.110.00_0_0" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.110.00" fromLane="1" toLane="1" via=":B3B2.110.00_0_1" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.110.00" fromLane="1" toLane="2" via=":B3B2.110.00_0_2" dir="s" state="M"/>
    <connection from="B3B2.110.00" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2.110.00" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2.110.00" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2.110.00" to="B2C2" fromLane="2" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="B3C3.110.00" fromLane="0" toLane="0" via=":B3C3.110.00_0_0" dir="s" state="M"/>
    <connection from="B3C3" to="B3C3.110.00" fromLane="1" toLane="1" via=":B3C3.110.00_0_1" dir="s" state="M"/>
    <connection from="B3C3" to="B3C3.110.00" fromLane="1" toLane="2" via=":B3C3.110.00_0_2" dir="s" state="M"/>
    <connection from="B3C3.110.00" to="C3C2" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="O"/>
    <connection from="B3C3.110.00" to="C3D3" fromLane="1" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="s" state="O"/>
    <connection from="B3C3.110.00" to="C3D3" fromLane="2" toLane="1" via=":C3_7_1" tl="C3" linkIndex="8" dir="s" state="O"/>
    <connection from="C0B0" to="C0B0.110.00" fromLane="0" toLane="0" via=":C0B0.110.00_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.110.00" fromLane="1" toLane="1" via=":C0B0.110.00_0_1" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.110.00" fromLane="1" toLane="2" via=":C0B0.110.00_0_2" dir="s" state="M"/>
    <connection from="C0B0.110.00" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="O"/>
    <connection from="C0B0.110.00" to="B0A0" fromLane="1" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0B0.110.00" to="B0A0" fromLane="2" toLane="1" via=":B0_4_1" tl="B0" linkIndex="5" dir="s" state="O"/>
    <connection from="C0C1" to="C0C1.110.00" fromLane="0" toLane="0" via=":C0C1.110.00_0_0" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.110.00" fromLane="1" toLane="1" via=":C0C1.110.00_0_1" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.110.00" fromLane="1" toLane="2" via=":C0C1.110.00_0_2" dir="s" state="M"/>
    <connection from="C0C1.110.00" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1.110.00" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1.110.00" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1.110.00" to="C1B1" fromLane="2" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_2_0" dir="l" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_2_1" dir="l" state="M"/>
    <connection from="C1B1" to="C1B1.110.00" fromLane="0" toLane="0" via=":C1B1.110.00_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.110.00" fromLane="1" toLane="1" via=":C1B1.110.00_0_1" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.110.00" fromLane="1" toLane="2" via=":C1B1.110.00_0_2" dir="s" state="M"/>
    <connection from="C1B1.110.00" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1.110.00" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1.110.00" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1.110.00" to="B1B0" fromLane="2" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C1C0.110.00" fromLane="0" toLane="0" via=":C1C0.110.00_0_0" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.110.00" fromLane="1" toLane="1" via=":C1C0.110.00_0_1" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.110.00" fromLane="1" toLane="2" via=":C1C0.110.00_0_2" dir="s" state="M"/>
    <connection from="C1C0.110.00" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0.110.00" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="o"/>
    <connection from="C1C0.110.00" to="C0D0" fromLane="2" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C1C2.110.00" fromLane="0" toLane="0" via=":C1C2.110.00_0_0" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.110.00" fromLane="1" toLane="1" via=":C1C2.110.00_0_1" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.110.00" fromLane="1" toLane="2" via=":C1C2.110.00_0_2" dir="s" state="M"/>
    <connection from="C1C2.110.00" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2.110.00" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2.110.00" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2.110.00" to="C2B2" fromLane="2" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="C1D1.110.00" fromLane="0" toLane="0" via=":C1D1.110.00_0_0" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.110.00" fromLane="1" toLane="1" via=":C1D1.110.00_0_1" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.110.00" fromLane="1" toLane="2" via=":C1D1.110.00_0_2" dir="s" state="M"/>
    <connection from="C1D1.110.00" to="D1D0" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="o"/>
    <connection from="C1D1.110.00" to="D1D0" fromLane="1" toLane="1" via=":D1_6_1" tl="D1" linkIndex="7" dir="r" state="o"/>
    <connection from="C1D1.110.00" to="D1D2" fromLane="2" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="C2B2" to="C2B2.110.00" fromLane="0" toLane="0" via=":C2B2.110.00_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.110.00" fromLane="1" toLane="1" via=":C2B2.110.00_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.110.00" fromLane="1" toLane="2" via=":C2B2.110.00_0_2" dir="s" state="M"/>
    <connection from="C2B2.110.00" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2.110.00" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2.110.00" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2.110.00" to="B2B1" fromLane="2" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C2C1.110.00" fromLane="0" toLane="0" via=":C2C1.110.00_0_0" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.110.00" fromLane="1" toLane="1" via=":C2C1.110.00_0_1" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.110.00" fromLane="1" toLane="2" via=":C2C1.110.00_0_2" dir="s" state="M"/>
    <connection from="C2C1.110.00" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1.110.00" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1.110.00" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1.110.00" to="C1D1" fromLane="2" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C2C3.110.00" fromLane="0" toLane="0" via=":C2C3.110.00_0_0" dir="s" state="M"/>
    <connection from="C2C3" to="C2C3.110.00" fromLane="1" toLane="1" via=":C2C3.110.00_0_1" dir="s" state="M"/>
    <connection from="C2C3" to="C2C3.110.00" fromLane="1" toLane="2" via=":C2C3.110.00_0_2" dir="s" state="M"/>
    <connection from="C2C3.110.00" to="C3D3" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="C2C3.110.00" to="C3D3" fromLane="1" toLane="1" via=":C3_3_1" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="C2C3.110.00" to="C3B3" fromLane="2" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="C2D2" to="C2D2.110.00" fromLane="0" toLane="0" via=":C2D2.110.00_0_0" dir="s" state="M"/>
    <connection from="C2D2" to="C2D2.110.00" fromLane="1" toLane="1" via=":C2D2.110.00_0_1" dir="s" state="M"/>
    <connection from="C2D2" to="C2D2.110.00" fromLane="1" toLane="2" via=":C2D2.110.00_0_2" dir="s" state="M"/>
    <connection from="C2D2.110.00" to="D2D1" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="o"/>
    <connection from="C2D2.110.00" to="D2D1" fromLane="1" toLane="1" via=":D2_6_1" tl="D2" linkIndex="7" dir="r" state="o"/>
    <connection from="C2D2.110.00" to="D2D3" fromLane="2" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="C3B3" to="C3B3.110.00" fromLane="0" toLane="0" via=":C3B3.110.00_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.110.00" fromLane="1" toLane="1" via=":C3B3.110.00_0_1" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.110.00" fromLane="1" toLane="2" via=":C3B3.110.00_0_2" dir="s" state="M"/>
    <connection from="C3B3.110.00" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="s" state="O"/>
    <connection from="C3B3.110.00" to="B3A3" fromLane="1" toLane="1" via=":B3_0_1" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="C3B3.110.00" to="B3B2" fromLane="2" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="C3C2" to="C3C2.110.00" fromLane="0" toLane="0" via=":C3C2.110.00_0_0" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.110.00" fromLane="1" toLane="1" via=":C3C2.110.00_0_1" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.110.00" fromLane="1" toLane="2" via=":C3C2.110.00_0_2" dir="s" state="M"/>
    <connection from="C3C2.110.00" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2.110.00" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2.110.00" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2.110.00" to="C2D2" fromLane="2" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_2_0" dir="r" state="M"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_2_1" dir="r" state="M"/>
    <connection from="D0C0" to="D0C0.110.00" fromLane="0" toLane="0" via=":D0C0.110.00_0_0" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.110.00" fromLane="1" toLane="1" via=":D0C0.110.00_0_1" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.110.00" fromLane="1" toLane="2" via=":D0C0.110.00_0_2" dir="s" state="M"/>
    <connection from="D0C0.110.00" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="O"/>
    <connection from="D0C0.110.00" to="C0B0" fromLane="1" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="D0C0.110.00" to="C0B0" fromLane="2" toLane="1" via=":C0_4_1" tl="C0" linkIndex="5" dir="s" state="O"/>
    <connection from="D0D1" to="D0D1.110.00" fromLane="0" toLane="0" via=":D0D1.110.00_0_0" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.110.00" fromLane="1" toLane="1" via=":D0D1.110.00_0_1" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.110.00" fromLane="1" toLane="2" via=":D0D1.110.00_0_2" dir="s" state="M"/>
    <connection from="D0D1.110.00" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="s" state="O"/>
    <connection from="D0D1.110.00" to="D1D2" fromLane="1" toLane="1" via=":D1_3_1" tl="D1" linkIndex="4" dir="s" state="O"/>
    <connection from="D0D1.110.00" to="D1C1" fromLane="2" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1C1" to="D1C1.110.00" fromLane="0" toLane="0" via=":D1C1.110.00_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.110.00" fromLane="1" toLane="1" via=":D1C1.110.00_0_1" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.110.00" fromLane="1" toLane="2" via=":D1C1.110.00_0_2" dir="s" state="M"/>
    <connection from="D1C1.110.00" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1.110.00" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1.110.00" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1.110.00" to="C1C0" fromLane="2" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" dir="r" state="M"/>
    <connection from="D1D2" to="D1D2.110.00" fromLane="0" toLane="0" via=":D1D2.110.00_0_0" dir="s" state="M"/>
    <connection from="D1D2" to="D1D2.110.00" fromLane="1" toLane="1" via=":D1D2.110.00_0_1" dir="s" state="M"/>
    <connection from="D1D2" to="D1D2.110.00" fromLane="1" toLane="2" via=":D1D2.110.00_0_2" dir="s" state="M"/>
    <connection from="D1D2.110.00" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="s" state="O"/>
    <connection from="D1D2.110.00" to="D2D3" fromLane="1" toLane="1" via=":D2_3_1" tl="D2" linkIndex="4" dir="s" state="O"/>
    <connection from="D1D2.110.00" to="D2C2" fromLane="2" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2C2" to="D2C2.110.00" fromLane="0" toLane="0" via=":D2C2.110.00_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.110.00" fromLane="1" toLane="1" via=":D2C2.110.00_0_1" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.110.00" fromLane="1" toLane="2" via=":D2C2.110.00_0_2" dir="s" state="M"/>
    <connection from="D2C2.110.00" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2.110.00" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2.110.00" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2.110.00" to="C2C1" fromLane="2" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D2D1.110.00" fromLane="0" toLane="0" via=":D2D1.110.00_0_0" dir="s" state="M"/>
    <connection from="D2D1" to="D2D1.110.00" fromLane="1" toLane="1" via=":D2D1.110.00_0_1" dir="s" state="M"/>
    <connection from="D2D1" to="D2D1.110.00" fromLane="1" toLane="2" via=":D2D1.110.00_0_2" dir="s" state="M"/>
    <connection from="D2D1.110.00" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1.110.00" to="D1D0" fromLane="1" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1.110.00" to="D1D0" fromLane="2" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="l" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_1" dir="l" state="M"/>
    <connection from="D3C3" to="D3C3.110.00" fromLane="0" toLane="0" via=":D3C3.110.00_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="D3C3.110.00" fromLane="1" toLane="1" via=":D3C3.110.00_0_1" dir="s" state="M"/>
    <connection from="D3C3" to="D3C3.110.00" fromLane="1" toLane="2" via=":D3C3.110.00_0_2" dir="s" state="M"/>
    <connection from="D3C3.110.00" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="s" state="O"/>
    <connection from="D3C3.110.00" to="C3B3" fromLane="1" toLane="1" via=":C3_0_1" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="D3C3.110.00" to="C3C2" fromLane="2" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="D3D2" to="D3D2.110.00" fromLane="0" toLane="0" via=":D3D2.110.00_0_0" dir="s" state="M"/>
    <connection from="D3D2" to="D3D2.110.00" fromLane="1" toLane="1" via=":D3D2.110.00_0_1" dir="s" state="M"/>
    <connection from="D3D2" to="D3D2.110.00" fromLane="1" toLane="2" via=":D3D2.110.00_0_2" dir="s" state="M"/>
    <connection from="D3D2.110.00" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2.110.00" to="D2D1" fromLane="1" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2.110.00" to="D2D1" fromLane="2" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A0A1.110.00_0" to="A0A1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0A1.110.00_0" to="A0A1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0A1.110.00_0" to="A0A1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0B0.110.00_0" to="A0B0.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.110.00_0" to="A0B0.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0B0.110.00_0" to="A0B0.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_9_0" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A2.110.00_0" to="A1A2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A2.110.00_0" to="A1A2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A2.110.00_0" to="A1A2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B1.110.00_0" to="A1B1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.110.00_0" to="A1B1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.110.00_0" to="A1B1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2A1.110.00_0" to="A2A1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2A1.110.00_0" to="A2A1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2A1.110.00_0" to="A2A1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2B2.110.00_0" to="A2B2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2B2.110.00_0" to="A2B2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2B2.110.00_0" to="A2B2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3A2.110.00_0" to="A3A2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3A2.110.00_0" to="A3A2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3A2.110.00_0" to="A3A2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3B3.110.00_0" to="A3B3.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3B3.110.00_0" to="A3B3.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3B3.110.00_0" to="A3B3.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" via=":B0_9_0" dir="l" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0B1.110.00_0" to="B0B1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0B1.110.00_0" to="B0B1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0B1.110.00_0" to="B0B1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0C0.110.00_0" to="B0C0.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0C0.110.00_0" to="B0C0.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0C0.110.00_0" to="B0C0.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1A1.110.00_0" to="B1A1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.110.00_0" to="B1A1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1A1.110.00_0" to="B1A1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B0.110.00_0" to="B1B0.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B0.110.00_0" to="B1B0.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B0.110.00_0" to="B1B0.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B2.110.00_0" to="B1B2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B2.110.00_0" to="B1B2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B2.110.00_0" to="B1B2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1C1.110.00_0" to="B1C1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1C1.110.00_0" to="B1C1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1C1.110.00_0" to="B1C1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2A2.110.00_0" to="B2A2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2A2.110.00_0" to="B2A2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2A2.110.00_0" to="B2A2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2B1.110.00_0" to="B2B1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B1.110.00_0" to="B2B1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B1.110.00_0" to="B2B1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2B3.110.00_0" to="B2B3.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B3.110.00_0" to="B2B3.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B3.110.00_0" to="B2B3.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2C2.110.00_0" to="B2C2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2C2.110.00_0" to="B2C2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2C2.110.00_0" to="B2C2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="1" via=":B3_9_0" dir="l" state="m"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_7" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3B2.110.00_0" to="B3B2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3B2.110.00_0" to="B3B2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3B2.110.00_0" to="B3B2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3C3.110.00_0" to="B3C3.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3C3.110.00_0" to="B3C3.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3C3.110.00_0" to="B3C3.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="1" via=":C0_9_0" dir="l" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0B0.110.00_0" to="C0B0.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0B0.110.00_0" to="C0B0.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0B0.110.00_0" to="C0B0.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0C1.110.00_0" to="C0C1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0C1.110.00_0" to="C0C1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0C1.110.00_0" to="C0C1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1B1.110.00_0" to="C1B1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1B1.110.00_0" to="C1B1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1B1.110.00_0" to="C1B1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C0.110.00_0" to="C1C0.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C0.110.00_0" to="C1C0.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C0.110.00_0" to="C1C0.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C2.110.00_0" to="C1C2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C2.110.00_0" to="C1C2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C2.110.00_0" to="C1C2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1D1.110.00_0" to="C1D1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1D1.110.00_0" to="C1D1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1D1.110.00_0" to="C1D1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2B2.110.00_0" to="C2B2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2B2.110.00_0" to="C2B2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2B2.110.00_0" to="C2B2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2C1.110.00_0" to="C2C1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C1.110.00_0" to="C2C1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C1.110.00_0" to="C2C1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2C3.110.00_0" to="C2C3.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C3.110.00_0" to="C2C3.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C3.110.00_0" to="C2C3.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2D2.110.00_0" to="C2D2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2D2.110.00_0" to="C2D2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2D2.110.00_0" to="C2D2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="1" via=":C3_9_0" dir="l" state="m"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_7" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3B3.110.00_0" to="C3B3.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3B3.110.00_0" to="C3B3.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3B3.110.00_0" to="C3B3.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3C2.110.00_0" to="C3C2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3C2.110.00_0" to="C3C2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3C2.110.00_0" to="C3C2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D0C0.110.00_0" to="D0C0.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0C0.110.00_0" to="D0C0.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0C0.110.00_0" to="D0C0.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0D1.110.00_0" to="D0D1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0D1.110.00_0" to="D0D1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0D1.110.00_0" to="D0D1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="1" via=":D1_9_0" dir="l" state="m"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_6" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_6" to="D1D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_8" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1C1.110.00_0" to="D1C1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1C1.110.00_0" to="D1C1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1C1.110.00_0" to="D1C1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1D2.110.00_0" to="D1D2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D2.110.00_0" to="D1D2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D2.110.00_0" to="D1D2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="1" via=":D2_9_0" dir="l" state="m"/>
    <connection from=":D2_9" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_6" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_6" to="D2D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_8" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2C2.110.00_0" to="D2C2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2C2.110.00_0" to="D2C2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2C2.110.00_0" to="D2C2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2D1.110.00_0" to="D2D1.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2D1.110.00_0" to="D2D1.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2D1.110.00_0" to="D2D1.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3C3.110.00_0" to="D3C3.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3C3.110.00_0" to="D3C3.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3C3.110.00_0" to="D3C3.110.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3D2.110.00_0" to="D3D2.110.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3D2.110.00_0" to="D3D2.110.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3D2.110.00_0" to="D3D2.110.00" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
