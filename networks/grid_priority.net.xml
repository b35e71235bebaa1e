<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T04:36:02.933947+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.x-number value="5"/>
        <grid.y-number value="4"/>
        <grid.x-length value="130"/>
        <grid.y-length value="110"/>
    </grid_network>

    <output>
        <output-file value="grid_priority.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="13.89"/>
        <default.junctions.type value="priority"/>
    </building_defaults>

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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,520.00,330.00" origBoundary="0.00,0.00,520.00,330.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="-1.75,3.50 -1.42,1.20 -0.44,-0.44 1.20,-1.42 3.50,-1.75"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="3.50,1.75 2.73,1.86 2.19,2.19 1.86,2.73 1.75,3.50"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-1.75,117.50 -1.75,102.50"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="-1.75,117.50 -1.17,113.45 -0.96,113.10"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="-0.96,113.10 0.56,110.56 3.45,108.83 7.50,108.25"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,111.75 4.98,112.11 3.19,113.19 2.11,114.98 1.75,117.50"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="7.50,111.75 3.45,111.17 0.56,109.44 -1.17,106.55 -1.75,102.50"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,102.50 2.11,105.02 3.19,106.81 4.98,107.89 7.50,108.25"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="1.75,102.50 1.75,117.50"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-1.75,227.50 -1.75,212.50"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="-1.75,227.50 -1.17,223.45 -0.96,223.10"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="-0.96,223.10 0.56,220.56 3.45,218.83 7.50,218.25"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,221.75 4.98,222.11 3.19,223.19 2.11,224.98 1.75,227.50"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="7.50,221.75 3.45,221.17 0.56,219.44 -1.17,216.55 -1.75,212.50"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,212.50 2.11,215.02 3.19,216.81 4.98,217.89 7.50,218.25"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="1.75,212.50 1.75,227.50"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="3.50,331.75 1.20,331.42 -0.44,330.44 -1.42,328.80 -1.75,326.50"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="1.75,326.50 1.86,327.27 2.19,327.81 2.73,328.14 3.50,328.25"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="128.25,7.50 127.89,4.98 126.81,3.19 125.02,2.11 122.50,1.75"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="128.25,7.50 128.83,3.45 130.56,0.56 133.45,-1.17 137.50,-1.75"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="137.50,1.75 134.98,2.11 133.19,3.19 132.11,4.98 131.75,7.50"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="15.00" width="3.50" shape="137.50,1.75 122.50,1.75"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="122.50,-1.75 137.50,-1.75"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.22" length="4.50" width="3.50" shape="122.50,-1.75 126.55,-1.17 126.90,-0.96"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="126.90,-0.96 129.44,0.56 131.17,3.45 131.75,7.50"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="128.25,117.50 127.89,114.98 126.81,113.19 125.02,112.11 122.50,111.75"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="128.25,117.50 128.25,102.50"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="128.25,117.50 129.08,114.22 129.74,113.31"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="129.74,113.31 131.24,111.24 134.22,109.08 137.50,108.25"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="137.50,111.75 134.98,112.11 133.19,113.19 132.11,114.98 131.75,117.50"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="137.50,111.75 122.50,111.75"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="137.50,111.75 134.22,110.92 131.24,108.76 129.08,105.78 128.25,102.50"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="131.75,102.50 132.11,105.02 133.19,106.81 134.98,107.89 137.50,108.25"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="131.75,102.50 131.75,117.50"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="131.75,102.50 130.92,105.78 130.26,106.69"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="130.26,106.69 128.76,108.76 125.78,110.92 122.50,111.75"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="122.50,108.25 125.02,107.89 126.81,106.81 127.89,105.02 128.25,102.50"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="122.50,108.25 137.50,108.25"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="122.50,108.25 125.78,109.08 128.76,111.24 130.92,114.22 131.75,117.50"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="128.25,227.50 127.89,224.98 126.81,223.19 125.02,222.11 122.50,221.75"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="128.25,227.50 128.25,212.50"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="128.25,227.50 129.08,224.22 129.74,223.31"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="129.74,223.31 131.24,221.24 134.22,219.08 137.50,218.25"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="137.50,221.75 134.98,222.11 133.19,223.19 132.11,224.98 131.75,227.50"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="137.50,221.75 122.50,221.75"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="137.50,221.75 134.22,220.92 131.24,218.76 129.08,215.78 128.25,212.50"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="131.75,212.50 132.11,215.02 133.19,216.81 134.98,217.89 137.50,218.25"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="131.75,212.50 131.75,227.50"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="131.75,212.50 130.92,215.78 130.26,216.69"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="130.26,216.69 128.76,218.76 125.78,220.92 122.50,221.75"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="122.50,218.25 125.02,217.89 126.81,216.81 127.89,215.02 128.25,212.50"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="122.50,218.25 137.50,218.25"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="122.50,218.25 125.78,219.08 128.76,221.24 130.92,224.22 131.75,227.50"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="137.50,331.75 122.50,331.75"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="137.50,331.75 133.45,331.17 133.10,330.96"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="133.10,330.96 130.56,329.44 128.83,326.55 128.25,322.50"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="131.75,322.50 132.11,325.02 133.19,326.81 134.98,327.89 137.50,328.25"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="131.75,322.50 131.17,326.55 129.44,329.44 126.55,331.17 122.50,331.75"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="122.50,328.25 125.02,327.89 126.81,326.81 127.89,325.02 128.25,322.50"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="122.50,328.25 137.50,328.25"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="258.25,7.50 257.89,4.98 256.81,3.19 255.02,2.11 252.50,1.75"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="258.25,7.50 258.83,3.45 260.56,0.56 263.45,-1.17 267.50,-1.75"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="267.50,1.75 264.98,2.11 263.19,3.19 262.11,4.98 261.75,7.50"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="13.89" length="15.00" width="3.50" shape="267.50,1.75 252.50,1.75"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="252.50,-1.75 267.50,-1.75"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.22" length="4.50" width="3.50" shape="252.50,-1.75 256.55,-1.17 256.90,-0.96"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="256.90,-0.96 259.44,0.56 261.17,3.45 261.75,7.50"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="258.25,117.50 257.89,114.98 256.81,113.19 255.02,112.11 252.50,111.75"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="258.25,117.50 258.25,102.50"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="258.25,117.50 259.08,114.22 259.74,113.31"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="259.74,113.31 261.24,111.24 264.22,109.08 267.50,108.25"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="267.50,111.75 264.98,112.11 263.19,113.19 262.11,114.98 261.75,117.50"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="267.50,111.75 252.50,111.75"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="267.50,111.75 264.22,110.92 261.24,108.76 259.08,105.78 258.25,102.50"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="261.75,102.50 262.11,105.02 263.19,106.81 264.98,107.89 267.50,108.25"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="261.75,102.50 261.75,117.50"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="261.75,102.50 260.92,105.78 260.26,106.69"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="260.26,106.69 258.76,108.76 255.78,110.92 252.50,111.75"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="252.50,108.25 255.02,107.89 256.81,106.81 257.89,105.02 258.25,102.50"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="252.50,108.25 267.50,108.25"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="252.50,108.25 255.78,109.08 258.76,111.24 260.92,114.22 261.75,117.50"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="258.25,227.50 257.89,224.98 256.81,223.19 255.02,222.11 252.50,221.75"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="258.25,227.50 258.25,212.50"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="258.25,227.50 259.08,224.22 259.74,223.31"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="259.74,223.31 261.24,221.24 264.22,219.08 267.50,218.25"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="267.50,221.75 264.98,222.11 263.19,223.19 262.11,224.98 261.75,227.50"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="267.50,221.75 252.50,221.75"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="267.50,221.75 264.22,220.92 261.24,218.76 259.08,215.78 258.25,212.50"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="261.75,212.50 262.11,215.02 263.19,216.81 264.98,217.89 267.50,218.25"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="261.75,212.50 261.75,227.50"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="261.75,212.50 260.92,215.78 260.26,216.69"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="260.26,216.69 258.76,218.76 255.78,220.92 252.50,221.75"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="252.50,218.25 255.02,217.89 256.81,216.81 257.89,215.02 258.25,212.50"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="252.50,218.25 267.50,218.25"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="252.50,218.25 255.78,219.08 258.76,221.24 260.92,224.22 261.75,227.50"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="267.50,331.75 252.50,331.75"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="267.50,331.75 263.45,331.17 263.10,330.96"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="263.10,330.96 260.56,329.44 258.83,326.55 258.25,322.50"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="261.75,322.50 262.11,325.02 263.19,326.81 264.98,327.89 267.50,328.25"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="261.75,322.50 261.17,326.55 259.44,329.44 256.55,331.17 252.50,331.75"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="252.50,328.25 255.02,327.89 256.81,326.81 257.89,325.02 258.25,322.50"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="252.50,328.25 267.50,328.25"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="388.25,7.50 387.89,4.98 386.81,3.19 385.02,2.11 382.50,1.75"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="388.25,7.50 388.83,3.45 390.56,0.56 393.45,-1.17 397.50,-1.75"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="397.50,1.75 394.98,2.11 393.19,3.19 392.11,4.98 391.75,7.50"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="13.89" length="15.00" width="3.50" shape="397.50,1.75 382.50,1.75"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="382.50,-1.75 397.50,-1.75"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.22" length="4.50" width="3.50" shape="382.50,-1.75 386.55,-1.17 386.90,-0.96"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="386.90,-0.96 389.44,0.56 391.17,3.45 391.75,7.50"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="388.25,117.50 387.89,114.98 386.81,113.19 385.02,112.11 382.50,111.75"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="388.25,117.50 388.25,102.50"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="388.25,117.50 389.08,114.22 389.74,113.31"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="389.74,113.31 391.24,111.24 394.22,109.08 397.50,108.25"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="397.50,111.75 394.98,112.11 393.19,113.19 392.11,114.98 391.75,117.50"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="397.50,111.75 382.50,111.75"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="397.50,111.75 394.22,110.92 391.24,108.76 389.08,105.78 388.25,102.50"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="391.75,102.50 392.11,105.02 393.19,106.81 394.98,107.89 397.50,108.25"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="391.75,102.50 391.75,117.50"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="391.75,102.50 390.92,105.78 390.26,106.69"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="390.26,106.69 388.76,108.76 385.78,110.92 382.50,111.75"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="382.50,108.25 385.02,107.89 386.81,106.81 387.89,105.02 388.25,102.50"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="382.50,108.25 397.50,108.25"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="382.50,108.25 385.78,109.08 388.76,111.24 390.92,114.22 391.75,117.50"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="388.25,227.50 387.89,224.98 386.81,223.19 385.02,222.11 382.50,221.75"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="388.25,227.50 388.25,212.50"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="388.25,227.50 389.08,224.22 389.74,223.31"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="389.74,223.31 391.24,221.24 394.22,219.08 397.50,218.25"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="397.50,221.75 394.98,222.11 393.19,223.19 392.11,224.98 391.75,227.50"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="397.50,221.75 382.50,221.75"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="397.50,221.75 394.22,220.92 391.24,218.76 389.08,215.78 388.25,212.50"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="391.75,212.50 392.11,215.02 393.19,216.81 394.98,217.89 397.50,218.25"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="391.75,212.50 391.75,227.50"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="391.75,212.50 390.92,215.78 390.26,216.69"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="390.26,216.69 388.76,218.76 385.78,220.92 382.50,221.75"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="382.50,218.25 385.02,217.89 386.81,216.81 387.89,215.02 388.25,212.50"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="382.50,218.25 397.50,218.25"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="382.50,218.25 385.78,219.08 388.76,221.24 390.92,224.22 391.75,227.50"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="397.50,331.75 382.50,331.75"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="397.50,331.75 393.45,331.17 393.10,330.96"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="393.10,330.96 390.56,329.44 388.83,326.55 388.25,322.50"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="391.75,322.50 392.11,325.02 393.19,326.81 394.98,327.89 397.50,328.25"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="391.75,322.50 391.17,326.55 389.44,329.44 386.55,331.17 382.50,331.75"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="382.50,328.25 385.02,327.89 386.81,326.81 387.89,325.02 388.25,322.50"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="382.50,328.25 397.50,328.25"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="518.25,3.50 518.14,2.73 517.81,2.19 517.27,1.86 516.50,1.75"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="6.36" length="8.47" width="3.50" shape="516.50,-1.75 518.80,-1.42 520.44,-0.44 521.42,1.20 521.75,3.50"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="518.25,117.50 517.89,114.98 516.81,113.19 515.02,112.11 512.50,111.75"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="518.25,117.50 518.25,102.50"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="13.89" length="15.00" width="3.50" shape="521.75,102.50 521.75,117.50"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="8.22" length="4.50" width="3.50" shape="521.75,102.50 521.17,106.55 520.96,106.90"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="520.96,106.90 519.44,109.44 516.55,111.17 512.50,111.75"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="512.50,108.25 515.02,107.89 516.81,106.81 517.89,105.02 518.25,102.50"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="8.22" length="14.92" width="3.50" shape="512.50,108.25 516.55,108.83 519.44,110.56 521.17,113.45 521.75,117.50"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="518.25,227.50 517.89,224.98 516.81,223.19 515.02,222.11 512.50,221.75"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="518.25,227.50 518.25,212.50"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="13.89" length="15.00" width="3.50" shape="521.75,212.50 521.75,227.50"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="8.22" length="4.50" width="3.50" shape="521.75,212.50 521.17,216.55 520.96,216.90"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="520.96,216.90 519.44,219.44 516.55,221.17 512.50,221.75"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="512.50,218.25 515.02,217.89 516.81,216.81 517.89,215.02 518.25,212.50"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="8.22" length="14.92" width="3.50" shape="512.50,218.25 516.55,218.83 519.44,220.56 521.17,223.45 521.75,227.50"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="521.75,326.50 521.42,328.80 520.44,330.44 518.80,331.42 516.50,331.75"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="516.50,328.25 517.27,328.14 517.81,327.81 518.14,327.27 518.25,326.50"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="99.00" width="3.50" shape="1.75,3.50 1.75,102.50"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="119.00" width="3.50" shape="3.50,-1.75 122.50,-1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="99.00" width="3.50" shape="-1.75,102.50 -1.75,3.50"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="1.75,117.50 1.75,212.50"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="7.50,108.25 122.50,108.25"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="-1.75,212.50 -1.75,117.50"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="99.00" width="3.50" shape="1.75,227.50 1.75,326.50"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="7.50,218.25 122.50,218.25"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="99.00" width="3.50" shape="-1.75,326.50 -1.75,227.50"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="119.00" width="3.50" shape="3.50,328.25 122.50,328.25"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="119.00" width="3.50" shape="122.50,1.75 3.50,1.75"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="131.75,7.50 131.75,102.50"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="115.00" width="3.50" shape="137.50,-1.75 252.50,-1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="122.50,111.75 7.50,111.75"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="95.00" width="3.50" shape="128.25,102.50 128.25,7.50"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="131.75,117.50 131.75,212.50"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="137.50,108.25 252.50,108.25"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="122.50,221.75 7.50,221.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="128.25,212.50 128.25,117.50"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="95.00" width="3.50" shape="131.75,227.50 131.75,322.50"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="137.50,218.25 252.50,218.25"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="119.00" width="3.50" shape="122.50,331.75 3.50,331.75"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="128.25,322.50 128.25,227.50"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="115.00" width="3.50" shape="137.50,328.25 252.50,328.25"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="115.00" width="3.50" shape="252.50,1.75 137.50,1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="261.75,7.50 261.75,102.50"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="115.00" width="3.50" shape="267.50,-1.75 382.50,-1.75"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="252.50,111.75 137.50,111.75"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="95.00" width="3.50" shape="258.25,102.50 258.25,7.50"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="261.75,117.50 261.75,212.50"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="267.50,108.25 382.50,108.25"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="252.50,221.75 137.50,221.75"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="258.25,212.50 258.25,117.50"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="95.00" width="3.50" shape="261.75,227.50 261.75,322.50"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="267.50,218.25 382.50,218.25"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="115.00" width="3.50" shape="252.50,331.75 137.50,331.75"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="258.25,322.50 258.25,227.50"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="115.00" width="3.50" shape="267.50,328.25 382.50,328.25"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="115.00" width="3.50" shape="382.50,1.75 267.50,1.75"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="391.75,7.50 391.75,102.50"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="119.00" width="3.50" shape="397.50,-1.75 516.50,-1.75"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="382.50,111.75 267.50,111.75"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="95.00" width="3.50" shape="388.25,102.50 388.25,7.50"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="391.75,117.50 391.75,212.50"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="397.50,108.25 512.50,108.25"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="382.50,221.75 267.50,221.75"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="388.25,212.50 388.25,117.50"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="95.00" width="3.50" shape="391.75,227.50 391.75,322.50"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="397.50,218.25 512.50,218.25"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="115.00" width="3.50" shape="382.50,331.75 267.50,331.75"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="388.25,322.50 388.25,227.50"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="119.00" width="3.50" shape="397.50,328.25 516.50,328.25"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="119.00" width="3.50" shape="516.50,1.75 397.50,1.75"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="99.00" width="3.50" shape="521.75,3.50 521.75,102.50"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="115.00" width="3.50" shape="512.50,111.75 397.50,111.75"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="99.00" width="3.50" shape="518.25,102.50 518.25,3.50"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="95.00" width="3.50" shape="521.75,117.50 521.75,212.50"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="115.00" width="3.50" shape="512.50,221.75 397.50,221.75"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="95.00" width="3.50" shape="518.25,212.50 518.25,117.50"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="99.00" width="3.50" shape="521.75,227.50 521.75,326.50"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="119.00" width="3.50" shape="516.50,331.75 397.50,331.75"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="99.00" width="3.50" shape="518.25,326.50 518.25,227.50"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 B0A0_0" intLanes=":A0_0_0 :A0_1_0" shape="-3.50,3.50 3.50,3.50 3.50,-3.50 1.36,-3.31 -0.39,-2.72 -1.75,-1.75 -2.72,-0.39 -3.31,1.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="110.00" incLanes="A2A1_0 B1A1_0 A0A1_0" intLanes=":A1_0_0 :A1_6_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="-3.50,117.50 3.50,117.50 3.94,115.28 4.50,114.50 5.28,113.94 6.28,113.61 7.50,113.50 7.50,106.50 5.28,106.06 4.50,105.50 3.94,104.72 3.61,103.72 3.50,102.50 -3.50,102.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="220.00" incLanes="A3A2_0 B2A2_0 A1A2_0" intLanes=":A2_0_0 :A2_6_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_5_0" shape="-3.50,227.50 3.50,227.50 3.94,225.28 4.50,224.50 5.28,223.94 6.28,223.61 7.50,223.50 7.50,216.50 5.28,216.06 4.50,215.50 3.94,214.72 3.61,213.72 3.50,212.50 -3.50,212.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="330.00" incLanes="B3A3_0 A2A3_0" intLanes=":A3_0_0 :A3_1_0" shape="3.50,333.50 3.50,326.50 -3.50,326.50 -3.31,328.64 -2.72,330.39 -1.75,331.75 -0.39,332.72 1.36,333.31">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="130.00" y="0.00" incLanes="B1B0_0 C0B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_6_0" shape="126.50,7.50 133.50,7.50 133.94,5.28 134.50,4.50 135.28,3.94 136.28,3.61 137.50,3.50 137.50,-3.50 122.50,-3.50 122.50,3.50 124.72,3.94 125.50,4.50 126.06,5.28 126.39,6.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="130.00" y="110.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_13_0 :B1_9_0 :B1_10_0 :B1_11_0" shape="126.50,117.50 133.50,117.50 133.94,115.28 134.50,114.50 135.28,113.94 136.28,113.61 137.50,113.50 137.50,106.50 135.28,106.06 134.50,105.50 133.94,104.72 133.61,103.72 133.50,102.50 126.50,102.50 126.06,104.72 125.50,105.50 124.72,106.06 123.72,106.39 122.50,106.50 122.50,113.50 124.72,113.94 125.50,114.50 126.06,115.28 126.39,116.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="130.00" y="220.00" incLanes="B3B2_0 C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_13_0 :B2_9_0 :B2_10_0 :B2_11_0" shape="126.50,227.50 133.50,227.50 133.94,225.28 134.50,224.50 135.28,223.94 136.28,223.61 137.50,223.50 137.50,216.50 135.28,216.06 134.50,215.50 133.94,214.72 133.61,213.72 133.50,212.50 126.50,212.50 126.06,214.72 125.50,215.50 124.72,216.06 123.72,216.39 122.50,216.50 122.50,223.50 124.72,223.94 125.50,224.50 126.06,225.28 126.39,226.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="130.00" y="330.00" incLanes="C3B3_0 B2B3_0 A3B3_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0" shape="137.50,333.50 137.50,326.50 135.28,326.06 134.50,325.50 133.94,324.72 133.61,323.72 133.50,322.50 126.50,322.50 126.06,324.72 125.50,325.50 124.72,326.06 123.72,326.39 122.50,326.50 122.50,333.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="260.00" y="0.00" incLanes="C1C0_0 D0C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_6_0" shape="256.50,7.50 263.50,7.50 263.94,5.28 264.50,4.50 265.28,3.94 266.28,3.61 267.50,3.50 267.50,-3.50 252.50,-3.50 252.50,3.50 254.72,3.94 255.50,4.50 256.06,5.28 256.39,6.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="260.00" y="110.00" incLanes="C2C1_0 D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_13_0 :C1_9_0 :C1_10_0 :C1_11_0" shape="256.50,117.50 263.50,117.50 263.94,115.28 264.50,114.50 265.28,113.94 266.28,113.61 267.50,113.50 267.50,106.50 265.28,106.06 264.50,105.50 263.94,104.72 263.61,103.72 263.50,102.50 256.50,102.50 256.06,104.72 255.50,105.50 254.72,106.06 253.72,106.39 252.50,106.50 252.50,113.50 254.72,113.94 255.50,114.50 256.06,115.28 256.39,116.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="260.00" y="220.00" incLanes="C3C2_0 D2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_12_0 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_13_0 :C2_9_0 :C2_10_0 :C2_11_0" shape="256.50,227.50 263.50,227.50 263.94,225.28 264.50,224.50 265.28,223.94 266.28,223.61 267.50,223.50 267.50,216.50 265.28,216.06 264.50,215.50 263.94,214.72 263.61,213.72 263.50,212.50 256.50,212.50 256.06,214.72 255.50,215.50 254.72,216.06 253.72,216.39 252.50,216.50 252.50,223.50 254.72,223.94 255.50,224.50 256.06,225.28 256.39,226.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="260.00" y="330.00" incLanes="D3C3_0 C2C3_0 B3C3_0" intLanes=":C3_0_0 :C3_6_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0" shape="267.50,333.50 267.50,326.50 265.28,326.06 264.50,325.50 263.94,324.72 263.61,323.72 263.50,322.50 256.50,322.50 256.06,324.72 255.50,325.50 254.72,326.06 253.72,326.39 252.50,326.50 252.50,333.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="390.00" y="0.00" incLanes="D1D0_0 E0D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_6_0" shape="386.50,7.50 393.50,7.50 393.94,5.28 394.50,4.50 395.28,3.94 396.28,3.61 397.50,3.50 397.50,-3.50 382.50,-3.50 382.50,3.50 384.72,3.94 385.50,4.50 386.06,5.28 386.39,6.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="D1" type="priority" x="390.00" y="110.00" incLanes="D2D1_0 E1D1_0 D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_13_0 :D1_9_0 :D1_10_0 :D1_11_0" shape="386.50,117.50 393.50,117.50 393.94,115.28 394.50,114.50 395.28,113.94 396.28,113.61 397.50,113.50 397.50,106.50 395.28,106.06 394.50,105.50 393.94,104.72 393.61,103.72 393.50,102.50 386.50,102.50 386.06,104.72 385.50,105.50 384.72,106.06 383.72,106.39 382.50,106.50 382.50,113.50 384.72,113.94 385.50,114.50 386.06,115.28 386.39,116.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="390.00" y="220.00" incLanes="D3D2_0 E2D2_0 D1D2_0 C2D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_12_0 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_13_0 :D2_9_0 :D2_10_0 :D2_11_0" shape="386.50,227.50 393.50,227.50 393.94,225.28 394.50,224.50 395.28,223.94 396.28,223.61 397.50,223.50 397.50,216.50 395.28,216.06 394.50,215.50 393.94,214.72 393.61,213.72 393.50,212.50 386.50,212.50 386.06,214.72 385.50,215.50 384.72,216.06 383.72,216.39 382.50,216.50 382.50,223.50 384.72,223.94 385.50,224.50 386.06,225.28 386.39,226.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="390.00" y="330.00" incLanes="E3D3_0 D2D3_0 C3D3_0" intLanes=":D3_0_0 :D3_6_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_5_0" shape="397.50,333.50 397.50,326.50 395.28,326.06 394.50,325.50 393.94,324.72 393.61,323.72 393.50,322.50 386.50,322.50 386.06,324.72 385.50,325.50 384.72,326.06 383.72,326.39 382.50,326.50 382.50,333.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="E0" type="priority" x="520.00" y="0.00" incLanes="E1E0_0 D0E0_0" intLanes=":E0_0_0 :E0_1_0" shape="516.50,3.50 523.50,3.50 523.31,1.36 522.72,-0.39 521.75,-1.75 520.39,-2.72 518.64,-3.31 516.50,-3.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="E1" type="priority" x="520.00" y="110.00" incLanes="E2E1_0 E0E1_0 D1E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_2_0 :E1_6_0 :E1_4_0 :E1_5_0" shape="516.50,117.50 523.50,117.50 523.50,102.50 516.50,102.50 516.06,104.72 515.50,105.50 514.72,106.06 513.72,106.39 512.50,106.50 512.50,113.50 514.72,113.94 515.50,114.50 516.06,115.28 516.39,116.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="520.00" y="220.00" incLanes="E3E2_0 E1E2_0 D2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_2_0 :E2_6_0 :E2_4_0 :E2_5_0" shape="516.50,227.50 523.50,227.50 523.50,212.50 516.50,212.50 516.06,214.72 515.50,215.50 514.72,216.06 513.72,216.39 512.50,216.50 512.50,223.50 514.72,223.94 515.50,224.50 516.06,225.28 516.39,226.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="520.00" y="330.00" incLanes="E2E3_0 D3E3_0" intLanes=":E3_0_0 :E3_1_0" shape="523.50,326.50 516.50,326.50 516.50,333.50 518.64,333.31 520.39,332.72 521.75,331.75 522.72,330.39 523.31,328.64">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.96" y="113.10" incLanes=":A1_1_0 A0A1_0" intLanes=":A1_3_0 :A1_4_0 :A1_5_0"/>
    <junction id=":A2_6_0" type="internal" x="-0.96" y="223.10" incLanes=":A2_1_0 A1A2_0" intLanes=":A2_3_0 :A2_4_0 :A2_5_0"/>
    <junction id=":B0_6_0" type="internal" x="126.90" y="-0.96" incLanes=":B0_5_0 C0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0"/>
    <junction id=":B1_12_0" type="internal" x="129.74" y="113.31" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="130.26" y="106.69" incLanes=":B1_8_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B2_12_0" type="internal" x="129.74" y="223.31" incLanes=":B2_2_0 B1B2_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="130.26" y="216.69" incLanes=":B2_8_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B3_6_0" type="internal" x="133.10" y="330.96" incLanes=":B3_1_0 A3B3_0" intLanes=":B3_3_0 :B3_4_0 :B3_5_0"/>
    <junction id=":C0_6_0" type="internal" x="256.90" y="-0.96" incLanes=":C0_5_0 D0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0"/>
    <junction id=":C1_12_0" type="internal" x="259.74" y="113.31" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="260.26" y="106.69" incLanes=":C1_8_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C2_12_0" type="internal" x="259.74" y="223.31" incLanes=":C2_2_0 C1C2_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_13_0" type="internal" x="260.26" y="216.69" incLanes=":C2_8_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C3_6_0" type="internal" x="263.10" y="330.96" incLanes=":C3_1_0 B3C3_0" intLanes=":C3_3_0 :C3_4_0 :C3_5_0"/>
    <junction id=":D0_6_0" type="internal" x="386.90" y="-0.96" incLanes=":D0_5_0 E0D0_0" intLanes=":D0_1_0 :D0_2_0 :D0_3_0"/>
    <junction id=":D1_12_0" type="internal" x="389.74" y="113.31" incLanes=":D1_2_0 D0D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="390.26" y="106.69" incLanes=":D1_8_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D2_12_0" type="internal" x="389.74" y="223.31" incLanes=":D2_2_0 D1D2_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_13_0" type="internal" x="390.26" y="216.69" incLanes=":D2_8_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D3_6_0" type="internal" x="393.10" y="330.96" incLanes=":D3_1_0 C3D3_0" intLanes=":D3_3_0 :D3_4_0 :D3_5_0"/>
    <junction id=":E1_6_0" type="internal" x="520.96" y="106.90" incLanes=":E1_3_0 E2E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_5_0"/>
    <junction id=":E2_6_0" type="internal" x="520.96" y="216.90" incLanes=":E2_3_0 E3E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_5_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_4_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_5_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_1_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_1_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_1_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_1_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_8_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_4_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_2_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_3_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_7_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_8_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_2_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_3_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_5_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_4_0" dir="s" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_5_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_7_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_8_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_9_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_4_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_2_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_3_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_9_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_4_0" dir="r" state="M"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_5_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_3_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_8_0" dir="l" state="m"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_1_0" dir="l" state="M"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_5_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="m"/>
    <connection from="D1D0" to="D0E0" fromLane="0" toLane="0" via=":D0_1_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_6_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_8_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_4_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_5_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_5_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_2_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_2_0" dir="r" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_3_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_4_0" dir="r" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_5_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_2_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" dir="r" state="M"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_2_0" dir="r" state="M"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_3_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_2_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1D1" fromLane="0" toLane="0" via=":E1_3_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" dir="r" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" dir="s" state="m"/>
    <connection from="E1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_5_0" dir="l" state="m"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" dir="r" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_2_0" dir="s" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_3_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" dir="r" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" dir="s" state="m"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_5_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" dir="l" state="M"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_2" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_4" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" via=":B0_6_0" dir="l" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" via=":C0_6_0" dir="l" state="m"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" via=":C3_6_0" dir="l" state="m"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_4" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="0" via=":D0_6_0" dir="l" state="m"/>
    <connection from=":D0_6" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="0" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" via=":D3_6_0" dir="l" state="m"/>
    <connection from=":D3_6" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_3" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_2" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_3" to="E1D1" fromLane="0" toLane="0" via=":E1_6_0" dir="l" state="m"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_3" to="E2D2" fromLane="0" toLane="0" via=":E2_6_0" dir="l" state="m"/>
    <connection from=":E2_6" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
