<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T04:39:32.371817+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/old_town/town.nod.xml"/>
        <edge-files value="src/old_town/town.edg.xml"/>
        <connection-files value="src/old_town/town.con.xml"/>
    </input>

    <output>
        <output-file value="old_town.net.xml"/>
    </output>

    <building_defaults>
        <default.lanewidth value="3.5"/>
    </building_defaults>

    <tls_building>
        <tls.left-green.time value="8"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <pedestrian>
        <crossings.guess value="true"/>
    </pedestrian>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="20.00,40.00" convBoundary="0.00,0.00,670.00,560.00" origBoundary="-20.00,-40.00,650.00,520.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.95" length="10.84" width="3.50" shape="33.91,113.61 28.11,112.20 23.88,112.14 23.30,112.42"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="9.23" length="27.69" width="3.50" shape="36.03,106.94 29.82,103.10 27.95,97.63 29.96,91.44 35.40,85.44"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" disallow="pedestrian" speed="7.95" length="5.23" width="3.50" shape="23.30,112.42 21.19,113.44 20.06,116.10"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" disallow="pedestrian" speed="6.43" length="12.59" width="3.50" shape="37.59,88.17 34.93,90.93 34.31,93.31 35.74,95.31 39.21,96.93"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" disallow="pedestrian" speed="11.11" length="33.82" width="3.50" shape="37.59,88.17 30.52,94.69 25.25,101.52 21.76,108.66 20.06,116.10"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="11.11" length="36.59" width="3.50" shape="16.58,115.74 18.42,107.60 22.16,99.84 27.83,92.45 35.40,85.44"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" disallow="pedestrian" speed="11.07" length="32.37" width="3.50" shape="16.58,115.74 18.63,106.50 22.68,100.83 29.07,98.74 38.15,100.27"/>
        <lane id=":A0_5_1" index="1" disallow="pedestrian" speed="10.44" length="28.64" width="3.50" shape="16.58,115.74 18.58,108.21 22.66,103.68 28.83,102.14 37.09,103.60"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0_A1 A1_A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="37.84,94.66 31.47,114.67" outlineShape="39.74,95.26 33.35,115.37 29.97,114.32 29.51,114.24 29.56,114.06 35.93,94.05 36.63,92.16 36.54,92.90 37.01,93.80 38.08,94.58"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0_B1 B1_A0">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="32.75,85.32 37.12,90.79" outlineShape="34.31,84.07 38.68,89.54 37.37,90.77 36.66,91.89 36.54,92.90 36.89,93.56 35.56,92.04 31.19,86.57 31.30,86.72"/>
    </edge>
    <edge id=":A0_c2" function="crossing" crossingEdges="A0_W W_A0">
        <lane id=":A0_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="22.01,114.30 15.05,113.57" outlineShape="21.80,116.29 14.84,115.55 14.74,115.54 15.57,111.61 15.26,111.58 22.22,112.31 24.54,113.86 23.30,114.16 22.26,115.00"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.32" width="4.00" shape="21.80,116.29 24.29,116.55 32.62,117.66 33.38,115.27 29.97,114.32 27.16,113.82 24.94,113.76 23.30,114.16 22.26,115.00"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="39.74,95.26 40.50,92.88 40.24,91.49 38.68,89.54 37.37,90.77 36.66,91.89 36.54,92.90 37.01,93.80 38.08,94.58"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="2.78" length="24.56" width="4.00" shape="34.31,84.07 32.75,82.12 27.06,87.14 22.28,92.37 18.42,97.79 15.48,103.42 13.46,109.26 12.36,115.29 14.84,115.55 15.89,109.85 17.82,104.33 20.62,99.00 24.31,93.84 28.87,88.86"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.51" length="5.64" width="3.50" shape="244.51,202.04 241.88,201.17 239.71,201.41 239.18,201.84"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.98" width="3.50" shape="244.51,202.04 227.66,193.61"/>
        <lane id=":A1_1_1" index="1" disallow="pedestrian" speed="13.89" length="18.98" width="3.50" shape="246.08,198.91 229.23,190.48"/>
        <lane id=":A1_1_2" index="2" disallow="pedestrian" speed="13.89" length="18.98" width="3.50" shape="246.08,198.91 241.28,195.90 238.43,193.13 235.59,190.36 230.79,187.35"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="10.76" length="5.36" width="3.50" shape="247.64,195.78 243.70,192.63 243.57,192.35"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.27" width="3.50" shape="239.18,201.84 238.01,202.77 236.76,205.25"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="10.76" length="18.21" width="3.50" shape="243.57,192.35 241.65,188.08 241.50,182.12 243.24,174.75"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="8.20" length="9.28" width="3.50" shape="246.56,175.86 246.10,178.97 246.91,181.76 248.99,184.24"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="11.11" length="30.98" width="3.50" shape="246.56,175.86 236.76,205.25"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="9.52" length="7.88" width="3.50" shape="246.56,175.86 243.50,182.81 243.31,183.02"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="8.20" length="3.98" width="3.50" shape="248.99,184.24 252.34,186.39"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="9.52" length="14.77" width="3.50" shape="243.31,183.02 239.85,187.04 235.61,188.55 230.79,187.35"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="6.51" length="5.64" width="3.50" shape="235.49,177.96 238.12,178.83 240.29,178.59 240.82,178.16"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="13.89" length="18.98" width="3.50" shape="235.49,177.96 252.34,186.39"/>
        <lane id=":A1_9_1" index="1" disallow="pedestrian" speed="13.89" length="18.98" width="3.50" shape="233.92,181.09 250.77,189.52"/>
        <lane id=":A1_9_2" index="2" disallow="pedestrian" speed="13.89" length="18.98" width="3.50" shape="233.92,181.09 238.72,184.10 241.57,186.87 244.41,189.64 249.21,192.65"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="10.76" length="5.36" width="3.50" shape="232.36,184.22 236.30,187.37 236.43,187.65"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.27" width="3.50" shape="240.82,178.16 241.99,177.23 243.24,174.75"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" disallow="pedestrian" speed="10.76" length="18.21" width="3.50" shape="236.43,187.65 238.35,191.92 238.50,197.88 236.76,205.25"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="8.20" length="9.28" width="3.50" shape="233.44,204.14 233.90,201.03 233.09,198.24 231.01,195.76"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" disallow="pedestrian" speed="11.11" length="30.98" width="3.50" shape="233.44,204.14 243.24,174.75"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="9.52" length="7.88" width="3.50" shape="233.44,204.14 236.50,197.19 236.69,196.98"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" disallow="pedestrian" speed="8.20" length="3.98" width="3.50" shape="231.01,195.76 227.66,193.61"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" disallow="pedestrian" speed="9.52" length="14.77" width="3.50" shape="236.69,196.98 240.15,192.96 244.39,191.45 249.21,192.65"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1_P P_A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="251.33,183.93 241.94,202.71" outlineShape="253.12,184.82 243.73,203.60 243.68,203.69 243.73,203.60 242.49,203.12 241.40,202.98 240.44,203.17 239.63,203.71 239.54,203.82 240.15,201.81 249.54,183.03 249.79,182.54 251.15,183.67"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1_Bm Bm_A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="240.95,176.10 247.59,178.31" outlineShape="241.58,174.20 248.22,176.41 248.31,176.44 248.22,176.41 247.88,178.06 248.01,179.62 248.45,180.70 246.95,180.21 240.31,177.99 238.46,177.00 238.60,177.02 239.56,176.83 240.37,176.29 241.05,175.41"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1_A0 A0_A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="228.67,196.07 238.06,177.29" outlineShape="226.88,195.18 236.27,176.40 237.51,176.88 238.60,177.02 239.56,176.83 240.37,176.29 240.46,176.18 239.85,178.19 230.46,196.97 230.21,197.46 228.85,196.33"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1_B0 B0_A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="239.05,203.90 232.41,201.69" outlineShape="238.42,205.80 231.78,203.59 231.69,203.56 231.78,203.59 232.12,201.94 231.99,200.38 231.55,199.30 233.05,199.79 239.69,202.01 241.54,203.00 241.40,202.98 240.44,203.17 239.63,203.71 238.95,204.59"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="238.42,205.80 240.79,206.59 242.61,205.84 243.73,203.60 242.49,203.12 241.40,202.98 240.44,203.17 239.63,203.71 238.95,204.59"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.85" width="4.00" shape="253.12,184.82 254.24,182.58 250.59,177.20 248.22,176.41 247.88,178.06 248.01,179.62 248.59,181.07 249.64,182.42 251.15,183.67"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="241.58,174.20 239.21,173.41 237.39,174.16 236.27,176.40 237.51,176.88 238.60,177.02 239.56,176.83 240.37,176.29 241.05,175.41"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.85" width="4.00" shape="226.88,195.18 225.76,197.42 229.41,202.80 231.78,203.59 232.12,201.94 231.99,200.38 231.41,198.93 230.36,197.58 228.85,196.33"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="6.50" length="5.68" width="3.50" shape="465.43,311.74 462.73,311.05 460.58,311.45 460.07,311.93"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.10" width="3.50" shape="465.43,311.74 448.00,303.78"/>
        <lane id=":A2_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.10" width="3.50" shape="466.78,308.51 449.57,300.65"/>
        <lane id=":A2_1_2" index="2" disallow="pedestrian" speed="13.89" length="19.10" width="3.50" shape="466.78,308.51 461.81,305.84 458.85,303.24 455.94,300.53 451.13,297.52"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="10.28" length="5.36" width="3.50" shape="468.12,305.28 463.96,302.40 463.83,302.13"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" disallow="pedestrian" speed="6.50" length="4.27" width="3.50" shape="460.07,311.93 458.98,312.93 457.93,315.51"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" disallow="pedestrian" speed="10.28" length="17.80" width="3.50" shape="463.83,302.13 461.82,298.07 461.69,292.28 463.58,285.04"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="7.58" length="8.03" width="3.50" shape="466.87,286.24 466.35,289.15 467.06,291.68 468.70,293.49"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="11.11" length="30.62" width="3.50" shape="466.87,286.24 464.37,293.41 462.02,300.76 459.87,308.17 457.93,315.51"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="9.54" length="7.50" width="3.50" shape="466.87,286.24 463.67,293.02"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" disallow="pedestrian" speed="7.58" length="4.07" width="3.50" shape="468.70,293.49 469.00,293.82 472.16,295.59"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" disallow="pedestrian" speed="9.54" length="14.80" width="3.50" shape="463.67,293.02 459.99,297.16 455.81,298.66 451.13,297.52"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian" speed="6.53" length="5.51" width="3.50" shape="455.83,288.13 458.41,288.99 460.57,288.76 461.06,288.38"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="13.89" length="18.30" width="3.50" shape="455.83,288.13 472.16,295.59"/>
        <lane id=":A2_9_1" index="1" disallow="pedestrian" speed="13.89" length="18.30" width="3.50" shape="454.26,291.26 470.82,298.82"/>
        <lane id=":A2_9_2" index="2" disallow="pedestrian" speed="13.89" length="18.30" width="3.50" shape="454.26,291.26 458.95,294.20 461.77,296.87 464.64,299.44 469.47,302.05"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian" speed="11.12" length="5.23" width="3.50" shape="452.70,294.39 456.53,297.46 456.67,297.76"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" disallow="pedestrian" speed="6.53" length="4.27" width="3.50" shape="461.06,288.38 462.29,287.45 463.58,285.04"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" disallow="pedestrian" speed="11.12" length="18.32" width="3.50" shape="456.67,297.76 458.67,302.01 459.14,308.02 457.93,315.51"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" disallow="pedestrian" speed="8.64" length="9.81" width="3.50" shape="454.53,314.66 454.76,311.45 453.74,308.56 451.49,306.01 451.39,305.94"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" disallow="pedestrian" speed="11.11" length="30.98" width="3.50" shape="454.53,314.66 456.49,307.26 458.68,299.74 461.06,292.27 463.58,285.04"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" disallow="pedestrian" speed="9.52" length="8.18" width="3.50" shape="454.53,314.66 457.06,307.48 457.40,307.03"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" disallow="pedestrian" speed="8.64" length="4.02" width="3.50" shape="451.39,305.94 448.00,303.78"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" disallow="pedestrian" speed="9.52" length="14.57" width="3.50" shape="457.40,307.03 460.40,302.98 464.53,301.17 469.47,302.05"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2_A3 A3_A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="470.99,293.20 462.91,312.59" outlineShape="472.84,293.97 464.76,313.36 464.72,313.45 464.76,313.36 463.49,312.96 462.38,312.89 461.44,313.16 460.67,313.75 460.60,313.86 461.07,311.82 469.14,292.43 469.43,291.76 469.68,292.07 471.05,293.08"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2_Cm Cm_A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="461.25,286.32 467.83,288.72" outlineShape="461.93,284.45 468.51,286.84 468.60,286.87 468.51,286.84 468.16,288.32 468.24,289.69 468.75,290.94 469.03,291.28 467.14,290.60 460.57,288.20 458.73,287.16 458.91,287.19 459.87,287.00 460.69,286.48 461.38,285.63"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2_P P_A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="449.01,306.24 458.40,287.46" outlineShape="447.22,305.35 456.61,286.57 457.83,287.04 458.91,287.19 459.87,287.00 460.69,286.48 460.80,286.34 460.19,288.35 450.80,307.14 450.57,307.59 449.31,306.56"/>
    </edge>
    <edge id=":A2_c3" function="crossing" crossingEdges="A2_C0 C0_A2">
        <lane id=":A2_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="460.11,314.00 453.32,312.30" outlineShape="459.62,315.94 452.83,314.24 452.74,314.22 453.05,312.49 452.81,310.85 452.43,310.02 453.80,310.36 460.59,312.06 462.51,312.90 462.38,312.89 461.44,313.16 460.67,313.75 460.06,314.68"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="459.62,315.94 462.05,316.54 463.80,315.67 464.76,313.36 463.49,312.96 462.38,312.89 461.44,313.16 460.67,313.75 460.06,314.68"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.96" width="4.00" shape="472.84,293.97 473.80,291.67 470.86,287.69 468.51,286.84 468.16,288.32 468.24,289.69 468.75,290.94 469.68,292.07 471.05,293.08"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="461.93,284.45 459.58,283.59 457.73,284.33 456.61,286.57 457.83,287.04 458.91,287.19 459.87,287.00 460.69,286.48 461.38,285.63"/>
    </edge>
    <edge id=":A2_w3" function="walkingarea">
        <lane id=":A2_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.35" width="4.00" shape="447.22,305.35 446.10,307.58 450.41,313.63 452.83,314.24 453.05,312.49 452.81,310.85 452.10,309.31 450.94,307.88 449.31,306.56"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="648.25,354.50 647.89,351.98 646.81,350.19 645.02,349.11 642.50,348.75"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="11.11" length="28.26" width="3.50" shape="648.25,354.50 648.41,347.27 648.92,340.39 649.84,333.55 651.22,326.46"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" disallow="pedestrian" speed="11.11" length="27.49" width="3.50" shape="654.63,327.22 653.27,334.19 652.38,340.77 651.90,347.39 651.75,354.50"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian" speed="11.03" length="23.18" width="3.50" shape="654.63,327.22 652.37,335.11 649.60,340.74 646.31,344.12 642.50,345.25"/>
        <lane id=":A3_3_1" index="1" disallow="pedestrian" speed="10.40" length="20.47" width="3.50" shape="654.63,327.22 652.66,333.58 649.99,338.12 646.60,340.84 642.50,341.75"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="7.70" length="6.29" width="3.50" shape="642.50,331.25 645.91,330.95 648.51,330.05 648.60,329.97"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" disallow="pedestrian" speed="9.62" length="20.87" width="3.50" shape="642.50,338.25 646.55,339.27 649.44,342.31 651.17,347.39 651.75,354.50"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian" speed="7.70" length="4.49" width="3.50" shape="648.60,329.97 650.27,328.55 651.22,326.46"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3_N3 N3_A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="653.50,352.50 646.50,352.50" outlineShape="653.50,354.50 646.50,354.50 642.50,350.50 642.50,353.00 644.00,354.50 646.50,354.50 642.50,350.50 653.50,350.50"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3_C1 C1_A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="649.07,328.03 655.91,329.55" outlineShape="649.51,326.08 656.34,327.60 655.49,331.50 645.33,329.25 646.06,329.12 647.38,328.64 648.39,327.98 649.10,327.12"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3_A2 A2_A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="644.50,350.50 644.50,329.50" outlineShape="642.50,350.50 642.50,329.50 644.43,329.40 646.06,329.12 646.50,328.96 646.50,354.50 646.39,353.28 646.06,352.28 645.50,351.50 644.72,350.94 643.72,350.61"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="642.50,350.50 642.50,353.00 644.00,354.50 646.50,354.50 646.39,353.28 646.06,352.28 645.50,351.50 644.72,350.94 643.72,350.61"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="17.42" width="4.00" shape="653.50,354.50 656.00,354.50 658.78,328.14 656.34,327.60 655.11,333.23 654.30,337.43 653.82,340.93 653.58,344.45 653.51,348.73"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.61" width="4.00" shape="649.51,326.08 647.07,325.54 642.50,327.00 642.50,329.50 644.43,329.40 646.06,329.12 647.38,328.64 648.39,327.98 649.10,327.12"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="11.11" length="10.45" width="3.50" shape="193.02,464.12 190.40,462.58 188.37,461.97 186.18,461.95 183.08,462.16"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="9.91" length="12.63" width="3.50" shape="193.02,464.12 190.94,462.22 189.47,459.72 188.63,456.63 188.41,452.93"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="8.50" length="9.11" width="3.50" shape="191.91,453.01 192.05,455.80 192.60,458.09 193.57,459.89 194.96,461.21"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="8.29" length="14.25" width="3.50" shape="191.91,453.01 191.28,456.82 189.60,459.62 186.87,461.40 183.08,462.16"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="6.69" length="8.93" width="3.50" shape="182.88,458.67 185.25,458.19 186.96,457.07 188.02,455.32 188.41,452.93"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="11.11" length="12.74" width="3.50" shape="182.88,458.67 186.64,458.43 189.30,458.52 191.77,459.31 194.96,461.21"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0_C0 C0_B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="194.27,458.64 190.39,464.46" outlineShape="195.99,459.67 191.99,465.66 190.40,464.56 189.08,463.97 188.41,463.82 193.82,455.71 193.86,456.06 194.17,457.28 194.62,458.30 195.21,459.12"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0_A1 A1_B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="186.61,454.89 193.61,455.05" outlineShape="186.66,452.89 193.66,453.05 193.76,453.05 193.66,453.05 193.69,454.65 193.86,456.06 194.11,457.06 183.43,456.82 183.94,456.75 184.89,456.37 185.64,455.80 186.19,455.03 186.53,454.06"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0_W W_B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="185.18,463.79 184.77,456.80" outlineShape="183.18,463.91 182.77,456.92 182.77,456.82 182.77,456.92 183.94,456.75 184.89,456.37 185.64,455.80 186.19,455.03 186.53,454.06 186.58,453.55 187.18,463.68 186.65,463.67 185.14,463.76"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.36" width="4.00" shape="183.18,463.91 183.33,466.40 190.66,467.65 192.05,465.57 190.40,464.56 189.08,463.97 187.90,463.70 186.65,463.67 185.14,463.76"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.10" width="4.00" shape="195.93,459.75 197.32,457.67 196.15,453.10 193.66,453.05 193.69,454.65 193.86,456.06 194.17,457.28 194.62,458.30 195.21,459.12"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.21" width="4.00" shape="186.66,452.89 184.16,452.84 182.63,454.42 182.77,456.92 183.94,456.75 184.89,456.37 185.64,455.80 186.19,455.03 186.53,454.06"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="7.80" length="12.04" width="3.50" shape="306.41,2.84 303.98,3.01 301.88,4.36 300.10,6.90 298.64,10.63"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.82" width="3.50" shape="306.41,2.84 301.48,2.14 298.07,2.01 294.64,2.31 289.69,2.91"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="11.11" length="17.79" width="3.50" shape="289.30,-0.57 294.54,-1.19 298.17,-1.50 301.78,-1.35 306.98,-0.61"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="8.08" length="18.82" width="3.50" shape="289.30,-0.57 294.81,-0.42 298.20,1.50 299.48,5.18 298.64,10.63"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.41" length="11.28" width="3.50" shape="295.29,9.62 295.79,6.36 295.02,4.15 292.99,3.00 289.69,2.91"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="9.19" length="17.14" width="3.50" shape="295.29,9.62 297.32,4.63 299.95,1.26 303.17,-0.48 306.98,-0.61"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1_Em Em_B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="305.30,-2.67 304.15,4.24" outlineShape="307.27,-2.34 306.12,4.57 304.94,4.58 303.85,5.03 302.84,5.90 302.52,6.36 302.17,3.91 303.32,-2.99 303.44,-2.92"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1_A0 A0_B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="291.87,4.43 291.09,-2.53" outlineShape="289.88,4.65 289.11,-2.31 289.10,-2.41 292.96,-2.76 293.08,-2.78 293.85,4.20 293.84,6.31 293.44,5.47 292.63,4.88 291.44,4.61"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1_Bm Bm_B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="300.89,9.22 294.18,7.20" outlineShape="300.31,11.13 293.61,9.12 293.93,7.59 293.87,6.38 293.44,5.47 292.69,4.93 294.76,5.29 301.46,7.30 301.82,7.41 301.07,8.96"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.27" width="4.00" shape="300.31,11.13 302.71,11.85 305.71,7.03 306.12,4.57 304.94,4.58 303.85,5.03 302.84,5.90 301.92,7.21 301.07,8.96"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.70" width="4.00" shape="307.27,-2.34 307.68,-4.80 303.71,-5.41 300.74,-5.72 298.28,-5.77 295.81,-5.60 292.83,-5.27 288.83,-4.80 289.11,-2.31 292.96,-2.76 295.84,-3.10 298.21,-3.26 300.58,-3.22 303.44,-2.92"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.47" width="4.00" shape="289.88,4.65 290.16,7.13 291.22,8.40 293.61,9.12 293.93,7.59 293.87,6.38 293.44,5.47 292.63,4.88 291.44,4.61"/>
    </edge>
    <edge id=":Bm_0" function="internal">
        <lane id=":Bm_0_0" index="0" disallow="pedestrian" speed="6.59" length="9.39" width="3.50" shape="276.60,104.26 274.08,103.73 272.01,104.15 270.39,105.51 269.24,107.82"/>
    </edge>
    <edge id=":Bm_1" function="internal">
        <lane id=":Bm_1_0" index="0" disallow="pedestrian" speed="8.37" length="14.85" width="3.50" shape="276.60,104.26 272.93,102.34 270.67,99.76 269.82,96.53 270.38,92.63"/>
    </edge>
    <edge id=":Bm_2" function="internal">
        <lane id=":Bm_2_0" index="0" disallow="pedestrian" speed="6.80" length="5.24" width="3.50" shape="273.74,93.64 273.40,96.08 273.96,98.11 274.41,98.61"/>
    </edge>
    <edge id=":Bm_3" function="internal">
        <lane id=":Bm_3_0" index="0" disallow="pedestrian" speed="11.11" length="14.88" width="3.50" shape="273.74,93.64 269.24,107.82"/>
    </edge>
    <edge id=":Bm_6" function="internal">
        <lane id=":Bm_6_0" index="0" disallow="pedestrian" speed="6.80" length="4.20" width="3.50" shape="274.41,98.61 275.43,99.75 277.80,100.97"/>
    </edge>
    <edge id=":Bm_4" function="internal">
        <lane id=":Bm_4_0" index="0" disallow="pedestrian" speed="11.11" length="14.78" width="3.50" shape="265.92,106.72 270.38,92.63"/>
    </edge>
    <edge id=":Bm_5" function="internal">
        <lane id=":Bm_5_0" index="0" disallow="pedestrian" speed="8.20" length="4.43" width="3.50" shape="265.92,106.72 267.78,102.99 267.98,102.82"/>
    </edge>
    <edge id=":Bm_7" function="internal">
        <lane id=":Bm_7_0" index="0" disallow="pedestrian" speed="8.20" length="10.72" width="3.50" shape="267.98,102.82 270.38,100.79 273.72,100.12 277.80,100.97"/>
    </edge>
    <edge id=":Bm_c0" function="crossing" crossingEdges="Bm_M M_Bm">
        <lane id=":Bm_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="276.52,98.65 274.13,105.23" outlineShape="278.40,99.33 276.01,105.91 275.97,106.00 274.80,105.59 273.74,105.56 272.82,105.83 272.04,106.39 271.85,106.64 272.25,104.54 274.64,97.96 275.25,96.30 275.60,97.29 276.25,98.09 277.18,98.77"/>
    </edge>
    <edge id=":Bm_c1" function="crossing" crossingEdges="Bm_B1 B1_Bm">
        <lane id=":Bm_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="268.13,94.05 274.84,96.06" outlineShape="268.71,92.13 275.41,94.14 275.19,95.31 275.25,96.36 275.60,97.29 276.25,98.09 277.18,98.77 277.66,98.99 267.56,95.96"/>
    </edge>
    <edge id=":Bm_c2" function="crossing" crossingEdges="Bm_A1 A1_Bm">
        <lane id=":Bm_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="271.53,106.48 264.89,104.27" outlineShape="270.90,108.38 264.26,106.16 265.52,102.37 272.16,104.58 274.05,105.57 273.74,105.56 272.82,105.83 272.04,106.39 271.40,107.24"/>
    </edge>
    <edge id=":Bm_w0" function="walkingarea">
        <lane id=":Bm_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="270.90,108.38 273.27,109.17 275.15,108.26 276.01,105.91 274.80,105.59 273.74,105.56 272.82,105.83 272.04,106.39 271.40,107.24"/>
    </edge>
    <edge id=":Bm_w1" function="walkingarea">
        <lane id=":Bm_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.46" width="4.00" shape="278.40,99.33 279.25,96.98 277.81,94.86 275.41,94.14 275.19,95.31 275.25,96.36 275.60,97.29 276.25,98.09 277.18,98.77"/>
    </edge>
    <edge id=":Bm_w2" function="walkingarea">
        <lane id=":Bm_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.28" width="4.00" shape="267.56,95.96 268.71,92.13 266.31,91.41 261.88,105.37 264.26,106.16 265.52,102.37"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="11.11" length="14.88" width="3.50" shape="426.46,542.85 411.76,540.59"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="8.60" length="15.01" width="3.50" shape="426.46,542.85 422.87,541.65 420.37,539.41 418.96,536.14 418.66,531.84"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="7.08" length="9.83" width="3.50" shape="422.15,532.02 422.33,534.92 423.21,537.12 424.78,538.61 427.04,539.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="8.15" length="15.71" width="3.50" shape="422.15,532.02 421.31,536.30 419.30,539.15 416.12,540.58 411.76,540.59"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="6.54" length="9.68" width="3.50" shape="412.25,537.13 414.94,537.12 416.90,536.24 418.14,534.48 418.66,531.84"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="11.11" length="14.96" width="3.50" shape="412.25,537.13 427.04,539.40"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0_N3 N3_C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="425.36,537.34 424.20,544.25" outlineShape="427.33,537.67 426.18,544.58 426.16,544.68 426.18,544.58 422.23,543.92 423.94,533.69 424.17,534.93 424.63,535.97 425.31,536.78 426.21,537.35"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0_A2 A2_C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="416.81,533.75 423.80,534.10" outlineShape="416.81,531.75 423.90,532.11 423.93,533.64 424.17,534.93 424.63,535.97 424.78,536.16 423.70,536.10 416.71,535.75 414.64,535.30 414.85,535.26 415.70,534.78 416.32,534.04 416.73,533.03"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0_B0 B0_C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="413.49,542.61 414.48,535.68" outlineShape="411.49,542.42 412.51,535.29 413.79,535.46 414.85,535.26 415.70,534.78 416.32,534.04 416.40,533.84 416.46,535.96 415.47,542.89"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.36" width="4.00" shape="415.47,542.89 411.51,542.32 411.15,544.80 425.77,547.04 426.18,544.58 422.23,543.92"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.80" width="4.00" shape="427.33,537.67 427.74,535.21 426.40,532.23 423.90,532.11 423.93,533.64 424.17,534.93 424.63,535.97 425.31,536.78 426.21,537.35"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="416.91,531.76 414.41,531.63 412.85,532.92 412.50,535.39 413.79,535.46 414.85,535.26 415.70,534.78 416.32,534.04 416.73,533.03"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.41" length="11.65" width="3.50" shape="547.19,88.73 544.32,86.81 541.96,86.58 540.10,88.06 538.75,91.24"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.52" width="3.50" shape="547.19,88.73 534.66,77.97"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="11.11" length="16.70" width="3.50" shape="536.84,75.23 549.51,86.11"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="10.42" length="16.98" width="3.50" shape="536.84,75.23 538.89,77.78 539.89,81.29 539.85,85.78 538.75,91.24"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="9.16" length="12.94" width="3.50" shape="535.37,90.32 536.32,85.92 536.51,82.40 535.96,79.74 534.66,77.97"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="8.09" length="19.53" width="3.50" shape="535.37,90.32 537.64,84.99 540.75,82.52 544.71,82.89 549.51,86.11"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1_A3 A3_C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="549.18,83.48 544.53,88.71" outlineShape="550.68,84.81 546.03,90.04 544.72,89.06 543.57,88.59 542.56,88.62 541.83,89.07 543.04,87.38 547.69,82.15 550.68,84.81"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1_Em Em_C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="535.13,80.58 539.50,75.12" outlineShape="533.56,79.33 537.94,73.87 541.06,76.37 534.74,84.26 534.82,82.95 534.67,81.38 534.25,80.17"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1_Cm Cm_C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="540.96,89.77 534.21,87.93" outlineShape="540.44,91.70 533.68,89.86 534.33,87.19 534.53,85.94 534.74,86.00 541.49,87.84 543.42,88.59 542.56,88.62 541.70,89.14 541.00,90.17"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="540.44,91.70 542.85,92.36 544.36,91.91 546.03,90.04 544.72,89.06 543.57,88.59 542.56,88.62 541.70,89.14 541.00,90.17"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.68" width="4.00" shape="547.69,82.15 550.68,84.81 552.34,82.94 539.50,71.92 537.94,73.87 541.06,76.37"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="533.56,79.33 532.00,81.29 531.27,89.20 533.68,89.86 534.33,87.19 534.71,84.88 534.82,82.95 534.67,81.38 534.25,80.17"/>
    </edge>
    <edge id=":Cm_0" function="internal">
        <lane id=":Cm_0_0" index="0" disallow="pedestrian" speed="11.11" length="14.39" width="3.50" shape="504.62,184.07 499.17,197.39"/>
    </edge>
    <edge id=":Cm_1" function="internal">
        <lane id=":Cm_1_0" index="0" disallow="pedestrian" speed="8.24" length="4.15" width="3.50" shape="504.62,184.07 502.47,187.44 502.34,187.53"/>
    </edge>
    <edge id=":Cm_6" function="internal">
        <lane id=":Cm_6_0" index="0" disallow="pedestrian" speed="8.24" length="10.50" width="3.50" shape="502.34,187.53 499.74,189.35 496.45,189.81 492.58,188.80"/>
    </edge>
    <edge id=":Cm_2" function="internal">
        <lane id=":Cm_2_0" index="0" disallow="pedestrian" speed="6.65" length="9.14" width="3.50" shape="493.92,185.57 496.34,186.20 498.39,185.91 500.09,184.72 501.43,182.62"/>
    </edge>
    <edge id=":Cm_3" function="internal">
        <lane id=":Cm_3_0" index="0" disallow="pedestrian" speed="8.27" length="14.60" width="3.50" shape="493.92,185.57 497.36,187.61 499.38,190.25 499.99,193.52 499.17,197.39"/>
    </edge>
    <edge id=":Cm_4" function="internal">
        <lane id=":Cm_4_0" index="0" disallow="pedestrian" speed="6.68" length="4.89" width="3.50" shape="495.88,196.20 496.39,193.78 496.01,191.74 495.80,191.47"/>
    </edge>
    <edge id=":Cm_5" function="internal">
        <lane id=":Cm_5_0" index="0" disallow="pedestrian" speed="11.11" length="14.67" width="3.50" shape="495.88,196.20 501.43,182.62"/>
    </edge>
    <edge id=":Cm_7" function="internal">
        <lane id=":Cm_7_0" index="0" disallow="pedestrian" speed="6.68" length="4.26" width="3.50" shape="495.80,191.47 494.74,190.08 492.58,188.80"/>
    </edge>
    <edge id=":Cm_c0" function="crossing" crossingEdges="Cm_C1 C1_Cm">
        <lane id=":Cm_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="499.01,183.72 505.38,186.61" outlineShape="499.84,181.90 506.21,184.79 504.56,188.43 494.96,184.07 495.75,184.32 496.79,184.40 497.72,184.20 498.54,183.71 499.24,182.94"/>
    </edge>
    <edge id=":Cm_c1" function="crossing" crossingEdges="Cm_M M_Cm">
        <lane id=":Cm_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="493.75,191.19 496.44,184.73" outlineShape="491.90,190.42 494.60,183.96 495.75,184.32 496.79,184.40 497.72,184.20 498.54,183.71 499.24,182.94 499.65,182.23 494.51,194.56 494.54,194.44 494.57,193.40 494.32,192.48 493.79,191.67 492.99,190.99"/>
    </edge>
    <edge id=":Cm_c2" function="crossing" crossingEdges="Cm_A2 A2_Cm">
        <lane id=":Cm_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="501.50,196.11 494.92,193.72" outlineShape="500.82,197.99 494.24,195.60 494.15,195.56 494.24,195.60 494.54,194.44 494.57,193.40 494.32,192.48 493.79,191.67 492.99,190.99 492.37,190.66 502.19,194.23 500.91,198.03 503.17,198.85 508.49,185.83 506.21,184.79 504.56,188.43 502.19,194.23"/>
    </edge>
    <edge id=":Cm_w0" function="walkingarea">
        <lane id=":Cm_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.95" width="4.00" shape="502.19,194.23 500.82,197.99 503.17,198.85 508.49,185.83 506.21,184.79 504.56,188.43"/>
    </edge>
    <edge id=":Cm_w1" function="walkingarea">
        <lane id=":Cm_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.24" width="4.00" shape="499.84,181.90 497.56,180.86 495.56,181.65 494.60,183.96 495.75,184.32 496.79,184.40 497.72,184.20 498.54,183.71 499.24,182.94"/>
    </edge>
    <edge id=":Cm_w2" function="walkingarea">
        <lane id=":Cm_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.27" width="4.00" shape="491.90,190.42 490.94,192.73 491.89,194.74 494.24,195.60 494.54,194.44 494.57,193.40 494.32,192.48 493.79,191.67 492.99,190.99"/>
    </edge>
    <edge id=":Em_0" function="internal">
        <lane id=":Em_0_0" index="0" disallow="pedestrian" speed="6.99" length="6.02" width="3.50" shape="426.49,23.67 424.01,23.41 421.93,24.15 421.01,25.10"/>
    </edge>
    <edge id=":Em_1" function="internal">
        <lane id=":Em_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.56" width="3.50" shape="426.49,23.67 422.04,22.43 418.97,21.68 415.86,21.09 411.31,20.33"/>
    </edge>
    <edge id=":Em_6" function="internal">
        <lane id=":Em_6_0" index="0" disallow="pedestrian" speed="6.99" length="4.13" width="3.50" shape="421.01,25.10 420.25,25.89 418.97,28.64"/>
    </edge>
    <edge id=":Em_2" function="internal">
        <lane id=":Em_2_0" index="0" disallow="pedestrian" speed="11.11" length="15.96" width="3.50" shape="411.88,16.87 416.55,17.65 419.74,18.26 422.89,19.03 427.45,20.31"/>
    </edge>
    <edge id=":Em_3" function="internal">
        <lane id=":Em_3_0" index="0" disallow="pedestrian" speed="8.12" length="4.80" width="3.50" shape="411.88,16.87 416.23,18.26 416.41,18.42"/>
    </edge>
    <edge id=":Em_7" function="internal">
        <lane id=":Em_7_0" index="0" disallow="pedestrian" speed="8.12" length="11.49" width="3.50" shape="416.41,18.42 418.87,20.68 419.78,24.14 418.97,28.64"/>
    </edge>
    <edge id=":Em_4" function="internal">
        <lane id=":Em_4_0" index="0" disallow="pedestrian" speed="6.50" length="9.98" width="3.50" shape="415.65,27.53 416.14,24.78 415.58,22.66 413.97,21.17 411.31,20.33"/>
    </edge>
    <edge id=":Em_5" function="internal">
        <lane id=":Em_5_0" index="0" disallow="pedestrian" speed="8.52" length="15.61" width="3.50" shape="415.65,27.53 417.59,23.45 420.21,20.89 423.49,19.84 427.45,20.31"/>
    </edge>
    <edge id=":Em_c0" function="crossing" crossingEdges="Em_C1 C1_Em">
        <lane id=":Em_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="426.00,18.08 424.08,24.81" outlineShape="427.93,18.62 426.00,25.36 424.82,25.17 423.74,25.31 422.79,25.78 421.98,26.56 422.16,24.26 424.08,17.53 424.62,17.69"/>
    </edge>
    <edge id=":Em_c1" function="crossing" crossingEdges="Em_B1 B1_Em">
        <lane id=":Em_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="412.99,22.38 414.14,15.48" outlineShape="411.02,22.05 412.17,15.15 415.56,15.71 416.11,15.81 414.96,22.71 414.28,24.69 414.28,24.56 413.94,23.65 413.29,22.92 412.31,22.39"/>
    </edge>
    <edge id=":Em_c2" function="crossing" crossingEdges="Em_M M_Em">
        <lane id=":Em_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="421.26,27.29 414.62,25.08" outlineShape="420.63,29.19 413.98,26.98 414.29,25.67 414.28,24.56 413.94,23.65 413.29,22.92 413.18,22.86 415.25,23.18 421.89,25.40 422.89,25.73 422.79,25.78 421.95,26.58 421.23,27.72"/>
    </edge>
    <edge id=":Em_w0" function="walkingarea">
        <lane id=":Em_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.86" width="4.00" shape="420.63,29.19 423.00,29.98 425.32,27.76 426.00,25.36 424.82,25.17 423.74,25.31 422.79,25.78 421.95,26.58 421.23,27.72"/>
    </edge>
    <edge id=":Em_w1" function="walkingarea">
        <lane id=":Em_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.28" width="4.00" shape="427.93,18.62 428.61,16.22 425.25,15.27 422.75,14.60 420.67,14.11 418.58,13.70 416.03,13.25 412.58,12.68 412.17,15.15 415.56,15.71 418.07,16.15 420.12,16.55 422.16,17.03 424.62,17.69"/>
    </edge>
    <edge id=":Em_w2" function="walkingarea">
        <lane id=":Em_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="411.02,22.05 410.61,24.52 411.61,26.19 413.98,26.98 414.29,25.67 414.28,24.56 413.94,23.65 413.29,22.92 412.31,22.39"/>
    </edge>
    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" disallow="pedestrian" speed="6.53" length="9.79" width="3.50" shape="386.94,144.79 384.29,144.11 382.16,144.48 380.53,145.92 379.42,148.41"/>
    </edge>
    <edge id=":M_1" function="internal">
        <lane id=":M_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.82" width="3.50" shape="386.94,144.79 372.20,139.03"/>
    </edge>
    <edge id=":M_2" function="internal">
        <lane id=":M_2_0" index="0" disallow="pedestrian" speed="8.48" length="15.07" width="3.50" shape="386.94,144.79 383.94,142.68 381.68,139.46 380.50,135.75 380.76,132.18"/>
    </edge>
    <edge id=":M_3" function="internal">
        <lane id=":M_3_0" index="0" disallow="pedestrian" speed="7.15" length="10.41" width="3.50" shape="384.08,133.28 383.63,135.95 384.18,138.21 385.73,140.08 388.28,141.56"/>
    </edge>
    <edge id=":M_4" function="internal">
        <lane id=":M_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.83" width="3.50" shape="384.08,133.28 379.42,148.41"/>
    </edge>
    <edge id=":M_5" function="internal">
        <lane id=":M_5_0" index="0" disallow="pedestrian" speed="8.20" length="15.15" width="3.50" shape="384.08,133.28 382.22,137.01 379.62,139.21 376.28,139.88 372.20,139.03"/>
    </edge>
    <edge id=":M_6" function="internal">
        <lane id=":M_6_0" index="0" disallow="pedestrian" speed="6.59" length="9.39" width="3.50" shape="373.40,135.74 375.92,136.27 377.99,135.85 379.61,134.49 380.76,132.18"/>
    </edge>
    <edge id=":M_7" function="internal">
        <lane id=":M_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.98" width="3.50" shape="373.40,135.74 388.28,141.56"/>
    </edge>
    <edge id=":M_8" function="internal">
        <lane id=":M_8_0" index="0" disallow="pedestrian" speed="8.47" length="15.06" width="3.50" shape="373.40,135.74 376.36,137.75 378.53,140.98 379.63,144.75 379.42,148.41"/>
    </edge>
    <edge id=":M_9" function="internal">
        <lane id=":M_9_0" index="0" disallow="pedestrian" speed="7.14" length="10.40" width="3.50" shape="376.05,147.45 376.49,144.53 376.00,142.16 374.57,140.32 372.20,139.03"/>
    </edge>
    <edge id=":M_10" function="internal">
        <lane id=":M_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.98" width="3.50" shape="376.05,147.45 380.76,132.18"/>
    </edge>
    <edge id=":M_11" function="internal">
        <lane id=":M_11_0" index="0" disallow="pedestrian" speed="8.14" length="15.93" width="3.50" shape="376.05,147.45 377.87,143.40 380.51,141.06 383.98,140.45 388.28,141.56"/>
    </edge>
    <edge id=":M_c0" function="crossing" crossingEdges="M_Cm Cm_M">
        <lane id=":M_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="387.11,139.17 384.42,145.63" outlineShape="388.99,139.85 386.22,146.49 385.01,146.01 383.92,145.94 382.98,146.19 382.20,146.77 382.10,146.92 382.57,144.86 385.26,138.40 385.76,137.20 385.85,137.45 386.55,138.41 387.59,139.24 388.96,139.94"/>
    </edge>
    <edge id=":M_c1" function="crossing" crossingEdges="M_Em Em_M">
        <lane id=":M_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="378.47,133.52 385.11,135.73" outlineShape="379.10,131.62 385.74,133.84 385.45,135.17 385.48,136.37 385.85,137.45 386.42,138.23 384.48,137.63 377.84,135.42 375.95,134.43 376.26,134.44 377.18,134.17 377.96,133.61 378.60,132.76"/>
    </edge>
    <edge id=":M_c2" function="crossing" crossingEdges="M_Bm Bm_M">
        <lane id=":M_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="373.48,141.35 375.87,134.77" outlineShape="371.57,140.76 374.03,134.00 375.20,134.41 376.26,134.44 377.18,134.17 377.96,133.61 378.15,133.36 377.75,135.46 375.36,142.04 374.62,143.93 374.36,143.00 373.75,142.04 372.83,141.26"/>
    </edge>
    <edge id=":M_c3" function="crossing" crossingEdges="M_P P_M">
        <lane id=":M_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="381.65,146.96 374.92,145.04" outlineShape="381.10,148.89 374.37,146.96 374.27,146.94 374.37,146.96 374.67,145.46 374.67,144.14 374.36,143.00 374.21,142.76 375.47,143.12 382.20,145.04 384.10,145.95 383.92,145.94 382.98,146.19 382.20,146.77 381.57,147.67"/>
    </edge>
    <edge id=":M_w0" function="walkingarea">
        <lane id=":M_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="381.10,148.89 383.50,149.57 385.30,148.71 386.26,146.40 385.01,146.01 383.92,145.94 382.98,146.19 382.20,146.77 381.57,147.67"/>
    </edge>
    <edge id=":M_w1" function="walkingarea">
        <lane id=":M_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.02" width="4.00" shape="388.96,139.94 389.92,137.63 388.12,134.63 385.74,133.84 385.45,135.17 385.48,136.37 385.85,137.45 386.55,138.41 387.59,139.24"/>
    </edge>
    <edge id=":M_w2" function="walkingarea">
        <lane id=":M_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="379.10,131.62 376.73,130.83 374.85,131.74 373.99,134.09 375.20,134.41 376.26,134.44 377.18,134.17 377.96,133.61 378.60,132.76"/>
    </edge>
    <edge id=":M_w3" function="walkingarea">
        <lane id=":M_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.01" width="4.00" shape="371.60,140.67 370.75,143.02 371.97,146.28 374.37,146.96 374.67,145.46 374.67,144.14 374.36,143.00 373.75,142.04 372.83,141.26"/>
    </edge>
    <edge id=":N3_0" function="internal">
        <lane id=":N3_0_0" index="0" disallow="pedestrian" speed="7.71" length="9.54" width="3.50" shape="651.75,515.80 651.43,518.29 650.47,520.33 648.88,521.93 646.65,523.08"/>
    </edge>
    <edge id=":N3_1" function="internal">
        <lane id=":N3_1_0" index="0" disallow="pedestrian" speed="5.90" length="5.23" width="3.50" shape="645.45,519.79 646.68,519.16 647.55,518.28 648.08,517.16 648.25,515.80"/>
    </edge>
    <edge id=":N3_c0" function="crossing" crossingEdges="N3_A3 A3_N3">
        <lane id=":N3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="646.50,517.80 653.50,517.80" outlineShape="646.50,515.80 653.50,515.80 655.40,519.80 655.78,518.45 656.00,515.80 653.50,515.80 653.50,519.80 646.50,519.80 644.85,518.15 645.36,517.92 645.77,517.62 646.09,517.26 646.32,516.84 646.45,516.35"/>
    </edge>
    <edge id=":N3_w0" function="walkingarea">
        <lane id=":N3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.22" width="4.00" shape="647.25,524.73 648.10,527.07 650.51,525.96 652.49,524.55 654.03,522.82 655.12,520.79 655.78,518.45 656.00,515.80 653.50,515.80 653.33,517.89 652.81,519.75 651.94,521.36 650.72,522.72 649.16,523.85"/>
    </edge>
    <edge id=":N3_w1" function="walkingarea">
        <lane id=":N3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.01" width="4.00" shape="646.50,515.80 644.00,515.80 644.85,518.15 645.36,517.92 645.77,517.62 646.09,517.26 646.32,516.84 646.45,516.35"/>
    </edge>
    <edge id=":P_0" function="internal">
        <lane id=":P_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.21" width="3.50" shape="350.71,255.14 337.10,248.34"/>
        <lane id=":P_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.21" width="3.50" shape="352.27,252.01 338.67,245.20"/>
        <lane id=":P_0_2" index="2" disallow="pedestrian" speed="13.89" length="15.21" width="3.50" shape="353.84,248.88 340.24,242.07"/>
    </edge>
    <edge id=":P_3" function="internal">
        <lane id=":P_3_0" index="0" disallow="pedestrian" speed="10.34" length="2.77" width="3.50" shape="353.84,248.88 351.90,246.90"/>
    </edge>
    <edge id=":P_11" function="internal">
        <lane id=":P_11_0" index="0" disallow="pedestrian" speed="10.34" length="18.09" width="3.50" shape="351.90,246.90 351.55,246.54 350.59,242.50 350.96,236.74 352.67,229.28"/>
    </edge>
    <edge id=":P_4" function="internal">
        <lane id=":P_4_0" index="0" disallow="pedestrian" speed="7.49" length="10.46" width="3.50" shape="356.04,230.24 355.44,233.44 355.66,236.05 356.69,238.06 358.53,239.48"/>
    </edge>
    <edge id=":P_5" function="internal">
        <lane id=":P_5_0" index="0" disallow="pedestrian" speed="10.23" length="27.10" width="3.50" shape="356.04,230.24 353.19,238.42 349.62,244.10 344.92,246.60 338.67,245.20"/>
        <lane id=":P_5_1" index="1" disallow="pedestrian" speed="9.50" length="23.22" width="3.50" shape="356.04,230.24 353.20,237.45 349.62,241.83 345.30,243.37 340.24,242.07"/>
    </edge>
    <edge id=":P_7" function="internal">
        <lane id=":P_7_0" index="0" disallow="pedestrian" speed="6.48" length="5.85" width="3.50" shape="344.93,232.68 347.64,233.58 349.83,233.31 350.43,232.80"/>
    </edge>
    <edge id=":P_8" function="internal">
        <lane id=":P_8_0" index="0" disallow="pedestrian" speed="13.89" length="15.21" width="3.50" shape="344.93,232.68 358.53,239.48"/>
        <lane id=":P_8_1" index="1" disallow="pedestrian" speed="13.89" length="15.21" width="3.50" shape="343.37,235.81 356.97,242.62"/>
        <lane id=":P_8_2" index="2" disallow="pedestrian" speed="13.89" length="15.21" width="3.50" shape="341.80,238.94 355.40,245.75"/>
    </edge>
    <edge id=":P_12" function="internal">
        <lane id=":P_12_0" index="0" disallow="pedestrian" speed="6.48" length="4.26" width="3.50" shape="350.43,232.80 351.51,231.88 352.67,229.28"/>
    </edge>
    <edge id=":P_c0" function="crossing" crossingEdges="P_A2 A2_P">
        <lane id=":P_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="357.53,237.02 348.14,255.81" outlineShape="359.36,237.83 349.88,256.79 346.35,254.91 357.27,233.07 357.19,234.01 357.32,235.32 357.72,236.41 358.38,237.28"/>
    </edge>
    <edge id=":P_c1" function="crossing" crossingEdges="P_M M_P">
        <lane id=":P_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="350.44,230.72 357.17,232.64" outlineShape="350.99,228.80 357.72,230.72 357.82,230.75 357.72,230.72 357.32,232.48 357.19,234.01 357.26,234.75 356.62,234.57 349.89,232.64 348.01,231.75 349.05,231.55 349.85,230.98 350.50,230.07"/>
    </edge>
    <edge id=":P_c2" function="crossing" crossingEdges="P_A1 A1_P">
        <lane id=":P_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="338.11,250.79 347.50,232.01" outlineShape="336.28,249.99 345.71,231.12 346.98,231.61 348.09,231.76 349.05,231.55 349.85,230.98 349.29,232.91 339.90,251.69"/>
    </edge>
    <edge id=":P_w0" function="walkingarea">
        <lane id=":P_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.61" width="4.00" shape="339.90,251.69 336.32,249.90 335.20,252.14 348.81,258.94 349.93,256.70 346.35,254.91"/>
    </edge>
    <edge id=":P_w1" function="walkingarea">
        <lane id=":P_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.34" width="4.00" shape="359.32,237.92 360.44,235.68 360.12,231.41 357.72,230.72 357.32,232.48 357.19,234.01 357.32,235.32 357.72,236.41 358.38,237.28"/>
    </edge>
    <edge id=":P_w2" function="walkingarea">
        <lane id=":P_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="350.99,228.80 348.59,228.11 346.83,228.88 345.71,231.12 346.98,231.61 348.09,231.76 349.05,231.55 349.85,230.98 350.50,230.07"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" disallow="pedestrian" speed="7.58" length="12.03" width="3.50" shape="25.79,471.41 22.53,471.14 20.08,469.91 18.45,467.70 17.63,464.53"/>
    </edge>
    <edge id=":W_1" function="internal">
        <lane id=":W_1_0" index="0" disallow="pedestrian" speed="5.80" length="1.28" width="3.50" shape="21.11,464.15 21.43,465.38"/>
    </edge>
    <edge id=":W_2" function="internal">
        <lane id=":W_2_0" index="0" disallow="pedestrian" speed="5.80" length="5.32" width="3.50" shape="21.43,465.38 21.56,465.88 22.45,467.09 23.79,467.77 25.58,467.92"/>
    </edge>
    <edge id=":W_c0" function="crossing" crossingEdges="W_B0 B0_W">
        <lane id=":W_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="23.48,466.29 23.90,473.28" outlineShape="25.48,466.17 25.89,473.16 23.11,473.07 21.86,472.74 21.90,473.39 21.49,466.41 22.88,464.10 23.00,464.67 23.26,465.25 23.64,465.69 24.14,465.99 24.75,466.15"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.89" width="4.00" shape="15.89,464.72 13.41,465.00 14.11,468.44 15.37,471.22 17.19,473.33 19.58,474.77 22.53,475.55 26.04,475.66 25.89,473.16 23.11,473.07 20.78,472.46 18.89,471.32 17.45,469.65 16.45,467.45"/>
    </edge>
    <edge id=":W_w1" function="walkingarea">
        <lane id=":W_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.21" width="4.00" shape="25.48,466.17 25.33,463.68 22.85,463.95 23.00,464.67 23.26,465.25 23.64,465.69 24.14,465.99 24.75,466.15"/>
    </edge>

    <edge id="A0_A1" from="A0" to="A1" priority="5" shape="20.00,100.00 130.00,135.00 240.00,190.00">
        <lane id="A0_A1_0" index="0" allow="pedestrian" speed="13.89" length="212.69" width="2.50" shape="40.12,94.07 134.44,124.08 236.83,175.28"/>
        <lane id="A0_A1_1" index="1" disallow="pedestrian" speed="13.89" length="212.69" width="3.50" shape="39.21,96.93 133.30,126.87 235.49,177.96"/>
        <lane id="A0_A1_2" index="2" disallow="pedestrian" speed="13.89" length="212.69" width="3.50" shape="38.15,100.27 131.98,130.12 233.92,181.09"/>
        <lane id="A0_A1_3" index="3" disallow="pedestrian" speed="13.89" length="212.69" width="3.50" shape="37.09,103.60 130.66,133.37 232.36,184.22"/>
    </edge>
    <edge id="A0_B1" from="A0" to="B1" priority="2" shape="20.00,100.00 120.00,20.00 300.00,0.00">
        <lane id="A0_B1_0" index="0" allow="pedestrian" speed="11.11" length="279.36" width="2.50" shape="33.53,83.09 118.11,15.43 288.97,-3.55"/>
        <lane id="A0_B1_1" index="1" disallow="pedestrian" speed="11.11" length="279.36" width="3.50" shape="35.40,85.44 119.30,18.32 289.30,-0.57"/>
    </edge>
    <edge id="A0_W" from="A0" to="W" priority="2" shape="20.00,100.00 0.00,290.00 20.00,470.00">
        <lane id="A0_W_0" index="0" allow="pedestrian" speed="11.11" length="349.75" width="2.50" shape="23.05,116.42 4.78,289.99 24.09,463.81"/>
        <lane id="A0_W_1" index="1" disallow="pedestrian" speed="11.11" length="349.75" width="3.50" shape="20.06,116.10 1.76,289.99 21.11,464.15"/>
    </edge>
    <edge id="A1_A0" from="A1" to="A0" priority="5" shape="240.00,190.00 130.00,135.00 20.00,100.00">
        <lane id="A1_A0_0" index="0" allow="pedestrian" speed="13.89" length="210.55" width="2.50" shape="226.32,196.30 125.56,145.92 33.00,116.47"/>
        <lane id="A1_A0_1" index="1" disallow="pedestrian" speed="13.89" length="210.55" width="3.50" shape="227.66,193.61 126.70,143.13 33.91,113.61"/>
        <lane id="A1_A0_2" index="2" disallow="pedestrian" speed="13.89" length="210.55" width="3.50" shape="229.23,190.48 128.02,139.88 34.97,110.27"/>
        <lane id="A1_A0_3" index="3" disallow="pedestrian" speed="13.89" length="210.55" width="3.50" shape="230.79,187.35 129.34,136.63 36.03,106.94"/>
    </edge>
    <edge id="A1_B0" from="A1" to="B0" priority="2" shape="240.00,190.00 210.00,280.00 192.00,370.00 190.00,460.00">
        <lane id="A1_B0_0" index="0" allow="pedestrian" speed="11.11" length="253.18" width="2.50" shape="239.61,206.20 214.60,281.22 196.74,370.52 194.91,453.07"/>
        <lane id="A1_B0_1" index="1" disallow="pedestrian" speed="11.11" length="253.18" width="3.50" shape="236.76,205.25 211.69,280.45 193.75,370.19 191.91,453.01"/>
    </edge>
    <edge id="A1_Bm" from="A1" to="Bm" priority="2">
        <lane id="A1_Bm_0" index="0" allow="pedestrian" speed="11.11" length="71.71" width="2.50" shape="240.39,173.80 263.07,105.77"/>
        <lane id="A1_Bm_1" index="1" disallow="pedestrian" speed="11.11" length="71.71" width="3.50" shape="243.24,174.75 265.92,106.72"/>
    </edge>
    <edge id="A1_P" from="A1" to="P" priority="5">
        <lane id="A1_P_0" index="0" allow="pedestrian" speed="13.89" length="103.52" width="2.50" shape="253.68,183.70 346.27,230.00"/>
        <lane id="A1_P_1" index="1" disallow="pedestrian" speed="13.89" length="103.52" width="3.50" shape="252.34,186.39 344.93,232.68"/>
        <lane id="A1_P_2" index="2" disallow="pedestrian" speed="13.89" length="103.52" width="3.50" shape="250.77,189.52 343.37,235.81"/>
        <lane id="A1_P_3" index="3" disallow="pedestrian" speed="13.89" length="103.52" width="3.50" shape="249.21,192.65 341.80,238.94"/>
    </edge>
    <edge id="A2_A3" from="A2" to="A3" priority="5" shape="460.00,300.00 520.00,325.00 580.00,340.00 650.00,340.00">
        <lane id="A2_A3_0" index="0" allow="pedestrian" speed="13.89" length="177.09" width="2.50" shape="473.32,292.82 523.71,313.81 581.45,328.25 642.50,328.25"/>
        <lane id="A2_A3_1" index="1" disallow="pedestrian" speed="13.89" length="177.09" width="3.50" shape="472.16,295.59 522.76,316.67 581.08,331.25 642.50,331.25"/>
        <lane id="A2_A3_2" index="2" disallow="pedestrian" speed="13.89" length="177.09" width="3.50" shape="470.82,298.82 521.66,320.00 580.65,334.75 642.50,334.75"/>
        <lane id="A2_A3_3" index="3" disallow="pedestrian" speed="13.89" length="177.09" width="3.50" shape="469.47,302.05 520.55,323.33 580.22,338.25 642.50,338.25"/>
    </edge>
    <edge id="A2_C0" from="A2" to="C0" priority="2" shape="460.00,300.00 425.00,440.00 420.00,540.00">
        <lane id="A2_C0_0" index="0" allow="pedestrian" speed="11.11" length="220.17" width="2.50" shape="460.84,316.24 429.72,440.70 425.15,532.17"/>
        <lane id="A2_C0_1" index="1" disallow="pedestrian" speed="11.11" length="220.17" width="3.50" shape="457.93,315.51 426.74,440.26 422.15,532.02"/>
    </edge>
    <edge id="A2_Cm" from="A2" to="Cm" priority="2">
        <lane id="A2_Cm_0" index="0" allow="pedestrian" speed="11.11" length="94.54" width="2.50" shape="460.76,284.02 493.07,195.17"/>
        <lane id="A2_Cm_1" index="1" disallow="pedestrian" speed="11.11" length="94.54" width="3.50" shape="463.58,285.04 495.88,196.20"/>
    </edge>
    <edge id="A2_P" from="A2" to="P" priority="5">
        <lane id="A2_P_0" index="0" allow="pedestrian" speed="13.89" length="108.78" width="2.50" shape="446.66,306.47 349.37,257.82"/>
        <lane id="A2_P_1" index="1" disallow="pedestrian" speed="13.89" length="108.78" width="3.50" shape="448.00,303.78 350.71,255.14"/>
        <lane id="A2_P_2" index="2" disallow="pedestrian" speed="13.89" length="108.78" width="3.50" shape="449.57,300.65 352.27,252.01"/>
        <lane id="A2_P_3" index="3" disallow="pedestrian" speed="13.89" length="108.78" width="3.50" shape="451.13,297.52 353.84,248.88"/>
    </edge>
    <edge id="A3_A2" from="A3" to="A2" priority="5" shape="650.00,340.00 580.00,340.00 520.00,325.00 460.00,300.00">
        <lane id="A3_A2_0" index="0" allow="pedestrian" speed="13.89" length="182.54" width="2.50" shape="642.50,351.75 578.55,351.75 516.29,336.19 464.28,314.51"/>
        <lane id="A3_A2_1" index="1" disallow="pedestrian" speed="13.89" length="182.54" width="3.50" shape="642.50,348.75 578.92,348.75 517.24,333.33 465.43,311.74"/>
        <lane id="A3_A2_2" index="2" disallow="pedestrian" speed="13.89" length="182.54" width="3.50" shape="642.50,345.25 579.35,345.25 518.34,330.00 466.78,308.51"/>
        <lane id="A3_A2_3" index="3" disallow="pedestrian" speed="13.89" length="182.54" width="3.50" shape="642.50,341.75 579.78,341.75 519.45,326.67 468.12,305.28"/>
    </edge>
    <edge id="A3_C1" from="A3" to="C1" priority="2" shape="650.00,340.00 670.00,250.00 630.00,160.00 540.00,80.00">
        <lane id="A3_C1_0" index="0" allow="pedestrian" speed="11.11" length="282.89" width="2.50" shape="648.29,325.81 665.02,250.50 626.08,162.87 545.20,90.97"/>
        <lane id="A3_C1_1" index="1" disallow="pedestrian" speed="11.11" length="282.89" width="3.50" shape="651.22,326.46 668.17,250.18 628.55,161.06 547.19,88.73"/>
    </edge>
    <edge id="A3_N3" from="A3" to="N3" priority="2">
        <lane id="A3_N3_0" index="0" allow="pedestrian" speed="11.11" length="161.30" width="2.50" shape="654.75,354.50 654.75,515.80"/>
        <lane id="A3_N3_1" index="1" disallow="pedestrian" speed="11.11" length="161.30" width="3.50" shape="651.75,354.50 651.75,515.80"/>
    </edge>
    <edge id="B0_A1" from="B0" to="A1" priority="2" shape="190.00,460.00 192.00,370.00 210.00,280.00 240.00,190.00">
        <lane id="B0_A1_0" index="0" allow="pedestrian" speed="11.11" length="255.13" width="2.50" shape="185.41,452.86 187.26,369.48 205.40,278.78 230.60,203.19"/>
        <lane id="B0_A1_1" index="1" disallow="pedestrian" speed="11.11" length="255.13" width="3.50" shape="188.41,452.93 190.25,369.81 208.31,279.55 233.44,204.14"/>
    </edge>
    <edge id="B0_C0" from="B0" to="C0" priority="2" shape="190.00,460.00 280.00,520.00 420.00,540.00">
        <lane id="B0_C0_0" index="0" allow="pedestrian" speed="11.11" length="235.24" width="2.50" shape="196.63,458.71 281.74,515.45 412.67,534.16"/>
        <lane id="B0_C0_1" index="1" disallow="pedestrian" speed="11.11" length="235.24" width="3.50" shape="194.96,461.21 280.64,518.32 412.25,537.13"/>
    </edge>
    <edge id="B0_W" from="B0" to="W" priority="2">
        <lane id="B0_W_0" index="0" allow="pedestrian" speed="11.11" length="157.56" width="2.50" shape="183.26,465.15 25.97,474.41"/>
        <lane id="B0_W_1" index="1" disallow="pedestrian" speed="11.11" length="157.56" width="3.50" shape="183.08,462.16 25.79,471.41"/>
    </edge>
    <edge id="B1_A0" from="B1" to="A0" priority="2" shape="300.00,0.00 120.00,20.00 20.00,100.00">
        <lane id="B1_A0_0" index="0" allow="pedestrian" speed="11.11" length="275.59" width="2.50" shape="290.02,5.89 121.89,24.57 39.46,90.51"/>
        <lane id="B1_A0_1" index="1" disallow="pedestrian" speed="11.11" length="275.59" width="3.50" shape="289.69,2.91 120.70,21.68 37.59,88.17"/>
    </edge>
    <edge id="B1_Bm" from="B1" to="Bm" priority="2">
        <lane id="B1_Bm_0" index="0" allow="pedestrian" speed="11.11" length="86.67" width="2.50" shape="301.51,11.49 276.61,94.50"/>
        <lane id="B1_Bm_1" index="1" disallow="pedestrian" speed="11.11" length="86.67" width="3.50" shape="298.64,10.63 273.74,93.64"/>
    </edge>
    <edge id="B1_Em" from="B1" to="Em" priority="2">
        <lane id="B1_Em_0" index="0" allow="pedestrian" speed="11.11" length="106.35" width="2.50" shape="307.47,-3.57 412.38,13.91"/>
        <lane id="B1_Em_1" index="1" disallow="pedestrian" speed="11.11" length="106.35" width="3.50" shape="306.98,-0.61 411.88,16.87"/>
    </edge>
    <edge id="Bm_A1" from="Bm" to="A1" priority="2">
        <lane id="Bm_A1_0" index="0" allow="pedestrian" speed="11.11" length="71.71" width="2.50" shape="272.08,108.77 249.40,176.81"/>
        <lane id="Bm_A1_1" index="1" disallow="pedestrian" speed="11.11" length="71.71" width="3.50" shape="269.24,107.82 246.56,175.86"/>
    </edge>
    <edge id="Bm_B1" from="Bm" to="B1" priority="2">
        <lane id="Bm_B1_0" index="0" allow="pedestrian" speed="11.11" length="86.67" width="2.50" shape="267.51,91.77 292.41,8.76"/>
        <lane id="Bm_B1_1" index="1" disallow="pedestrian" speed="11.11" length="86.67" width="3.50" shape="270.38,92.63 295.29,9.62"/>
    </edge>
    <edge id="Bm_M" from="Bm" to="M" priority="1">
        <lane id="Bm_M_0" index="0" allow="pedestrian" speed="11.11" length="101.72" width="2.50" shape="278.83,98.16 374.42,132.92"/>
        <lane id="Bm_M_1" index="1" disallow="pedestrian" speed="11.11" length="101.72" width="3.50" shape="277.80,100.97 373.40,135.74"/>
    </edge>
    <edge id="C0_A2" from="C0" to="A2" priority="2" shape="420.00,540.00 425.00,440.00 460.00,300.00">
        <lane id="C0_A2_0" index="0" allow="pedestrian" speed="11.11" length="221.44" width="2.50" shape="415.66,531.69 420.28,439.30 451.62,313.94"/>
        <lane id="C0_A2_1" index="1" disallow="pedestrian" speed="11.11" length="221.44" width="3.50" shape="418.66,531.84 423.26,439.74 454.53,314.66"/>
    </edge>
    <edge id="C0_B0" from="C0" to="B0" priority="2" shape="420.00,540.00 280.00,520.00 190.00,460.00">
        <lane id="C0_B0_0" index="0" allow="pedestrian" speed="11.11" length="238.19" width="2.50" shape="411.33,543.56 278.26,524.55 191.36,466.61"/>
        <lane id="C0_B0_1" index="1" disallow="pedestrian" speed="11.11" length="238.19" width="3.50" shape="411.76,540.59 279.36,521.68 193.02,464.12"/>
    </edge>
    <edge id="C0_N3" from="C0" to="N3" priority="2" shape="420.00,540.00 540.00,560.00 650.00,520.00">
        <lane id="C0_N3_0" index="0" allow="pedestrian" speed="11.11" length="225.95" width="2.50" shape="427.53,536.44 539.55,555.11 644.43,516.97"/>
        <lane id="C0_N3_1" index="1" disallow="pedestrian" speed="11.11" length="225.95" width="3.50" shape="427.04,539.40 539.83,558.20 645.45,519.79"/>
    </edge>
    <edge id="C1_A3" from="C1" to="A3" priority="2" shape="540.00,80.00 630.00,160.00 670.00,250.00 650.00,340.00">
        <lane id="C1_A3_0" index="0" allow="pedestrian" speed="11.11" length="289.99" width="2.50" shape="551.51,83.87 633.92,157.13 674.98,249.50 657.56,327.87"/>
        <lane id="C1_A3_1" index="1" disallow="pedestrian" speed="11.11" length="289.99" width="3.50" shape="549.51,86.11 631.45,158.94 671.83,249.82 654.63,327.22"/>
    </edge>
    <edge id="C1_Cm" from="C1" to="Cm" priority="2" shape="540.00,80.00 525.00,135.00 500.00,190.00">
        <lane id="C1_Cm_0" index="0" allow="pedestrian" speed="11.11" length="99.46" width="2.50" shape="541.64,92.03 529.48,136.62 507.35,185.31"/>
        <lane id="C1_Cm_1" index="1" disallow="pedestrian" speed="11.11" length="99.46" width="3.50" shape="538.75,91.24 526.65,135.60 504.62,184.07"/>
    </edge>
    <edge id="C1_Em" from="C1" to="Em" priority="2" shape="540.00,80.00 490.00,40.00 420.00,20.00">
        <lane id="C1_Em_0" index="0" allow="pedestrian" speed="11.11" length="122.84" width="2.50" shape="532.78,80.31 487.78,44.31 425.66,26.56"/>
        <lane id="C1_Em_1" index="1" disallow="pedestrian" speed="11.11" length="122.84" width="3.50" shape="534.66,77.97 489.18,41.59 426.49,23.67"/>
    </edge>
    <edge id="Cm_A2" from="Cm" to="A2" priority="2">
        <lane id="Cm_A2_0" index="0" allow="pedestrian" speed="11.11" length="94.54" width="2.50" shape="501.99,198.42 469.69,287.26"/>
        <lane id="Cm_A2_1" index="1" disallow="pedestrian" speed="11.11" length="94.54" width="3.50" shape="499.17,197.39 466.87,286.24"/>
    </edge>
    <edge id="Cm_C1" from="Cm" to="C1" priority="2" shape="500.00,190.00 525.00,135.00 540.00,80.00">
        <lane id="Cm_C1_0" index="0" allow="pedestrian" speed="11.11" length="98.42" width="2.50" shape="498.70,181.38 520.52,133.38 532.48,89.53"/>
        <lane id="Cm_C1_1" index="1" disallow="pedestrian" speed="11.11" length="98.42" width="3.50" shape="501.43,182.62 523.35,134.40 535.37,90.32"/>
    </edge>
    <edge id="Cm_M" from="Cm" to="M" priority="1">
        <lane id="Cm_M_0" index="0" allow="pedestrian" speed="11.11" length="114.44" width="2.50" shape="491.42,191.57 385.78,147.56"/>
        <lane id="Cm_M_1" index="1" disallow="pedestrian" speed="11.11" length="114.44" width="3.50" shape="492.58,188.80 386.94,144.79"/>
    </edge>
    <edge id="Em_B1" from="Em" to="B1" priority="2">
        <lane id="Em_B1_0" index="0" allow="pedestrian" speed="11.11" length="106.35" width="2.50" shape="410.81,23.28 305.91,5.80"/>
        <lane id="Em_B1_1" index="1" disallow="pedestrian" speed="11.11" length="106.35" width="3.50" shape="411.31,20.33 306.41,2.84"/>
    </edge>
    <edge id="Em_C1" from="Em" to="C1" priority="2" shape="420.00,20.00 490.00,40.00 540.00,80.00">
        <lane id="Em_C1_0" index="0" allow="pedestrian" speed="11.11" length="125.45" width="2.50" shape="428.27,17.42 492.22,35.69 538.72,72.89"/>
        <lane id="Em_C1_1" index="1" disallow="pedestrian" speed="11.11" length="125.45" width="3.50" shape="427.45,20.31 490.82,38.41 536.84,75.23"/>
    </edge>
    <edge id="Em_M" from="Em" to="M" priority="1">
        <lane id="Em_M_0" index="0" allow="pedestrian" speed="11.11" length="110.31" width="2.50" shape="421.81,29.59 386.93,134.23"/>
        <lane id="Em_M_1" index="1" disallow="pedestrian" speed="11.11" length="110.31" width="3.50" shape="418.97,28.64 384.08,133.28"/>
    </edge>
    <edge id="M_Bm" from="M" to="Bm" priority="1">
        <lane id="M_Bm_0" index="0" allow="pedestrian" speed="11.11" length="101.72" width="2.50" shape="371.17,141.84 275.58,107.08"/>
        <lane id="M_Bm_1" index="1" disallow="pedestrian" speed="11.11" length="101.72" width="3.50" shape="372.20,139.03 276.60,104.26"/>
    </edge>
    <edge id="M_Cm" from="M" to="Cm" priority="1">
        <lane id="M_Cm_0" index="0" allow="pedestrian" speed="11.11" length="114.44" width="2.50" shape="389.44,138.79 495.08,182.80"/>
        <lane id="M_Cm_1" index="1" disallow="pedestrian" speed="11.11" length="114.44" width="3.50" shape="388.28,141.56 493.92,185.57"/>
    </edge>
    <edge id="M_Em" from="M" to="Em" priority="1">
        <lane id="M_Em_0" index="0" allow="pedestrian" speed="11.11" length="110.31" width="2.50" shape="377.92,131.23 412.80,26.58"/>
        <lane id="M_Em_1" index="1" disallow="pedestrian" speed="11.11" length="110.31" width="3.50" shape="380.76,132.18 415.65,27.53"/>
    </edge>
    <edge id="M_P" from="M" to="P" priority="1">
        <lane id="M_P_0" index="0" allow="pedestrian" speed="11.11" length="85.11" width="2.50" shape="382.30,149.23 358.92,231.06"/>
        <lane id="M_P_1" index="1" disallow="pedestrian" speed="11.11" length="85.11" width="3.50" shape="379.42,148.41 356.04,230.24"/>
    </edge>
    <edge id="N3_A3" from="N3" to="A3" priority="2">
        <lane id="N3_A3_0" index="0" allow="pedestrian" speed="11.11" length="161.30" width="2.50" shape="645.25,515.80 645.25,354.50"/>
        <lane id="N3_A3_1" index="1" disallow="pedestrian" speed="11.11" length="161.30" width="3.50" shape="648.25,515.80 648.25,354.50"/>
    </edge>
    <edge id="N3_C0" from="N3" to="C0" priority="2" shape="650.00,520.00 540.00,560.00 420.00,540.00">
        <lane id="N3_C0_0" index="0" allow="pedestrian" speed="11.11" length="229.36" width="2.50" shape="647.67,525.90 540.45,564.89 425.97,545.81"/>
        <lane id="N3_C0_1" index="1" disallow="pedestrian" speed="11.11" length="229.36" width="3.50" shape="646.65,523.08 540.17,561.80 426.46,542.85"/>
    </edge>
    <edge id="P_A1" from="P" to="A1" priority="5">
        <lane id="P_A1_0" index="0" allow="pedestrian" speed="13.89" length="103.52" width="2.50" shape="335.76,251.02 243.17,204.72"/>
        <lane id="P_A1_1" index="1" disallow="pedestrian" speed="13.89" length="103.52" width="3.50" shape="337.10,248.34 244.51,202.04"/>
        <lane id="P_A1_2" index="2" disallow="pedestrian" speed="13.89" length="103.52" width="3.50" shape="338.67,245.20 246.08,198.91"/>
        <lane id="P_A1_3" index="3" disallow="pedestrian" speed="13.89" length="103.52" width="3.50" shape="340.24,242.07 247.64,195.78"/>
    </edge>
    <edge id="P_A2" from="P" to="A2" priority="5">
        <lane id="P_A2_0" index="0" allow="pedestrian" speed="13.89" length="108.78" width="2.50" shape="359.88,236.80 457.17,285.45"/>
        <lane id="P_A2_1" index="1" disallow="pedestrian" speed="13.89" length="108.78" width="3.50" shape="358.53,239.48 455.83,288.13"/>
        <lane id="P_A2_2" index="2" disallow="pedestrian" speed="13.89" length="108.78" width="3.50" shape="356.97,242.62 454.26,291.26"/>
        <lane id="P_A2_3" index="3" disallow="pedestrian" speed="13.89" length="108.78" width="3.50" shape="355.40,245.75 452.70,294.39"/>
    </edge>
    <edge id="P_M" from="P" to="M" priority="1">
        <lane id="P_M_0" index="0" allow="pedestrian" speed="11.11" length="85.11" width="2.50" shape="349.79,228.45 373.17,146.62"/>
        <lane id="P_M_1" index="1" disallow="pedestrian" speed="11.11" length="85.11" width="3.50" shape="352.67,229.28 376.05,147.45"/>
    </edge>
    <edge id="W_A0" from="W" to="A0" priority="2" shape="20.00,470.00 0.00,290.00 20.00,100.00">
        <lane id="W_A0_0" index="0" allow="pedestrian" speed="11.11" length="351.16" width="2.50" shape="14.65,464.86 -4.78,290.01 13.60,115.42"/>
        <lane id="W_A0_1" index="1" disallow="pedestrian" speed="11.11" length="351.16" width="3.50" shape="17.63,464.53 -1.76,290.01 16.58,115.74"/>
    </edge>
    <edge id="W_B0" from="W" to="B0" priority="2">
        <lane id="W_B0_0" index="0" allow="pedestrian" speed="11.11" length="157.56" width="2.50" shape="25.41,464.92 182.70,455.67"/>
        <lane id="W_B0_1" index="1" disallow="pedestrian" speed="11.11" length="157.56" width="3.50" shape="25.58,467.92 182.88,458.67"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="32" state="gGGGgrrrgGGGgrrrrGrG"/>
        <phase duration="5"  state="gGGGgrrrgGGGgrrrrrrr"/>
        <phase duration="3"  state="yyyygrrryyyygrrrrrrr"/>
        <phase duration="8"  state="rrrrGrrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrryrrrrrrr"/>
        <phase duration="31" state="rrrrrgGgrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrryyyrrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="32" state="gGGGgrrrgGGGgrrrrGrG"/>
        <phase duration="5"  state="gGGGgrrrgGGGgrrrrrrr"/>
        <phase duration="3"  state="yyyygrrryyyygrrrrrrr"/>
        <phase duration="8"  state="rrrrGrrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrryrrrrrrr"/>
        <phase duration="31" state="rrrrrgGgrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrryyyrrrrryyyrrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="20.00" y="100.00" incLanes="A1_A0_0 A1_A0_1 A1_A0_2 A1_A0_3 B1_A0_0 B1_A0_1 W_A0_0 W_A0_1 :A0_w1_0 :A0_w2_0 :A0_w0_0" intLanes=":A0_7_0 :A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_c0_0 :A0_c1_0 :A0_c2_0" shape="32.62,117.66 40.50,92.88 39.84,92.52 39.72,92.31 39.75,92.06 39.93,91.79 40.24,91.49 32.75,82.12 27.06,87.14 22.28,92.37 18.42,97.79 15.48,103.42 13.46,109.26 12.36,115.29 24.29,116.55 25.29,116.01 26.45,116.08 28.06,116.38 30.12,116.90">
        <request index="0" response="1000000000" foes="1010001000" cont="1"/>
        <request index="1" response="0100000000" foes="0111111000" cont="0"/>
        <request index="2" response="0010000000" foes="0110000000" cont="0"/>
        <request index="3" response="0000000011" foes="1101100011" cont="0"/>
        <request index="4" response="0000000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001010" foes="1010001010" cont="0"/>
        <request index="6" response="0010001010" foes="1010001010" cont="0"/>
        <request index="7" response="0000000011" foes="0001100111" cont="0"/>
        <request index="8" response="0000011100" foes="0000011110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="240.00" y="190.00" incLanes="P_A1_0 P_A1_1 P_A1_2 P_A1_3 Bm_A1_0 Bm_A1_1 A0_A1_0 A0_A1_1 A0_A1_2 A0_A1_3 B0_A1_0 B0_A1_1 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_16_0 :A1_1_0 :A1_1_1 :A1_1_2 :A1_17_0 :A1_18_0 :A1_6_0 :A1_19_0 :A1_20_0 :A1_9_0 :A1_9_1 :A1_9_2 :A1_21_0 :A1_22_0 :A1_14_0 :A1_23_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="242.61,205.84 254.24,182.58 251.76,180.95 250.99,180.07 250.54,179.16 250.41,178.20 250.59,177.20 239.21,173.41 238.79,174.12 238.51,174.31 238.19,174.38 237.81,174.33 237.39,174.16 225.76,197.42 228.24,199.05 229.01,199.93 229.46,200.84 229.59,201.80 229.41,202.80 240.79,206.59 241.21,205.88 241.49,205.69 241.81,205.62 242.19,205.67">
        <request index="0"  response="10010000000000000000" foes="10010001000001000000" cont="1"/>
        <request index="1"  response="01011010000000000000" foes="01011111000011000000" cont="0"/>
        <request index="2"  response="01011000000000000000" foes="01011111000011000000" cont="0"/>
        <request index="3"  response="01011000000010000000" foes="01011111000011000000" cont="0"/>
        <request index="4"  response="00111000111110000000" foes="00111100111111000000" cont="1"/>
        <request index="5"  response="00110000111000000000" foes="00110000111000000000" cont="1"/>
        <request index="6"  response="10100001111000011111" foes="10101001111000011111" cont="0"/>
        <request index="7"  response="01100101111000011110" foes="01100101111000011110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100100000000010000" cont="1"/>
        <request index="9"  response="01010000000010100000" foes="01011100000011110000" cont="0"/>
        <request index="10" response="01010000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="11" response="01011000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="12" response="11001000000010001111" foes="11001100000011001111" cont="1"/>
        <request index="13" response="11000000000000001110" foes="11000000000000001110" cont="1"/>
        <request index="14" response="10100001111100011110" foes="10100001111110011110" cont="0"/>
        <request index="15" response="10010001111001011110" foes="10010001111001011110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000111000111111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000100000111110000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000011111110001110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111000001000001" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="460.00" y="300.00" incLanes="A3_A2_0 A3_A2_1 A3_A2_2 A3_A2_3 Cm_A2_0 Cm_A2_1 P_A2_0 P_A2_1 P_A2_2 P_A2_3 C0_A2_0 C0_A2_1 :A2_w1_0 :A2_w2_0 :A2_w3_0 :A2_w0_0" intLanes=":A2_16_0 :A2_1_0 :A2_1_1 :A2_1_2 :A2_17_0 :A2_18_0 :A2_6_0 :A2_19_0 :A2_20_0 :A2_9_0 :A2_9_1 :A2_9_2 :A2_21_0 :A2_22_0 :A2_14_0 :A2_23_0 :A2_c0_0 :A2_c1_0 :A2_c2_0 :A2_c3_0" shape="463.80,315.67 473.80,291.67 471.78,290.52 471.16,289.88 470.80,289.19 470.70,288.47 470.86,287.69 459.58,283.59 459.15,284.30 458.86,284.48 458.53,284.55 458.15,284.50 457.73,284.33 446.10,307.58 448.88,309.41 449.76,310.39 450.31,311.42 450.53,312.50 450.41,313.63 462.05,316.54 462.40,315.80 462.67,315.60 462.99,315.51 463.36,315.53">
        <request index="0"  response="10010000000000000000" foes="10010001000001000000" cont="1"/>
        <request index="1"  response="01011010000000000000" foes="01011111000011000000" cont="0"/>
        <request index="2"  response="01011000000000000000" foes="01011111000011000000" cont="0"/>
        <request index="3"  response="01011000000010000000" foes="01011111000011000000" cont="0"/>
        <request index="4"  response="00111000111110000000" foes="00111100111111000000" cont="1"/>
        <request index="5"  response="00110000111000000000" foes="00110000111000000000" cont="1"/>
        <request index="6"  response="10100001111000011111" foes="10101001111000011111" cont="0"/>
        <request index="7"  response="01100101111000011110" foes="01100101111000011110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100100000000010000" cont="1"/>
        <request index="9"  response="01010000000010100000" foes="01011100000011110000" cont="0"/>
        <request index="10" response="01010000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="11" response="01011000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="12" response="11001000000010001111" foes="11001100000011001111" cont="1"/>
        <request index="13" response="11000000000000001110" foes="11000000000000001110" cont="1"/>
        <request index="14" response="10100001111100011110" foes="10100001111110011110" cont="0"/>
        <request index="15" response="10010001111001011110" foes="10010001111001011110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000111000111111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000100000111110000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000011111110001110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111000001000001" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="650.00" y="340.00" incLanes="N3_A3_0 N3_A3_1 C1_A3_0 C1_A3_1 A2_A3_0 A2_A3_1 A2_A3_2 A2_A3_3 :A3_w1_0 :A3_w2_0 :A3_w0_0" intLanes=":A3_0_0 :A3_1_0 :A3_2_0 :A3_3_0 :A3_3_1 :A3_7_0 :A3_6_0 :A3_c0_0 :A3_c1_0 :A3_c2_0" shape="644.00,354.50 656.00,354.50 656.01,348.84 656.08,344.65 656.31,341.20 656.78,337.78 657.58,333.66 658.78,328.14 647.07,325.54 646.42,326.35 645.76,326.63 644.89,326.84 643.81,326.96 642.50,327.00 642.50,353.00 643.33,353.17 643.62,353.38 643.83,353.67 643.96,354.04">
        <request index="0" response="1000000000" foes="1010000000" cont="0"/>
        <request index="1" response="0001100000" foes="0111111000" cont="0"/>
        <request index="2" response="0001000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000010" foes="1101000010" cont="0"/>
        <request index="4" response="1001000010" foes="1101000010" cont="0"/>
        <request index="5" response="0100000000" foes="1100000010" cont="1"/>
        <request index="6" response="0010000000" foes="1010011110" cont="0"/>
        <request index="7" response="0000000111" foes="0001000111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="B0" type="right_before_left" x="190.00" y="460.00" incLanes="C0_B0_0 C0_B0_1 A1_B0_0 A1_B0_1 W_B0_0 W_B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="190.66,467.65 197.32,457.67 196.64,456.79 196.40,456.11 196.25,455.27 196.16,454.27 196.15,453.10 184.16,452.84 183.97,453.68 183.76,453.98 183.46,454.21 183.09,454.35 182.63,454.42 183.33,466.40 186.19,466.17 187.23,466.17 188.21,466.36 189.30,466.83">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="B1" type="right_before_left" x="300.00" y="0.00" incLanes="Em_B1_0 Em_B1_1 A0_B1_0 A0_B1_1 Bm_B1_0 Bm_B1_1 :B1_w1_0 :B1_w2_0 :B1_w0_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_c0_0 :B1_c1_0 :B1_c2_0" shape="305.71,7.03 307.68,-4.80 303.71,-5.41 300.74,-5.72 298.28,-5.77 295.81,-5.60 292.83,-5.27 288.83,-4.80 290.16,7.13 290.94,7.20 291.17,7.37 291.29,7.62 291.31,7.97 291.22,8.40 302.71,11.85 303.72,9.06 304.22,8.11 304.72,7.46 305.21,7.10">
        <request index="0" response="100000000" foes="101001000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="Bm" type="priority" x="270.00" y="100.00" incLanes="M_Bm_0 M_Bm_1 B1_Bm_0 B1_Bm_1 A1_Bm_0 A1_Bm_1 :Bm_w1_0 :Bm_w2_0 :Bm_w0_0" intLanes=":Bm_0_0 :Bm_1_0 :Bm_6_0 :Bm_3_0 :Bm_4_0 :Bm_7_0 :Bm_c0_0 :Bm_c1_0 :Bm_c2_0" shape="275.15,108.26 279.25,96.98 278.26,96.44 277.95,96.11 277.78,95.73 277.73,95.32 277.81,94.86 266.31,91.41 261.88,105.37 273.27,109.17 273.69,108.43 273.98,108.23 274.32,108.13 274.71,108.14">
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
    <junction id="C0" type="right_before_left" x="420.00" y="540.00" incLanes="N3_C0_0 N3_C0_1 A2_C0_0 A2_C0_1 B0_C0_0 B0_C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="425.77,547.04 427.74,535.21 426.93,534.77 426.66,534.34 426.48,533.77 426.40,533.07 426.40,532.23 414.41,531.63 414.20,532.44 413.98,532.70 413.68,532.87 413.31,532.94 412.85,532.92 411.15,544.80">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="C1" type="right_before_left" x="540.00" y="80.00" incLanes="A3_C1_0 A3_C1_1 Em_C1_0 Em_C1_1 Cm_C1_0 Cm_C1_1 :C1_w1_0 :C1_w2_0 :C1_w0_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_c0_0 :C1_c1_0 :C1_c2_0" shape="544.36,91.91 552.34,82.94 539.50,71.92 532.00,81.29 532.44,82.58 532.41,83.73 532.20,85.22 531.82,87.04 531.27,89.20 542.85,92.36 543.19,91.66 543.43,91.52 543.70,91.51 544.01,91.64">
        <request index="0" response="100000000" foes="101001000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="Cm" type="priority" x="500.00" y="190.00" incLanes="C1_Cm_0 C1_Cm_1 M_Cm_0 M_Cm_1 A2_Cm_0 A2_Cm_1 :Cm_w1_0 :Cm_w2_0 :Cm_w0_0" intLanes=":Cm_0_0 :Cm_6_0 :Cm_2_0 :Cm_3_0 :Cm_7_0 :Cm_5_0 :Cm_c0_0 :Cm_c1_0 :Cm_c2_0" shape="508.49,185.83 497.56,180.86 497.06,181.56 496.75,181.74 496.40,181.82 496.00,181.79 495.56,181.65 490.94,192.73 491.70,193.22 491.91,193.53 492.01,193.89 492.01,194.30 491.89,194.74 503.17,198.85">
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
    <junction id="Em" type="priority" x="420.00" y="20.00" incLanes="C1_Em_0 C1_Em_1 B1_Em_0 B1_Em_1 M_Em_0 M_Em_1 :Em_w1_0 :Em_w2_0 :Em_w0_0" intLanes=":Em_6_0 :Em_1_0 :Em_2_0 :Em_7_0 :Em_4_0 :Em_5_0 :Em_c0_0 :Em_c1_0 :Em_c2_0" shape="425.32,27.76 428.61,16.22 425.25,15.27 422.75,14.60 420.67,14.11 418.58,13.70 416.03,13.25 412.58,12.68 410.61,24.52 411.38,24.81 411.60,25.06 411.71,25.37 411.72,25.75 411.61,26.19 423.00,29.98 423.65,28.56 424.02,28.11 424.42,27.82 424.85,27.71">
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
    <junction id="M" type="right_before_left" x="380.00" y="140.00" incLanes="Cm_M_0 Cm_M_1 Em_M_0 Em_M_1 Bm_M_0 Bm_M_1 P_M_0 P_M_1 :M_w1_0 :M_w2_0 :M_w3_0 :M_w0_0" intLanes=":M_0_0 :M_1_0 :M_2_0 :M_3_0 :M_4_0 :M_5_0 :M_6_0 :M_7_0 :M_8_0 :M_9_0 :M_10_0 :M_11_0 :M_c0_0 :M_c1_0 :M_c2_0 :M_c3_0" shape="385.30,148.71 389.92,137.63 388.62,136.84 388.24,136.37 388.02,135.84 387.98,135.26 388.12,134.63 376.73,130.83 376.31,131.57 376.02,131.77 375.68,131.87 375.29,131.86 374.85,131.74 370.75,143.02 371.75,143.70 372.03,144.19 372.15,144.78 372.13,145.48 371.97,146.28 383.50,149.57 383.89,148.84 384.16,148.64 384.49,148.55 384.87,148.57">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011000000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000000000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100111000000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000000000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011000" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="N3" type="priority" x="650.00" y="520.00" incLanes="A3_N3_0 A3_N3_1 C0_N3_0 C0_N3_1 :N3_w1_0" intLanes=":N3_0_0 :N3_1_0 :N3_c0_0" shape="656.00,515.80 644.00,515.80 648.10,527.07 650.51,525.96 652.49,524.55 654.03,522.82 655.12,520.79 655.78,518.45">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="P" type="priority" x="350.00" y="245.00" incLanes="A2_P_0 A2_P_1 A2_P_2 A2_P_3 M_P_0 M_P_1 A1_P_0 A1_P_1 A1_P_2 A1_P_3 :P_w1_0 :P_w2_0 :P_w0_0" intLanes=":P_0_0 :P_0_1 :P_0_2 :P_11_0 :P_4_0 :P_5_0 :P_5_1 :P_12_0 :P_8_0 :P_8_1 :P_8_2 :P_c0_0 :P_c1_0 :P_c2_0" shape="348.81,258.94 360.44,235.68 359.80,234.91 359.69,234.28 359.70,233.48 359.85,232.53 360.12,231.41 348.59,228.11 348.21,228.84 347.94,229.02 347.62,229.09 347.25,229.05 346.83,228.88 335.20,252.14">
        <request index="0"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="3"  response="01011110000000" foes="01111111100000" cont="1"/>
        <request index="4"  response="00111100000000" foes="01111100000000" cont="0"/>
        <request index="5"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="6"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001000" cont="1"/>
        <request index="8"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="10" response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="11" response="00011100001111" foes="00011100011111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000011111000" cont="0"/>
        <request index="13" response="00011110000111" foes="00011111100111" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="20.00" y="470.00" incLanes="B0_W_0 B0_W_1 A0_W_0 A0_W_1 :W_w1_0" intLanes=":W_0_0 :W_2_0 :W_c0_0" shape="26.04,475.66 25.33,463.68 13.41,465.00 14.11,468.44 15.37,471.22 17.19,473.33 19.58,474.77 22.53,475.55">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":A0_7_0" type="internal" x="23.30" y="112.42" incLanes=":A0_0_0" intLanes=":A0_3_0 :A0_c0_0 :A0_c2_0"/>
    <junction id=":A1_16_0" type="internal" x="239.18" y="201.84" incLanes=":A1_0_0" intLanes=":A1_6_0 :A1_12_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_17_0" type="internal" x="243.57" y="192.35" incLanes=":A1_4_0 A0_A1_1 A0_A1_2" intLanes=":A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_9_2 :A1_14_0 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_18_0" type="internal" x="248.99" y="184.24" incLanes=":A1_5_0" intLanes=":A1_9_0 :A1_9_1 :A1_9_2 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_19_0" type="internal" x="243.31" y="183.02" incLanes=":A1_7_0 B0_A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_1_2 :A1_4_0 :A1_9_0 :A1_9_1 :A1_9_2 :A1_12_0 :A1_13_0 :A1_14_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_20_0" type="internal" x="240.82" y="178.16" incLanes=":A1_8_0" intLanes=":A1_4_0 :A1_14_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_21_0" type="internal" x="236.43" y="187.65" incLanes=":A1_12_0 P_A1_1 P_A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_1_2 :A1_6_0 :A1_7_0 :A1_14_0 :A1_15_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_22_0" type="internal" x="231.01" y="195.76" incLanes=":A1_13_0" intLanes=":A1_1_0 :A1_1_1 :A1_1_2 :A1_7_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_23_0" type="internal" x="236.69" y="196.98" incLanes=":A1_15_0 Bm_A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_1_2 :A1_4_0 :A1_5_0 :A1_6_0 :A1_9_0 :A1_9_1 :A1_9_2 :A1_12_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A2_16_0" type="internal" x="460.07" y="311.93" incLanes=":A2_0_0" intLanes=":A2_6_0 :A2_12_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_17_0" type="internal" x="463.83" y="302.13" incLanes=":A2_4_0 P_A2_1 P_A2_2" intLanes=":A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_9_2 :A2_14_0 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_18_0" type="internal" x="468.70" y="293.49" incLanes=":A2_5_0" intLanes=":A2_9_0 :A2_9_1 :A2_9_2 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_19_0" type="internal" x="463.67" y="293.02" incLanes=":A2_7_0 C0_A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_1_2 :A2_4_0 :A2_9_0 :A2_9_1 :A2_9_2 :A2_12_0 :A2_13_0 :A2_14_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_20_0" type="internal" x="461.06" y="288.38" incLanes=":A2_8_0" intLanes=":A2_4_0 :A2_14_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_21_0" type="internal" x="456.67" y="297.76" incLanes=":A2_12_0 A3_A2_1 A3_A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_1_2 :A2_6_0 :A2_7_0 :A2_14_0 :A2_15_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_22_0" type="internal" x="451.39" y="305.94" incLanes=":A2_13_0" intLanes=":A2_1_0 :A2_1_1 :A2_1_2 :A2_7_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_23_0" type="internal" x="457.40" y="307.03" incLanes=":A2_15_0 Cm_A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_1_2 :A2_4_0 :A2_5_0 :A2_6_0 :A2_9_0 :A2_9_1 :A2_9_2 :A2_12_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A3_7_0" type="internal" x="648.60" y="329.97" incLanes=":A3_5_0" intLanes=":A3_1_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":Bm_6_0" type="internal" x="274.41" y="98.61" incLanes=":Bm_2_0" intLanes=":Bm_5_0 :Bm_c0_0 :Bm_c1_0"/>
    <junction id=":Bm_7_0" type="internal" x="267.98" y="102.82" incLanes=":Bm_5_0 B1_Bm_1" intLanes=":Bm_1_0 :Bm_2_0 :Bm_3_0 :Bm_c0_0 :Bm_c2_0"/>
    <junction id=":Cm_6_0" type="internal" x="502.34" y="187.53" incLanes=":Cm_1_0 A2_Cm_1" intLanes=":Cm_3_0 :Cm_4_0 :Cm_5_0 :Cm_c0_0 :Cm_c1_0"/>
    <junction id=":Cm_7_0" type="internal" x="495.80" y="191.47" incLanes=":Cm_4_0" intLanes=":Cm_1_0 :Cm_c1_0 :Cm_c2_0"/>
    <junction id=":Em_6_0" type="internal" x="421.01" y="25.10" incLanes=":Em_0_0" intLanes=":Em_3_0 :Em_c0_0 :Em_c2_0"/>
    <junction id=":Em_7_0" type="internal" x="416.41" y="18.42" incLanes=":Em_3_0 C1_Em_1" intLanes=":Em_0_0 :Em_1_0 :Em_5_0 :Em_c1_0 :Em_c2_0"/>
    <junction id=":P_11_0" type="internal" x="351.90" y="246.90" incLanes=":P_3_0 A1_P_1 A1_P_2 A1_P_3" intLanes=":P_5_0 :P_5_1 :P_7_0 :P_8_0 :P_8_1 :P_8_2 :P_c0_0 :P_c1_0"/>
    <junction id=":P_12_0" type="internal" x="350.43" y="232.80" incLanes=":P_7_0" intLanes=":P_3_0 :P_c1_0 :P_c2_0"/>
    <junction id=":W_2_0" type="internal" x="21.43" y="465.38" incLanes=":W_1_0" intLanes=":W_c0_0"/>

    <connection from="A0_A1" to="A1_Bm" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="o"/>
    <connection from="A0_A1" to="A1_P" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="o"/>
    <connection from="A0_A1" to="A1_P" fromLane="2" toLane="2" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="A0_A1" to="A1_P" fromLane="2" toLane="3" via=":A1_9_2" tl="A1" linkIndex="11" dir="s" state="o"/>
    <connection from="A0_A1" to="A1_B0" fromLane="3" toLane="1" via=":A1_12_0" tl="A1" linkIndex="12" dir="l" state="o"/>
    <connection from="A0_B1" to="B1_Em" fromLane="1" toLane="1" via=":B1_2_0" dir="s" state="M"/>
    <connection from="A0_B1" to="B1_Bm" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="="/>
    <connection from="A0_W" to="W_B0" fromLane="1" toLane="1" via=":W_1_0" dir="r" state="m"/>
    <connection from="A1_A0" to="A0_W" fromLane="1" toLane="1" via=":A0_0_0" dir="r" state="m"/>
    <connection from="A1_A0" to="A0_B1" fromLane="3" toLane="1" via=":A0_1_0" dir="l" state="m"/>
    <connection from="A1_B0" to="B0_C0" fromLane="1" toLane="1" via=":B0_2_0" dir="r" state="="/>
    <connection from="A1_B0" to="B0_W" fromLane="1" toLane="1" via=":B0_3_0" dir="l" state="="/>
    <connection from="A1_Bm" to="Bm_B1" fromLane="1" toLane="1" via=":Bm_4_0" dir="s" state="M"/>
    <connection from="A1_Bm" to="Bm_M" fromLane="1" toLane="1" via=":Bm_5_0" dir="l" state="m"/>
    <connection from="A1_P" to="P_M" fromLane="1" toLane="1" via=":P_7_0" dir="r" state="m"/>
    <connection from="A1_P" to="P_A2" fromLane="1" toLane="1" via=":P_8_0" dir="s" state="M"/>
    <connection from="A1_P" to="P_A2" fromLane="2" toLane="2" via=":P_8_1" dir="s" state="M"/>
    <connection from="A1_P" to="P_A2" fromLane="3" toLane="3" via=":P_8_2" dir="s" state="M"/>
    <connection from="A2_A3" to="A3_C1" fromLane="1" toLane="1" via=":A3_5_0" dir="r" state="m"/>
    <connection from="A2_A3" to="A3_N3" fromLane="3" toLane="1" via=":A3_6_0" dir="l" state="m"/>
    <connection from="A2_C0" to="C0_N3" fromLane="1" toLane="1" via=":C0_2_0" dir="r" state="="/>
    <connection from="A2_C0" to="C0_B0" fromLane="1" toLane="1" via=":C0_3_0" dir="l" state="="/>
    <connection from="A2_Cm" to="Cm_M" fromLane="1" toLane="1" via=":Cm_4_0" dir="r" state="m"/>
    <connection from="A2_Cm" to="Cm_C1" fromLane="1" toLane="1" via=":Cm_5_0" dir="s" state="M"/>
    <connection from="A2_P" to="P_A1" fromLane="1" toLane="1" via=":P_0_0" dir="s" state="M"/>
    <connection from="A2_P" to="P_A1" fromLane="2" toLane="2" via=":P_0_1" dir="s" state="M"/>
    <connection from="A2_P" to="P_A1" fromLane="3" toLane="3" via=":P_0_2" dir="s" state="M"/>
    <connection from="A2_P" to="P_M" fromLane="3" toLane="1" via=":P_3_0" dir="l" state="m"/>
    <connection from="A3_A2" to="A2_C0" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="o"/>
    <connection from="A3_A2" to="A2_P" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A3_A2" to="A2_P" fromLane="2" toLane="2" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="o"/>
    <connection from="A3_A2" to="A2_P" fromLane="2" toLane="3" via=":A2_1_2" tl="A2" linkIndex="3" dir="s" state="o"/>
    <connection from="A3_A2" to="A2_Cm" fromLane="3" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="l" state="o"/>
    <connection from="A3_C1" to="C1_Cm" fromLane="1" toLane="1" via=":C1_0_0" dir="r" state="="/>
    <connection from="A3_C1" to="C1_Em" fromLane="1" toLane="1" via=":C1_1_0" dir="s" state="="/>
    <connection from="A3_N3" to="N3_C0" fromLane="1" toLane="1" via=":N3_0_0" dir="l" state="M"/>
    <connection from="B0_A1" to="A1_A0" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="r" state="o"/>
    <connection from="B0_A1" to="A1_Bm" fromLane="1" toLane="1" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B0_A1" to="A1_P" fromLane="1" toLane="3" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B0_C0" to="C0_A2" fromLane="1" toLane="1" via=":C0_4_0" dir="r" state="="/>
    <connection from="B0_C0" to="C0_N3" fromLane="1" toLane="1" via=":C0_5_0" dir="s" state="="/>
    <connection from="B0_W" to="W_A0" fromLane="1" toLane="1" via=":W_0_0" dir="l" state="M"/>
    <connection from="B1_A0" to="A0_A1" fromLane="1" toLane="1" via=":A0_2_0" dir="r" state="m"/>
    <connection from="B1_A0" to="A0_W" fromLane="1" toLane="1" via=":A0_3_0" dir="R" state="m"/>
    <connection from="B1_Bm" to="Bm_M" fromLane="1" toLane="1" via=":Bm_2_0" dir="r" state="m"/>
    <connection from="B1_Bm" to="Bm_A1" fromLane="1" toLane="1" via=":Bm_3_0" dir="s" state="M"/>
    <connection from="B1_Em" to="Em_C1" fromLane="1" toLane="1" via=":Em_2_0" dir="s" state="M"/>
    <connection from="B1_Em" to="Em_M" fromLane="1" toLane="1" via=":Em_3_0" dir="l" state="m"/>
    <connection from="Bm_A1" to="A1_P" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="Bm_A1" to="A1_B0" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="Bm_A1" to="A1_A0" fromLane="1" toLane="3" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="Bm_B1" to="B1_A0" fromLane="1" toLane="1" via=":B1_4_0" dir="r" state="="/>
    <connection from="Bm_B1" to="B1_Em" fromLane="1" toLane="1" via=":B1_5_0" dir="l" state="="/>
    <connection from="Bm_M" to="M_Em" fromLane="1" toLane="1" via=":M_6_0" dir="r" state="="/>
    <connection from="Bm_M" to="M_Cm" fromLane="1" toLane="1" via=":M_7_0" dir="s" state="="/>
    <connection from="Bm_M" to="M_P" fromLane="1" toLane="1" via=":M_8_0" dir="l" state="="/>
    <connection from="C0_A2" to="A2_P" fromLane="1" toLane="1" via=":A2_13_0" tl="A2" linkIndex="13" dir="r" state="o"/>
    <connection from="C0_A2" to="A2_Cm" fromLane="1" toLane="1" via=":A2_14_0" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="C0_A2" to="A2_A3" fromLane="1" toLane="3" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="C0_B0" to="B0_W" fromLane="1" toLane="1" via=":B0_0_0" dir="s" state="M"/>
    <connection from="C0_B0" to="B0_A1" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="="/>
    <connection from="C0_N3" to="N3_A3" fromLane="1" toLane="1" via=":N3_1_0" dir="r" state="m"/>
    <connection from="C1_A3" to="A3_N3" fromLane="1" toLane="1" via=":A3_2_0" dir="s" state="m"/>
    <connection from="C1_A3" to="A3_A2" fromLane="1" toLane="2" via=":A3_3_0" dir="l" state="m"/>
    <connection from="C1_A3" to="A3_A2" fromLane="1" toLane="3" via=":A3_3_1" dir="l" state="m"/>
    <connection from="C1_Cm" to="Cm_A2" fromLane="1" toLane="1" via=":Cm_0_0" dir="s" state="M"/>
    <connection from="C1_Cm" to="Cm_M" fromLane="1" toLane="1" via=":Cm_1_0" dir="l" state="m"/>
    <connection from="C1_Em" to="Em_M" fromLane="1" toLane="1" via=":Em_0_0" dir="r" state="m"/>
    <connection from="C1_Em" to="Em_B1" fromLane="1" toLane="1" via=":Em_1_0" dir="s" state="M"/>
    <connection from="Cm_A2" to="A2_A3" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="r" state="o"/>
    <connection from="Cm_A2" to="A2_C0" fromLane="1" toLane="1" via=":A2_6_0" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="Cm_A2" to="A2_P" fromLane="1" toLane="3" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="Cm_C1" to="C1_Em" fromLane="1" toLane="1" via=":C1_4_0" dir="r" state="="/>
    <connection from="Cm_C1" to="C1_A3" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="="/>
    <connection from="Cm_M" to="M_P" fromLane="1" toLane="1" via=":M_0_0" dir="r" state="="/>
    <connection from="Cm_M" to="M_Bm" fromLane="1" toLane="1" via=":M_1_0" dir="s" state="="/>
    <connection from="Cm_M" to="M_Em" fromLane="1" toLane="1" via=":M_2_0" dir="l" state="="/>
    <connection from="Em_B1" to="B1_Bm" fromLane="1" toLane="1" via=":B1_0_0" dir="r" state="="/>
    <connection from="Em_B1" to="B1_A0" fromLane="1" toLane="1" via=":B1_1_0" dir="s" state="="/>
    <connection from="Em_C1" to="C1_A3" fromLane="1" toLane="1" via=":C1_2_0" dir="s" state="M"/>
    <connection from="Em_C1" to="C1_Cm" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="="/>
    <connection from="Em_M" to="M_Cm" fromLane="1" toLane="1" via=":M_3_0" dir="r" state="="/>
    <connection from="Em_M" to="M_P" fromLane="1" toLane="1" via=":M_4_0" dir="s" state="="/>
    <connection from="Em_M" to="M_Bm" fromLane="1" toLane="1" via=":M_5_0" dir="l" state="="/>
    <connection from="M_Bm" to="Bm_A1" fromLane="1" toLane="1" via=":Bm_0_0" dir="r" state="m"/>
    <connection from="M_Bm" to="Bm_B1" fromLane="1" toLane="1" via=":Bm_1_0" dir="l" state="m"/>
    <connection from="M_Cm" to="Cm_C1" fromLane="1" toLane="1" via=":Cm_2_0" dir="r" state="m"/>
    <connection from="M_Cm" to="Cm_A2" fromLane="1" toLane="1" via=":Cm_3_0" dir="l" state="m"/>
    <connection from="M_Em" to="Em_B1" fromLane="1" toLane="1" via=":Em_4_0" dir="r" state="m"/>
    <connection from="M_Em" to="Em_C1" fromLane="1" toLane="1" via=":Em_5_0" dir="l" state="m"/>
    <connection from="M_P" to="P_A2" fromLane="1" toLane="1" via=":P_4_0" dir="r" state="m"/>
    <connection from="M_P" to="P_A1" fromLane="1" toLane="2" via=":P_5_0" dir="l" state="m"/>
    <connection from="M_P" to="P_A1" fromLane="1" toLane="3" via=":P_5_1" dir="l" state="m"/>
    <connection from="N3_A3" to="A3_A2" fromLane="1" toLane="1" via=":A3_0_0" dir="r" state="m"/>
    <connection from="N3_A3" to="A3_C1" fromLane="1" toLane="1" via=":A3_1_0" dir="s" state="m"/>
    <connection from="N3_C0" to="C0_B0" fromLane="1" toLane="1" via=":C0_0_0" dir="s" state="M"/>
    <connection from="N3_C0" to="C0_A2" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="="/>
    <connection from="P_A1" to="A1_B0" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="P_A1" to="A1_A0" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="P_A1" to="A1_A0" fromLane="2" toLane="2" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="P_A1" to="A1_A0" fromLane="2" toLane="3" via=":A1_1_2" tl="A1" linkIndex="3" dir="s" state="o"/>
    <connection from="P_A1" to="A1_Bm" fromLane="3" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="P_A2" to="A2_Cm" fromLane="1" toLane="1" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="o"/>
    <connection from="P_A2" to="A2_A3" fromLane="1" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="o"/>
    <connection from="P_A2" to="A2_A3" fromLane="2" toLane="2" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="P_A2" to="A2_A3" fromLane="2" toLane="3" via=":A2_9_2" tl="A2" linkIndex="11" dir="s" state="o"/>
    <connection from="P_A2" to="A2_C0" fromLane="3" toLane="1" via=":A2_12_0" tl="A2" linkIndex="12" dir="l" state="o"/>
    <connection from="P_M" to="M_Bm" fromLane="1" toLane="1" via=":M_9_0" dir="r" state="="/>
    <connection from="P_M" to="M_Em" fromLane="1" toLane="1" via=":M_10_0" dir="s" state="="/>
    <connection from="P_M" to="M_Cm" fromLane="1" toLane="1" via=":M_11_0" dir="l" state="="/>
    <connection from="W_A0" to="A0_B1" fromLane="1" toLane="1" via=":A0_4_0" dir="L" state="m"/>
    <connection from="W_A0" to="A0_A1" fromLane="1" toLane="2" via=":A0_5_0" dir="l" state="m"/>
    <connection from="W_A0" to="A0_A1" fromLane="1" toLane="3" via=":A0_5_1" dir="l" state="m"/>
    <connection from="W_B0" to="B0_A1" fromLane="1" toLane="1" via=":B0_4_0" dir="r" state="="/>
    <connection from="W_B0" to="B0_C0" fromLane="1" toLane="1" via=":B0_5_0" dir="s" state="="/>

    <connection from=":A0_0" to="A0_W" fromLane="0" toLane="1" via=":A0_7_0" dir="r" state="m"/>
    <connection from=":A0_7" to="A0_W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_1" to="A0_B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0_A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_3" to="A0_W" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":A0_4" to="A0_B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":A0_5" to="A0_A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_5" to="A0_A1" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":A1_0" to="A1_B0" fromLane="0" toLane="1" via=":A1_16_0" dir="r" state="m"/>
    <connection from=":A1_16" to="A1_B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_1" to="A1_A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1_A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_1" to="A1_A0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A1_4" to="A1_Bm" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1_Bm" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_5" to="A1_P" fromLane="0" toLane="1" via=":A1_18_0" dir="r" state="m"/>
    <connection from=":A1_18" to="A1_P" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_6" to="A1_B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1_A0" fromLane="0" toLane="3" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1_A0" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":A1_8" to="A1_Bm" fromLane="0" toLane="1" via=":A1_20_0" dir="r" state="m"/>
    <connection from=":A1_20" to="A1_Bm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_9" to="A1_P" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1_P" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_9" to="A1_P" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A1_12" to="A1_B0" fromLane="0" toLane="1" via=":A1_21_0" dir="l" state="m"/>
    <connection from=":A1_21" to="A1_B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_13" to="A1_A0" fromLane="0" toLane="1" via=":A1_22_0" dir="r" state="m"/>
    <connection from=":A1_22" to="A1_A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_14" to="A1_Bm" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1_P" fromLane="0" toLane="3" via=":A1_23_0" dir="l" state="m"/>
    <connection from=":A1_23" to="A1_P" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":A2_0" to="A2_C0" fromLane="0" toLane="1" via=":A2_16_0" dir="r" state="m"/>
    <connection from=":A2_16" to="A2_C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_1" to="A2_P" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_1" to="A2_P" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_1" to="A2_P" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A2_4" to="A2_Cm" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2_Cm" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_5" to="A2_A3" fromLane="0" toLane="1" via=":A2_18_0" dir="r" state="m"/>
    <connection from=":A2_18" to="A2_A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_6" to="A2_C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2_P" fromLane="0" toLane="3" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2_P" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":A2_8" to="A2_Cm" fromLane="0" toLane="1" via=":A2_20_0" dir="r" state="m"/>
    <connection from=":A2_20" to="A2_Cm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_9" to="A2_A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_9" to="A2_A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_9" to="A2_A3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":A2_12" to="A2_C0" fromLane="0" toLane="1" via=":A2_21_0" dir="l" state="m"/>
    <connection from=":A2_21" to="A2_C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_13" to="A2_P" fromLane="0" toLane="1" via=":A2_22_0" dir="r" state="m"/>
    <connection from=":A2_22" to="A2_P" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_14" to="A2_Cm" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2_A3" fromLane="0" toLane="3" via=":A2_23_0" dir="l" state="m"/>
    <connection from=":A2_23" to="A2_A3" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":A3_0" to="A3_A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_1" to="A3_C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3_N3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3_A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_3" to="A3_A2" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":A3_5" to="A3_C1" fromLane="0" toLane="1" via=":A3_7_0" dir="r" state="m"/>
    <connection from=":A3_7" to="A3_C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_6" to="A3_N3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_0" to="B0_W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_1" to="B0_A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0_C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_3" to="B0_W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0_A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_5" to="B0_C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_0" to="B1_Bm" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_1" to="B1_A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1_Em" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1_Bm" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1_A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_5" to="B1_Em" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":Bm_0" to="Bm_A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":Bm_1" to="Bm_B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":Bm_2" to="Bm_M" fromLane="0" toLane="1" via=":Bm_6_0" dir="r" state="m"/>
    <connection from=":Bm_6" to="Bm_M" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":Bm_3" to="Bm_A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":Bm_4" to="Bm_B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":Bm_5" to="Bm_M" fromLane="0" toLane="1" via=":Bm_7_0" dir="l" state="m"/>
    <connection from=":Bm_7" to="Bm_M" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C0_0" to="C0_B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_1" to="C0_A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0_N3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_3" to="C0_B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0_A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_5" to="C0_N3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_0" to="C1_Cm" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_1" to="C1_Em" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1_A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1_Cm" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1_Em" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_5" to="C1_A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":Cm_0" to="Cm_A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":Cm_1" to="Cm_M" fromLane="0" toLane="1" via=":Cm_6_0" dir="l" state="m"/>
    <connection from=":Cm_6" to="Cm_M" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":Cm_2" to="Cm_C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":Cm_3" to="Cm_A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":Cm_4" to="Cm_M" fromLane="0" toLane="1" via=":Cm_7_0" dir="r" state="m"/>
    <connection from=":Cm_7" to="Cm_M" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":Cm_5" to="Cm_C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":Em_0" to="Em_M" fromLane="0" toLane="1" via=":Em_6_0" dir="r" state="m"/>
    <connection from=":Em_6" to="Em_M" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":Em_1" to="Em_B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":Em_2" to="Em_C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":Em_3" to="Em_M" fromLane="0" toLane="1" via=":Em_7_0" dir="l" state="m"/>
    <connection from=":Em_7" to="Em_M" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":Em_4" to="Em_B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":Em_5" to="Em_C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":M_0" to="M_P" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":M_1" to="M_Bm" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_2" to="M_Em" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":M_3" to="M_Cm" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":M_4" to="M_P" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_5" to="M_Bm" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":M_6" to="M_Em" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":M_7" to="M_Cm" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_8" to="M_P" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":M_9" to="M_Bm" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":M_10" to="M_Em" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_11" to="M_Cm" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":N3_0" to="N3_C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":N3_1" to="N3_A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":P_0" to="P_A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":P_0" to="P_A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":P_0" to="P_A1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":P_3" to="P_M" fromLane="0" toLane="1" via=":P_11_0" dir="l" state="m"/>
    <connection from=":P_11" to="P_M" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":P_4" to="P_A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":P_5" to="P_A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":P_5" to="P_A1" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":P_7" to="P_M" fromLane="0" toLane="1" via=":P_12_0" dir="r" state="m"/>
    <connection from=":P_12" to="P_M" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":P_8" to="P_A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":P_8" to="P_A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":P_8" to="P_A2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":W_0" to="W_A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":W_1" to="W_B0" fromLane="0" toLane="1" via=":W_2_0" dir="r" state="m"/>
    <connection from=":W_2" to="W_B0" fromLane="0" toLane="1" dir="r" state="m"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c1" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c2" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to=":A0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w0" to="A0_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1_A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w2" to=":A0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w2" to="A0_B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W_A0" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="19" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1_B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P_A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="16" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1_P" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Bm_A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="17" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1_Bm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0_A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="18" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1_A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0_A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c3" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c3" fromLane="0" toLane="0" tl="A2" linkIndex="19" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2_C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3_A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="16" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Cm_A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="17" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2_Cm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P_A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w3" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="18" dir="s" state="M"/>
    <connection from=":A2_w3" to="A2_P" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0_A2" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w0" to="A3_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N3_A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w1" to="A3_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1_A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w2" to="A3_C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w0" to="B0_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0_B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w1" to="B0_C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w2" to="B0_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W_B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w0" to="B1_Bm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Em_B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w1" to="B1_Em" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0_B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w2" to="B1_A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Bm_B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Bm_c0" to=":Bm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Bm_c1" to=":Bm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Bm_c2" to=":Bm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Bm_w0" to=":Bm_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Bm_w0" to="Bm_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M_Bm" to=":Bm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Bm_w1" to=":Bm_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Bm_w1" to="Bm_M" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1_Bm" to=":Bm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Bm_w2" to=":Bm_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Bm_w2" to="Bm_B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_Bm" to=":Bm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w0" to="C0_B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N3_C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w2" to="C0_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0_C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w0" to="C1_Cm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3_C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Em_C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1_Em" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Cm_C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Cm_c0" to=":Cm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Cm_c1" to=":Cm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Cm_c2" to=":Cm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Cm_w0" to=":Cm_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Cm_w0" to="Cm_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1_Cm" to=":Cm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Cm_w1" to=":Cm_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Cm_w1" to="Cm_C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M_Cm" to=":Cm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Cm_w2" to=":Cm_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Cm_w2" to="Cm_M" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_Cm" to=":Cm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Em_c0" to=":Em_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Em_c1" to=":Em_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Em_c2" to=":Em_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Em_w0" to=":Em_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Em_w0" to="Em_M" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1_Em" to=":Em_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Em_w1" to=":Em_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Em_w1" to="Em_C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1_Em" to=":Em_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Em_w2" to=":Em_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":Em_w2" to="Em_B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M_Em" to=":Em_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_c0" to=":M_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_c1" to=":M_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_c2" to=":M_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_c3" to=":M_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_w0" to=":M_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":M_w0" to="M_P" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Cm_M" to=":M_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_w1" to=":M_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":M_w1" to="M_Cm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Em_M" to=":M_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_w2" to=":M_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":M_w2" to="M_Em" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Bm_M" to=":M_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_w3" to=":M_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":M_w3" to="M_Bm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P_M" to=":M_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N3_c0" to=":N3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N3_w0" to="N3_C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3_N3" to=":N3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N3_w1" to=":N3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":N3_w1" to="N3_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0_N3" to=":N3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P_c0" to=":P_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P_c1" to=":P_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P_c2" to=":P_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P_w0" to=":P_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":P_w0" to="P_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_P" to=":P_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P_w1" to=":P_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":P_w1" to="P_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="M_P" to=":P_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P_w2" to=":P_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":P_w2" to="P_M" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_P" to=":P_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_c0" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W_A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0_W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w1" to=":W_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":W_w1" to="W_B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0_W" to=":W_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
