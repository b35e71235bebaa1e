<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T04:41:53.300677+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="7"/>
        <spider.circle-number value="3"/>
        <spider.space-radius value="85"/>
        <spider.omit-center value="true"/>
    </spider_network>

    <output>
        <output-file value="spider_town.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="11.11"/>
        <default.sidewalk-width value="2.5"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
        <tls.guess.threshold value="40"/>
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

    <location netOffset="229.75,248.61" convBoundary="0.00,0.00,484.75,497.21" origBoundary="-229.75,-248.61,255.00,248.61" projParameter="!"/>

    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="7.25" length="7.48" width="3.50" shape="320.02,250.36 318.08,250.59 316.44,251.30 315.09,252.47 314.04,254.12"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="8.82" length="11.42" width="3.50" shape="320.02,250.36 317.06,250.00 314.55,248.93 312.49,247.13 310.89,244.62"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="7.25" length="3.18" width="3.50" shape="314.04,243.10 315.09,244.75 316.02,245.55"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="10.17" length="11.40" width="3.50" shape="314.04,243.10 315.03,245.86 315.37,248.61 315.03,251.36 314.04,254.12"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="7.25" length="4.30" width="3.50" shape="316.02,245.55 316.44,245.92 318.08,246.63 320.02,246.86"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="310.89,252.60 311.61,250.60 311.85,248.61"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="8.82" length="3.11" width="3.50" shape="310.89,252.60 312.49,250.09 312.59,250.01"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="311.85,248.61 311.61,246.62 310.89,244.62"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="8.82" length="8.31" width="3.50" shape="312.59,250.01 314.55,248.29 317.06,247.22 320.02,246.86"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="318.02,245.11 318.02,252.11" outlineShape="320.02,245.01 320.02,252.21 319.04,252.19 318.17,252.42 317.38,252.80 316.70,253.34 316.11,254.03 316.02,254.18 316.02,243.04 316.11,243.19 316.70,243.88 317.38,244.42 318.17,244.80 319.04,245.03"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1B7 B7B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="310.18,247.18 316.48,244.15" outlineShape="309.31,245.38 315.62,242.34 316.11,243.19 316.70,243.88 317.38,244.42 318.17,244.80 319.04,245.03 319.22,245.05 310.02,249.48 310.09,248.61 310.00,247.53 309.74,246.46"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="316.48,253.07 310.18,250.04" outlineShape="315.62,254.88 309.31,251.84 309.74,250.76 310.00,249.69 310.09,248.61 310.02,247.74 319.22,252.17 319.04,252.19 318.17,252.42 317.38,252.80 316.70,253.34 316.11,254.03"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="315.62,254.88 317.87,255.96 320.02,254.61 320.02,252.11 319.04,252.19 318.17,252.42 317.38,252.80 316.70,253.34 316.11,254.03"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="320.02,245.11 320.02,242.61 317.87,241.26 315.62,242.34 316.11,243.19 316.70,243.88 317.38,244.42 318.17,244.80 319.04,245.03"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="309.31,245.38 307.06,246.47 307.06,250.75 309.31,251.84 309.74,250.76 310.00,249.69 310.09,248.61 310.00,247.53 309.74,246.46"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="7.25" length="7.48" width="3.50" shape="284.66,320.27 283.27,318.90 281.69,318.06 279.93,317.74 277.99,317.94"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="8.82" length="11.42" width="3.50" shape="284.66,320.27 283.09,317.73 282.37,315.10 282.49,312.37 283.45,309.55"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="7.25" length="3.18" width="3.50" shape="286.60,311.07 285.97,312.92 285.92,314.15"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="10.17" length="11.40" width="3.50" shape="286.60,311.07 285.07,313.57 283.12,315.54 280.76,317.00 277.99,317.94"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="7.25" length="4.30" width="3.50" shape="285.92,314.15 285.90,314.70 286.37,316.43 287.39,318.09"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="277.21,314.53 279.22,313.85 280.93,312.79"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="8.82" length="3.11" width="3.50" shape="277.21,314.53 280.18,314.22 280.30,314.24"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="280.93,312.79 282.34,311.36 283.45,309.55"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="8.82" length="8.32" width="3.50" shape="280.30,314.24 282.86,314.71 285.27,316.00 287.39,318.09"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="287.52,315.43 282.04,319.80" outlineShape="288.76,317.00 283.29,321.36 282.62,320.65 281.89,320.10 281.11,319.73 280.26,319.53 279.35,319.50 279.17,319.53 287.89,312.58 287.83,312.74 287.65,313.63 287.66,314.51 287.85,315.36 288.21,316.19"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="281.01,310.59 287.31,313.63" outlineShape="281.78,308.75 288.27,311.87 287.83,312.74 287.65,313.63 287.66,314.51 287.85,315.36 288.21,316.19 288.31,316.33 279.11,311.90 279.83,311.41 280.62,310.68 281.30,309.80"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="280.33,319.20 278.77,312.38" outlineShape="278.38,319.65 276.82,312.82 277.93,312.49 278.94,312.02 279.83,311.41 280.47,310.82 282.74,320.78 282.62,320.65 281.89,320.10 281.11,319.73 280.26,319.53 279.35,319.50"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="278.38,319.65 278.94,322.08 281.34,322.92 283.29,321.36 282.62,320.65 281.89,320.10 281.11,319.73 280.26,319.53 279.35,319.50"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="288.76,317.00 290.72,315.44 290.43,312.92 288.18,311.83 287.83,312.74 287.65,313.63 287.66,314.51 287.85,315.36 288.21,316.19"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="281.87,308.79 279.62,307.71 276.27,310.38 276.82,312.82 277.93,312.49 278.94,312.02 279.83,311.41 280.62,310.68 281.30,309.80"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="7.25" length="3.18" width="3.50" shape="216.36,332.01 214.52,332.67 213.53,333.40"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="10.17" length="11.40" width="3.50" shape="216.36,332.01 213.45,332.37 210.69,332.08 208.08,331.14 205.62,329.56"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="7.25" length="4.30" width="3.50" shape="213.53,333.40 213.08,333.73 212.02,335.17 211.36,337.01"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="207.80,326.83 209.58,327.97 211.48,328.65"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="8.82" length="3.11" width="3.50" shape="207.80,326.83 209.89,328.95 209.95,329.06"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="211.48,328.65 213.47,328.86 215.58,328.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="8.82" length="8.31" width="3.50" shape="209.95,329.06 211.18,331.36 211.67,334.04 211.36,337.01"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="7.25" length="7.48" width="3.50" shape="207.95,336.23 208.15,334.29 207.83,332.53 206.99,330.95 205.62,329.56"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="8.82" length="11.42" width="3.50" shape="207.95,336.23 208.96,333.42 210.57,331.22 212.77,329.61 215.58,328.60"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="213.24,327.34 214.80,334.16" outlineShape="215.19,326.89 216.75,333.72 215.81,334.01 215.01,334.43 214.33,334.98 213.78,335.66 213.36,336.46 213.31,336.63 211.03,326.67 211.87,326.93 212.94,327.09 214.04,327.08"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="206.09,332.18 210.46,326.70" outlineShape="204.53,330.93 208.89,325.46 208.95,325.38 208.89,325.46 209.85,326.12 210.84,326.61 211.87,326.93 212.73,327.06 206.36,335.05 206.39,334.87 206.36,333.96 206.16,333.12 205.79,332.33 205.24,331.60"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="213.51,335.45 206.69,333.89" outlineShape="213.07,337.40 206.25,335.84 206.15,335.82 206.25,335.84 206.39,334.87 206.36,333.96 206.16,333.12 205.79,332.33 205.24,331.60 205.11,331.48 215.98,333.96 215.81,334.01 215.01,334.43 214.33,334.98 213.78,335.66 213.36,336.46"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="213.07,337.40 215.51,337.95 217.30,336.16 216.75,333.72 215.81,334.01 215.01,334.43 214.33,334.98 213.78,335.66 213.36,336.46"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="215.19,326.89 214.63,324.46 210.45,323.50 208.89,325.46 209.85,326.12 210.84,326.61 211.87,326.93 212.94,327.09 214.04,327.08"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="204.53,330.93 202.97,332.89 203.81,335.28 206.25,335.84 206.39,334.87 206.36,333.96 206.16,333.12 205.79,332.33 205.24,331.60"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="7.25" length="3.18" width="3.50" shape="156.19,290.14 154.53,289.12 153.34,288.79"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="10.17" length="11.40" width="3.50" shape="156.19,290.14 154.10,288.09 152.60,285.76 151.71,283.13 151.41,280.22"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" disallow="pedestrian" speed="7.25" length="4.30" width="3.50" shape="153.34,288.79 152.80,288.65 151.02,288.72 149.17,289.35"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="154.91,280.22 155.13,282.33 155.78,284.23"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="8.82" length="3.11" width="3.50" shape="154.91,280.22 154.55,283.18 154.50,283.29"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="155.78,284.23 156.86,285.92 158.37,287.41"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="8.82" length="8.32" width="3.50" shape="154.50,283.29 153.48,285.69 151.68,287.75 149.17,289.35"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="7.25" length="7.48" width="3.50" shape="147.65,286.20 149.30,285.15 150.47,283.80 151.18,282.16 151.41,280.22"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="8.82" length="11.42" width="3.50" shape="147.65,286.20 150.47,285.24 153.20,285.12 155.83,285.84 158.37,287.41"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="157.90,284.79 153.53,290.27" outlineShape="159.46,286.04 155.10,291.51 155.04,291.59 155.10,291.51 154.29,290.96 153.46,290.60 152.61,290.41 151.73,290.40 150.84,290.58 150.68,290.64 157.05,282.65 157.36,283.47 157.91,284.40 158.61,285.26"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4B5 B5B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="149.66,282.22 156.66,282.22" outlineShape="149.56,280.22 156.76,280.22 156.74,281.38 156.97,282.46 157.36,283.47 157.80,284.22 147.59,284.22 147.74,284.13 148.43,283.54 148.97,282.86 149.35,282.07 149.58,281.20"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="151.73,290.06 148.70,283.76" outlineShape="149.93,290.93 146.89,284.62 147.74,284.13 148.43,283.54 148.97,282.86 149.35,282.07 149.58,281.20 149.60,281.02 154.43,291.06 154.29,290.96 153.46,290.60 152.61,290.41 151.73,290.40 150.84,290.58"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="149.93,290.93 151.02,293.18 153.54,293.47 155.10,291.51 154.29,290.96 153.46,290.60 152.61,290.41 151.73,290.40 150.84,290.58"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="159.46,286.04 161.02,284.08 159.16,280.22 156.66,280.22 156.74,281.38 156.97,282.46 157.36,283.47 157.91,284.40 158.61,285.26"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="149.66,280.22 147.16,280.22 145.81,282.37 146.89,284.62 147.74,284.13 148.43,283.54 148.97,282.86 149.35,282.07 149.58,281.20"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" disallow="pedestrian" speed="7.25" length="3.18" width="3.50" shape="151.41,217.00 151.18,215.06 150.69,213.93"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" disallow="pedestrian" speed="10.17" length="11.40" width="3.50" shape="151.41,217.00 151.71,214.09 152.60,211.46 154.10,209.13 156.19,207.08"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" disallow="pedestrian" speed="7.25" length="4.30" width="3.50" shape="150.69,213.93 150.47,213.42 149.30,212.07 147.65,211.02"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="158.37,209.81 156.86,211.30 155.78,212.99"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" disallow="pedestrian" speed="8.82" length="3.11" width="3.50" shape="158.37,209.81 155.83,211.38 155.71,211.41"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="155.78,212.99 155.13,214.89 154.91,217.00"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" disallow="pedestrian" speed="8.82" length="8.32" width="3.50" shape="155.71,211.41 153.20,212.10 150.47,211.98 147.65,211.02"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" disallow="pedestrian" speed="7.25" length="7.48" width="3.50" shape="149.17,207.87 151.02,208.50 152.80,208.57 154.53,208.10 156.19,207.08"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" disallow="pedestrian" speed="8.82" length="11.42" width="3.50" shape="149.17,207.87 151.68,209.47 153.48,211.53 154.55,214.04 154.91,217.00"/>
    </edge>
    <edge id=":B5_c0" function="crossing" crossingEdges="B5B4 B4B5">
        <lane id=":B5_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="156.66,215.00 149.66,215.00" outlineShape="156.76,217.00 149.56,217.00 149.58,216.02 149.35,215.15 148.97,214.36 148.43,213.68 147.74,213.09 147.59,213.00 157.80,213.00 157.36,213.75 156.97,214.76 156.74,215.84"/>
    </edge>
    <edge id=":B5_c1" function="crossing" crossingEdges="B5B6 B6B5">
        <lane id=":B5_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="153.53,206.95 157.90,212.43" outlineShape="155.10,205.71 159.46,211.18 158.61,211.96 157.91,212.82 157.36,213.75 157.05,214.57 150.68,206.58 150.84,206.64 151.73,206.82 152.61,206.81 153.46,206.62 154.29,206.26"/>
    </edge>
    <edge id=":B5_c2" function="crossing" crossingEdges="B5C5 C5B5">
        <lane id=":B5_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="148.70,213.46 151.73,207.16" outlineShape="146.89,212.60 149.93,206.29 150.84,206.64 151.73,206.82 152.61,206.81 153.46,206.62 154.29,206.26 154.43,206.16 149.60,216.20 149.58,216.02 149.35,215.15 148.97,214.36 148.43,213.68 147.74,213.09"/>
    </edge>
    <edge id=":B5_w0" function="walkingarea">
        <lane id=":B5_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="146.89,212.60 145.81,214.85 147.16,217.00 149.66,217.00 149.58,216.02 149.35,215.15 148.97,214.36 148.43,213.68 147.74,213.09"/>
    </edge>
    <edge id=":B5_w1" function="walkingarea">
        <lane id=":B5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="156.66,217.00 159.16,217.00 161.02,213.14 159.46,211.18 158.61,211.96 157.91,212.82 157.36,213.75 156.97,214.76 156.74,215.84"/>
    </edge>
    <edge id=":B5_w2" function="walkingarea">
        <lane id=":B5_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="155.10,205.71 153.54,203.75 151.02,204.04 149.93,206.29 150.84,206.64 151.73,206.82 152.61,206.81 153.46,206.62 154.29,206.26"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="215.58,168.62 213.47,168.36 211.48,168.57"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" disallow="pedestrian" speed="8.82" length="3.11" width="3.50" shape="215.58,168.62 212.77,167.61 212.67,167.54"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="211.48,168.57 209.59,169.25 207.80,170.39"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" disallow="pedestrian" speed="8.82" length="8.32" width="3.50" shape="212.67,167.54 210.57,166.00 208.96,163.80 207.95,160.99"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" disallow="pedestrian" speed="7.25" length="7.48" width="3.50" shape="211.36,160.21 212.02,162.05 213.08,163.49 214.52,164.55 216.36,165.21"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" disallow="pedestrian" speed="8.82" length="11.42" width="3.50" shape="211.36,160.21 211.67,163.18 211.18,165.86 209.89,168.27 207.80,170.39"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" disallow="pedestrian" speed="7.25" length="3.18" width="3.50" shape="205.62,167.66 206.99,166.27 207.57,165.18"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" disallow="pedestrian" speed="10.17" length="11.40" width="3.50" shape="205.62,167.66 208.08,166.08 210.69,165.14 213.45,164.85 216.36,165.21"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" disallow="pedestrian" speed="7.25" length="4.30" width="3.50" shape="207.57,165.18 207.83,164.69 208.15,162.93 207.95,160.99"/>
    </edge>
    <edge id=":B6_c0" function="crossing" crossingEdges="B6B7 B7B6">
        <lane id=":B6_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="214.80,163.06 213.24,169.88" outlineShape="216.75,163.50 215.19,170.32 215.17,170.42 215.19,170.32 214.04,170.14 212.94,170.13 211.87,170.29 211.04,170.55 213.31,160.59 213.36,160.76 213.78,161.56 214.33,162.24 215.01,162.79 215.81,163.21"/>
    </edge>
    <edge id=":B6_c1" function="crossing" crossingEdges="B6C6 C6B6">
        <lane id=":B6_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="206.69,163.33 213.51,161.77" outlineShape="206.25,161.38 213.07,159.82 213.36,160.76 213.78,161.56 214.33,162.24 215.01,162.79 215.81,163.21 215.98,163.26 205.11,165.74 205.24,165.62 205.79,164.89 206.16,164.10 206.36,163.26 206.39,162.35"/>
    </edge>
    <edge id=":B6_c2" function="crossing" crossingEdges="B6B5 B5B6">
        <lane id=":B6_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="210.46,170.52 206.09,165.04" outlineShape="208.89,171.76 204.53,166.29 205.24,165.62 205.79,164.89 206.16,164.10 206.36,163.26 206.39,162.35 206.36,162.17 212.73,170.16 211.87,170.29 210.84,170.61 209.85,171.10"/>
    </edge>
    <edge id=":B6_w0" function="walkingarea">
        <lane id=":B6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="208.89,171.76 210.45,173.72 214.63,172.76 215.19,170.32 214.04,170.14 212.94,170.13 211.87,170.29 210.84,170.61 209.85,171.10"/>
    </edge>
    <edge id=":B6_w1" function="walkingarea">
        <lane id=":B6_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="216.75,163.50 217.30,161.06 215.51,159.27 213.07,159.82 213.36,160.76 213.78,161.56 214.33,162.24 215.01,162.79 215.81,163.21"/>
    </edge>
    <edge id=":B6_w2" function="walkingarea">
        <lane id=":B6_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="206.25,161.38 203.81,161.94 202.97,164.33 204.53,166.29 205.24,165.62 205.79,164.89 206.16,164.10 206.36,163.26 206.39,162.35"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="283.45,187.66 282.34,185.85 280.93,184.42"/>
    </edge>
    <edge id=":B7_1" function="internal">
        <lane id=":B7_1_0" index="0" disallow="pedestrian" speed="8.82" length="3.11" width="3.50" shape="283.45,187.66 282.49,184.84 282.48,184.71"/>
    </edge>
    <edge id=":B7_6" function="internal">
        <lane id=":B7_6_0" index="0" disallow="pedestrian" speed="8.73" length="4.13" width="3.50" shape="280.93,184.42 279.22,183.36 277.21,182.68"/>
    </edge>
    <edge id=":B7_7" function="internal">
        <lane id=":B7_7_0" index="0" disallow="pedestrian" speed="8.82" length="8.32" width="3.50" shape="282.48,184.71 282.37,182.11 283.09,179.48 284.66,176.94"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" disallow="pedestrian" speed="7.25" length="7.48" width="3.50" shape="287.39,179.12 286.37,180.78 285.90,182.51 285.97,184.29 286.60,186.14"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" disallow="pedestrian" speed="8.82" length="11.42" width="3.50" shape="287.39,179.12 285.27,181.21 282.86,182.50 280.18,182.99 277.21,182.68"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" disallow="pedestrian" speed="7.26" length="3.18" width="3.50" shape="277.99,179.27 279.93,179.47 281.14,179.25"/>
    </edge>
    <edge id=":B7_5" function="internal">
        <lane id=":B7_5_0" index="0" disallow="pedestrian" speed="10.17" length="11.40" width="3.50" shape="277.99,179.27 280.76,180.21 283.12,181.67 285.07,183.64 286.60,186.14"/>
    </edge>
    <edge id=":B7_8" function="internal">
        <lane id=":B7_8_0" index="0" disallow="pedestrian" speed="7.26" length="4.30" width="3.50" shape="281.14,179.25 281.69,179.15 283.27,178.31 284.66,176.94"/>
    </edge>
    <edge id=":B7_c0" function="crossing" crossingEdges="B7B1 B1B7">
        <lane id=":B7_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="287.31,183.58 281.01,186.62" outlineShape="288.18,185.38 281.87,188.42 281.30,187.41 280.62,186.53 279.83,185.80 279.11,185.31 288.31,180.88 288.21,181.02 287.85,181.85 287.66,182.70 287.65,183.58 287.83,184.47"/>
    </edge>
    <edge id=":B7_c1" function="crossing" crossingEdges="B7C7 C7B7">
        <lane id=":B7_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="282.04,177.41 287.52,181.78" outlineShape="283.29,175.85 288.76,180.21 288.84,180.27 288.21,181.02 287.85,181.85 287.66,182.70 287.65,183.58 287.83,184.47 287.89,184.63 279.18,177.68 279.35,177.71 280.26,177.68 281.11,177.48 281.89,177.11 282.62,176.56"/>
    </edge>
    <edge id=":B7_c2" function="crossing" crossingEdges="B7B6 B6B7">
        <lane id=":B7_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="278.77,184.83 280.33,178.01" outlineShape="276.82,184.39 278.38,177.57 279.35,177.71 280.26,177.68 281.11,177.48 281.89,177.11 282.62,176.56 282.74,176.43 280.47,186.39 279.83,185.80 278.94,185.19 277.93,184.72"/>
    </edge>
    <edge id=":B7_w0" function="walkingarea">
        <lane id=":B7_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="276.82,184.39 276.27,186.83 279.62,189.50 281.87,188.42 281.30,187.41 280.62,186.53 279.83,185.80 278.94,185.19 277.93,184.72"/>
    </edge>
    <edge id=":B7_w1" function="walkingarea">
        <lane id=":B7_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="288.18,185.38 290.43,184.29 290.72,181.77 288.76,180.21 288.21,181.02 287.85,181.85 287.66,182.70 287.65,183.58 287.83,184.47"/>
    </edge>
    <edge id=":B7_w2" function="walkingarea">
        <lane id=":B7_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="4.00" shape="283.29,175.85 281.34,174.29 278.94,175.13 278.38,177.57 279.35,177.71 280.26,177.68 281.11,177.48 281.89,177.11 282.62,176.56"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="9.33" length="8.85" width="3.50" shape="405.02,250.36 402.93,250.92 400.81,252.60 398.68,255.40 398.46,255.81"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="405.02,250.36 388.70,250.36"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="10.58" length="3.41" width="3.50" shape="405.02,250.36 401.90,249.68 401.72,249.55"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" width="3.50" shape="398.46,255.81 396.53,259.32"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="10.58" length="13.34" width="3.50" shape="401.72,249.55 398.92,247.62 396.08,244.20 393.38,239.41"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.33" length="8.26" width="3.50" shape="396.53,237.90 398.68,241.82 400.81,244.62 401.02,244.78"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="11.11" length="18.16" width="3.50" shape="396.53,237.90 398.47,243.25 399.11,248.61 398.47,253.97 397.90,255.54"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="396.53,237.90 398.29,243.35 397.95,245.22"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" disallow="pedestrian" speed="9.33" length="4.60" width="3.50" shape="401.02,244.78 402.93,246.30 405.02,246.86"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="397.90,255.54 396.53,259.32"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="397.95,245.22 397.58,247.24 394.38,249.58 388.70,250.36"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="388.70,246.86 392.09,246.39 394.00,245.00 394.29,243.41"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="388.70,246.86 405.02,246.86"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="8.09" length="5.73" width="3.50" shape="388.70,246.86 394.38,247.64"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="394.29,243.41 394.43,242.67 393.38,239.41"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="8.09" length="13.65" width="3.50" shape="394.38,247.64 397.58,249.98 398.29,253.87 396.53,259.32"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="393.38,257.81 394.43,254.55 394.00,252.22 392.70,251.27"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="393.38,257.81 395.04,253.21 395.59,248.61 395.04,244.01 394.75,243.20"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="10.58" length="5.07" width="3.50" shape="393.38,257.81 395.87,253.39"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="392.70,251.27 392.09,250.83 388.70,250.36"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="394.75,243.20 393.38,239.41"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="10.58" length="11.69" width="3.50" shape="395.87,253.39 396.08,253.02 398.92,249.60 401.90,247.54 405.02,246.86"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.02,245.11 403.02,252.11" outlineShape="405.02,245.01 405.02,252.21 403.97,252.33 402.89,253.00 401.76,254.10 401.02,255.08 401.02,242.14 401.76,243.12 402.89,244.22 403.97,244.89"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C7 C7C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="392.67,241.98 398.98,238.94" outlineShape="391.80,240.17 398.11,237.14 399.37,239.57 400.03,240.65 399.84,240.74 393.54,243.78 391.58,244.47 392.22,243.88 392.51,242.92 392.38,241.68"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="390.70,252.11 390.70,245.11" outlineShape="388.70,252.21 388.70,245.01 390.31,244.97 391.48,244.56 392.22,243.88 392.48,243.04 392.70,245.11 392.70,252.11 392.48,254.18 392.22,253.34 391.48,252.66 390.31,252.25"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="398.98,258.28 392.67,255.24" outlineShape="398.11,260.08 391.80,257.05 391.71,257.00 392.38,255.54 392.51,254.30 392.22,253.34 391.58,252.75 393.54,253.44 399.84,256.48 400.03,256.57 399.37,257.65"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="398.11,260.08 400.36,261.17 405.02,254.61 405.02,252.11 403.97,252.33 402.89,253.00 401.76,254.10 400.58,255.65 399.37,257.65"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="405.02,245.11 405.02,242.61 400.36,236.05 398.11,237.14 399.37,239.57 400.58,241.57 401.76,243.12 402.89,244.22 403.97,244.89"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="391.80,240.17 389.55,241.26 388.70,242.61 388.70,245.11 390.31,244.97 391.48,244.56 392.22,243.88 392.51,242.92 392.38,241.68"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="388.70,252.11 388.70,254.61 389.55,255.96 391.80,257.05 392.38,255.54 392.51,254.30 392.22,253.34 391.48,252.66 390.31,252.25"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="9.33" length="8.86" width="3.50" shape="337.66,386.73 335.91,385.44 333.28,384.84 329.76,384.92 329.30,385.00"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="337.66,386.73 327.48,373.97"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="10.58" length="3.41" width="3.50" shape="337.66,386.73 336.25,383.87 336.23,383.65"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" width="3.50" shape="329.30,385.00 325.36,385.68"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="10.58" length="13.34" width="3.50" shape="336.23,383.65 336.00,380.26 336.90,375.91 338.96,370.81"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="9.33" length="8.26" width="3.50" shape="342.11,372.32 340.38,376.45 339.52,379.86 339.52,380.13"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="11.11" length="18.16" width="3.50" shape="342.11,372.32 339.13,377.18 335.34,381.02 330.75,383.86 329.17,384.39"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="342.11,372.32 338.95,377.10 337.27,378.00"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="9.33" length="4.60" width="3.50" shape="339.52,380.13 339.53,382.56 340.39,384.55"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="329.17,384.39 325.36,385.68"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="337.27,378.00 335.45,378.97 331.63,377.93 327.48,373.97"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="330.22,371.79 332.70,374.15 334.98,374.77 336.40,374.02"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="330.22,371.79 340.39,384.55"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="8.09" length="5.73" width="3.50" shape="330.22,371.79 333.15,376.71"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="336.40,374.02 337.07,373.66 338.96,370.81"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="8.09" length="13.65" width="3.50" shape="333.15,376.71 333.32,380.67 330.72,383.66 325.36,385.68"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="324.58,382.27 327.78,381.06 329.33,379.28 329.27,377.67"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="324.58,382.27 329.21,380.70 333.15,378.27 336.40,374.97 336.85,374.23"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="10.58" length="5.07" width="3.50" shape="324.58,382.27 329.58,381.47"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="329.27,377.67 329.23,376.91 327.48,373.97"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="336.85,374.23 338.96,370.81"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="10.58" length="11.69" width="3.50" shape="329.58,381.47 330.01,381.40 334.45,381.49 337.92,382.54 340.39,384.55"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="340.52,381.89 335.04,386.26" outlineShape="341.76,383.46 336.29,387.82 335.47,387.14 334.27,386.71 332.70,386.51 331.48,386.55 341.59,378.48 341.29,379.66 341.13,381.24 341.28,382.50"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="336.51,371.85 342.82,374.89" outlineShape="337.38,370.05 343.69,373.08 343.78,373.13 342.57,375.59 342.13,376.78 341.95,376.69 335.65,373.65 333.88,372.55 334.74,372.68 335.68,372.31 336.56,371.44"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="327.36,376.63 332.83,372.26" outlineShape="326.11,375.06 331.59,370.70 332.70,371.87 333.75,372.53 334.74,372.68 335.56,372.36 334.08,373.83 328.61,378.19 326.85,379.31 327.34,378.58 327.42,377.58 327.01,376.41"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="327.70,386.95 326.14,380.12" outlineShape="325.75,387.39 324.19,380.57 324.17,380.47 324.19,380.57 325.73,380.07 326.78,379.41 327.34,378.58 327.41,377.71 328.09,379.68 329.65,386.50 329.69,386.70 328.44,386.86"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="325.75,387.39 326.30,389.83 334.34,389.38 336.29,387.82 335.47,387.14 334.27,386.71 332.70,386.51 330.75,386.56 328.44,386.86"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="341.76,383.46 343.72,381.90 345.94,374.17 343.69,373.08 342.57,375.59 341.77,377.78 341.29,379.66 341.13,381.24 341.28,382.50"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="337.38,370.05 335.13,368.96 333.54,369.14 331.59,370.70 332.70,371.87 333.75,372.53 334.74,372.68 335.68,372.31 336.56,371.44"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="326.11,375.06 324.16,376.62 323.63,378.13 324.19,380.57 325.73,380.07 326.78,379.41 327.34,378.58 327.42,377.58 327.01,376.41"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="9.33" length="8.26" width="3.50" shape="203.08,413.59 198.78,414.81 195.57,416.26 195.37,416.43"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="11.11" length="18.16" width="3.50" shape="203.08,413.59 197.43,414.28 192.06,413.72 186.98,411.90 185.57,410.99"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="203.08,413.59 197.37,414.09 195.63,413.34"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="9.33" length="4.60" width="3.50" shape="195.37,416.43 193.47,417.95 192.45,419.87"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="185.57,410.99 182.19,408.82"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="195.63,413.34 193.74,412.52 192.17,408.89 192.67,403.18"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="196.08,403.96 195.78,407.37 196.72,409.54 198.20,410.18"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="196.08,403.96 192.45,419.87"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="8.09" length="5.73" width="3.50" shape="196.08,403.96 194.06,409.32"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="198.20,410.18 198.89,410.48 202.30,410.18"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="8.09" length="13.65" width="3.50" shape="194.06,409.32 191.07,411.92 187.11,411.75 182.19,408.82"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="184.37,406.08 187.31,407.83 189.68,407.93 190.89,406.88"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="184.37,406.08 188.49,408.73 192.84,410.29 197.45,410.77 198.31,410.67"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="10.58" length="5.07" width="3.50" shape="184.37,406.08 188.12,409.49"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="190.89,406.88 191.46,406.38 192.67,403.18"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="198.31,410.67 202.30,410.18"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="10.58" length="11.69" width="3.50" shape="188.12,409.49 188.44,409.79 191.14,413.32 192.48,416.68 192.45,419.87"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="9.33" length="8.85" width="3.50" shape="189.04,419.09 188.96,416.92 187.79,414.49 185.54,411.79 185.19,411.48"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="189.04,419.09 192.67,403.18"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="10.58" length="3.41" width="3.50" shape="189.04,419.09 190.40,416.20 190.56,416.05"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" width="3.50" shape="185.19,411.48 182.19,408.82"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" disallow="pedestrian" speed="10.58" length="13.34" width="3.50" shape="190.56,416.05 193.07,413.76 197.03,411.75 202.30,410.18"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="199.96,408.91 201.52,415.74" outlineShape="201.91,408.47 203.47,415.29 203.49,415.39 203.47,415.29 200.81,415.98 199.62,416.38 199.57,416.18 198.01,409.36 197.77,407.29 198.21,408.05 199.08,408.55 200.31,408.69"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="190.52,404.74 197.35,406.30" outlineShape="190.97,402.79 197.79,404.35 197.89,404.37 197.57,405.95 197.71,407.18 198.21,408.05 198.97,408.49 196.90,408.25 190.08,406.69 188.11,406.01 188.98,405.94 189.81,405.38 190.47,404.33"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="182.66,411.44 187.03,405.96" outlineShape="181.10,410.19 185.46,404.72 185.53,404.64 185.46,404.72 186.81,405.61 187.98,406.02 188.98,405.94 189.71,405.45 188.59,407.21 184.23,412.68 184.10,412.84 183.19,411.96"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="194.60,418.31 187.78,416.75" outlineShape="194.16,420.26 187.33,418.70 187.35,417.63 186.95,416.42 186.12,415.07 185.33,414.14 197.94,417.02 196.83,417.52 195.50,418.38 194.61,419.29"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="194.16,420.26 196.60,420.81 204.03,417.73 203.47,415.29 200.81,415.98 198.60,416.72 196.83,417.52 195.50,418.38 194.61,419.29"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="201.91,408.47 201.36,406.03 200.23,404.90 197.79,404.35 197.57,405.95 197.71,407.18 198.21,408.05 199.08,408.55 200.31,408.69"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="190.97,402.79 188.53,402.23 187.02,402.76 185.46,404.72 186.81,405.61 187.98,406.02 188.98,405.94 189.81,405.38 190.47,404.33"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="181.10,410.19 179.54,412.14 184.90,418.14 187.33,418.70 187.35,417.63 186.95,416.42 186.12,415.07 184.87,413.59 183.19,411.96"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="9.33" length="8.26" width="3.50" shape="84.13,330.63 80.49,328.03 77.35,326.43 77.10,326.37"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="11.11" length="18.16" width="3.50" shape="84.13,330.63 80.06,326.64 77.15,322.09 75.41,316.99 75.24,315.32"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="84.13,330.63 80.17,326.48 79.67,324.64"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" disallow="pedestrian" speed="9.33" length="4.60" width="3.50" shape="77.10,326.37 74.72,325.83 72.59,326.23"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="75.24,315.32 74.83,311.32"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="79.67,324.64 79.13,322.66 81.00,319.16 85.78,316.00"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="87.29,319.15 84.44,321.04 83.33,323.13 83.75,324.69"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="87.29,319.15 72.59,326.23"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="8.09" length="5.73" width="3.50" shape="87.29,319.15 81.84,320.91"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="83.75,324.69 83.95,325.41 86.31,327.89"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" disallow="pedestrian" speed="8.09" length="13.65" width="3.50" shape="81.84,320.91 77.95,320.20 75.61,317.00 74.83,311.32"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="78.33,311.32 78.80,314.71 80.19,316.62 81.78,316.91"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="78.33,311.32 78.83,316.18 80.33,320.57 82.82,324.47 83.44,325.08"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="10.58" length="5.07" width="3.50" shape="78.33,311.32 78.00,316.38"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="81.78,316.91 82.52,317.05 85.78,316.00"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="83.44,325.08 86.31,327.89"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" disallow="pedestrian" speed="10.58" length="11.69" width="3.50" shape="78.00,316.38 77.97,316.81 76.90,321.12 75.10,324.26 72.59,326.23"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" disallow="pedestrian" speed="9.33" length="8.85" width="3.50" shape="71.07,323.08 72.72,321.67 73.89,319.24 74.60,315.79 74.62,315.32"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="71.07,323.08 85.78,316.00"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" disallow="pedestrian" speed="10.58" length="3.41" width="3.50" shape="71.07,323.08 74.18,322.34 74.39,322.38"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" width="3.50" shape="74.62,315.32 74.83,311.32"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" disallow="pedestrian" speed="10.58" length="13.34" width="3.50" shape="74.39,322.38 77.75,322.90 81.80,324.75 86.31,327.89"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="85.84,325.28 81.47,330.75" outlineShape="87.40,326.52 83.04,332.00 82.97,332.07 83.04,332.00 80.85,330.35 79.78,329.66 79.91,329.50 84.27,324.03 85.74,322.55 85.42,323.37 85.57,324.36 86.23,325.41"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="83.21,315.29 86.25,321.60" outlineShape="85.02,314.42 88.05,320.73 88.10,320.82 86.66,321.55 85.79,322.43 85.42,323.37 85.55,324.23 84.45,322.46 81.41,316.16 80.72,314.20 81.31,314.84 82.27,315.13 83.51,315.00"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4C5 C5C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="73.08,313.32 80.08,313.32" outlineShape="72.98,311.32 80.18,311.32 80.22,312.93 80.63,314.10 81.31,314.84 82.15,315.10 80.08,315.32 73.08,315.32 72.88,315.32 73.00,314.06"/>
    </edge>
    <edge id=":C4_c3" function="crossing" crossingEdges="C4D4 D4C4">
        <lane id=":C4_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="75.15,326.94 72.12,320.64" outlineShape="73.35,327.81 70.31,321.50 70.27,321.41 71.16,320.85 71.85,319.78 72.39,318.29 72.63,317.09 78.24,328.75 77.16,328.19 75.66,327.68 74.39,327.56"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="73.35,327.81 74.44,330.06 81.48,333.95 83.04,332.00 80.85,330.35 78.89,329.08 77.16,328.19 75.66,327.68 74.39,327.56"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="87.40,326.52 88.96,324.57 89.14,322.98 88.05,320.73 86.66,321.55 85.79,322.43 85.42,323.37 85.57,324.36 86.23,325.41"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="85.02,314.42 83.93,312.17 82.58,311.32 80.08,311.32 80.22,312.93 80.63,314.10 81.31,314.84 82.27,315.13 83.51,315.00"/>
    </edge>
    <edge id=":C4_w3" function="walkingarea">
        <lane id=":C4_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="73.08,311.32 70.58,311.32 69.23,319.25 70.31,321.50 71.16,320.85 71.85,319.78 72.39,318.29 72.77,316.39 73.00,314.06"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" disallow="pedestrian" speed="9.33" length="8.26" width="3.50" shape="74.83,185.90 74.60,181.43 73.89,177.98 73.78,177.75"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" disallow="pedestrian" speed="11.11" length="18.16" width="3.50" shape="74.83,185.90 75.41,180.23 77.15,175.13 80.06,170.58 81.26,169.41"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="74.83,185.90 75.61,180.22 76.73,178.69"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" disallow="pedestrian" speed="9.33" length="4.60" width="3.50" shape="73.78,177.75 72.72,175.55 71.07,174.14"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="81.26,169.41 84.13,166.59"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="76.73,178.69 77.95,177.02 81.84,176.31 87.29,178.07"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="85.78,181.22 82.52,180.17 80.19,180.60 79.24,181.90"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="85.78,181.22 71.07,174.14"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" disallow="pedestrian" speed="8.09" length="5.73" width="3.50" shape="85.78,181.22 81.00,178.06"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="79.24,181.90 78.80,182.51 78.33,185.90"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" disallow="pedestrian" speed="8.09" length="13.65" width="3.50" shape="81.00,178.06 79.13,174.56 80.17,170.74 84.13,166.59"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="86.31,169.33 83.95,171.81 83.33,174.09 84.09,175.51"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="86.31,169.33 82.82,172.75 80.32,176.65 78.83,181.04 78.74,181.90"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" disallow="pedestrian" speed="10.58" length="5.07" width="3.50" shape="86.31,169.33 82.15,172.22"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="84.09,175.51 84.44,176.18 87.29,178.07"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="78.74,181.90 78.33,185.90"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" disallow="pedestrian" speed="10.58" length="11.69" width="3.50" shape="82.15,172.22 81.80,172.47 77.75,174.32 74.18,174.88 71.07,174.14"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" disallow="pedestrian" speed="9.33" length="8.85" width="3.50" shape="72.59,170.99 74.72,171.39 77.35,170.79 80.49,169.19 80.87,168.92"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="72.59,170.99 87.29,178.07"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" disallow="pedestrian" speed="10.58" length="3.41" width="3.50" shape="72.59,170.99 75.10,172.96 75.21,173.15"/>
    </edge>
    <edge id=":C5_20" function="internal">
        <lane id=":C5_20_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" width="3.50" shape="80.87,168.92 84.13,166.59"/>
    </edge>
    <edge id=":C5_21" function="internal">
        <lane id=":C5_21_0" index="0" disallow="pedestrian" speed="10.58" length="13.34" width="3.50" shape="75.21,173.15 76.90,176.10 77.97,180.41 78.33,185.90"/>
    </edge>
    <edge id=":C5_c0" function="crossing" crossingEdges="C5C4 C4C5">
        <lane id=":C5_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="80.08,183.90 73.08,183.90" outlineShape="80.18,185.90 72.98,185.90 73.00,183.16 72.88,181.90 73.08,181.90 80.08,181.90 82.15,182.12 81.31,182.38 80.63,183.12 80.22,184.29"/>
    </edge>
    <edge id=":C5_c1" function="crossing" crossingEdges="C5B5 B5C5">
        <lane id=":C5_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="86.25,175.62 83.21,181.93" outlineShape="88.05,176.49 85.02,182.80 83.51,182.22 82.27,182.09 81.31,182.38 80.72,183.02 81.41,181.06 84.45,174.76 85.55,172.99 85.42,173.85 85.79,174.79 86.66,175.67"/>
    </edge>
    <edge id=":C5_c2" function="crossing" crossingEdges="C5C6 C6C5">
        <lane id=":C5_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="81.47,166.47 85.84,171.94" outlineShape="82.97,165.15 87.46,170.78 86.23,171.81 85.57,172.86 85.42,173.85 85.74,174.67 84.27,173.19 79.91,167.72 79.78,167.56 80.85,166.87 83.04,165.22"/>
    </edge>
    <edge id=":C5_c3" function="crossing" crossingEdges="C5D5 D5C5">
        <lane id=":C5_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="72.12,176.58 75.15,170.28" outlineShape="70.27,175.81 73.39,169.32 74.39,169.66 75.66,169.54 77.16,169.03 78.24,168.47 72.63,180.13 72.39,178.93 71.85,177.44 71.16,176.37"/>
    </edge>
    <edge id=":C5_w0" function="walkingarea">
        <lane id=":C5_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="70.31,175.72 69.23,177.97 70.58,185.90 73.08,185.90 73.00,183.16 72.77,180.83 72.39,178.93 71.85,177.44 71.16,176.37"/>
    </edge>
    <edge id=":C5_w1" function="walkingarea">
        <lane id=":C5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="80.08,185.90 82.58,185.90 83.93,185.05 85.02,182.80 83.51,182.22 82.27,182.09 81.31,182.38 80.63,183.12 80.22,184.29"/>
    </edge>
    <edge id=":C5_w2" function="walkingarea">
        <lane id=":C5_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="88.05,176.49 89.14,174.24 88.96,172.65 87.40,170.70 86.23,171.81 85.57,172.86 85.42,173.85 85.79,174.79 86.66,175.67"/>
    </edge>
    <edge id=":C5_w3" function="walkingarea">
        <lane id=":C5_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="83.04,165.22 81.48,163.27 74.44,167.16 73.35,169.41 74.39,169.66 75.66,169.54 77.16,169.03 78.88,168.14 80.85,166.87"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="192.67,94.03 191.46,90.83 189.68,89.28 188.07,89.35"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="192.67,94.03 189.04,78.12"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" disallow="pedestrian" speed="8.09" length="5.73" width="3.50" shape="192.67,94.03 192.17,88.32"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="188.07,89.35 187.31,89.38 184.37,91.13"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" disallow="pedestrian" speed="8.09" length="13.65" width="3.50" shape="192.17,88.32 193.74,84.69 197.37,83.12 203.08,83.62"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="202.30,87.03 198.89,86.73 196.72,87.67 196.08,89.15"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="202.30,87.03 197.45,86.44 192.84,86.92 188.49,88.49 187.76,88.95"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" disallow="pedestrian" speed="10.58" length="5.07" width="3.50" shape="202.30,87.03 197.45,85.59"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="196.08,89.15 195.78,89.84 196.08,93.25"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="187.76,88.95 184.37,91.13"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" disallow="pedestrian" speed="10.58" length="11.69" width="3.50" shape="197.45,85.59 197.03,85.46 193.07,83.45 190.40,81.01 189.04,78.12"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" disallow="pedestrian" speed="9.33" length="8.85" width="3.50" shape="192.45,77.34 193.47,79.26 195.57,80.95 198.78,82.40 199.23,82.53"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="192.45,77.34 196.08,93.25"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" disallow="pedestrian" speed="10.58" length="3.41" width="3.50" shape="192.45,77.34 192.48,80.53 192.40,80.74"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" width="3.50" shape="199.23,82.53 203.08,83.62"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" disallow="pedestrian" speed="10.58" length="13.34" width="3.50" shape="192.40,80.74 191.14,83.89 188.44,87.43 184.37,91.13"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" disallow="pedestrian" speed="9.33" length="8.26" width="3.50" shape="182.19,88.39 185.54,85.42 187.79,82.72 187.91,82.48"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" disallow="pedestrian" speed="11.11" length="18.16" width="3.50" shape="182.19,88.39 186.98,85.31 192.06,83.49 197.43,82.93 199.09,83.13"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="182.19,88.39 187.11,85.46 189.01,85.38"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" disallow="pedestrian" speed="9.33" length="4.60" width="3.50" shape="187.91,82.48 188.96,80.29 189.04,78.12"/>
    </edge>
    <edge id=":C6_20" function="internal">
        <lane id=":C6_20_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="199.09,83.13 203.08,83.62"/>
    </edge>
    <edge id=":C6_21" function="internal">
        <lane id=":C6_21_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="189.01,85.38 191.07,85.29 194.06,87.89 196.08,93.25"/>
    </edge>
    <edge id=":C6_c0" function="crossing" crossingEdges="C6B6 B6C6">
        <lane id=":C6_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="197.35,90.91 190.52,92.47" outlineShape="197.89,92.84 190.87,94.44 190.47,92.88 189.81,91.83 188.98,91.27 188.11,91.20 190.08,90.52 196.90,88.96 198.97,88.72 198.21,89.16 197.71,90.03 197.57,91.27"/>
    </edge>
    <edge id=":C6_c1" function="crossing" crossingEdges="C6C7 C7C6">
        <lane id=":C6_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="201.52,81.47 199.96,88.30" outlineShape="203.47,81.92 201.89,88.84 200.31,88.52 199.08,88.66 198.21,89.16 197.77,89.92 198.01,87.85 199.57,81.03 199.62,80.83 200.82,81.23"/>
    </edge>
    <edge id=":C6_c2" function="crossing" crossingEdges="C6D6 D6C6">
        <lane id=":C6_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="187.78,80.46 194.60,78.90" outlineShape="187.33,78.51 194.16,76.95 194.61,77.92 195.50,78.84 196.83,79.69 197.94,80.19 185.33,83.07 186.12,82.14 186.95,80.79 187.35,79.58"/>
    </edge>
    <edge id=":C6_c3" function="crossing" crossingEdges="C6C5 C5C6">
        <lane id=":C6_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="187.03,91.25 182.66,85.78" outlineShape="185.46,92.50 181.10,87.02 183.19,85.25 184.10,84.37 184.23,84.53 188.59,90.00 189.71,91.76 188.98,91.27 187.98,91.19 186.81,91.60"/>
    </edge>
    <edge id=":C6_w0" function="walkingarea">
        <lane id=":C6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="185.46,92.50 187.02,94.45 188.53,94.98 190.97,94.42 190.47,92.88 189.81,91.83 188.98,91.27 187.98,91.19 186.81,91.60"/>
    </edge>
    <edge id=":C6_w1" function="walkingarea">
        <lane id=":C6_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="197.79,92.86 200.23,92.31 201.36,91.18 201.91,88.74 200.31,88.52 199.08,88.66 198.21,89.16 197.71,90.03 197.57,91.27"/>
    </edge>
    <edge id=":C6_w2" function="walkingarea">
        <lane id=":C6_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="203.47,81.92 204.03,79.48 196.60,76.40 194.16,76.95 194.61,77.92 195.50,78.84 196.83,79.69 198.60,80.49 200.82,81.23"/>
    </edge>
    <edge id=":C6_w3" function="walkingarea">
        <lane id=":C6_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="187.33,78.51 184.90,79.07 179.54,85.07 181.10,87.02 183.19,85.25 184.87,83.62 186.12,82.14 186.95,80.79 187.35,79.58"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="338.96,126.41 337.07,123.56 334.98,122.44 333.42,122.87"/>
    </edge>
    <edge id=":C7_1" function="internal">
        <lane id=":C7_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="338.96,126.41 336.40,122.25 333.15,118.95 329.21,116.52 328.39,116.24"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" disallow="pedestrian" speed="10.58" length="5.07" width="3.50" shape="338.96,126.41 337.06,121.72"/>
    </edge>
    <edge id=":C7_12" function="internal">
        <lane id=":C7_12_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="333.42,122.87 332.70,123.07 330.22,125.43"/>
    </edge>
    <edge id=":C7_13" function="internal">
        <lane id=":C7_13_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="328.39,116.24 324.58,114.95"/>
    </edge>
    <edge id=":C7_14" function="internal">
        <lane id=":C7_14_0" index="0" disallow="pedestrian" speed="10.58" length="11.69" width="3.50" shape="337.06,121.72 336.90,121.31 336.00,116.96 336.25,113.35 337.66,110.49"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" disallow="pedestrian" speed="9.33" length="8.85" width="3.50" shape="340.39,112.67 339.53,114.66 339.52,117.36 340.38,120.77 340.56,121.20"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="340.39,112.67 330.22,125.43"/>
    </edge>
    <edge id=":C7_5" function="internal">
        <lane id=":C7_5_0" index="0" disallow="pedestrian" speed="10.58" length="3.41" width="3.50" shape="340.39,112.67 337.92,114.68 337.71,114.74"/>
    </edge>
    <edge id=":C7_15" function="internal">
        <lane id=":C7_15_0" index="0" disallow="pedestrian" speed="9.33" length="4.01" width="3.50" shape="340.56,121.20 342.11,124.89"/>
    </edge>
    <edge id=":C7_16" function="internal">
        <lane id=":C7_16_0" index="0" disallow="pedestrian" speed="10.58" length="13.34" width="3.50" shape="337.71,114.74 334.45,115.73 330.01,115.82 324.58,114.95"/>
    </edge>
    <edge id=":C7_6" function="internal">
        <lane id=":C7_6_0" index="0" disallow="pedestrian" speed="9.33" length="8.26" width="3.50" shape="325.36,111.53 329.76,112.30 333.28,112.38 333.54,112.32"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" disallow="pedestrian" speed="11.11" length="18.16" width="3.50" shape="325.36,111.53 330.75,113.36 335.34,116.20 339.13,120.04 340.01,121.47"/>
    </edge>
    <edge id=":C7_8" function="internal">
        <lane id=":C7_8_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="325.36,111.53 330.72,113.56 331.97,114.99"/>
    </edge>
    <edge id=":C7_17" function="internal">
        <lane id=":C7_17_0" index="0" disallow="pedestrian" speed="9.33" length="4.60" width="3.50" shape="333.54,112.32 335.91,111.78 337.66,110.49"/>
    </edge>
    <edge id=":C7_18" function="internal">
        <lane id=":C7_18_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="340.01,121.47 342.11,124.89"/>
    </edge>
    <edge id=":C7_19" function="internal">
        <lane id=":C7_19_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="331.97,114.99 333.32,116.55 333.15,120.51 330.22,125.43"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="327.48,123.25 329.23,120.31 329.33,117.94 328.28,116.72"/>
    </edge>
    <edge id=":C7_10" function="internal">
        <lane id=":C7_10_0" index="0" disallow="pedestrian" speed="11.11" length="16.32" width="3.50" shape="327.48,123.25 337.66,110.49"/>
    </edge>
    <edge id=":C7_11" function="internal">
        <lane id=":C7_11_0" index="0" disallow="pedestrian" speed="8.09" length="5.73" width="3.50" shape="327.48,123.25 331.63,119.29"/>
    </edge>
    <edge id=":C7_20" function="internal">
        <lane id=":C7_20_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="328.28,116.72 327.78,116.16 324.58,114.95"/>
    </edge>
    <edge id=":C7_21" function="internal">
        <lane id=":C7_21_0" index="0" disallow="pedestrian" speed="8.09" length="13.65" width="3.50" shape="331.63,119.29 335.45,118.25 338.95,120.12 342.11,124.89"/>
    </edge>
    <edge id=":C7_c0" function="crossing" crossingEdges="C7C1 C1C7">
        <lane id=":C7_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="342.82,122.33 336.51,125.37" outlineShape="343.78,124.09 337.29,127.22 336.56,125.78 335.68,124.91 334.74,124.54 333.88,124.67 335.64,123.57 341.95,120.53 342.13,120.44 342.57,121.63"/>
    </edge>
    <edge id=":C7_c1" function="crossing" crossingEdges="C7D7 D7C7">
        <lane id=":C7_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="335.04,110.96 340.52,115.33" outlineShape="336.29,109.40 341.76,113.76 341.84,113.82 341.76,113.76 341.28,114.72 341.13,115.98 341.29,117.56 341.59,118.74 331.48,110.67 332.70,110.71 334.27,110.51 335.46,110.08"/>
    </edge>
    <edge id=":C7_c2" function="crossing" crossingEdges="C7C6 C6C7">
        <lane id=":C7_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="326.14,117.10 327.70,110.27" outlineShape="324.19,116.65 325.75,109.83 328.44,110.36 329.69,110.52 329.65,110.72 328.09,117.54 327.41,119.51 327.34,118.64 326.78,117.81 325.73,117.14"/>
    </edge>
    <edge id=":C7_c3" function="crossing" crossingEdges="C7B7 B7C7">
        <lane id=":C7_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="332.83,124.96 327.36,120.59" outlineShape="331.59,126.52 326.11,122.16 327.01,120.81 327.42,119.64 327.34,118.64 326.85,117.91 328.61,119.03 334.08,123.39 335.56,124.86 334.74,124.54 333.75,124.69 332.70,125.35"/>
    </edge>
    <edge id=":C7_w0" function="walkingarea">
        <lane id=":C7_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="331.59,126.52 333.54,128.08 335.13,128.26 337.38,127.17 336.56,125.78 335.68,124.91 334.74,124.54 333.75,124.69 332.70,125.35"/>
    </edge>
    <edge id=":C7_w1" function="walkingarea">
        <lane id=":C7_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="343.69,124.14 345.94,123.05 343.72,115.32 341.76,113.76 341.28,114.72 341.13,115.98 341.29,117.56 341.77,119.44 342.57,121.63"/>
    </edge>
    <edge id=":C7_w2" function="walkingarea">
        <lane id=":C7_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="336.29,109.40 334.33,107.84 326.30,107.39 325.75,109.83 328.44,110.36 330.75,110.66 332.70,110.71 334.27,110.51 335.46,110.08"/>
    </edge>
    <edge id=":C7_w3" function="walkingarea">
        <lane id=":C7_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="324.19,116.65 323.63,119.09 324.16,120.60 326.11,122.16 327.01,120.81 327.42,119.64 327.34,118.64 326.78,117.81 325.73,117.14"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.18" width="3.50" shape="481.53,237.90 483.47,243.25 484.11,248.61 483.47,253.97 481.53,259.32"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="481.53,237.90 483.29,243.35 482.95,245.22"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="482.95,245.22 482.58,247.24 479.38,249.58 473.70,250.36"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="6.41" length="11.58" width="3.50" shape="473.70,246.86 477.09,246.39 479.00,245.00 479.43,242.67 478.38,239.41"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="8.09" length="19.38" width="3.50" shape="473.70,246.86 479.38,247.64 482.58,249.98 483.29,253.87 481.53,259.32"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="478.38,257.81 479.43,254.55 479.00,252.22 477.70,251.27"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="478.38,257.81 480.04,253.21 480.59,248.61 480.04,244.01 479.75,243.20"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="477.70,251.27 477.09,250.83 473.70,250.36"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="479.75,243.20 478.38,239.41"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D7 D7D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="477.67,241.98 483.98,238.94" outlineShape="476.71,240.22 483.11,237.14 484.60,240.86 484.85,240.74 478.54,243.78 476.58,244.47 477.22,243.88 477.51,242.92 477.38,241.68"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="475.70,252.11 475.70,245.11" outlineShape="473.70,252.21 473.70,245.01 475.31,244.97 476.48,244.56 477.22,243.88 477.48,243.04 477.70,245.11 477.70,252.11 477.48,254.18 477.22,253.34 476.48,252.66 475.31,252.25"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="483.98,258.28 477.67,255.24" outlineShape="483.20,260.13 476.71,257.00 477.38,255.54 477.51,254.30 477.22,253.34 476.58,252.75 478.54,253.44 484.84,256.48 484.60,256.36"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="483.11,260.08 485.36,261.17 487.04,256.98 488.05,252.80 488.39,248.61 488.05,244.42 487.04,240.24 485.36,236.05 483.11,237.14 484.64,240.96 485.57,244.79 485.87,248.61 485.57,252.43 484.64,256.26"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="476.80,240.17 474.55,241.26 473.70,242.61 473.70,245.11 475.31,244.97 476.48,244.56 477.22,243.88 477.51,242.92 477.38,241.68"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="473.70,252.11 473.70,254.61 474.55,255.96 476.80,257.05 477.38,255.54 477.51,254.30 477.22,253.34 476.48,252.66 475.31,252.25"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.18" width="3.50" shape="395.11,438.78 392.13,443.63 388.34,447.47 383.75,450.31 378.36,452.13"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="395.11,438.78 391.95,443.55 390.27,444.45"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="390.27,444.45 388.45,445.42 384.63,444.38 380.48,440.42"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" disallow="pedestrian" speed="6.41" length="11.58" width="3.50" shape="383.22,438.24 385.70,440.60 387.98,441.23 390.07,440.11 391.96,437.26"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="8.09" length="19.38" width="3.50" shape="383.22,438.24 386.15,443.16 386.32,447.12 383.72,450.11 378.36,452.13"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="377.58,448.72 380.78,447.51 382.33,445.73 382.26,444.12"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="377.58,448.72 382.21,447.15 386.15,444.72 389.40,441.42 389.85,440.68"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="382.26,444.12 382.23,443.36 380.48,440.42"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="389.85,440.68 391.96,437.26"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="389.51,438.30 395.82,441.34" outlineShape="390.38,436.50 396.69,439.53 394.71,443.02 394.95,443.14 388.64,440.10 386.88,439.00 387.74,439.13 388.68,438.76 389.56,437.89"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="380.36,443.08 385.83,438.71" outlineShape="379.11,441.51 384.59,437.15 385.70,438.32 386.75,438.98 387.74,439.13 388.56,438.81 387.08,440.28 381.61,444.64 379.85,445.76 380.34,445.03 380.42,444.03 380.01,442.86"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="380.70,453.40 379.14,446.57" outlineShape="378.75,453.84 377.19,447.02 377.17,446.92 378.73,446.52 379.78,445.86 380.34,445.03 380.41,444.16 381.09,446.13 382.65,452.95 382.59,452.69"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="378.75,453.84 379.30,456.28 383.62,454.98 387.52,453.16 391.01,450.81 394.07,447.94 396.71,444.54 398.94,440.62 396.69,439.53 394.65,443.12 392.24,446.22 389.44,448.85 386.26,450.99 382.69,452.66"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="390.38,436.50 388.13,435.41 386.54,435.59 384.59,437.15 385.70,438.32 386.75,438.98 387.74,439.13 388.68,438.76 389.56,437.89"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="379.11,441.51 377.16,443.07 376.63,444.58 377.19,447.02 378.73,446.52 379.78,445.86 380.34,445.03 380.42,444.03 380.01,442.86"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.18" width="3.50" shape="184.16,496.46 178.51,497.15 173.14,496.59 168.06,494.77 163.27,491.69"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="184.16,496.46 178.45,496.96 176.71,496.21"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="176.71,496.21 174.82,495.39 173.25,491.76 173.75,486.05"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" disallow="pedestrian" speed="6.41" length="11.58" width="3.50" shape="177.17,486.83 176.86,490.24 177.80,492.41 179.97,493.35 183.38,493.05"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="8.09" length="19.38" width="3.50" shape="177.17,486.83 175.14,492.19 172.15,494.79 168.20,494.62 163.27,491.69"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="165.45,488.95 168.39,490.70 170.76,490.80 171.98,489.75"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="165.45,488.95 169.57,491.60 173.93,493.16 178.53,493.64 179.39,493.54"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="171.98,489.75 172.54,489.25 173.75,486.05"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="179.39,493.54 183.38,493.05"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="181.04,491.78 182.60,498.61" outlineShape="182.99,491.34 184.55,498.16 184.57,498.26 180.59,498.79 180.65,499.05 179.09,492.23 178.85,490.16 179.29,490.92 180.16,491.42 181.40,491.56"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="171.60,487.61 178.43,489.17" outlineShape="172.05,485.66 178.87,487.22 178.65,488.81 178.79,490.05 179.29,490.92 180.05,491.36 177.98,491.12 171.16,489.56 169.19,488.88 170.06,488.81 170.89,488.25 171.56,487.20"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D4 D4D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="163.74,494.31 168.11,488.83" outlineShape="162.18,493.06 166.54,487.59 167.89,488.48 169.06,488.89 170.06,488.81 170.79,488.32 169.67,490.08 165.31,495.55 165.48,495.34"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="162.18,493.06 160.62,495.01 164.33,497.58 168.19,499.50 172.19,500.75 176.35,501.36 180.65,501.31 185.11,500.60 184.55,498.16 180.48,498.81 176.55,498.86 172.75,498.30 169.09,497.15 165.57,495.41"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="182.99,491.34 182.44,488.90 181.31,487.77 178.87,487.22 178.65,488.81 178.79,490.05 179.29,490.92 180.16,491.42 181.40,491.56"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="172.05,485.66 169.61,485.10 168.10,485.63 166.54,487.59 167.89,488.48 169.06,488.89 170.06,488.81 170.89,488.25 171.56,487.20"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.18" width="3.50" shape="7.55,367.51 3.48,363.52 0.57,358.97 -1.17,353.87 -1.75,348.20"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="7.55,367.51 3.59,363.36 3.09,361.52"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="3.09,361.52 2.55,359.54 4.42,356.04 9.20,352.88"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" disallow="pedestrian" speed="6.41" length="11.58" width="3.50" shape="10.71,356.03 7.86,357.92 6.75,360.01 7.37,362.29 9.73,364.77"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" disallow="pedestrian" speed="8.09" length="19.38" width="3.50" shape="10.71,356.03 5.26,357.79 1.37,357.08 -0.97,353.88 -1.75,348.20"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="1.75,348.20 2.22,351.59 3.61,353.50 5.20,353.79"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="1.75,348.20 2.25,353.06 3.74,357.45 6.24,361.35 6.86,361.96"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="5.20,353.79 5.94,353.93 9.20,352.88"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="6.86,361.96 9.73,364.77"/>
    </edge>
    <edge id=":D4_c0" function="crossing" crossingEdges="D4D3 D3D4">
        <lane id=":D4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="9.26,362.16 4.89,367.63" outlineShape="10.82,363.40 6.46,368.88 6.39,368.95 6.46,368.88 3.50,366.17 3.33,366.38 7.69,360.91 9.16,359.43 8.84,360.25 8.99,361.24 9.65,362.29"/>
    </edge>
    <edge id=":D4_c1" function="crossing" crossingEdges="D4C4 C4D4">
        <lane id=":D4_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="6.63,352.17 9.67,358.48" outlineShape="8.44,351.30 11.47,357.61 11.52,357.70 10.08,358.43 9.21,359.31 8.84,360.25 8.97,361.11 7.87,359.34 4.83,353.04 4.14,351.08 4.73,351.72 5.69,352.01 6.93,351.88"/>
    </edge>
    <edge id=":D4_c2" function="crossing" crossingEdges="D4D5 D5D4">
        <lane id=":D4_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,350.20 3.50,350.20" outlineShape="-3.50,348.20 3.60,348.20 3.50,348.20 3.64,349.81 4.05,350.98 4.73,351.72 5.57,351.98 3.50,352.20 -3.50,352.20 -3.23,352.20"/>
    </edge>
    <edge id=":D4_w0" function="walkingarea">
        <lane id=":D4_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="-3.50,348.20 -6.00,348.20 -5.70,352.70 -4.79,356.91 -3.28,360.83 -1.16,364.45 1.57,367.79 4.90,370.83 6.46,368.88 3.41,366.10 0.93,363.05 -1.01,359.74 -2.39,356.16 -3.22,352.31"/>
    </edge>
    <edge id=":D4_w1" function="walkingarea">
        <lane id=":D4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="10.82,363.40 12.38,361.45 12.56,359.86 11.47,357.61 10.08,358.43 9.21,359.31 8.84,360.25 8.99,361.24 9.65,362.29"/>
    </edge>
    <edge id=":D4_w2" function="walkingarea">
        <lane id=":D4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="8.44,351.30 7.35,349.05 6.00,348.20 3.50,348.20 3.64,349.81 4.05,350.98 4.73,351.72 5.69,352.01 6.93,351.88"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.18" width="3.50" shape="-1.75,149.02 -1.17,143.35 0.57,138.25 3.48,133.70 7.55,129.71"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="-1.75,149.02 -0.97,143.34 0.15,141.81"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="0.15,141.81 1.37,140.14 5.26,139.43 10.71,141.19"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" disallow="pedestrian" speed="6.41" length="11.58" width="3.50" shape="9.20,144.34 5.94,143.29 3.61,143.72 2.22,145.63 1.75,149.02"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" disallow="pedestrian" speed="8.09" length="19.38" width="3.50" shape="9.20,144.34 4.42,141.18 2.55,137.68 3.59,133.86 7.55,129.71"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="9.73,132.45 7.37,134.93 6.75,137.21 7.51,138.63"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="9.73,132.45 6.24,135.87 3.74,139.77 2.25,144.16 2.16,145.02"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="7.51,138.63 7.86,139.30 10.71,141.19"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="2.16,145.02 1.75,149.02"/>
    </edge>
    <edge id=":D5_c0" function="crossing" crossingEdges="D5D4 D4D5">
        <lane id=":D5_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,147.02 -3.50,147.02" outlineShape="3.50,149.02 -3.60,149.02 -3.50,149.02 -3.23,145.02 -3.50,145.02 3.50,145.02 5.57,145.24 4.73,145.50 4.05,146.24 3.64,147.41"/>
    </edge>
    <edge id=":D5_c1" function="crossing" crossingEdges="D5C5 C5D5">
        <lane id=":D5_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="9.67,138.74 6.63,145.05" outlineShape="11.47,139.61 8.44,145.92 6.93,145.34 5.69,145.21 4.73,145.50 4.14,146.14 4.83,144.18 7.87,137.88 8.97,136.11 8.84,136.97 9.21,137.91 10.08,138.79"/>
    </edge>
    <edge id=":D5_c2" function="crossing" crossingEdges="D5D6 D6D5">
        <lane id=":D5_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="4.89,129.59 9.26,135.06" outlineShape="6.46,128.34 10.82,133.82 9.65,134.93 8.99,135.98 8.84,136.97 9.16,137.79 7.69,136.31 3.33,130.84 3.50,131.05"/>
    </edge>
    <edge id=":D5_w0" function="walkingarea">
        <lane id=":D5_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="6.46,128.34 4.90,126.39 1.57,129.43 -1.16,132.77 -3.28,136.39 -4.79,140.31 -5.70,144.52 -6.00,149.02 -3.50,149.02 -3.22,144.91 -2.39,141.06 -1.01,137.48 0.92,134.17 3.41,131.12"/>
    </edge>
    <edge id=":D5_w1" function="walkingarea">
        <lane id=":D5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="3.50,149.02 6.00,149.02 7.35,148.17 8.44,145.92 6.93,145.34 5.69,145.21 4.73,145.50 4.05,146.24 3.64,147.41"/>
    </edge>
    <edge id=":D5_w2" function="walkingarea">
        <lane id=":D5_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="11.47,139.61 12.56,137.36 12.38,135.77 10.82,133.82 9.65,134.93 8.99,135.98 8.84,136.97 9.21,137.91 10.08,138.79"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" disallow="pedestrian" speed="6.41" length="11.58" width="3.50" shape="173.75,11.16 172.54,7.96 170.76,6.41 168.39,6.51 165.45,8.26"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" disallow="pedestrian" speed="8.09" length="19.38" width="3.50" shape="173.75,11.16 173.25,5.45 174.82,1.82 178.45,0.25 184.16,0.75"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="183.38,4.16 179.97,3.86 177.80,4.80 177.16,6.28"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="183.38,4.16 178.53,3.57 173.93,4.05 169.57,5.62 168.84,6.08"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="177.16,6.28 176.86,6.97 177.17,10.38"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="168.84,6.08 165.45,8.26"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.18" width="3.50" shape="163.27,5.52 168.06,2.44 173.14,0.62 178.51,0.06 184.16,0.75"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="163.27,5.52 168.20,2.59 170.09,2.51"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="170.09,2.51 172.15,2.42 175.14,5.02 177.17,10.38"/>
    </edge>
    <edge id=":D6_c0" function="crossing" crossingEdges="D6C6 C6D6">
        <lane id=":D6_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="178.43,8.04 171.60,9.60" outlineShape="178.87,9.99 172.05,11.55 171.56,10.01 170.89,8.96 170.06,8.40 169.19,8.33 171.16,7.65 177.98,6.09 180.05,5.85 179.29,6.29 178.79,7.16 178.65,8.40"/>
    </edge>
    <edge id=":D6_c1" function="crossing" crossingEdges="D6D7 D7D6">
        <lane id=":D6_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="182.60,-1.40 181.04,5.43" outlineShape="184.55,-0.95 182.97,5.97 181.40,5.65 180.16,5.79 179.29,6.29 178.85,7.05 179.09,4.98 180.65,-1.84 180.59,-1.58"/>
    </edge>
    <edge id=":D6_c2" function="crossing" crossingEdges="D6D5 D5D6">
        <lane id=":D6_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="168.11,8.38 163.74,2.91" outlineShape="166.54,9.63 162.18,4.15 165.47,1.87 165.31,1.66 169.67,7.13 170.79,8.89 170.06,8.40 169.06,8.32 167.89,8.73"/>
    </edge>
    <edge id=":D6_w0" function="walkingarea">
        <lane id=":D6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="166.54,9.63 168.10,11.58 169.61,12.11 172.05,11.55 171.56,10.01 170.89,8.96 170.06,8.40 169.06,8.32 167.89,8.73"/>
    </edge>
    <edge id=":D6_w1" function="walkingarea">
        <lane id=":D6_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="178.87,9.99 181.31,9.44 182.44,8.31 182.99,5.87 181.40,5.65 180.16,5.79 179.29,6.29 178.79,7.16 178.65,8.40"/>
    </edge>
    <edge id=":D6_w2" function="walkingarea">
        <lane id=":D6_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="184.55,-0.95 185.11,-3.39 180.65,-4.10 176.35,-4.15 172.19,-3.54 168.18,-2.29 164.33,-0.37 160.62,2.20 162.18,4.15 165.57,1.81 169.09,0.06 172.75,-1.09 176.55,-1.65 180.48,-1.60"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" disallow="pedestrian" speed="6.41" length="7.40" width="3.50" shape="391.96,59.95 390.07,57.10 387.98,55.99 386.42,56.41"/>
    </edge>
    <edge id=":D7_1" function="internal">
        <lane id=":D7_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.02" width="3.50" shape="391.96,59.95 389.40,55.79 386.15,52.49 382.21,50.06 381.39,49.78"/>
    </edge>
    <edge id=":D7_6" function="internal">
        <lane id=":D7_6_0" index="0" disallow="pedestrian" speed="6.41" length="4.18" width="3.50" shape="386.42,56.41 385.70,56.61 383.22,58.97"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" width="3.50" shape="381.39,49.78 377.58,48.49"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.18" width="3.50" shape="378.36,45.08 383.75,46.90 388.34,49.74 392.13,53.58 395.11,58.44"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" disallow="pedestrian" speed="8.09" length="7.63" width="3.50" shape="378.36,45.08 383.72,47.10 384.97,48.53"/>
    </edge>
    <edge id=":D7_8" function="internal">
        <lane id=":D7_8_0" index="0" disallow="pedestrian" speed="8.09" length="11.75" width="3.50" shape="384.97,48.53 386.32,50.09 386.15,54.05 383.22,58.97"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" disallow="pedestrian" speed="6.41" length="11.58" width="3.50" shape="380.48,56.79 382.23,53.85 382.33,51.48 380.78,49.70 377.58,48.49"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" disallow="pedestrian" speed="8.09" length="19.38" width="3.50" shape="380.48,56.79 384.63,52.83 388.45,51.79 391.95,53.66 395.11,58.44"/>
    </edge>
    <edge id=":D7_c0" function="crossing" crossingEdges="D7D1 D1D7">
        <lane id=":D7_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="395.82,55.87 389.51,58.91" outlineShape="396.78,57.63 390.38,60.71 389.56,59.32 388.68,58.45 387.74,58.08 386.88,58.21 388.65,57.11 394.95,54.07 394.71,54.19"/>
    </edge>
    <edge id=":D7_c1" function="crossing" crossingEdges="D7D6 D6D7">
        <lane id=":D7_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="379.14,50.64 380.70,43.81" outlineShape="377.19,50.19 378.75,43.37 382.59,44.52 382.65,44.26 381.09,51.08 380.41,53.05 380.34,52.18 379.78,51.35 378.73,50.69"/>
    </edge>
    <edge id=":D7_c2" function="crossing" crossingEdges="D7C7 C7D7">
        <lane id=":D7_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="385.83,58.50 380.36,54.13" outlineShape="384.59,60.06 379.11,55.70 380.01,54.35 380.42,53.18 380.34,52.18 379.85,51.45 381.61,52.57 387.08,56.93 388.56,58.40 387.74,58.08 386.75,58.23 385.70,58.89"/>
    </edge>
    <edge id=":D7_w0" function="walkingarea">
        <lane id=":D7_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="384.59,60.06 386.54,61.62 388.13,61.80 390.38,60.71 389.56,59.32 388.68,58.45 387.74,58.08 386.75,58.23 385.70,58.89"/>
    </edge>
    <edge id=":D7_w1" function="walkingarea">
        <lane id=":D7_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="396.69,57.68 398.94,56.59 396.71,52.67 394.07,49.27 391.01,46.40 387.52,44.05 383.62,42.23 379.30,40.93 378.75,43.37 382.69,44.55 386.26,46.22 389.44,48.36 392.24,50.99 394.65,54.09"/>
    </edge>
    <edge id=":D7_w2" function="walkingarea">
        <lane id=":D7_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="377.19,50.19 376.63,52.63 377.16,54.14 379.11,55.70 380.01,54.35 380.42,53.18 380.34,52.18 379.78,51.35 378.73,50.69"/>
    </edge>

    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="316.74,255.42 289.31,312.37"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="314.04,254.12 286.60,311.07"/>
    </edge>
    <edge id="B1B7" from="B1" to="B7" priority="-1">
        <lane id="B1B7_0" index="0" allow="pedestrian" speed="11.11" length="63.23" width="2.50" shape="308.18,245.92 280.75,188.96"/>
        <lane id="B1B7_1" index="1" disallow="pedestrian" speed="11.11" length="63.23" width="3.50" shape="310.89,244.62 283.45,187.66"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="320.02,243.86 388.70,243.86"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="320.02,246.86 388.70,246.86"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="280.75,308.25 308.18,251.30"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="283.45,309.55 310.89,252.60"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="278.66,320.86 217.02,334.94"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="277.99,317.94 216.36,332.01"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="11.11" length="68.69" width="2.50" shape="289.74,316.22 332.56,369.92"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="11.11" length="68.69" width="3.50" shape="287.39,318.09 330.22,371.79"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="214.91,325.68 276.54,311.60"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="215.58,328.60 277.21,314.53"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="203.75,331.91 154.32,292.49"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="205.62,329.56 156.19,290.14"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="11.11" length="68.67" width="2.50" shape="214.29,337.67 199.01,404.63"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="11.11" length="68.67" width="3.50" shape="211.36,337.01 196.08,403.96"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="160.24,285.06 209.67,324.48"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="158.37,287.41 207.80,326.83"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="148.41,280.22 148.41,217.00"/>
        <lane id="B4B5_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="151.41,280.22 151.41,217.00"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="150.47,292.06 88.60,321.86"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="149.17,289.35 87.29,319.15"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="157.91,217.00 157.91,280.22"/>
        <lane id="B5B4_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="154.91,217.00 154.91,280.22"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="154.32,204.73 203.75,165.31"/>
        <lane id="B5B6_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="156.19,207.08 205.62,167.66"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="146.35,213.72 84.47,183.92"/>
        <lane id="B5C5_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="147.65,211.02 85.78,181.22"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="209.67,172.74 160.24,212.16"/>
        <lane id="B6B5_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="207.80,170.39 158.37,209.81"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="217.03,162.28 278.66,176.35"/>
        <lane id="B6B7_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="216.36,165.21 277.99,179.27"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="205.03,161.66 189.75,94.70"/>
        <lane id="B6C6_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="207.95,160.99 192.67,94.03"/>
    </edge>
    <edge id="B7B1" from="B7" to="B1" priority="-1">
        <lane id="B7B1_0" index="0" allow="pedestrian" speed="11.11" length="63.23" width="2.50" shape="289.31,184.84 316.74,241.80"/>
        <lane id="B7B1_1" index="1" disallow="pedestrian" speed="11.11" length="63.23" width="3.50" shape="286.60,186.14 314.04,243.10"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" allow="pedestrian" speed="11.11" length="63.22" width="2.50" shape="276.55,185.61 214.91,171.54"/>
        <lane id="B7B6_1" index="1" disallow="pedestrian" speed="11.11" length="63.22" width="3.50" shape="277.21,182.68 215.58,168.62"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="282.31,175.07 325.14,121.38"/>
        <lane id="B7C7_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="284.66,176.94 327.48,123.25"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="388.70,253.36 320.02,253.36"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="388.70,250.36 320.02,250.36"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="399.24,260.63 344.81,373.63"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="396.53,259.32 342.11,372.32"/>
    </edge>
    <edge id="C1C7" from="C1" to="C7" priority="-1">
        <lane id="C1C7_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="390.68,240.72 336.25,127.71"/>
        <lane id="C1C7_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="393.38,239.41 338.96,126.41"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="405.02,243.86 473.70,243.86"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="405.02,246.86 473.70,246.86"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="11.11" length="68.69" width="2.50" shape="325.14,375.84 282.31,322.14"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="11.11" length="68.69" width="3.50" shape="327.48,373.97 284.66,320.27"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="336.25,369.50 390.68,256.50"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="338.96,370.81 393.38,257.81"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="326.02,388.61 203.75,416.51"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="325.36,385.68 203.08,413.59"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="342.74,382.68 385.56,436.37"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="340.39,384.55 383.22,438.24"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="11.11" length="68.67" width="2.50" shape="189.75,402.51 205.03,335.56"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="11.11" length="68.67" width="3.50" shape="192.67,403.18 207.95,336.23"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="201.63,407.25 323.91,379.35"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="202.30,410.18 324.58,382.27"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="180.32,411.17 82.26,332.97"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="182.19,408.82 84.13,330.63"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="195.38,420.54 180.09,487.49"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="192.45,419.87 177.17,486.83"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="84.47,313.30 146.35,283.50"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="85.78,316.00 147.65,286.20"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="88.18,325.54 186.24,403.74"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="86.31,327.89 184.37,406.08"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="71.83,311.32 71.83,185.90"/>
        <lane id="C4C5_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="74.83,311.32 74.83,185.90"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="73.89,328.94 12.02,358.74"/>
        <lane id="C4D4_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="72.59,326.23 10.71,356.03"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="88.60,175.36 150.47,205.16"/>
        <lane id="C5B5_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="87.29,178.07 149.17,207.87"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="81.33,185.90 81.33,311.32"/>
        <lane id="C5C4_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="78.33,185.90 78.33,311.32"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" allow="pedestrian" speed="11.11" length="125.43" width="2.50" shape="82.26,164.25 180.32,86.05"/>
        <lane id="C5C6_1" index="1" disallow="pedestrian" speed="11.11" length="125.43" width="3.50" shape="84.13,166.59 182.19,88.39"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="69.77,176.84 7.89,147.04"/>
        <lane id="C5D5_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="71.07,174.14 9.20,144.34"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="199.01,92.59 214.29,159.54"/>
        <lane id="C6B6_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="196.08,93.25 211.36,160.21"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" allow="pedestrian" speed="11.11" length="125.43" width="2.50" shape="186.24,93.47 88.18,171.67"/>
        <lane id="C6C5_1" index="1" disallow="pedestrian" speed="11.11" length="125.43" width="3.50" shape="184.37,91.13 86.31,169.33"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="203.75,80.70 326.02,108.61"/>
        <lane id="C6C7_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="203.08,83.62 325.36,111.53"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="186.12,78.79 170.83,11.83"/>
        <lane id="C6D6_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="189.04,78.12 173.75,11.16"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="332.56,127.30 289.74,180.99"/>
        <lane id="C7B7_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="330.22,125.43 287.39,179.12"/>
    </edge>
    <edge id="C7C1" from="C7" to="C1" priority="-1">
        <lane id="C7C1_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="344.81,123.59 399.24,236.59"/>
        <lane id="C7C1_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="342.11,124.89 396.53,237.90"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" allow="pedestrian" speed="11.11" length="125.42" width="2.50" shape="323.91,117.87 201.63,89.96"/>
        <lane id="C7C6_1" index="1" disallow="pedestrian" speed="11.11" length="125.42" width="3.50" shape="324.58,114.95 202.30,87.03"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" allow="pedestrian" speed="11.11" length="68.69" width="2.50" shape="335.31,108.62 378.14,54.92"/>
        <lane id="C7D7_1" index="1" disallow="pedestrian" speed="11.11" length="68.69" width="3.50" shape="337.66,110.49 380.48,56.79"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="473.70,253.36 405.02,253.36"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="473.70,250.36 405.02,250.36"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="484.24,260.63 397.81,440.08"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="481.53,259.32 395.11,438.78"/>
    </edge>
    <edge id="D1D7" from="D1" to="D7" priority="-1">
        <lane id="D1D7_0" index="0" allow="pedestrian" speed="11.11" length="199.19" width="2.50" shape="475.68,240.72 389.25,61.26"/>
        <lane id="D1D7_1" index="1" disallow="pedestrian" speed="11.11" length="199.19" width="3.50" shape="478.38,239.41 391.96,59.95"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="378.14,442.29 335.31,388.60"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="380.48,440.42 337.66,386.73"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="389.25,435.96 475.68,256.50"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="391.96,437.26 478.38,257.81"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="11.11" length="199.19" width="2.50" shape="379.02,455.06 184.83,499.38"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="11.11" length="199.19" width="3.50" shape="378.36,452.13 184.16,496.46"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="170.83,485.38 186.12,418.42"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="173.75,486.05 189.04,419.09"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="11.11" length="199.19" width="2.50" shape="182.72,490.12 376.91,445.80"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="11.11" length="199.19" width="3.50" shape="183.38,493.05 377.58,448.72"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="161.40,494.04 5.68,369.85"/>
        <lane id="D3D4_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="163.27,491.69 7.55,367.51"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="7.89,350.18 69.77,320.38"/>
        <lane id="D4C4_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="9.20,352.88 71.07,323.08"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="11.60,362.43 167.32,486.61"/>
        <lane id="D4D3_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="9.73,364.77 165.45,488.95"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="-4.75,348.20 -4.75,149.02"/>
        <lane id="D4D5_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="-1.75,348.20 -1.75,149.02"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="12.02,138.48 73.89,168.28"/>
        <lane id="D5C5_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="10.71,141.19 72.59,170.99"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="4.75,149.02 4.75,348.20"/>
        <lane id="D5D4_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="1.75,149.02 1.75,348.20"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="5.68,127.37 161.40,3.18"/>
        <lane id="D5D6_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="7.55,129.71 163.27,5.52"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" allow="pedestrian" speed="11.11" length="68.68" width="2.50" shape="180.09,9.72 195.38,76.67"/>
        <lane id="D6C6_1" index="1" disallow="pedestrian" speed="11.11" length="68.68" width="3.50" shape="177.17,10.38 192.45,77.34"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" allow="pedestrian" speed="11.11" length="199.18" width="2.50" shape="167.32,10.60 11.60,134.79"/>
        <lane id="D6D5_1" index="1" disallow="pedestrian" speed="11.11" length="199.18" width="3.50" shape="165.45,8.26 9.73,132.45"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" allow="pedestrian" speed="11.11" length="199.19" width="2.50" shape="184.83,-2.17 379.02,42.15"/>
        <lane id="D6D7_1" index="1" disallow="pedestrian" speed="11.11" length="199.19" width="3.50" shape="184.16,0.75 378.36,45.08"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" allow="pedestrian" speed="11.11" length="68.69" width="2.50" shape="385.56,60.84 342.74,114.54"/>
        <lane id="D7C7_1" index="1" disallow="pedestrian" speed="11.11" length="68.69" width="3.50" shape="383.22,58.97 340.39,112.67"/>
    </edge>
    <edge id="D7D1" from="D7" to="D1" priority="-1">
        <lane id="D7D1_0" index="0" allow="pedestrian" speed="11.11" length="199.19" width="2.50" shape="397.81,57.13 484.24,236.59"/>
        <lane id="D7D1_1" index="1" disallow="pedestrian" speed="11.11" length="199.19" width="3.50" shape="395.11,58.44 481.53,237.90"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" allow="pedestrian" speed="11.11" length="199.19" width="2.50" shape="376.91,51.41 182.72,7.09"/>
        <lane id="D7D6_1" index="1" disallow="pedestrian" speed="11.11" length="199.19" width="3.50" shape="377.58,48.49 183.38,4.16"/>
    </edge>

    <tlLogic id="C1" type="static" programID="0" offset="0">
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
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C7" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>

    <junction id="B1" type="priority" x="314.75" y="248.61" incLanes="C1B1_0 C1B1_1 B7B1_0 B7B1_1 B2B1_0 B2B1_1 :B1_w1_0 :B1_w2_0 :B1_w0_0" intLanes=":B1_0_0 :B1_1_0 :B1_6_0 :B1_3_0 :B1_7_0 :B1_8_0 :B1_c0_0 :B1_c1_0 :B1_c2_0" shape="320.02,254.61 320.02,242.61 319.11,242.46 318.73,242.27 318.40,242.01 318.11,241.67 317.87,241.26 307.06,246.47 307.52,247.90 307.57,248.61 307.52,249.32 307.34,250.04 307.06,250.75 317.87,255.96 318.40,255.21 318.73,254.95 319.11,254.76 319.54,254.65">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="282.74" y="315.06" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 B3B2_0 B3B2_1 :B2_w1_0 :B2_w2_0 :B2_w0_0" intLanes=":B2_0_0 :B2_1_0 :B2_6_0 :B2_3_0 :B2_7_0 :B2_8_0 :B2_c0_0 :B2_c1_0 :B2_c2_0" shape="281.34,322.92 290.72,315.44 290.27,314.64 290.18,314.22 290.18,313.80 290.26,313.36 290.43,312.92 279.62,307.71 278.79,308.96 278.27,309.45 277.67,309.85 277.00,310.16 276.27,310.38 278.94,322.08 279.85,322.03 280.27,322.13 280.65,322.31 281.01,322.57">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="210.83" y="331.48" incLanes="B2B3_0 B2B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1 :B3_w1_0 :B3_w2_0 :B3_w0_0" intLanes=":B3_6_0 :B3_1_0 :B3_7_0 :B3_8_0 :B3_4_0 :B3_5_0 :B3_c0_0 :B3_c1_0 :B3_c2_0" shape="217.30,336.16 214.63,324.46 213.14,324.59 212.43,324.48 211.74,324.27 211.08,323.94 210.45,323.50 202.97,332.89 203.58,333.57 203.76,333.95 203.86,334.37 203.88,334.81 203.81,335.28 215.51,337.95 215.85,337.10 216.12,336.77 216.45,336.50 216.85,336.30">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010000000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="153.16" y="285.49" incLanes="B3B4_0 B3B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1 :B4_w1_0 :B4_w2_0 :B4_w0_0" intLanes=":B4_6_0 :B4_1_0 :B4_7_0 :B4_8_0 :B4_4_0 :B4_5_0 :B4_c0_0 :B4_c1_0 :B4_c2_0" shape="153.54,293.47 161.02,284.08 159.99,283.00 159.63,282.38 159.37,281.71 159.21,280.99 159.16,280.22 147.16,280.22 147.01,281.13 146.82,281.51 146.56,281.84 146.22,282.13 145.81,282.37 151.02,293.18 151.90,292.92 152.32,292.93 152.74,293.02 153.14,293.20">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010000000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="153.16" y="211.73" incLanes="B4B5_0 B4B5_1 B6B5_0 B6B5_1 C5B5_0 C5B5_1 :B5_w1_0 :B5_w2_0 :B5_w0_0" intLanes=":B5_6_0 :B5_1_0 :B5_7_0 :B5_8_0 :B5_4_0 :B5_5_0 :B5_c0_0 :B5_c1_0 :B5_c2_0" shape="147.16,217.00 159.16,217.00 159.37,215.51 159.63,214.84 159.99,214.22 160.45,213.65 161.02,213.14 153.54,203.75 152.74,204.20 152.32,204.29 151.90,204.30 151.46,204.21 151.02,204.04 145.81,214.85 146.56,215.38 146.82,215.71 147.01,216.09 147.12,216.52">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010000000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="210.83" y="165.74" incLanes="B7B6_0 B7B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1 :B6_w1_0 :B6_w2_0 :B6_w0_0" intLanes=":B6_6_0 :B6_7_0 :B6_2_0 :B6_3_0 :B6_8_0 :B6_5_0 :B6_c0_0 :B6_c1_0 :B6_c2_0" shape="214.63,172.76 217.30,161.06 216.45,160.72 216.12,160.45 215.86,160.12 215.65,159.72 215.51,159.27 203.81,161.94 203.86,162.85 203.77,163.27 203.58,163.65 203.32,164.01 202.97,164.33 210.45,173.72 211.74,172.95 212.43,172.74 213.14,172.63 213.87,172.64">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B7" type="priority" x="282.74" y="182.15" incLanes="B1B7_0 B1B7_1 C7B7_0 C7B7_1 B6B7_0 B6B7_1 :B7_w1_0 :B7_w2_0 :B7_w0_0" intLanes=":B7_6_0 :B7_7_0 :B7_2_0 :B7_3_0 :B7_8_0 :B7_5_0 :B7_c0_0 :B7_c1_0 :B7_c2_0" shape="279.62,189.50 290.43,184.29 290.18,183.41 290.18,182.99 290.27,182.57 290.45,182.17 290.72,181.77 281.34,174.29 280.65,174.90 280.27,175.08 279.85,175.18 279.41,175.20 278.94,175.13 276.27,186.83 277.67,187.36 278.27,187.76 278.79,188.25 279.24,188.83">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="399.75" y="248.61" incLanes="D1C1_0 D1C1_1 C7C1_0 C7C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_12_0 :C1_1_0 :C1_13_0 :C1_14_0 :C1_15_0 :C1_16_0 :C1_17_0 :C1_7_0 :C1_18_0 :C1_19_0 :C1_20_0 :C1_21_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="405.02,254.61 405.02,242.61 403.84,241.88 403.11,240.97 402.28,239.70 401.37,238.06 400.36,236.05 389.55,241.26 389.74,242.01 389.66,242.27 389.46,242.46 389.14,242.57 388.70,242.61 388.70,254.61 389.46,254.76 389.66,254.95 389.74,255.21 389.71,255.55 389.55,255.96 400.36,261.17 401.37,259.16 402.28,257.52 403.11,256.25 403.84,255.34 404.47,254.79">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="335.74" y="381.52" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_12_0 :C2_1_0 :C2_13_0 :C2_14_0 :C2_15_0 :C2_16_0 :C2_17_0 :C2_7_0 :C2_18_0 :C2_19_0 :C2_20_0 :C2_21_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="334.34,389.38 343.72,381.90 343.55,380.52 343.81,379.38 344.29,377.94 345.00,376.21 345.94,374.17 335.13,368.96 334.66,369.58 334.41,369.68 334.13,369.64 333.85,369.46 333.54,369.14 324.16,376.62 324.52,377.31 324.50,377.59 324.34,377.81 324.05,377.99 323.63,378.13 326.30,389.83 328.50,389.37 330.35,389.06 331.86,388.91 333.03,388.91 333.85,389.07">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="191.92" y="414.34" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_12_0 :C3_13_0 :C3_14_0 :C3_15_0 :C3_4_0 :C3_16_0 :C3_17_0 :C3_18_0 :C3_19_0 :C3_20_0 :C3_10_0 :C3_21_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="204.03,417.73 201.36,406.03 200.58,406.06 200.34,405.92 200.20,405.68 200.17,405.34 200.23,404.90 188.53,402.23 188.21,402.94 187.99,403.10 187.71,403.12 187.39,403.01 187.02,402.76 179.54,412.14 181.27,413.57 182.67,414.83 183.73,415.91 184.45,416.83 184.84,417.57 184.90,418.14 196.60,420.81 197.57,419.82 198.62,419.31 200.05,418.79 201.85,418.27">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="76.58" y="322.37" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1 :C4_w1_0 :C4_w2_0 :C4_w3_0 :C4_w0_0" intLanes=":C4_12_0 :C4_13_0 :C4_14_0 :C4_15_0 :C4_4_0 :C4_16_0 :C4_17_0 :C4_18_0 :C4_19_0 :C4_20_0 :C4_10_0 :C4_21_0 :C4_c0_0 :C4_c1_0 :C4_c2_0 :C4_c3_0" shape="81.48,333.95 88.96,324.57 88.46,323.98 88.42,323.70 88.52,323.45 88.76,323.21 89.14,322.98 83.93,312.17 83.18,312.36 82.92,312.28 82.73,312.08 82.62,311.76 82.58,311.32 70.58,311.32 70.54,313.56 70.43,315.44 70.24,316.94 69.98,318.08 69.64,318.85 69.23,319.25 74.44,330.06 75.82,330.21 76.87,330.71 78.17,331.50 79.70,332.58">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C5" type="traffic_light" x="76.58" y="174.85" incLanes="C4C5_0 C4C5_1 B5C5_0 B5C5_1 C6C5_0 C6C5_1 D5C5_0 D5C5_1 :C5_w1_0 :C5_w2_0 :C5_w3_0 :C5_w0_0" intLanes=":C5_12_0 :C5_13_0 :C5_14_0 :C5_15_0 :C5_4_0 :C5_16_0 :C5_17_0 :C5_18_0 :C5_19_0 :C5_20_0 :C5_10_0 :C5_21_0 :C5_c0_0 :C5_c1_0 :C5_c2_0 :C5_c3_0" shape="70.58,185.90 82.58,185.90 82.73,185.14 82.92,184.94 83.18,184.85 83.52,184.89 83.93,185.05 89.14,174.24 88.52,173.77 88.42,173.52 88.46,173.24 88.64,172.96 88.96,172.65 81.48,163.27 79.70,164.64 78.17,165.72 76.87,166.51 75.82,167.01 75.01,167.23 74.44,167.16 69.23,177.97 69.98,179.14 70.24,180.28 70.43,181.78 70.54,183.66">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C6" type="traffic_light" x="191.92" y="82.87" incLanes="B6C6_0 B6C6_1 C7C6_0 C7C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 :C6_w1_0 :C6_w2_0 :C6_w3_0 :C6_w0_0" intLanes=":C6_12_0 :C6_1_0 :C6_13_0 :C6_14_0 :C6_15_0 :C6_16_0 :C6_17_0 :C6_7_0 :C6_18_0 :C6_19_0 :C6_20_0 :C6_21_0 :C6_c0_0 :C6_c1_0 :C6_c2_0 :C6_c3_0" shape="188.53,94.98 200.23,92.31 200.20,91.53 200.34,91.29 200.58,91.16 200.92,91.12 201.36,91.18 204.03,79.48 201.85,78.94 200.05,78.42 198.62,77.90 197.57,77.39 196.90,76.89 196.60,76.40 184.90,79.07 184.45,80.38 183.73,81.30 182.66,82.38 181.27,83.64 179.54,85.07 187.02,94.45 187.71,94.09 187.99,94.11 188.21,94.27 188.39,94.56">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C7" type="traffic_light" x="335.74" y="115.70" incLanes="C1C7_0 C1C7_1 D7C7_0 D7C7_1 C6C7_0 C6C7_1 B7C7_0 B7C7_1 :C7_w1_0 :C7_w2_0 :C7_w3_0 :C7_w0_0" intLanes=":C7_12_0 :C7_13_0 :C7_14_0 :C7_15_0 :C7_4_0 :C7_16_0 :C7_17_0 :C7_18_0 :C7_19_0 :C7_20_0 :C7_10_0 :C7_21_0 :C7_c0_0 :C7_c1_0 :C7_c2_0 :C7_c3_0" shape="335.13,128.26 345.94,123.05 345.00,121.01 344.29,119.28 343.80,117.84 343.55,116.70 343.52,115.86 343.72,115.32 334.33,107.84 333.03,108.31 331.86,108.31 330.35,108.16 328.50,107.85 326.30,107.39 323.63,119.09 324.34,119.41 324.50,119.63 324.52,119.91 324.40,120.23 324.16,120.60 333.54,128.08 334.13,127.58 334.41,127.54 334.66,127.64 334.90,127.88">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="484.75" y="248.61" incLanes="D7D1_0 D7D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1 :D1_w1_0 :D1_w2_0 :D1_w0_0" intLanes=":D1_0_0 :D1_6_0 :D1_2_0 :D1_3_0 :D1_7_0 :D1_8_0 :D1_c0_0 :D1_c1_0 :D1_c2_0" shape="485.36,236.05 474.55,241.26 474.75,242.01 474.66,242.27 474.46,242.46 474.14,242.57 473.70,242.61 473.70,254.61 474.46,254.76 474.66,254.95 474.74,255.21 474.71,255.55 474.55,255.96 485.36,261.17 487.04,256.98 488.05,252.80 488.39,248.61 488.05,244.42 487.04,240.24">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="388.74" y="447.97" incLanes="D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1 :D2_w1_0 :D2_w2_0 :D2_w0_0" intLanes=":D2_0_0 :D2_6_0 :D2_2_0 :D2_3_0 :D2_7_0 :D2_8_0 :D2_c0_0 :D2_c1_0 :D2_c2_0" shape="398.94,440.62 388.13,435.41 387.66,436.03 387.41,436.13 387.13,436.09 386.84,435.91 386.54,435.59 377.16,443.07 377.52,443.76 377.50,444.04 377.34,444.26 377.05,444.44 376.63,444.58 379.30,456.28 383.62,454.98 387.52,453.16 391.01,450.81 394.07,447.94 396.71,444.54">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="173.00" y="497.21" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1 :D3_w1_0 :D3_w2_0 :D3_w0_0" intLanes=":D3_0_0 :D3_6_0 :D3_2_0 :D3_3_0 :D3_7_0 :D3_8_0 :D3_c0_0 :D3_c1_0 :D3_c2_0" shape="185.11,500.60 182.44,488.90 181.66,488.92 181.42,488.79 181.29,488.55 181.25,488.21 181.31,487.77 169.61,485.10 169.29,485.81 169.07,485.97 168.79,485.99 168.47,485.88 168.10,485.63 160.62,495.01 164.33,497.58 168.19,499.50 172.19,500.75 176.35,501.36 180.65,501.31">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="0.00" y="359.25" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1 :D4_w1_0 :D4_w2_0 :D4_w0_0" intLanes=":D4_0_0 :D4_6_0 :D4_2_0 :D4_3_0 :D4_7_0 :D4_8_0 :D4_c0_0 :D4_c1_0 :D4_c2_0" shape="4.90,370.83 12.38,361.45 11.88,360.86 11.84,360.58 11.94,360.33 12.18,360.09 12.56,359.86 7.35,349.05 6.60,349.25 6.34,349.16 6.15,348.96 6.04,348.64 6.00,348.20 -6.00,348.20 -5.70,352.70 -4.79,356.91 -3.28,360.83 -1.16,364.45 1.57,367.79">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="D5" type="priority" x="0.00" y="137.97" incLanes="D4D5_0 D4D5_1 C5D5_0 C5D5_1 D6D5_0 D6D5_1 :D5_w1_0 :D5_w2_0 :D5_w0_0" intLanes=":D5_0_0 :D5_6_0 :D5_2_0 :D5_3_0 :D5_7_0 :D5_8_0 :D5_c0_0 :D5_c1_0 :D5_c2_0" shape="-6.00,149.02 6.00,149.02 6.15,148.26 6.34,148.06 6.60,147.97 6.94,148.01 7.35,148.17 12.56,137.36 11.94,136.89 11.84,136.64 11.88,136.36 12.06,136.08 12.38,135.77 4.90,126.39 1.57,129.43 -1.16,132.77 -3.28,136.39 -4.79,140.31 -5.70,144.52">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="D6" type="priority" x="173.00" y="0.00" incLanes="C6D6_0 C6D6_1 D7D6_0 D7D6_1 D5D6_0 D5D6_1 :D6_w1_0 :D6_w2_0 :D6_w0_0" intLanes=":D6_0_0 :D6_1_0 :D6_6_0 :D6_7_0 :D6_4_0 :D6_8_0 :D6_c0_0 :D6_c1_0 :D6_c2_0" shape="169.61,12.11 181.31,9.44 181.29,8.66 181.42,8.42 181.66,8.29 182.00,8.25 182.44,8.31 185.11,-3.39 180.65,-4.10 176.35,-4.15 172.19,-3.54 168.18,-2.29 164.33,-0.37 160.62,2.20 168.10,11.58 168.79,11.22 169.07,11.24 169.29,11.40 169.48,11.69">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="1"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D7" type="priority" x="388.74" y="49.24" incLanes="D1D7_0 D1D7_1 D6D7_0 D6D7_1 C7D7_0 C7D7_1 :D7_w1_0 :D7_w2_0 :D7_w0_0" intLanes=":D7_6_0 :D7_7_0 :D7_2_0 :D7_8_0 :D7_4_0 :D7_5_0 :D7_c0_0 :D7_c1_0 :D7_c2_0" shape="388.13,61.80 398.94,56.59 396.71,52.67 394.07,49.27 391.01,46.40 387.52,44.05 383.62,42.23 379.30,40.93 376.63,52.63 377.34,52.95 377.50,53.17 377.52,53.45 377.41,53.77 377.16,54.14 386.54,61.62 387.13,61.12 387.41,61.08 387.66,61.18 387.90,61.42">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="1"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>

    <junction id=":B1_6_0" type="internal" x="316.02" y="245.55" incLanes=":B1_2_0" intLanes=":B1_5_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_7_0" type="internal" x="311.85" y="248.61" incLanes=":B1_4_0" intLanes=":B1_1_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_8_0" type="internal" x="312.59" y="250.01" incLanes=":B1_5_0 B7B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_c0_0 :B1_c2_0"/>
    <junction id=":B2_6_0" type="internal" x="285.92" y="314.15" incLanes=":B2_2_0" intLanes=":B2_5_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_7_0" type="internal" x="280.93" y="312.79" incLanes=":B2_4_0" intLanes=":B2_1_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_8_0" type="internal" x="280.30" y="314.24" incLanes=":B2_5_0 B1B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_c0_0 :B2_c2_0"/>
    <junction id=":B3_6_0" type="internal" x="213.53" y="333.40" incLanes=":B3_0_0" intLanes=":B3_3_0 :B3_c0_0 :B3_c2_0"/>
    <junction id=":B3_7_0" type="internal" x="211.48" y="328.65" incLanes=":B3_2_0" intLanes=":B3_5_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_8_0" type="internal" x="209.95" y="329.06" incLanes=":B3_3_0 B2B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_5_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B4_6_0" type="internal" x="153.34" y="288.79" incLanes=":B4_0_0" intLanes=":B4_3_0 :B4_c0_0 :B4_c2_0"/>
    <junction id=":B4_7_0" type="internal" x="155.78" y="284.23" incLanes=":B4_2_0" intLanes=":B4_5_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_8_0" type="internal" x="154.50" y="283.29" incLanes=":B4_3_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_5_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B5_6_0" type="internal" x="150.69" y="213.93" incLanes=":B5_0_0" intLanes=":B5_3_0 :B5_c0_0 :B5_c2_0"/>
    <junction id=":B5_7_0" type="internal" x="155.78" y="212.99" incLanes=":B5_2_0" intLanes=":B5_5_0 :B5_c0_0 :B5_c1_0"/>
    <junction id=":B5_8_0" type="internal" x="155.71" y="211.41" incLanes=":B5_3_0 B4B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_5_0 :B5_c1_0 :B5_c2_0"/>
    <junction id=":B6_6_0" type="internal" x="211.48" y="168.57" incLanes=":B6_0_0" intLanes=":B6_3_0 :B6_c0_0 :B6_c2_0"/>
    <junction id=":B6_7_0" type="internal" x="212.67" y="167.54" incLanes=":B6_1_0 B5B6_1" intLanes=":B6_3_0 :B6_4_0 :B6_5_0 :B6_c0_0 :B6_c1_0"/>
    <junction id=":B6_8_0" type="internal" x="207.57" y="165.18" incLanes=":B6_4_0" intLanes=":B6_1_0 :B6_c1_0 :B6_c2_0"/>
    <junction id=":B7_6_0" type="internal" x="280.93" y="184.42" incLanes=":B7_0_0" intLanes=":B7_3_0 :B7_c0_0 :B7_c2_0"/>
    <junction id=":B7_7_0" type="internal" x="282.48" y="184.71" incLanes=":B7_1_0 B6B7_1" intLanes=":B7_3_0 :B7_4_0 :B7_5_0 :B7_c0_0 :B7_c1_0"/>
    <junction id=":B7_8_0" type="internal" x="281.14" y="179.25" incLanes=":B7_4_0" intLanes=":B7_1_0 :B7_c1_0 :B7_c2_0"/>
    <junction id=":C1_12_0" type="internal" x="398.46" y="255.81" incLanes=":C1_0_0" intLanes=":C1_4_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_13_0" type="internal" x="401.72" y="249.55" incLanes=":C1_2_0 B1C1_1" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_14_0" type="internal" x="401.02" y="244.78" incLanes=":C1_3_0" intLanes=":C1_7_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_15_0" type="internal" x="397.90" y="255.54" incLanes=":C1_4_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_11_0 :C1_c1_0 :C1_c3_0"/>
    <junction id=":C1_16_0" type="internal" x="397.95" y="245.22" incLanes=":C1_5_0 C2C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_17_0" type="internal" x="394.29" y="243.41" incLanes=":C1_6_0" intLanes=":C1_2_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_18_0" type="internal" x="394.38" y="247.64" incLanes=":C1_8_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_19_0" type="internal" x="392.70" y="251.27" incLanes=":C1_9_0" intLanes=":C1_1_0 :C1_5_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_20_0" type="internal" x="394.75" y="243.20" incLanes=":C1_10_0" intLanes=":C1_1_0 :C1_2_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_c1_0 :C1_c3_0"/>
    <junction id=":C1_21_0" type="internal" x="395.87" y="253.39" incLanes=":C1_11_0 C7C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_12_0" type="internal" x="329.30" y="385.00" incLanes=":C2_0_0" intLanes=":C2_4_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_13_0" type="internal" x="336.23" y="383.65" incLanes=":C2_2_0 B2C2_1" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_14_0" type="internal" x="339.52" y="380.13" incLanes=":C2_3_0" intLanes=":C2_7_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_15_0" type="internal" x="329.17" y="384.39" incLanes=":C2_4_0" intLanes=":C2_0_0 :C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_11_0 :C2_c1_0 :C2_c3_0"/>
    <junction id=":C2_16_0" type="internal" x="337.27" y="378.00" incLanes=":C2_5_0 C3C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_17_0" type="internal" x="336.40" y="374.02" incLanes=":C2_6_0" intLanes=":C2_2_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_18_0" type="internal" x="333.15" y="376.71" incLanes=":C2_8_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_19_0" type="internal" x="329.27" y="377.67" incLanes=":C2_9_0" intLanes=":C2_1_0 :C2_5_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_20_0" type="internal" x="336.85" y="374.23" incLanes=":C2_10_0" intLanes=":C2_1_0 :C2_2_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_c1_0 :C2_c3_0"/>
    <junction id=":C2_21_0" type="internal" x="329.58" y="381.47" incLanes=":C2_11_0 C1C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_12_0" type="internal" x="195.37" y="416.43" incLanes=":C3_0_0" intLanes=":C3_4_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_13_0" type="internal" x="185.57" y="410.99" incLanes=":C3_1_0" intLanes=":C3_4_0 :C3_5_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c2_0"/>
    <junction id=":C3_14_0" type="internal" x="195.63" y="413.34" incLanes=":C3_2_0 C4C3_1" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_15_0" type="internal" x="198.20" y="410.18" incLanes=":C3_3_0" intLanes=":C3_7_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_16_0" type="internal" x="194.06" y="409.32" incLanes=":C3_5_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_17_0" type="internal" x="190.89" y="406.88" incLanes=":C3_6_0" intLanes=":C3_2_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_18_0" type="internal" x="198.31" y="410.67" incLanes=":C3_7_0" intLanes=":C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c2_0"/>
    <junction id=":C3_19_0" type="internal" x="188.12" y="409.49" incLanes=":C3_8_0 C2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_20_0" type="internal" x="185.19" y="411.48" incLanes=":C3_9_0" intLanes=":C3_1_0 :C3_5_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_21_0" type="internal" x="190.56" y="416.05" incLanes=":C3_11_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C4_12_0" type="internal" x="77.10" y="326.37" incLanes=":C4_0_0" intLanes=":C4_4_0 :C4_8_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C4_13_0" type="internal" x="75.24" y="315.32" incLanes=":C4_1_0" intLanes=":C4_4_0 :C4_5_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_c0_0 :C4_c2_0"/>
    <junction id=":C4_14_0" type="internal" x="79.67" y="324.64" incLanes=":C4_2_0 C5C4_1" intLanes=":C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_10_0 :C4_11_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_15_0" type="internal" x="83.75" y="324.69" incLanes=":C4_3_0" intLanes=":C4_7_0 :C4_11_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_16_0" type="internal" x="81.84" y="320.91" incLanes=":C4_5_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_17_0" type="internal" x="81.78" y="316.91" incLanes=":C4_6_0" intLanes=":C4_2_0 :C4_10_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_18_0" type="internal" x="83.44" y="325.08" incLanes=":C4_7_0" intLanes=":C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0 :C4_c0_0 :C4_c2_0"/>
    <junction id=":C4_19_0" type="internal" x="78.00" y="316.38" incLanes=":C4_8_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_20_0" type="internal" x="74.62" y="315.32" incLanes=":C4_9_0" intLanes=":C4_1_0 :C4_5_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_21_0" type="internal" x="74.39" y="322.38" incLanes=":C4_11_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_7_0 :C4_8_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C5_12_0" type="internal" x="73.78" y="177.75" incLanes=":C5_0_0" intLanes=":C5_4_0 :C5_8_0 :C5_c0_0 :C5_c3_0"/>
    <junction id=":C5_13_0" type="internal" x="81.26" y="169.41" incLanes=":C5_1_0" intLanes=":C5_4_0 :C5_5_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_11_0 :C5_c0_0 :C5_c2_0"/>
    <junction id=":C5_14_0" type="internal" x="76.73" y="178.69" incLanes=":C5_2_0 C6C5_1" intLanes=":C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_10_0 :C5_11_0 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_15_0" type="internal" x="79.24" y="181.90" incLanes=":C5_3_0" intLanes=":C5_7_0 :C5_11_0 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_16_0" type="internal" x="81.00" y="178.06" incLanes=":C5_5_0 D5C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_c1_0 :C5_c2_0"/>
    <junction id=":C5_17_0" type="internal" x="84.09" y="175.51" incLanes=":C5_6_0" intLanes=":C5_2_0 :C5_10_0 :C5_c1_0 :C5_c2_0"/>
    <junction id=":C5_18_0" type="internal" x="78.74" y="181.90" incLanes=":C5_7_0" intLanes=":C5_2_0 :C5_3_0 :C5_4_0 :C5_5_0 :C5_10_0 :C5_11_0 :C5_c0_0 :C5_c2_0"/>
    <junction id=":C5_19_0" type="internal" x="82.15" y="172.22" incLanes=":C5_8_0 C4C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_4_0 :C5_5_0 :C5_10_0 :C5_11_0 :C5_c2_0 :C5_c3_0"/>
    <junction id=":C5_20_0" type="internal" x="80.87" y="168.92" incLanes=":C5_9_0" intLanes=":C5_1_0 :C5_5_0 :C5_c2_0 :C5_c3_0"/>
    <junction id=":C5_21_0" type="internal" x="75.21" y="173.15" incLanes=":C5_11_0 B5C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_7_0 :C5_8_0 :C5_c0_0 :C5_c3_0"/>
    <junction id=":C6_12_0" type="internal" x="188.07" y="89.35" incLanes=":C6_0_0" intLanes=":C6_4_0 :C6_8_0 :C6_c0_0 :C6_c3_0"/>
    <junction id=":C6_13_0" type="internal" x="192.17" y="88.32" incLanes=":C6_2_0 D6C6_1" intLanes=":C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_10_0 :C6_11_0 :C6_c0_0 :C6_c1_0"/>
    <junction id=":C6_14_0" type="internal" x="196.08" y="89.15" incLanes=":C6_3_0" intLanes=":C6_7_0 :C6_11_0 :C6_c0_0 :C6_c1_0"/>
    <junction id=":C6_15_0" type="internal" x="187.76" y="88.95" incLanes=":C6_4_0" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_7_0 :C6_8_0 :C6_11_0 :C6_c1_0 :C6_c3_0"/>
    <junction id=":C6_16_0" type="internal" x="197.45" y="85.59" incLanes=":C6_5_0 C5C6_1" intLanes=":C6_1_0 :C6_2_0 :C6_7_0 :C6_8_0 :C6_9_0 :C6_10_0 :C6_c1_0 :C6_c2_0"/>
    <junction id=":C6_17_0" type="internal" x="199.23" y="82.53" incLanes=":C6_6_0" intLanes=":C6_2_0 :C6_10_0 :C6_c1_0 :C6_c2_0"/>
    <junction id=":C6_18_0" type="internal" x="192.40" y="80.74" incLanes=":C6_8_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_4_0 :C6_5_0 :C6_10_0 :C6_11_0 :C6_c2_0 :C6_c3_0"/>
    <junction id=":C6_19_0" type="internal" x="187.91" y="82.48" incLanes=":C6_9_0" intLanes=":C6_1_0 :C6_5_0 :C6_c2_0 :C6_c3_0"/>
    <junction id=":C6_20_0" type="internal" x="199.09" y="83.13" incLanes=":C6_10_0" intLanes=":C6_1_0 :C6_2_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_8_0 :C6_c1_0 :C6_c3_0"/>
    <junction id=":C6_21_0" type="internal" x="189.01" y="85.38" incLanes=":C6_11_0 C7C6_1" intLanes=":C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_7_0 :C6_8_0 :C6_c0_0 :C6_c3_0"/>
    <junction id=":C7_12_0" type="internal" x="333.42" y="122.87" incLanes=":C7_0_0" intLanes=":C7_4_0 :C7_8_0 :C7_c0_0 :C7_c3_0"/>
    <junction id=":C7_13_0" type="internal" x="328.39" y="116.24" incLanes=":C7_1_0" intLanes=":C7_4_0 :C7_5_0 :C7_8_0 :C7_9_0 :C7_10_0 :C7_11_0 :C7_c0_0 :C7_c2_0"/>
    <junction id=":C7_14_0" type="internal" x="337.06" y="121.72" incLanes=":C7_2_0 C6C7_1" intLanes=":C7_4_0 :C7_5_0 :C7_6_0 :C7_7_0 :C7_10_0 :C7_11_0 :C7_c0_0 :C7_c1_0"/>
    <junction id=":C7_15_0" type="internal" x="340.56" y="121.20" incLanes=":C7_3_0" intLanes=":C7_7_0 :C7_11_0 :C7_c0_0 :C7_c1_0"/>
    <junction id=":C7_16_0" type="internal" x="337.71" y="114.74" incLanes=":C7_5_0 B7C7_1" intLanes=":C7_1_0 :C7_2_0 :C7_7_0 :C7_8_0 :C7_9_0 :C7_10_0 :C7_c1_0 :C7_c2_0"/>
    <junction id=":C7_17_0" type="internal" x="333.54" y="112.32" incLanes=":C7_6_0" intLanes=":C7_2_0 :C7_10_0 :C7_c1_0 :C7_c2_0"/>
    <junction id=":C7_18_0" type="internal" x="340.01" y="121.47" incLanes=":C7_7_0" intLanes=":C7_2_0 :C7_3_0 :C7_4_0 :C7_5_0 :C7_10_0 :C7_11_0 :C7_c0_0 :C7_c2_0"/>
    <junction id=":C7_19_0" type="internal" x="331.97" y="114.99" incLanes=":C7_8_0 C1C7_1" intLanes=":C7_0_0 :C7_1_0 :C7_4_0 :C7_5_0 :C7_10_0 :C7_11_0 :C7_c2_0 :C7_c3_0"/>
    <junction id=":C7_20_0" type="internal" x="328.28" y="116.72" incLanes=":C7_9_0" intLanes=":C7_1_0 :C7_5_0 :C7_c2_0 :C7_c3_0"/>
    <junction id=":C7_21_0" type="internal" x="331.63" y="119.29" incLanes=":C7_11_0 D7C7_1" intLanes=":C7_1_0 :C7_2_0 :C7_3_0 :C7_4_0 :C7_7_0 :C7_8_0 :C7_c0_0 :C7_c3_0"/>
    <junction id=":D1_6_0" type="internal" x="482.95" y="245.22" incLanes=":D1_1_0 D2D1_1" intLanes=":D1_3_0 :D1_4_0 :D1_5_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_7_0" type="internal" x="477.70" y="251.27" incLanes=":D1_4_0" intLanes=":D1_1_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_8_0" type="internal" x="479.75" y="243.20" incLanes=":D1_5_0" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_c0_0 :D1_c2_0"/>
    <junction id=":D2_6_0" type="internal" x="390.27" y="444.45" incLanes=":D2_1_0 D3D2_1" intLanes=":D2_3_0 :D2_4_0 :D2_5_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_7_0" type="internal" x="382.26" y="444.12" incLanes=":D2_4_0" intLanes=":D2_1_0 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_8_0" type="internal" x="389.85" y="440.68" incLanes=":D2_5_0" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_c0_0 :D2_c2_0"/>
    <junction id=":D3_6_0" type="internal" x="176.71" y="496.21" incLanes=":D3_1_0 D4D3_1" intLanes=":D3_3_0 :D3_4_0 :D3_5_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_7_0" type="internal" x="171.98" y="489.75" incLanes=":D3_4_0" intLanes=":D3_1_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_8_0" type="internal" x="179.39" y="493.54" incLanes=":D3_5_0" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_c0_0 :D3_c2_0"/>
    <junction id=":D4_6_0" type="internal" x="3.09" y="361.52" incLanes=":D4_1_0 D5D4_1" intLanes=":D4_3_0 :D4_4_0 :D4_5_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_7_0" type="internal" x="5.20" y="353.79" incLanes=":D4_4_0" intLanes=":D4_1_0 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_8_0" type="internal" x="6.86" y="361.96" incLanes=":D4_5_0" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_c0_0 :D4_c2_0"/>
    <junction id=":D5_6_0" type="internal" x="0.15" y="141.81" incLanes=":D5_1_0 D6D5_1" intLanes=":D5_3_0 :D5_4_0 :D5_5_0 :D5_c0_0 :D5_c1_0"/>
    <junction id=":D5_7_0" type="internal" x="7.51" y="138.63" incLanes=":D5_4_0" intLanes=":D5_1_0 :D5_c1_0 :D5_c2_0"/>
    <junction id=":D5_8_0" type="internal" x="2.16" y="145.02" incLanes=":D5_5_0" intLanes=":D5_1_0 :D5_2_0 :D5_3_0 :D5_c0_0 :D5_c2_0"/>
    <junction id=":D6_6_0" type="internal" x="177.16" y="6.28" incLanes=":D6_2_0" intLanes=":D6_5_0 :D6_c0_0 :D6_c1_0"/>
    <junction id=":D6_7_0" type="internal" x="168.84" y="6.08" incLanes=":D6_3_0" intLanes=":D6_0_0 :D6_1_0 :D6_5_0 :D6_c1_0 :D6_c2_0"/>
    <junction id=":D6_8_0" type="internal" x="170.09" y="2.51" incLanes=":D6_5_0 D7D6_1" intLanes=":D6_1_0 :D6_2_0 :D6_3_0 :D6_c0_0 :D6_c2_0"/>
    <junction id=":D7_6_0" type="internal" x="386.42" y="56.41" incLanes=":D7_0_0" intLanes=":D7_3_0 :D7_c0_0 :D7_c2_0"/>
    <junction id=":D7_7_0" type="internal" x="381.39" y="49.78" incLanes=":D7_1_0" intLanes=":D7_3_0 :D7_4_0 :D7_5_0 :D7_c0_0 :D7_c1_0"/>
    <junction id=":D7_8_0" type="internal" x="384.97" y="48.53" incLanes=":D7_3_0 D1D7_1" intLanes=":D7_0_0 :D7_1_0 :D7_5_0 :D7_c1_0 :D7_c2_0"/>

    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_2_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B1B7" to="B7B6" fromLane="1" toLane="1" via=":B7_0_0" dir="r" state="m"/>
    <connection from="B1B7" to="B7C7" fromLane="1" toLane="1" via=":B7_1_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C7" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2B1" to="B1B7" fromLane="1" toLane="1" via=":B1_4_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_5_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_0_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_4_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_5_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_0_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_2_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="1" toLane="1" via=":B5_0_0" dir="r" state="m"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_1_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_5_0" tl="C4" linkIndex="5" dir="l" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_2_0" dir="r" state="m"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" dir="l" state="m"/>
    <connection from="B5B6" to="B6C6" fromLane="1" toLane="1" via=":B6_4_0" dir="r" state="m"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1" via=":B6_5_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="r" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_4_0" tl="C5" linkIndex="4" dir="s" state="o"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_5_0" tl="C5" linkIndex="5" dir="l" state="o"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_2_0" dir="r" state="m"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_3_0" dir="l" state="m"/>
    <connection from="B6B7" to="B7C7" fromLane="1" toLane="1" via=":B7_4_0" dir="r" state="m"/>
    <connection from="B6B7" to="B7B1" fromLane="1" toLane="1" via=":B7_5_0" dir="l" state="m"/>
    <connection from="B6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_1_0" tl="C6" linkIndex="1" dir="s" state="o"/>
    <connection from="B6C6" to="C6C7" fromLane="1" toLane="1" via=":C6_2_0" tl="C6" linkIndex="2" dir="l" state="o"/>
    <connection from="B7B1" to="B1C1" fromLane="1" toLane="1" via=":B1_2_0" dir="r" state="m"/>
    <connection from="B7B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B7B6" to="B6B5" fromLane="1" toLane="1" via=":B6_0_0" dir="r" state="m"/>
    <connection from="B7B6" to="B6C6" fromLane="1" toLane="1" via=":B6_1_0" dir="l" state="m"/>
    <connection from="B7C7" to="C7C6" fromLane="1" toLane="1" via=":C7_9_0" tl="C7" linkIndex="9" dir="r" state="o"/>
    <connection from="B7C7" to="C7D7" fromLane="1" toLane="1" via=":C7_10_0" tl="C7" linkIndex="10" dir="s" state="o"/>
    <connection from="B7C7" to="C7C1" fromLane="1" toLane="1" via=":C7_11_0" tl="C7" linkIndex="11" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1B7" fromLane="1" toLane="1" via=":B1_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="L" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C7" to="C7B7" fromLane="1" toLane="1" via=":C7_0_0" tl="C7" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C7" to="C7C6" fromLane="1" toLane="1" via=":C7_1_0" tl="C7" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C7" to="C7D7" fromLane="1" toLane="1" via=":C7_2_0" tl="C7" linkIndex="2" dir="l" state="o"/>
    <connection from="C1D1" to="D1D7" fromLane="1" toLane="1" via=":D1_2_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="C2C1" to="C1C7" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="R" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="L" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_2_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_5_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="R" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="L" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_2_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_3_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_4_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_5_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="R" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="1" toLane="1" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="o"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_1_0" tl="C5" linkIndex="1" dir="L" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_2_0" tl="C5" linkIndex="2" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_2_0" dir="r" state="m"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_3_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_4_0" dir="r" state="m"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_5_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="1" toLane="1" via=":C4_6_0" tl="C4" linkIndex="6" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_7_0" tl="C4" linkIndex="7" dir="R" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="1" toLane="1" via=":C6_9_0" tl="C6" linkIndex="9" dir="r" state="o"/>
    <connection from="C5C6" to="C6C7" fromLane="1" toLane="1" via=":C6_10_0" tl="C6" linkIndex="10" dir="L" state="o"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_11_0" tl="C6" linkIndex="11" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_2_0" dir="r" state="m"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_3_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6B7" fromLane="1" toLane="1" via=":B6_2_0" dir="r" state="m"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_3_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5B5" fromLane="1" toLane="1" via=":C5_6_0" tl="C5" linkIndex="6" dir="r" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="R" state="o"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_8_0" tl="C5" linkIndex="8" dir="l" state="o"/>
    <connection from="C6C7" to="C7D7" fromLane="1" toLane="1" via=":C7_6_0" tl="C7" linkIndex="6" dir="r" state="o"/>
    <connection from="C6C7" to="C7C1" fromLane="1" toLane="1" via=":C7_7_0" tl="C7" linkIndex="7" dir="L" state="o"/>
    <connection from="C6C7" to="C7B7" fromLane="1" toLane="1" via=":C7_8_0" tl="C7" linkIndex="8" dir="l" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_0_0" dir="r" state="m"/>
    <connection from="C6D6" to="D6D7" fromLane="1" toLane="1" via=":D6_1_0" dir="l" state="m"/>
    <connection from="C7B7" to="B7B1" fromLane="1" toLane="1" via=":B7_2_0" dir="r" state="m"/>
    <connection from="C7B7" to="B7B6" fromLane="1" toLane="1" via=":B7_3_0" dir="l" state="m"/>
    <connection from="C7C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="C7C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="L" state="o"/>
    <connection from="C7C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="C7C6" to="C6B6" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="r" state="o"/>
    <connection from="C7C6" to="C6C5" fromLane="1" toLane="1" via=":C6_4_0" tl="C6" linkIndex="4" dir="R" state="o"/>
    <connection from="C7C6" to="C6D6" fromLane="1" toLane="1" via=":C6_5_0" tl="C6" linkIndex="5" dir="l" state="o"/>
    <connection from="C7D7" to="D7D6" fromLane="1" toLane="1" via=":D7_4_0" dir="r" state="m"/>
    <connection from="C7D7" to="D7D1" fromLane="1" toLane="1" via=":D7_5_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="D1C1" to="C1C7" fromLane="1" toLane="1" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_0_0" dir="L" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_1_0" dir="l" state="m"/>
    <connection from="D1D7" to="D7C7" fromLane="1" toLane="1" via=":D7_0_0" dir="r" state="m"/>
    <connection from="D1D7" to="D7D6" fromLane="1" toLane="1" via=":D7_1_0" dir="R" state="M"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_4_0" dir="r" state="m"/>
    <connection from="D2D1" to="D1D7" fromLane="1" toLane="1" via=":D1_5_0" dir="R" state="M"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_0_0" dir="L" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_1_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_4_0" dir="r" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_5_0" dir="R" state="M"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_0_0" dir="L" state="M"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_1_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_10_0" tl="C4" linkIndex="10" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="1" via=":D3_4_0" dir="r" state="m"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_5_0" dir="R" state="M"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_0_0" dir="L" state="M"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_1_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_9_0" tl="C5" linkIndex="9" dir="r" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_10_0" tl="C5" linkIndex="10" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="1" toLane="1" via=":D4_4_0" dir="r" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_5_0" dir="R" state="M"/>
    <connection from="D5D6" to="D6D7" fromLane="1" toLane="1" via=":D6_4_0" dir="L" state="M"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_5_0" dir="l" state="m"/>
    <connection from="D6C6" to="C6C7" fromLane="1" toLane="1" via=":C6_6_0" tl="C6" linkIndex="6" dir="r" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_7_0" tl="C6" linkIndex="7" dir="s" state="o"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_8_0" tl="C6" linkIndex="8" dir="l" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="1" toLane="1" via=":D5_4_0" dir="r" state="m"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_5_0" dir="R" state="M"/>
    <connection from="D6D7" to="D7D1" fromLane="1" toLane="1" via=":D7_2_0" dir="L" state="M"/>
    <connection from="D6D7" to="D7C7" fromLane="1" toLane="1" via=":D7_3_0" dir="l" state="m"/>
    <connection from="D7C7" to="C7C1" fromLane="1" toLane="1" via=":C7_3_0" tl="C7" linkIndex="3" dir="r" state="o"/>
    <connection from="D7C7" to="C7B7" fromLane="1" toLane="1" via=":C7_4_0" tl="C7" linkIndex="4" dir="s" state="o"/>
    <connection from="D7C7" to="C7C6" fromLane="1" toLane="1" via=":C7_5_0" tl="C7" linkIndex="5" dir="l" state="o"/>
    <connection from="D7D1" to="D1D2" fromLane="1" toLane="1" via=":D1_0_0" dir="L" state="M"/>
    <connection from="D7D1" to="D1C1" fromLane="1" toLane="1" via=":D1_1_0" dir="l" state="m"/>
    <connection from="D7D6" to="D6C6" fromLane="1" toLane="1" via=":D6_2_0" dir="r" state="m"/>
    <connection from="D7D6" to="D6D5" fromLane="1" toLane="1" via=":D6_3_0" dir="R" state="M"/>

    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" via=":B1_6_0" dir="r" state="m"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B7" fromLane="0" toLane="1" via=":B1_7_0" dir="r" state="m"/>
    <connection from=":B1_7" to="B1B7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="1" via=":B2_6_0" dir="r" state="m"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="1" via=":B2_7_0" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="1" via=":B3_6_0" dir="r" state="m"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="1" via=":B3_7_0" dir="r" state="m"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_8_0" dir="l" state="m"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="1" via=":B4_6_0" dir="r" state="m"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="1" via=":B4_7_0" dir="r" state="m"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5C5" fromLane="0" toLane="1" via=":B5_6_0" dir="r" state="m"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_1" to="B5B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_2" to="B5B4" fromLane="0" toLane="1" via=":B5_7_0" dir="r" state="m"/>
    <connection from=":B5_7" to="B5B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="1" via=":B5_8_0" dir="l" state="m"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B5_4" to="B5B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_0" to="B6B5" fromLane="0" toLane="1" via=":B6_6_0" dir="r" state="m"/>
    <connection from=":B6_6" to="B6B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_1" to="B6C6" fromLane="0" toLane="1" via=":B6_7_0" dir="l" state="m"/>
    <connection from=":B6_7" to="B6C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B6_2" to="B6B7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_3" to="B6B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_4" to="B6C6" fromLane="0" toLane="1" via=":B6_8_0" dir="r" state="m"/>
    <connection from=":B6_8" to="B6C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_5" to="B6B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_0" to="B7B6" fromLane="0" toLane="1" via=":B7_6_0" dir="r" state="m"/>
    <connection from=":B7_6" to="B7B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B7_1" to="B7C7" fromLane="0" toLane="1" via=":B7_7_0" dir="l" state="m"/>
    <connection from=":B7_7" to="B7C7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B7_2" to="B7B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B7_3" to="B7B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_4" to="B7C7" fromLane="0" toLane="1" via=":B7_8_0" dir="r" state="m"/>
    <connection from=":B7_8" to="B7C7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B7_5" to="B7B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="1" via=":C1_12_0" dir="r" state="m"/>
    <connection from=":C1_12" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C7" fromLane="0" toLane="1" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_14_0" dir="r" state="m"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_15_0" dir="L" state="m"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_6" to="C1C7" fromLane="0" toLane="1" via=":C1_17_0" dir="r" state="m"/>
    <connection from=":C1_17" to="C1C7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_7" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="1" via=":C1_19_0" dir="r" state="m"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_10" to="C1C7" fromLane="0" toLane="1" via=":C1_20_0" dir="R" state="m"/>
    <connection from=":C1_20" to="C1C7" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C1_11" to="C1D1" fromLane="0" toLane="1" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="1" via=":C2_12_0" dir="r" state="m"/>
    <connection from=":C2_12" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="1" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_14_0" dir="r" state="m"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_15_0" dir="L" state="m"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="r" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_7" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C3" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_9" to="C2B2" fromLane="0" toLane="1" via=":C2_19_0" dir="r" state="m"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_10" to="C2C1" fromLane="0" toLane="1" via=":C2_20_0" dir="R" state="m"/>
    <connection from=":C2_20" to="C2C1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C2_11" to="C2D2" fromLane="0" toLane="1" via=":C2_21_0" dir="l" state="m"/>
    <connection from=":C2_21" to="C2D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="1" via=":C3_12_0" dir="r" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" via=":C3_13_0" dir="L" state="m"/>
    <connection from=":C3_13" to="C3C4" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="1" via=":C3_15_0" dir="r" state="m"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="1" via=":C3_17_0" dir="r" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" via=":C3_18_0" dir="R" state="m"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="1" via=":C3_20_0" dir="r" state="m"/>
    <connection from=":C3_20" to="C3C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_10" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C2" fromLane="0" toLane="1" via=":C3_21_0" dir="l" state="m"/>
    <connection from=":C3_21" to="C3C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="1" via=":C4_12_0" dir="r" state="m"/>
    <connection from=":C4_12" to="C4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" via=":C4_13_0" dir="L" state="m"/>
    <connection from=":C4_13" to="C4C5" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_14_0" dir="l" state="m"/>
    <connection from=":C4_14" to="C4B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="1" via=":C4_15_0" dir="r" state="m"/>
    <connection from=":C4_15" to="C4C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C5" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="1" via=":C4_17_0" dir="r" state="m"/>
    <connection from=":C4_17" to="C4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" via=":C4_18_0" dir="R" state="m"/>
    <connection from=":C4_18" to="C4C3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4D4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="1" via=":C4_20_0" dir="r" state="m"/>
    <connection from=":C4_20" to="C4C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_10" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_11" to="C4C3" fromLane="0" toLane="1" via=":C4_21_0" dir="l" state="m"/>
    <connection from=":C4_21" to="C4C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_0" to="C5D5" fromLane="0" toLane="1" via=":C5_12_0" dir="r" state="m"/>
    <connection from=":C5_12" to="C5D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_1" to="C5C6" fromLane="0" toLane="1" via=":C5_13_0" dir="L" state="m"/>
    <connection from=":C5_13" to="C5C6" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C5_2" to="C5B5" fromLane="0" toLane="1" via=":C5_14_0" dir="l" state="m"/>
    <connection from=":C5_14" to="C5B5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_3" to="C5C4" fromLane="0" toLane="1" via=":C5_15_0" dir="r" state="m"/>
    <connection from=":C5_15" to="C5C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_4" to="C5D5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_5" to="C5C6" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_6" to="C5B5" fromLane="0" toLane="1" via=":C5_17_0" dir="r" state="m"/>
    <connection from=":C5_17" to="C5B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_7" to="C5C4" fromLane="0" toLane="1" via=":C5_18_0" dir="R" state="m"/>
    <connection from=":C5_18" to="C5C4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C5_8" to="C5D5" fromLane="0" toLane="1" via=":C5_19_0" dir="l" state="m"/>
    <connection from=":C5_19" to="C5D5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_9" to="C5C6" fromLane="0" toLane="1" via=":C5_20_0" dir="r" state="m"/>
    <connection from=":C5_20" to="C5C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_10" to="C5B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C4" fromLane="0" toLane="1" via=":C5_21_0" dir="l" state="m"/>
    <connection from=":C5_21" to="C5C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_0" to="C6C5" fromLane="0" toLane="1" via=":C6_12_0" dir="r" state="m"/>
    <connection from=":C6_12" to="C6C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_1" to="C6D6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_2" to="C6C7" fromLane="0" toLane="1" via=":C6_13_0" dir="l" state="m"/>
    <connection from=":C6_13" to="C6C7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_3" to="C6B6" fromLane="0" toLane="1" via=":C6_14_0" dir="r" state="m"/>
    <connection from=":C6_14" to="C6B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_4" to="C6C5" fromLane="0" toLane="1" via=":C6_15_0" dir="R" state="m"/>
    <connection from=":C6_15" to="C6C5" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C6_5" to="C6D6" fromLane="0" toLane="1" via=":C6_16_0" dir="l" state="m"/>
    <connection from=":C6_16" to="C6D6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_6" to="C6C7" fromLane="0" toLane="1" via=":C6_17_0" dir="r" state="m"/>
    <connection from=":C6_17" to="C6C7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_7" to="C6B6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_8" to="C6C5" fromLane="0" toLane="1" via=":C6_18_0" dir="l" state="m"/>
    <connection from=":C6_18" to="C6C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_9" to="C6D6" fromLane="0" toLane="1" via=":C6_19_0" dir="r" state="m"/>
    <connection from=":C6_19" to="C6D6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_10" to="C6C7" fromLane="0" toLane="1" via=":C6_20_0" dir="L" state="m"/>
    <connection from=":C6_20" to="C6C7" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C6_11" to="C6B6" fromLane="0" toLane="1" via=":C6_21_0" dir="l" state="m"/>
    <connection from=":C6_21" to="C6B6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="1" via=":C7_12_0" dir="r" state="m"/>
    <connection from=":C7_12" to="C7B7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C7_1" to="C7C6" fromLane="0" toLane="1" via=":C7_13_0" dir="R" state="m"/>
    <connection from=":C7_13" to="C7C6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C7_2" to="C7D7" fromLane="0" toLane="1" via=":C7_14_0" dir="l" state="m"/>
    <connection from=":C7_14" to="C7D7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C7_3" to="C7C1" fromLane="0" toLane="1" via=":C7_15_0" dir="r" state="m"/>
    <connection from=":C7_15" to="C7C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C7_4" to="C7B7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C7_5" to="C7C6" fromLane="0" toLane="1" via=":C7_16_0" dir="l" state="m"/>
    <connection from=":C7_16" to="C7C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C7_6" to="C7D7" fromLane="0" toLane="1" via=":C7_17_0" dir="r" state="m"/>
    <connection from=":C7_17" to="C7D7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C7_7" to="C7C1" fromLane="0" toLane="1" via=":C7_18_0" dir="L" state="m"/>
    <connection from=":C7_18" to="C7C1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C7_8" to="C7B7" fromLane="0" toLane="1" via=":C7_19_0" dir="l" state="m"/>
    <connection from=":C7_19" to="C7B7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C7_9" to="C7C6" fromLane="0" toLane="1" via=":C7_20_0" dir="r" state="m"/>
    <connection from=":C7_20" to="C7C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C7_10" to="C7D7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C7_11" to="C7C1" fromLane="0" toLane="1" via=":C7_21_0" dir="l" state="m"/>
    <connection from=":C7_21" to="C7C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="1" via=":D1_6_0" dir="l" state="m"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_2" to="D1D7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" via=":D1_7_0" dir="r" state="m"/>
    <connection from=":D1_7" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_5" to="D1D7" fromLane="0" toLane="1" via=":D1_8_0" dir="R" state="m"/>
    <connection from=":D1_8" to="D1D7" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="1" via=":D2_6_0" dir="l" state="m"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_2" to="D2D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="1" via=":D2_7_0" dir="r" state="m"/>
    <connection from=":D2_7" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="1" via=":D2_8_0" dir="R" state="m"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D3_1" to="D3C3" fromLane="0" toLane="1" via=":D3_6_0" dir="l" state="m"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="1" via=":D3_7_0" dir="r" state="m"/>
    <connection from=":D3_7" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="1" via=":D3_8_0" dir="R" state="m"/>
    <connection from=":D3_8" to="D3D2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D4_0" to="D4D5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D4_1" to="D4C4" fromLane="0" toLane="1" via=":D4_6_0" dir="l" state="m"/>
    <connection from=":D4_6" to="D4C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_2" to="D4D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_3" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4C4" fromLane="0" toLane="1" via=":D4_7_0" dir="r" state="m"/>
    <connection from=":D4_7" to="D4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_5" to="D4D3" fromLane="0" toLane="1" via=":D4_8_0" dir="R" state="m"/>
    <connection from=":D4_8" to="D4D3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D5_0" to="D5D6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D5_1" to="D5C5" fromLane="0" toLane="1" via=":D5_6_0" dir="l" state="m"/>
    <connection from=":D5_6" to="D5C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D5_2" to="D5D4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="1" via=":D5_7_0" dir="r" state="m"/>
    <connection from=":D5_7" to="D5C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D5_5" to="D5D4" fromLane="0" toLane="1" via=":D5_8_0" dir="R" state="m"/>
    <connection from=":D5_8" to="D5D4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D6_0" to="D6D5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_2" to="D6C6" fromLane="0" toLane="1" via=":D6_6_0" dir="r" state="m"/>
    <connection from=":D6_6" to="D6C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D6_3" to="D6D5" fromLane="0" toLane="1" via=":D6_7_0" dir="R" state="m"/>
    <connection from=":D6_7" to="D6D5" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D6_4" to="D6D7" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="1" via=":D6_8_0" dir="l" state="m"/>
    <connection from=":D6_8" to="D6C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="1" via=":D7_6_0" dir="r" state="m"/>
    <connection from=":D7_6" to="D7C7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D7_1" to="D7D6" fromLane="0" toLane="1" via=":D7_7_0" dir="R" state="m"/>
    <connection from=":D7_7" to="D7D6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D7_2" to="D7D1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D7_3" to="D7C7" fromLane="0" toLane="1" via=":D7_8_0" dir="l" state="m"/>
    <connection from=":D7_8" to="D7C7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D7_4" to="D7D6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D7_5" to="D7D1" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w0" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w1" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B7B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w2" to="B1B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w0" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w1" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w0" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w2" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w0" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w2" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c0" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c1" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c2" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w0" to=":B5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B5_w0" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B5" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w1" to=":B5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B5_w1" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6B5" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w2" to=":B5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B5_w2" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5B5" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c0" to=":B6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c1" to=":B6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c2" to=":B6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w0" to=":B6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B6_w0" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B7B6" to=":B6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w1" to=":B6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B6_w1" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6B6" to=":B6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w2" to=":B6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B6_w2" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5B6" to=":B6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_c0" to=":B7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_c1" to=":B7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_c2" to=":B7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_w0" to=":B7_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B7_w0" to="B7B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B7" to=":B7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_w1" to=":B7_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B7_w1" to="B7B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C7B7" to=":B7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_w2" to=":B7_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B7_w2" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6B7" to=":B7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="15" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="12" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C7C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="13" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="14" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="15" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="12" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="13" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="14" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" tl="C3" linkIndex="15" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="12" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="13" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="14" dir="s" state="M"/>
    <connection from=":C3_w3" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c0" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c1" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c2" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c3" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w0" to=":C4_c3" fromLane="0" toLane="0" tl="C4" linkIndex="15" dir="s" state="M"/>
    <connection from=":C4_w0" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" tl="C4" linkIndex="12" dir="s" state="M"/>
    <connection from=":C4_w1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" tl="C4" linkIndex="13" dir="s" state="M"/>
    <connection from=":C4_w2" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w3" to=":C4_c2" fromLane="0" toLane="0" tl="C4" linkIndex="14" dir="s" state="M"/>
    <connection from=":C4_w3" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4C4" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c0" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c1" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c2" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c3" to=":C5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w0" to=":C5_c3" fromLane="0" toLane="0" tl="C5" linkIndex="15" dir="s" state="M"/>
    <connection from=":C5_w0" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C5" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w1" to=":C5_c0" fromLane="0" toLane="0" tl="C5" linkIndex="12" dir="s" state="M"/>
    <connection from=":C5_w1" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5C5" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w2" to=":C5_c1" fromLane="0" toLane="0" tl="C5" linkIndex="13" dir="s" state="M"/>
    <connection from=":C5_w2" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6C5" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w3" to=":C5_c2" fromLane="0" toLane="0" tl="C5" linkIndex="14" dir="s" state="M"/>
    <connection from=":C5_w3" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5C5" to=":C5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c0" to=":C6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c1" to=":C6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c2" to=":C6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c3" to=":C6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w0" to=":C6_c3" fromLane="0" toLane="0" tl="C6" linkIndex="15" dir="s" state="M"/>
    <connection from=":C6_w0" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6C6" to=":C6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w1" to=":C6_c0" fromLane="0" toLane="0" tl="C6" linkIndex="12" dir="s" state="M"/>
    <connection from=":C6_w1" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C7C6" to=":C6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w2" to=":C6_c1" fromLane="0" toLane="0" tl="C6" linkIndex="13" dir="s" state="M"/>
    <connection from=":C6_w2" to="C6C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6C6" to=":C6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w3" to=":C6_c2" fromLane="0" toLane="0" tl="C6" linkIndex="14" dir="s" state="M"/>
    <connection from=":C6_w3" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5C6" to=":C6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_c0" to=":C7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_c1" to=":C7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_c2" to=":C7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_c3" to=":C7_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_w0" to=":C7_c3" fromLane="0" toLane="0" tl="C7" linkIndex="15" dir="s" state="M"/>
    <connection from=":C7_w0" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C7" to=":C7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_w1" to=":C7_c0" fromLane="0" toLane="0" tl="C7" linkIndex="12" dir="s" state="M"/>
    <connection from=":C7_w1" to="C7C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D7C7" to=":C7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_w2" to=":C7_c1" fromLane="0" toLane="0" tl="C7" linkIndex="13" dir="s" state="M"/>
    <connection from=":C7_w2" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6C7" to=":C7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_w3" to=":C7_c2" fromLane="0" toLane="0" tl="C7" linkIndex="14" dir="s" state="M"/>
    <connection from=":C7_w3" to="C7C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B7C7" to=":C7_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w0" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D7D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w1" to="D1D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w2" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w0" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w2" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w0" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w2" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c0" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c1" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c2" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w0" to=":D4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D4_w0" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D4" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w1" to=":D4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D4_w1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4D4" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w2" to=":D4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D4_w2" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5D4" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c0" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c1" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c2" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w0" to=":D5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D5_w0" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D5" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w1" to=":D5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D5_w1" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5D5" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w2" to=":D5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D5_w2" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6D5" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c0" to=":D6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c1" to=":D6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c2" to=":D6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w0" to=":D6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D6_w0" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6D6" to=":D6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w1" to=":D6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D6_w1" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D7D6" to=":D6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w2" to=":D6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D6_w2" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5D6" to=":D6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_c0" to=":D7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_c1" to=":D7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_c2" to=":D7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_w0" to=":D7_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D7_w0" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D7" to=":D7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_w1" to=":D7_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D7_w1" to="D7D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6D7" to=":D7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_w2" to=":D7_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D7_w2" to="D7D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C7D7" to=":D7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
