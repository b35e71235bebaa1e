<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T04:40:53.038298+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/highway_town/town.nod.xml"/>
        <edge-files value="src/highway_town/town.edg.xml"/>
        <connection-files value="src/highway_town/town.con.xml"/>
    </input>

    <output>
        <output-file value="highway_town.net.xml"/>
    </output>

    <building_defaults>
        <default.lanewidth value="3.5"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,220.00" convBoundary="0.00,0.00,800.00,440.00" origBoundary="0.00,-220.00,800.00,220.00" projParameter="!"/>

    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="22.23" length="0.40" width="3.50" shape="100.05,208.24 100.30,208.25"/>
        <lane id=":E0_0_1" index="1" speed="22.23" length="0.40" width="3.50" shape="99.91,211.74 100.30,211.75"/>
        <lane id=":E0_0_2" index="2" speed="22.23" length="0.40" width="3.50" shape="99.77,215.24 100.30,215.25"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="27.78" length="8.24" width="3.50" shape="256.00,208.25 258.48,207.70 260.00,206.50 261.52,205.30 264.00,204.75"/>
        <lane id=":E1_0_1" index="1" speed="27.78" length="8.24" width="3.50" shape="256.00,208.25 264.00,208.25"/>
        <lane id=":E1_0_2" index="2" speed="27.78" length="8.24" width="3.50" shape="256.00,211.75 264.00,211.75"/>
        <lane id=":E1_0_3" index="3" speed="27.78" length="8.24" width="3.50" shape="256.00,215.25 264.00,215.25"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="22.23" length="2.99" width="3.50" shape="558.28,204.77 559.17,204.85 559.77,204.84 560.38,204.78 561.27,204.75"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="27.78" length="2.99" width="3.50" shape="558.28,208.25 561.27,208.25"/>
        <lane id=":E2_1_1" index="1" speed="27.78" length="2.99" width="3.50" shape="558.28,211.75 561.27,211.75"/>
        <lane id=":E2_1_2" index="2" speed="27.78" length="2.99" width="3.50" shape="558.27,215.25 561.27,215.25"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="22.23" length="7.99" width="3.50" shape="695.95,208.25 703.85,208.15"/>
        <lane id=":E3_0_1" index="1" speed="22.23" length="7.99" width="3.50" shape="695.95,211.75 703.94,211.65"/>
        <lane id=":E3_0_2" index="2" speed="22.23" length="7.99" width="3.50" shape="695.95,215.25 704.03,215.15"/>
    </edge>
    <edge id=":EN_0" function="internal">
        <lane id=":EN_0_0" index="0" speed="10.56" length="12.92" width="3.50" shape="798.25,272.50 797.71,270.84 796.10,268.73 793.41,266.18 789.65,263.18"/>
    </edge>
    <edge id=":EN_1" function="internal">
        <lane id=":EN_1_0" index="0" speed="13.89" length="17.12" width="3.50" shape="798.25,272.50 798.25,255.38"/>
    </edge>
    <edge id=":EN_2" function="internal">
        <lane id=":EN_2_0" index="0" speed="13.89" length="17.12" width="3.50" shape="801.75,255.38 801.75,272.50"/>
    </edge>
    <edge id=":EN_3" function="internal">
        <lane id=":EN_3_0" index="0" speed="7.13" length="5.24" width="3.50" shape="801.75,255.38 801.12,260.38 801.01,260.53"/>
        <lane id=":EN_3_1" index="1" speed="6.17" length="3.49" width="3.50" shape="801.75,255.38 801.26,258.56 801.06,258.75"/>
    </edge>
    <edge id=":EN_5" function="internal">
        <lane id=":EN_5_0" index="0" speed="7.13" length="11.09" width="3.50" shape="801.01,260.53 799.25,262.88 796.12,262.88 791.75,260.38"/>
        <lane id=":EN_5_1" index="1" speed="6.17" length="8.31" width="3.50" shape="801.06,258.75 799.77,259.99 797.31,259.66 793.85,257.57"/>
    </edge>
    <edge id=":ES_0" function="internal">
        <lane id=":ES_0_0" index="0" speed="13.89" length="21.93" width="3.50" shape="798.25,186.75 798.25,164.82"/>
    </edge>
    <edge id=":ES_1" function="internal">
        <lane id=":ES_1_0" index="0" speed="13.89" length="21.93" width="3.50" shape="801.75,164.82 801.75,186.75"/>
    </edge>
    <edge id=":ES_2" function="internal">
        <lane id=":ES_2_0" index="0" speed="15.28" length="19.74" width="3.50" shape="788.39,181.64 792.21,176.30 795.35,172.07 797.47,168.42 798.25,164.82"/>
    </edge>
    <edge id=":ES_3" function="internal">
        <lane id=":ES_3_0" index="0" speed="6.39" length="7.44" width="3.50" shape="794.21,185.53 797.51,181.36 799.41,180.41"/>
    </edge>
    <edge id=":ES_4" function="internal">
        <lane id=":ES_4_0" index="0" speed="6.39" length="7.59" width="3.50" shape="799.41,180.41 799.87,180.18 801.28,181.97 801.75,186.75"/>
    </edge>
    <edge id=":Ed_0" function="internal">
        <lane id=":Ed_0_0" index="0" speed="22.23" length="8.57" width="3.50" shape="323.22,204.75 325.75,204.65 327.46,204.36 329.16,203.90 331.63,203.29"/>
    </edge>
    <edge id=":Ed_1" function="internal">
        <lane id=":Ed_1_0" index="0" speed="27.78" length="3.38" width="3.50" shape="323.22,208.25 326.60,208.25"/>
        <lane id=":Ed_1_1" index="1" speed="27.78" length="3.38" width="3.50" shape="323.22,211.75 326.60,211.75"/>
        <lane id=":Ed_1_2" index="2" speed="27.78" length="3.38" width="3.50" shape="323.22,215.25 326.60,215.25"/>
    </edge>
    <edge id=":N1_0" function="internal">
        <lane id=":N1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="598.25,347.50 597.89,344.98 596.81,343.19 595.02,342.11 592.50,341.75"/>
    </edge>
    <edge id=":N1_1" function="internal">
        <lane id=":N1_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="598.25,347.50 598.83,343.45 600.56,340.56 603.45,338.83 607.50,338.25"/>
    </edge>
    <edge id=":N1_2" function="internal">
        <lane id=":N1_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="607.50,341.75 604.98,342.11 603.19,343.19 602.11,344.98 601.75,347.50"/>
    </edge>
    <edge id=":N1_3" function="internal">
        <lane id=":N1_3_0" index="0" speed="13.89" length="15.00" width="3.50" shape="607.50,341.75 592.50,341.75"/>
    </edge>
    <edge id=":N1_4" function="internal">
        <lane id=":N1_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="592.50,338.25 607.50,338.25"/>
    </edge>
    <edge id=":N1_5" function="internal">
        <lane id=":N1_5_0" index="0" speed="8.22" length="4.50" width="3.50" shape="592.50,338.25 596.55,338.83 596.90,339.04"/>
    </edge>
    <edge id=":N1_6" function="internal">
        <lane id=":N1_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="596.90,339.04 599.44,340.56 601.17,343.45 601.75,347.50"/>
    </edge>
    <edge id=":N2_0" function="internal">
        <lane id=":N2_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="178.25,347.50 177.89,344.98 176.81,343.19 175.02,342.11 172.50,341.75"/>
    </edge>
    <edge id=":N2_1" function="internal">
        <lane id=":N2_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="178.25,347.50 178.83,343.45 180.56,340.56 183.45,338.83 187.50,338.25"/>
    </edge>
    <edge id=":N2_2" function="internal">
        <lane id=":N2_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="187.50,341.75 184.98,342.11 183.19,343.19 182.11,344.98 181.75,347.50"/>
    </edge>
    <edge id=":N2_3" function="internal">
        <lane id=":N2_3_0" index="0" speed="13.89" length="15.00" width="3.50" shape="187.50,341.75 172.50,341.75"/>
    </edge>
    <edge id=":N2_4" function="internal">
        <lane id=":N2_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="172.50,338.25 187.50,338.25"/>
    </edge>
    <edge id=":N2_5" function="internal">
        <lane id=":N2_5_0" index="0" speed="8.22" length="4.50" width="3.50" shape="172.50,338.25 176.55,338.83 176.90,339.04"/>
    </edge>
    <edge id=":N2_6" function="internal">
        <lane id=":N2_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="176.90,339.04 179.44,340.56 181.17,343.45 181.75,347.50"/>
    </edge>
    <edge id=":NEc_0" function="internal">
        <lane id=":NEc_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="801.75,336.50 801.42,338.80 800.44,340.44 798.80,341.42 796.50,341.75"/>
    </edge>
    <edge id=":NEc_1" function="internal">
        <lane id=":NEc_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="796.50,338.25 797.27,338.14 797.81,337.81 798.14,337.27 798.25,336.50"/>
    </edge>
    <edge id=":NWc_0" function="internal">
        <lane id=":NWc_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="3.50,341.75 1.20,341.42 -0.44,340.44 -1.42,338.80 -1.75,336.50"/>
    </edge>
    <edge id=":NWc_1" function="internal">
        <lane id=":NWc_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="1.75,336.50 1.86,337.27 2.19,337.81 2.73,338.14 3.50,338.25"/>
    </edge>
    <edge id=":Noff_0" function="internal">
        <lane id=":Noff_0_0" index="0" speed="13.89" length="11.51" width="3.50" shape="407.71,341.75 396.20,341.75"/>
    </edge>
    <edge id=":Noff_1" function="internal">
        <lane id=":Noff_1_0" index="0" speed="6.50" length="9.29" width="3.50" shape="402.19,332.41 402.41,334.96 403.40,336.79 405.17,337.88 407.71,338.25"/>
    </edge>
    <edge id=":Noff_2" function="internal">
        <lane id=":Noff_2_0" index="0" speed="7.67" length="12.28" width="3.50" shape="402.19,332.41 401.61,336.49 400.42,339.41 398.62,341.17 396.20,341.75"/>
    </edge>
    <edge id=":Noff_3" function="internal">
        <lane id=":Noff_3_0" index="0" speed="13.89" length="11.51" width="3.50" shape="396.20,338.25 407.71,338.25"/>
    </edge>
    <edge id=":Non_0" function="internal">
        <lane id=":Non_0_0" index="0" speed="13.89" length="11.51" width="3.50" shape="333.70,341.75 322.19,341.75"/>
    </edge>
    <edge id=":Non_1" function="internal">
        <lane id=":Non_1_0" index="0" speed="7.76" length="2.70" width="3.50" shape="333.70,341.75 331.33,341.16 331.14,340.99"/>
    </edge>
    <edge id=":Non_4" function="internal">
        <lane id=":Non_4_0" index="0" speed="7.76" length="9.62" width="3.50" shape="331.14,340.99 329.52,339.40 328.27,336.47 327.59,332.37"/>
    </edge>
    <edge id=":Non_2" function="internal">
        <lane id=":Non_2_0" index="0" speed="6.44" length="9.30" width="3.50" shape="322.19,338.25 324.74,337.88 326.49,336.78 327.44,334.94 327.59,332.37"/>
    </edge>
    <edge id=":Non_3" function="internal">
        <lane id=":Non_3_0" index="0" speed="13.89" length="11.51" width="3.50" shape="322.19,338.25 333.70,338.25"/>
    </edge>
    <edge id=":S1_0" function="internal">
        <lane id=":S1_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="207.50,101.75 192.50,101.75"/>
    </edge>
    <edge id=":S1_1" function="internal">
        <lane id=":S1_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="207.50,101.75 203.45,101.17 203.10,100.96"/>
    </edge>
    <edge id=":S1_6" function="internal">
        <lane id=":S1_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="203.10,100.96 200.56,99.44 198.83,96.55 198.25,92.50"/>
    </edge>
    <edge id=":S1_2" function="internal">
        <lane id=":S1_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="201.75,92.50 202.11,95.02 203.19,96.81 204.98,97.89 207.50,98.25"/>
    </edge>
    <edge id=":S1_3" function="internal">
        <lane id=":S1_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="201.75,92.50 201.17,96.55 199.44,99.44 196.55,101.17 192.50,101.75"/>
    </edge>
    <edge id=":S1_4" function="internal">
        <lane id=":S1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="192.50,98.25 195.02,97.89 196.81,96.81 197.89,95.02 198.25,92.50"/>
    </edge>
    <edge id=":S1_5" function="internal">
        <lane id=":S1_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="192.50,98.25 207.50,98.25"/>
    </edge>
    <edge id=":S2_0" function="internal">
        <lane id=":S2_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="627.50,101.75 612.50,101.75"/>
    </edge>
    <edge id=":S2_1" function="internal">
        <lane id=":S2_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="627.50,101.75 623.45,101.17 623.10,100.96"/>
    </edge>
    <edge id=":S2_6" function="internal">
        <lane id=":S2_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="623.10,100.96 620.56,99.44 618.83,96.55 618.25,92.50"/>
    </edge>
    <edge id=":S2_2" function="internal">
        <lane id=":S2_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="621.75,92.50 622.11,95.02 623.19,96.81 624.98,97.89 627.50,98.25"/>
    </edge>
    <edge id=":S2_3" function="internal">
        <lane id=":S2_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="621.75,92.50 621.17,96.55 619.44,99.44 616.55,101.17 612.50,101.75"/>
    </edge>
    <edge id=":S2_4" function="internal">
        <lane id=":S2_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="612.50,98.25 615.02,97.89 616.81,96.81 617.89,95.02 618.25,92.50"/>
    </edge>
    <edge id=":S2_5" function="internal">
        <lane id=":S2_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="612.50,98.25 627.50,98.25"/>
    </edge>
    <edge id=":SEc_0" function="internal">
        <lane id=":SEc_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="798.25,103.50 798.14,102.73 797.81,102.19 797.27,101.86 796.50,101.75"/>
    </edge>
    <edge id=":SEc_1" function="internal">
        <lane id=":SEc_1_0" index="0" speed="6.36" length="8.47" width="3.50" shape="796.50,98.25 798.80,98.58 800.44,99.56 801.42,101.20 801.75,103.50"/>
    </edge>
    <edge id=":SWc_0" function="internal">
        <lane id=":SWc_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="-1.75,103.50 -1.42,101.20 -0.44,99.56 1.20,98.58 3.50,98.25"/>
    </edge>
    <edge id=":SWc_1" function="internal">
        <lane id=":SWc_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="3.50,101.75 2.73,101.86 2.19,102.19 1.86,102.73 1.75,103.50"/>
    </edge>
    <edge id=":Soff_0" function="internal">
        <lane id=":Soff_0_0" index="0" speed="13.89" length="11.51" width="3.50" shape="403.80,101.75 392.29,101.75"/>
    </edge>
    <edge id=":Soff_1" function="internal">
        <lane id=":Soff_1_0" index="0" speed="13.89" length="11.51" width="3.50" shape="392.29,98.25 403.80,98.25"/>
    </edge>
    <edge id=":Soff_2" function="internal">
        <lane id=":Soff_2_0" index="0" speed="6.50" length="9.29" width="3.50" shape="397.81,107.59 397.59,105.04 396.60,103.21 394.83,102.12 392.29,101.75"/>
    </edge>
    <edge id=":Soff_3" function="internal">
        <lane id=":Soff_3_0" index="0" speed="7.67" length="12.28" width="3.50" shape="397.81,107.59 398.39,103.51 399.58,100.59 401.38,98.83 403.80,98.25"/>
    </edge>
    <edge id=":Son_0" function="internal">
        <lane id=":Son_0_0" index="0" speed="6.44" length="9.30" width="3.50" shape="477.81,101.75 475.26,102.12 473.51,103.22 472.56,105.06 472.41,107.63"/>
    </edge>
    <edge id=":Son_1" function="internal">
        <lane id=":Son_1_0" index="0" speed="13.89" length="11.51" width="3.50" shape="477.81,101.75 466.30,101.75"/>
    </edge>
    <edge id=":Son_2" function="internal">
        <lane id=":Son_2_0" index="0" speed="13.89" length="11.51" width="3.50" shape="466.30,98.25 477.81,98.25"/>
    </edge>
    <edge id=":Son_3" function="internal">
        <lane id=":Son_3_0" index="0" speed="7.76" length="2.70" width="3.50" shape="466.30,98.25 468.67,98.84 468.86,99.01"/>
    </edge>
    <edge id=":Son_4" function="internal">
        <lane id=":Son_4_0" index="0" speed="7.76" length="9.62" width="3.50" shape="468.86,99.01 470.48,100.60 471.73,103.53 472.41,107.63"/>
    </edge>
    <edge id=":W0_0" function="internal">
        <lane id=":W0_0_0" index="0" speed="22.23" length="0.40" width="3.50" shape="699.95,231.76 699.70,231.75"/>
        <lane id=":W0_0_1" index="1" speed="22.23" length="0.40" width="3.50" shape="700.09,228.26 699.70,228.25"/>
        <lane id=":W0_0_2" index="2" speed="22.23" length="0.40" width="3.50" shape="700.23,224.76 699.70,224.75"/>
    </edge>
    <edge id=":W1_0" function="internal">
        <lane id=":W1_0_0" index="0" speed="27.78" length="8.24" width="3.50" shape="544.00,231.75 541.52,232.30 540.00,233.50 538.48,234.70 536.00,235.25"/>
        <lane id=":W1_0_1" index="1" speed="27.78" length="8.24" width="3.50" shape="544.00,231.75 536.00,231.75"/>
        <lane id=":W1_0_2" index="2" speed="27.78" length="8.24" width="3.50" shape="544.00,228.25 536.00,228.25"/>
        <lane id=":W1_0_3" index="3" speed="27.78" length="8.24" width="3.50" shape="544.00,224.75 536.00,224.75"/>
    </edge>
    <edge id=":W2_0" function="internal">
        <lane id=":W2_0_0" index="0" speed="22.23" length="2.99" width="3.50" shape="241.72,235.23 240.83,235.15 240.23,235.16 239.62,235.22 238.73,235.25"/>
    </edge>
    <edge id=":W2_1" function="internal">
        <lane id=":W2_1_0" index="0" speed="27.78" length="2.99" width="3.50" shape="241.72,231.75 238.73,231.75"/>
        <lane id=":W2_1_1" index="1" speed="27.78" length="2.99" width="3.50" shape="241.72,228.25 238.73,228.25"/>
        <lane id=":W2_1_2" index="2" speed="27.78" length="2.99" width="3.50" shape="241.73,224.75 238.73,224.75"/>
    </edge>
    <edge id=":W3_0" function="internal">
        <lane id=":W3_0_0" index="0" speed="22.23" length="7.99" width="3.50" shape="104.05,231.75 96.15,231.85"/>
        <lane id=":W3_0_1" index="1" speed="22.23" length="7.99" width="3.50" shape="104.05,228.25 96.06,228.35"/>
        <lane id=":W3_0_2" index="2" speed="22.23" length="7.99" width="3.50" shape="104.05,224.75 95.97,224.85"/>
    </edge>
    <edge id=":WN_0" function="internal">
        <lane id=":WN_0_0" index="0" speed="13.89" length="21.93" width="3.50" shape="-1.75,275.18 -1.75,253.25"/>
    </edge>
    <edge id=":WN_1" function="internal">
        <lane id=":WN_1_0" index="0" speed="15.28" length="19.74" width="3.50" shape="11.61,258.36 7.79,263.70 4.65,267.93 2.53,271.58 1.75,275.18"/>
    </edge>
    <edge id=":WN_2" function="internal">
        <lane id=":WN_2_0" index="0" speed="6.39" length="7.44" width="3.50" shape="5.79,254.47 2.49,258.64 0.59,259.59"/>
    </edge>
    <edge id=":WN_4" function="internal">
        <lane id=":WN_4_0" index="0" speed="6.39" length="7.59" width="3.50" shape="0.59,259.59 0.13,259.82 -1.28,258.03 -1.75,253.25"/>
    </edge>
    <edge id=":WN_3" function="internal">
        <lane id=":WN_3_0" index="0" speed="13.89" length="21.93" width="3.50" shape="1.75,253.25 1.75,275.18"/>
    </edge>
    <edge id=":WS_0" function="internal">
        <lane id=":WS_0_0" index="0" speed="13.89" length="17.12" width="3.50" shape="-1.75,184.62 -1.75,167.50"/>
    </edge>
    <edge id=":WS_1" function="internal">
        <lane id=":WS_1_0" index="0" speed="7.13" length="5.24" width="3.50" shape="-1.75,184.62 -1.13,179.62 -1.01,179.47"/>
        <lane id=":WS_1_1" index="1" speed="6.17" length="3.49" width="3.50" shape="-1.75,184.62 -1.26,181.44 -1.06,181.25"/>
    </edge>
    <edge id=":WS_5" function="internal">
        <lane id=":WS_5_0" index="0" speed="7.13" length="11.09" width="3.50" shape="-1.01,179.47 0.75,177.12 3.87,177.12 8.25,179.62"/>
        <lane id=":WS_5_1" index="1" speed="6.17" length="8.31" width="3.50" shape="-1.06,181.25 0.22,180.01 2.69,180.34 6.15,182.42"/>
    </edge>
    <edge id=":WS_3" function="internal">
        <lane id=":WS_3_0" index="0" speed="10.56" length="12.92" width="3.50" shape="1.75,167.50 2.29,169.16 3.90,171.27 6.59,173.82 10.35,176.83"/>
    </edge>
    <edge id=":WS_4" function="internal">
        <lane id=":WS_4_0" index="0" speed="13.89" length="17.12" width="3.50" shape="1.75,167.50 1.75,184.62"/>
    </edge>
    <edge id=":Wd_0" function="internal">
        <lane id=":Wd_0_0" index="0" speed="22.23" length="8.57" width="3.50" shape="476.78,235.25 474.25,235.35 472.54,235.64 470.84,236.10 468.37,236.71"/>
    </edge>
    <edge id=":Wd_1" function="internal">
        <lane id=":Wd_1_0" index="0" speed="27.78" length="3.38" width="3.50" shape="476.78,231.75 473.40,231.75"/>
        <lane id=":Wd_1_1" index="1" speed="27.78" length="3.38" width="3.50" shape="476.78,228.25 473.40,228.25"/>
        <lane id=":Wd_1_2" index="2" speed="27.78" length="3.38" width="3.50" shape="476.78,224.75 473.40,224.75"/>
    </edge>

    <edge id="E0_E1" from="E0" to="E1" priority="10">
        <lane id="E0_E1_0" index="0" speed="27.78" length="155.70" width="3.50" shape="100.30,208.25 256.00,208.25"/>
        <lane id="E0_E1_1" index="1" speed="27.78" length="155.70" width="3.50" shape="100.30,211.75 256.00,211.75"/>
        <lane id="E0_E1_2" index="2" speed="27.78" length="155.70" width="3.50" shape="100.30,215.25 256.00,215.25"/>
    </edge>
    <edge id="E1_Ed" from="E1" to="Ed" priority="10">
        <lane id="E1_Ed_0" index="0" speed="27.78" length="59.22" width="3.50" shape="264.00,204.75 323.22,204.75"/>
        <lane id="E1_Ed_1" index="1" speed="27.78" length="59.22" width="3.50" shape="264.00,208.25 323.22,208.25"/>
        <lane id="E1_Ed_2" index="2" speed="27.78" length="59.22" width="3.50" shape="264.00,211.75 323.22,211.75"/>
        <lane id="E1_Ed_3" index="3" speed="27.78" length="59.22" width="3.50" shape="264.00,215.25 323.22,215.25"/>
    </edge>
    <edge id="E2_E3" from="E2" to="E3" priority="10">
        <lane id="E2_E3_0" index="0" speed="27.78" length="134.68" width="3.50" acceleration="1" shape="561.27,204.75 695.95,204.75"/>
        <lane id="E2_E3_1" index="1" speed="27.78" length="134.68" width="3.50" shape="561.27,208.25 695.95,208.25"/>
        <lane id="E2_E3_2" index="2" speed="27.78" length="134.68" width="3.50" shape="561.27,211.75 695.95,211.75"/>
        <lane id="E2_E3_3" index="3" speed="27.78" length="134.68" width="3.50" shape="561.27,215.25 695.95,215.25"/>
    </edge>
    <edge id="E3_ES" from="E3" to="ES" priority="6" shape="700.00,217.00 740.00,216.00 770.00,208.00 790.00,195.00 800.00,180.00">
        <lane id="E3_ES_0" index="0" speed="16.67" length="95.98" width="3.50" shape="703.85,208.15 738.75,207.28 766.40,199.90 783.72,188.65 788.39,181.64"/>
        <lane id="E3_ES_1" index="1" speed="16.67" length="95.98" width="3.50" shape="703.94,211.65 739.25,210.77 767.84,203.14 786.23,191.19 791.30,183.59"/>
        <lane id="E3_ES_2" index="2" speed="16.67" length="95.98" width="3.50" shape="704.03,215.15 739.75,214.26 769.28,206.38 788.74,193.73 794.21,185.53"/>
    </edge>
    <edge id="EN_ES" from="EN" to="ES" priority="3">
        <lane id="EN_ES_0" index="0" speed="13.89" length="68.62" width="3.50" shape="798.25,255.38 798.25,186.75"/>
    </edge>
    <edge id="EN_NEc" from="EN" to="NEc" priority="3">
        <lane id="EN_NEc_0" index="0" speed="13.89" length="64.00" width="3.50" shape="801.75,272.50 801.75,336.50"/>
    </edge>
    <edge id="EN_W0" from="EN" to="W0" priority="6" shape="800.00,260.00 780.00,245.00 755.00,230.00 725.00,224.00 700.00,223.00">
        <lane id="EN_W0_0" index="0" speed="16.67" length="99.90" width="3.50" shape="789.65,263.18 775.11,252.27 751.80,238.28 723.96,232.72 699.95,231.76"/>
        <lane id="EN_W0_1" index="1" speed="16.67" length="99.90" width="3.50" shape="791.75,260.38 777.07,249.36 753.08,234.97 724.38,229.23 700.09,228.26"/>
        <lane id="EN_W0_2" index="2" speed="16.67" length="99.90" width="3.50" shape="793.85,257.57 779.02,246.45 754.36,231.66 724.79,225.74 700.23,224.76"/>
    </edge>
    <edge id="ES_EN" from="ES" to="EN" priority="3">
        <lane id="ES_EN_0" index="0" speed="13.89" length="68.62" width="3.50" shape="801.75,186.75 801.75,255.38"/>
    </edge>
    <edge id="ES_SEc" from="ES" to="SEc" priority="3">
        <lane id="ES_SEc_0" index="0" speed="13.89" length="61.32" width="3.50" shape="798.25,164.82 798.25,103.50"/>
    </edge>
    <edge id="Ed_E2" from="Ed" to="E2" priority="10">
        <lane id="Ed_E2_0" index="0" speed="27.78" length="231.68" width="3.50" shape="326.60,208.25 558.28,208.25"/>
        <lane id="Ed_E2_1" index="1" speed="27.78" length="231.68" width="3.50" shape="326.60,211.75 558.28,211.75"/>
        <lane id="Ed_E2_2" index="2" speed="27.78" length="231.68" width="3.50" shape="326.60,215.25 558.27,215.25"/>
    </edge>
    <edge id="Ed_Soff" from="Ed" to="Soff" priority="5" shape="332.00,205.00 355.00,200.00 375.00,188.00 390.00,165.00 398.00,135.00 400.00,100.00">
        <lane id="Ed_Soff_0" index="0" speed="16.67" length="130.42" width="3.50" shape="331.63,203.29 354.35,198.35 373.75,186.71 388.38,164.28 396.26,134.72 397.81,107.59"/>
    </edge>
    <edge id="N1_N1x" from="N1" to="N1x" priority="2">
        <lane id="N1_N1x_0" index="0" speed="13.89" length="92.50" width="3.50" shape="601.75,347.50 601.75,440.00"/>
    </edge>
    <edge id="N1_NEc" from="N1" to="NEc" priority="3">
        <lane id="N1_NEc_0" index="0" speed="13.89" length="189.00" width="3.50" shape="607.50,338.25 796.50,338.25"/>
    </edge>
    <edge id="N1_Noff" from="N1" to="Noff" priority="3">
        <lane id="N1_Noff_0" index="0" speed="13.89" length="184.79" width="3.50" shape="592.50,341.75 407.71,341.75"/>
    </edge>
    <edge id="N1x_N1" from="N1x" to="N1" priority="2">
        <lane id="N1x_N1_0" index="0" speed="13.89" length="92.50" width="3.50" shape="598.25,440.00 598.25,347.50"/>
    </edge>
    <edge id="N2_N2x" from="N2" to="N2x" priority="2">
        <lane id="N2_N2x_0" index="0" speed="13.89" length="92.50" width="3.50" shape="181.75,347.50 181.75,440.00"/>
    </edge>
    <edge id="N2_NWc" from="N2" to="NWc" priority="3">
        <lane id="N2_NWc_0" index="0" speed="13.89" length="169.00" width="3.50" shape="172.50,341.75 3.50,341.75"/>
    </edge>
    <edge id="N2_Non" from="N2" to="Non" priority="3">
        <lane id="N2_Non_0" index="0" speed="13.89" length="134.69" width="3.50" shape="187.50,338.25 322.19,338.25"/>
    </edge>
    <edge id="N2x_N2" from="N2x" to="N2" priority="2">
        <lane id="N2x_N2_0" index="0" speed="13.89" length="92.50" width="3.50" shape="178.25,440.00 178.25,347.50"/>
    </edge>
    <edge id="NEc_EN" from="NEc" to="EN" priority="3">
        <lane id="NEc_EN_0" index="0" speed="13.89" length="64.00" width="3.50" shape="798.25,336.50 798.25,272.50"/>
    </edge>
    <edge id="NEc_N1" from="NEc" to="N1" priority="3">
        <lane id="NEc_N1_0" index="0" speed="13.89" length="189.00" width="3.50" shape="796.50,341.75 607.50,341.75"/>
    </edge>
    <edge id="NWc_N2" from="NWc" to="N2" priority="3">
        <lane id="NWc_N2_0" index="0" speed="13.89" length="169.00" width="3.50" shape="3.50,338.25 172.50,338.25"/>
    </edge>
    <edge id="NWc_WN" from="NWc" to="WN" priority="3">
        <lane id="NWc_WN_0" index="0" speed="13.89" length="61.32" width="3.50" shape="-1.75,336.50 -1.75,275.18"/>
    </edge>
    <edge id="Noff_N1" from="Noff" to="N1" priority="3">
        <lane id="Noff_N1_0" index="0" speed="13.89" length="184.79" width="3.50" shape="407.71,338.25 592.50,338.25"/>
    </edge>
    <edge id="Noff_Non" from="Noff" to="Non" priority="3">
        <lane id="Noff_Non_0" index="0" speed="13.89" length="62.50" width="3.50" shape="396.20,341.75 333.70,341.75"/>
    </edge>
    <edge id="Non_N2" from="Non" to="N2" priority="3">
        <lane id="Non_N2_0" index="0" speed="13.89" length="134.69" width="3.50" shape="322.19,341.75 187.50,341.75"/>
    </edge>
    <edge id="Non_Noff" from="Non" to="Noff" priority="3">
        <lane id="Non_Noff_0" index="0" speed="13.89" length="62.50" width="3.50" shape="333.70,338.25 396.20,338.25"/>
    </edge>
    <edge id="Non_W2" from="Non" to="W2" priority="5" shape="330.00,340.00 327.00,305.00 317.00,275.00 300.00,252.00 275.00,238.00 242.00,233.50">
        <lane id="Non_W2_0" index="0" speed="16.67" length="147.16" width="3.50" shape="327.59,332.37 325.27,305.36 315.43,275.82 298.82,253.34 274.43,239.69 241.72,235.23"/>
    </edge>
    <edge id="S1_S1x" from="S1" to="S1x" priority="2">
        <lane id="S1_S1x_0" index="0" speed="13.89" length="92.50" width="3.50" shape="198.25,92.50 198.25,0.00"/>
    </edge>
    <edge id="S1_SWc" from="S1" to="SWc" priority="3">
        <lane id="S1_SWc_0" index="0" speed="13.89" length="189.00" width="3.50" shape="192.50,101.75 3.50,101.75"/>
    </edge>
    <edge id="S1_Soff" from="S1" to="Soff" priority="3">
        <lane id="S1_Soff_0" index="0" speed="13.89" length="184.79" width="3.50" shape="207.50,98.25 392.29,98.25"/>
    </edge>
    <edge id="S1x_S1" from="S1x" to="S1" priority="2">
        <lane id="S1x_S1_0" index="0" speed="13.89" length="92.50" width="3.50" shape="201.75,0.00 201.75,92.50"/>
    </edge>
    <edge id="S2_S2x" from="S2" to="S2x" priority="2">
        <lane id="S2_S2x_0" index="0" speed="13.89" length="92.50" width="3.50" shape="618.25,92.50 618.25,0.00"/>
    </edge>
    <edge id="S2_SEc" from="S2" to="SEc" priority="3">
        <lane id="S2_SEc_0" index="0" speed="13.89" length="169.00" width="3.50" shape="627.50,98.25 796.50,98.25"/>
    </edge>
    <edge id="S2_Son" from="S2" to="Son" priority="3">
        <lane id="S2_Son_0" index="0" speed="13.89" length="134.69" width="3.50" shape="612.50,101.75 477.81,101.75"/>
    </edge>
    <edge id="S2x_S2" from="S2x" to="S2" priority="2">
        <lane id="S2x_S2_0" index="0" speed="13.89" length="92.50" width="3.50" shape="621.75,0.00 621.75,92.50"/>
    </edge>
    <edge id="SEc_ES" from="SEc" to="ES" priority="3">
        <lane id="SEc_ES_0" index="0" speed="13.89" length="61.32" width="3.50" shape="801.75,103.50 801.75,164.82"/>
    </edge>
    <edge id="SEc_S2" from="SEc" to="S2" priority="3">
        <lane id="SEc_S2_0" index="0" speed="13.89" length="169.00" width="3.50" shape="796.50,101.75 627.50,101.75"/>
    </edge>
    <edge id="SWc_S1" from="SWc" to="S1" priority="3">
        <lane id="SWc_S1_0" index="0" speed="13.89" length="189.00" width="3.50" shape="3.50,98.25 192.50,98.25"/>
    </edge>
    <edge id="SWc_WS" from="SWc" to="WS" priority="3">
        <lane id="SWc_WS_0" index="0" speed="13.89" length="64.00" width="3.50" shape="1.75,103.50 1.75,167.50"/>
    </edge>
    <edge id="Soff_S1" from="Soff" to="S1" priority="3">
        <lane id="Soff_S1_0" index="0" speed="13.89" length="184.79" width="3.50" shape="392.29,101.75 207.50,101.75"/>
    </edge>
    <edge id="Soff_Son" from="Soff" to="Son" priority="3">
        <lane id="Soff_Son_0" index="0" speed="13.89" length="62.50" width="3.50" shape="403.80,98.25 466.30,98.25"/>
    </edge>
    <edge id="Son_E2" from="Son" to="E2" priority="5" shape="470.00,100.00 473.00,135.00 483.00,165.00 500.00,188.00 525.00,202.00 558.00,206.50">
        <lane id="Son_E2_0" index="0" speed="16.67" length="147.16" width="3.50" shape="472.41,107.63 474.73,134.64 484.57,164.18 501.18,186.66 525.57,200.31 558.28,204.77"/>
    </edge>
    <edge id="Son_S2" from="Son" to="S2" priority="3">
        <lane id="Son_S2_0" index="0" speed="13.89" length="134.69" width="3.50" shape="477.81,98.25 612.50,98.25"/>
    </edge>
    <edge id="Son_Soff" from="Son" to="Soff" priority="3">
        <lane id="Son_Soff_0" index="0" speed="13.89" length="62.50" width="3.50" shape="466.30,101.75 403.80,101.75"/>
    </edge>
    <edge id="W0_W1" from="W0" to="W1" priority="10">
        <lane id="W0_W1_0" index="0" speed="27.78" length="155.70" width="3.50" shape="699.70,231.75 544.00,231.75"/>
        <lane id="W0_W1_1" index="1" speed="27.78" length="155.70" width="3.50" shape="699.70,228.25 544.00,228.25"/>
        <lane id="W0_W1_2" index="2" speed="27.78" length="155.70" width="3.50" shape="699.70,224.75 544.00,224.75"/>
    </edge>
    <edge id="W1_Wd" from="W1" to="Wd" priority="10">
        <lane id="W1_Wd_0" index="0" speed="27.78" length="59.22" width="3.50" shape="536.00,235.25 476.78,235.25"/>
        <lane id="W1_Wd_1" index="1" speed="27.78" length="59.22" width="3.50" shape="536.00,231.75 476.78,231.75"/>
        <lane id="W1_Wd_2" index="2" speed="27.78" length="59.22" width="3.50" shape="536.00,228.25 476.78,228.25"/>
        <lane id="W1_Wd_3" index="3" speed="27.78" length="59.22" width="3.50" shape="536.00,224.75 476.78,224.75"/>
    </edge>
    <edge id="W2_W3" from="W2" to="W3" priority="10">
        <lane id="W2_W3_0" index="0" speed="27.78" length="134.68" width="3.50" acceleration="1" shape="238.73,235.25 104.05,235.25"/>
        <lane id="W2_W3_1" index="1" speed="27.78" length="134.68" width="3.50" shape="238.73,231.75 104.05,231.75"/>
        <lane id="W2_W3_2" index="2" speed="27.78" length="134.68" width="3.50" shape="238.73,228.25 104.05,228.25"/>
        <lane id="W2_W3_3" index="3" speed="27.78" length="134.68" width="3.50" shape="238.73,224.75 104.05,224.75"/>
    </edge>
    <edge id="W3_WN" from="W3" to="WN" priority="6" shape="100.00,223.00 60.00,224.00 30.00,232.00 10.00,245.00 0.00,260.00">
        <lane id="W3_WN_0" index="0" speed="16.67" length="95.98" width="3.50" shape="96.15,231.85 61.25,232.72 33.60,240.10 16.28,251.35 11.61,258.36"/>
        <lane id="W3_WN_1" index="1" speed="16.67" length="95.98" width="3.50" shape="96.06,228.35 60.75,229.23 32.16,236.86 13.77,248.81 8.70,256.41"/>
        <lane id="W3_WN_2" index="2" speed="16.67" length="95.98" width="3.50" shape="95.97,224.85 60.25,225.74 30.72,233.62 11.26,246.27 5.79,254.47"/>
    </edge>
    <edge id="WN_NWc" from="WN" to="NWc" priority="3">
        <lane id="WN_NWc_0" index="0" speed="13.89" length="61.32" width="3.50" shape="1.75,275.18 1.75,336.50"/>
    </edge>
    <edge id="WN_WS" from="WN" to="WS" priority="3">
        <lane id="WN_WS_0" index="0" speed="13.89" length="68.63" width="3.50" shape="-1.75,253.25 -1.75,184.62"/>
    </edge>
    <edge id="WS_E0" from="WS" to="E0" priority="6" shape="0.00,180.00 20.00,195.00 45.00,210.00 75.00,216.00 100.00,217.00">
        <lane id="WS_E0_0" index="0" speed="16.67" length="99.90" width="3.50" shape="10.35,176.83 24.89,187.73 48.20,201.72 76.04,207.28 100.05,208.24"/>
        <lane id="WS_E0_1" index="1" speed="16.67" length="99.90" width="3.50" shape="8.25,179.62 22.93,190.64 46.92,205.03 75.62,210.77 99.91,211.74"/>
        <lane id="WS_E0_2" index="2" speed="16.67" length="99.90" width="3.50" shape="6.15,182.42 20.98,193.55 45.64,208.34 75.21,214.26 99.77,215.24"/>
    </edge>
    <edge id="WS_SWc" from="WS" to="SWc" priority="3">
        <lane id="WS_SWc_0" index="0" speed="13.89" length="64.00" width="3.50" shape="-1.75,167.50 -1.75,103.50"/>
    </edge>
    <edge id="WS_WN" from="WS" to="WN" priority="3">
        <lane id="WS_WN_0" index="0" speed="13.89" length="68.63" width="3.50" shape="1.75,184.62 1.75,253.25"/>
    </edge>
    <edge id="Wd_Noff" from="Wd" to="Noff" priority="5" shape="468.00,235.00 445.00,240.00 425.00,252.00 410.00,275.00 402.00,305.00 400.00,340.00">
        <lane id="Wd_Noff_0" index="0" speed="16.67" length="130.42" width="3.50" shape="468.37,236.71 445.65,241.65 426.25,253.29 411.62,275.72 403.74,305.28 402.19,332.41"/>
    </edge>
    <edge id="Wd_W2" from="Wd" to="W2" priority="10">
        <lane id="Wd_W2_0" index="0" speed="27.78" length="231.68" width="3.50" shape="473.40,231.75 241.72,231.75"/>
        <lane id="Wd_W2_1" index="1" speed="27.78" length="231.68" width="3.50" shape="473.40,228.25 241.72,228.25"/>
        <lane id="Wd_W2_2" index="2" speed="27.78" length="231.68" width="3.50" shape="473.40,224.75 241.73,224.75"/>
    </edge>

    <junction id="E0" type="priority" x="100.00" y="217.00" incLanes="WS_E0_0 WS_E0_1 WS_E0_2" intLanes=":E0_0_0 :E0_0_1 :E0_0_2" shape="100.30,217.00 100.30,206.50 100.12,206.50 99.70,216.99">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1" type="priority" x="260.00" y="217.00" incLanes="E0_E1_0 E0_E1_1 E0_E1_2" intLanes=":E1_0_0 :E1_0_1 :E1_0_2 :E1_0_3" shape="264.00,217.00 264.00,203.00 260.96,203.91 259.04,205.59 257.81,206.24 256.00,206.50 256.00,217.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="560.00" y="217.00" incLanes="Son_E2_0 Ed_E2_0 Ed_E2_1 Ed_E2_2" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_1_2" shape="561.27,217.00 561.27,203.00 560.16,203.05 559.77,203.08 559.39,203.09 558.92,203.08 558.29,203.01 558.27,217.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="700.00" y="217.00" incLanes="E2_E3_0 E2_E3_1 E2_E3_2 E2_E3_3" intLanes=":E3_0_0 :E3_0_1 :E3_0_2" shape="704.07,216.90 703.81,206.40 700.82,205.57 699.88,204.74 698.94,203.91 697.72,203.26 695.95,203.00 695.95,217.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="EN" type="priority" x="800.00" y="260.00" incLanes="NEc_EN_0 ES_EN_0" intLanes=":EN_0_0 :EN_1_0 :EN_2_0 :EN_5_0 :EN_5_1" shape="796.50,272.50 803.50,272.50 803.50,255.38 796.50,255.38 796.32,256.35 796.10,256.58 795.79,256.62 795.39,256.49 794.90,256.18 788.60,264.57 791.01,266.44 792.99,268.09 794.52,269.52 795.62,270.73 796.28,271.72">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00010" foes="00010" cont="1"/>
        <request index="4" response="00010" foes="00010" cont="1"/>
    </junction>
    <junction id="ES" type="priority" x="800.00" y="180.00" incLanes="EN_ES_0 SEc_ES_0 E3_ES_0 E3_ES_1 E3_ES_2" intLanes=":ES_0_0 :ES_1_0 :ES_2_0 :ES_4_0" shape="796.50,186.75 803.50,186.75 803.50,164.82 796.50,164.82 796.15,168.67 795.16,171.33 793.64,173.33 791.69,175.20 789.42,177.47 786.93,180.67 795.67,186.50">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0010" foes="0011" cont="1"/>
    </junction>
    <junction id="Ed" type="priority" x="330.00" y="217.00" incLanes="E1_Ed_0 E1_Ed_1 E1_Ed_2 E1_Ed_3" intLanes=":Ed_0_0 :Ed_1_0 :Ed_1_1 :Ed_1_2" shape="326.60,217.00 326.60,206.50 326.53,206.33 327.20,206.12 328.33,205.83 329.93,205.46 332.00,205.00 331.26,201.58 328.31,202.33 327.28,202.61 326.23,202.82 324.96,202.95 323.22,203.00 323.22,217.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="N1" type="priority" x="600.00" y="340.00" incLanes="N1x_N1_0 NEc_N1_0 Noff_N1_0" intLanes=":N1_0_0 :N1_1_0 :N1_2_0 :N1_3_0 :N1_4_0 :N1_6_0" shape="596.50,347.50 603.50,347.50 603.94,345.28 604.50,344.50 605.28,343.94 606.28,343.61 607.50,343.50 607.50,336.50 592.50,336.50 592.50,343.50 594.72,343.94 595.50,344.50 596.06,345.28 596.39,346.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="N1x" type="dead_end" x="600.00" y="440.00" incLanes="N1_N1x_0" intLanes="" shape="600.00,440.00 603.50,440.00 600.00,440.00"/>
    <junction id="N2" type="priority" x="180.00" y="340.00" incLanes="N2x_N2_0 Non_N2_0 NWc_N2_0" intLanes=":N2_0_0 :N2_1_0 :N2_2_0 :N2_3_0 :N2_4_0 :N2_6_0" shape="176.50,347.50 183.50,347.50 183.94,345.28 184.50,344.50 185.28,343.94 186.28,343.61 187.50,343.50 187.50,336.50 172.50,336.50 172.50,343.50 174.72,343.94 175.50,344.50 176.06,345.28 176.39,346.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="N2x" type="dead_end" x="180.00" y="440.00" incLanes="N2_N2x_0" intLanes="" shape="180.00,440.00 183.50,440.00 180.00,440.00"/>
    <junction id="NEc" type="priority" x="800.00" y="340.00" incLanes="EN_NEc_0 N1_NEc_0" intLanes=":NEc_0_0 :NEc_1_0" shape="803.50,336.50 796.50,336.50 796.50,343.50 798.64,343.31 800.39,342.72 801.75,341.75 802.72,340.39 803.31,338.64">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="NWc" type="priority" x="0.00" y="340.00" incLanes="N2_NWc_0 WN_NWc_0" intLanes=":NWc_0_0 :NWc_1_0" shape="3.50,343.50 3.50,336.50 -3.50,336.50 -3.31,338.64 -2.72,340.39 -1.75,341.75 -0.39,342.72 1.36,343.31">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="Noff" type="priority" x="400.00" y="340.00" incLanes="N1_Noff_0 Wd_Noff_0 Non_Noff_0" intLanes=":Noff_0_0 :Noff_1_0 :Noff_2_0 :Noff_3_0" shape="407.71,343.50 407.71,336.50 405.51,336.06 404.76,335.50 404.25,334.73 403.98,333.73 403.93,332.51 400.44,332.31 399.86,334.64 399.26,335.45 398.45,336.03 397.43,336.38 396.20,336.50 396.20,343.50">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1001" cont="0"/>
        <request index="3" response="0110" foes="0110" cont="0"/>
    </junction>
    <junction id="Non" type="priority" x="330.00" y="340.00" incLanes="Noff_Non_0 N2_Non_0" intLanes=":Non_0_0 :Non_4_0 :Non_2_0 :Non_3_0" shape="333.70,343.50 333.70,336.50 331.44,336.02 330.61,335.43 329.98,334.60 329.56,333.52 329.33,332.22 325.85,332.51 325.59,334.73 325.10,335.50 324.37,336.06 323.40,336.39 322.19,336.50 322.19,343.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="S1" type="priority" x="200.00" y="100.00" incLanes="Soff_S1_0 S1x_S1_0 SWc_S1_0" intLanes=":S1_0_0 :S1_6_0 :S1_2_0 :S1_3_0 :S1_4_0 :S1_5_0" shape="207.50,103.50 207.50,96.50 205.28,96.06 204.50,95.50 203.94,94.72 203.61,93.72 203.50,92.50 196.50,92.50 196.06,94.72 195.50,95.50 194.72,96.06 193.72,96.39 192.50,96.50 192.50,103.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="S1x" type="dead_end" x="200.00" y="0.00" incLanes="S1_S1x_0" intLanes="" shape="200.00,0.00 196.50,0.00 200.00,0.00"/>
    <junction id="S2" type="priority" x="620.00" y="100.00" incLanes="SEc_S2_0 S2x_S2_0 Son_S2_0" intLanes=":S2_0_0 :S2_6_0 :S2_2_0 :S2_3_0 :S2_4_0 :S2_5_0" shape="627.50,103.50 627.50,96.50 625.28,96.06 624.50,95.50 623.94,94.72 623.61,93.72 623.50,92.50 616.50,92.50 616.06,94.72 615.50,95.50 614.72,96.06 613.72,96.39 612.50,96.50 612.50,103.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="S2x" type="dead_end" x="620.00" y="0.00" incLanes="S2_S2x_0" intLanes="" shape="620.00,0.00 616.50,0.00 620.00,0.00"/>
    <junction id="SEc" type="priority" x="800.00" y="100.00" incLanes="ES_SEc_0 S2_SEc_0" intLanes=":SEc_0_0 :SEc_1_0" shape="796.50,103.50 803.50,103.50 803.31,101.36 802.72,99.61 801.75,98.25 800.39,97.28 798.64,96.69 796.50,96.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="SWc" type="priority" x="0.00" y="100.00" incLanes="WS_SWc_0 S1_SWc_0" intLanes=":SWc_0_0 :SWc_1_0" shape="-3.50,103.50 3.50,103.50 3.50,96.50 1.36,96.69 -0.39,97.28 -1.75,98.25 -2.72,99.61 -3.31,101.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="Soff" type="priority" x="400.00" y="100.00" incLanes="Son_Soff_0 S1_Soff_0 Ed_Soff_0" intLanes=":Soff_0_0 :Soff_1_0 :Soff_2_0 :Soff_3_0" shape="403.80,103.50 403.80,96.50 392.29,96.50 392.29,103.50 394.49,103.94 395.24,104.50 395.75,105.27 396.02,106.27 396.07,107.49 399.56,107.69 400.14,105.36 400.74,104.55 401.55,103.97 402.57,103.62">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="Son" type="priority" x="470.00" y="100.00" incLanes="S2_Son_0 Soff_Son_0" intLanes=":Son_0_0 :Son_1_0 :Son_2_0 :Son_4_0" shape="470.67,107.78 474.15,107.49 474.41,105.27 474.90,104.50 475.63,103.94 476.60,103.61 477.81,103.50 477.81,96.50 466.30,96.50 466.30,103.50 468.56,103.98 469.39,104.57 470.02,105.40 470.44,106.48">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="1"/>
    </junction>
    <junction id="W0" type="priority" x="700.00" y="223.00" incLanes="EN_W0_0 EN_W0_1 EN_W0_2" intLanes=":W0_0_0 :W0_0_1 :W0_0_2" shape="699.88,233.50 700.30,223.01 699.70,223.00 699.70,233.50">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="W1" type="priority" x="540.00" y="223.00" incLanes="W0_W1_0 W0_W1_1 W0_W1_2" intLanes=":W1_0_0 :W1_0_1 :W1_0_2 :W1_0_3" shape="544.00,233.50 544.00,223.00 536.00,223.00 536.00,237.00 539.04,236.09 540.96,234.41 542.19,233.76">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="W2" type="priority" x="240.00" y="223.00" incLanes="Non_W2_0 Wd_W2_0 Wd_W2_1 Wd_W2_2" intLanes=":W2_0_0 :W2_1_0 :W2_1_1 :W2_1_2" shape="241.71,236.99 241.73,223.00 238.73,223.00 238.73,237.00 239.84,236.95 240.23,236.92 240.61,236.91 241.08,236.92">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="W3" type="priority" x="100.00" y="223.00" incLanes="W2_W3_0 W2_W3_1 W2_W3_2 W2_W3_3" intLanes=":W3_0_0 :W3_0_1 :W3_0_2" shape="104.05,237.00 104.05,223.00 95.93,223.10 96.19,233.60 99.18,234.43 100.12,235.26 101.06,236.09 102.28,236.74">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="WN" type="priority" x="0.00" y="260.00" incLanes="NWc_WN_0 W3_WN_0 W3_WN_1 W3_WN_2 WS_WN_0" intLanes=":WN_0_0 :WN_1_0 :WN_4_0 :WN_3_0" shape="-3.50,275.18 3.50,275.18 3.85,271.33 4.84,268.67 6.36,266.67 8.31,264.80 10.58,262.53 13.07,259.33 4.33,253.50 3.50,253.25 -3.50,253.25">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0001" foes="1001" cont="1"/>
        <request index="3" response="0110" foes="0110" cont="0"/>
    </junction>
    <junction id="WS" type="priority" x="0.00" y="180.00" incLanes="WN_WS_0 SWc_WS_0" intLanes=":WS_0_0 :WS_5_0 :WS_5_1 :WS_3_0 :WS_4_0" shape="-3.50,184.62 3.50,184.62 3.68,183.65 3.90,183.43 4.21,183.38 4.61,183.51 5.10,183.82 11.40,175.43 8.99,173.56 7.01,171.91 5.48,170.48 4.38,169.27 3.72,168.28 3.50,167.50 -3.50,167.50">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00110" cont="0"/>
    </junction>
    <junction id="Wd" type="priority" x="470.00" y="223.00" incLanes="W1_Wd_0 W1_Wd_1 W1_Wd_2 W1_Wd_3" intLanes=":Wd_0_0 :Wd_1_0 :Wd_1_1 :Wd_1_2" shape="476.78,237.00 476.78,223.00 473.40,223.00 473.40,233.50 473.47,233.67 472.80,233.88 471.67,234.17 470.07,234.54 468.00,235.00 468.74,238.42 471.69,237.67 472.72,237.39 473.77,237.18 475.04,237.05">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":EN_5_0" type="internal" x="801.01" y="260.53" incLanes=":EN_3_0 NEc_EN_0" intLanes=":EN_1_0"/>
    <junction id=":EN_5_1" type="internal" x="801.06" y="258.75" incLanes=":EN_3_1 NEc_EN_0" intLanes=":EN_1_0"/>
    <junction id=":ES_4_0" type="internal" x="799.41" y="180.41" incLanes=":ES_3_0 SEc_ES_0" intLanes=":ES_0_0 :ES_1_0"/>
    <junction id=":N1_6_0" type="internal" x="596.90" y="339.04" incLanes=":N1_5_0 NEc_N1_0" intLanes=":N1_1_0 :N1_2_0 :N1_3_0"/>
    <junction id=":N2_6_0" type="internal" x="176.90" y="339.04" incLanes=":N2_5_0 Non_N2_0" intLanes=":N2_1_0 :N2_2_0 :N2_3_0"/>
    <junction id=":Non_4_0" type="internal" x="331.14" y="340.99" incLanes=":Non_1_0 N2_Non_0" intLanes=":Non_2_0 :Non_3_0"/>
    <junction id=":S1_6_0" type="internal" x="203.10" y="100.96" incLanes=":S1_1_0 SWc_S1_0" intLanes=":S1_3_0 :S1_4_0 :S1_5_0"/>
    <junction id=":S2_6_0" type="internal" x="623.10" y="100.96" incLanes=":S2_1_0 Son_S2_0" intLanes=":S2_3_0 :S2_4_0 :S2_5_0"/>
    <junction id=":Son_4_0" type="internal" x="468.86" y="99.01" incLanes=":Son_3_0 S2_Son_0" intLanes=":Son_0_0 :Son_1_0"/>
    <junction id=":WN_4_0" type="internal" x="0.59" y="259.59" incLanes=":WN_2_0 NWc_WN_0" intLanes=":WN_0_0 :WN_3_0"/>
    <junction id=":WS_5_0" type="internal" x="-1.01" y="179.47" incLanes=":WS_1_0 SWc_WS_0" intLanes=":WS_4_0"/>
    <junction id=":WS_5_1" type="internal" x="-1.06" y="181.25" incLanes=":WS_1_1 SWc_WS_0" intLanes=":WS_4_0"/>

    <connection from="E0_E1" to="E1_Ed" fromLane="0" toLane="0" via=":E1_0_0" dir="s" state="M"/>
    <connection from="E0_E1" to="E1_Ed" fromLane="0" toLane="1" via=":E1_0_1" dir="s" state="M"/>
    <connection from="E0_E1" to="E1_Ed" fromLane="1" toLane="2" via=":E1_0_2" dir="s" state="M"/>
    <connection from="E0_E1" to="E1_Ed" fromLane="2" toLane="3" via=":E1_0_3" dir="s" state="M"/>
    <connection from="E1_Ed" to="Ed_Soff" fromLane="0" toLane="0" via=":Ed_0_0" dir="R" state="M"/>
    <connection from="E1_Ed" to="Ed_E2" fromLane="1" toLane="0" via=":Ed_1_0" dir="s" state="M"/>
    <connection from="E1_Ed" to="Ed_E2" fromLane="2" toLane="1" via=":Ed_1_1" dir="s" state="M"/>
    <connection from="E1_Ed" to="Ed_E2" fromLane="3" toLane="2" via=":Ed_1_2" dir="s" state="M"/>
    <connection from="E2_E3" to="E3_ES" fromLane="1" toLane="0" via=":E3_0_0" dir="s" state="M"/>
    <connection from="E2_E3" to="E3_ES" fromLane="2" toLane="1" via=":E3_0_1" dir="s" state="M"/>
    <connection from="E2_E3" to="E3_ES" fromLane="3" toLane="2" via=":E3_0_2" dir="s" state="M"/>
    <connection from="E3_ES" to="ES_SEc" fromLane="0" toLane="0" via=":ES_2_0" dir="s" state="M"/>
    <connection from="E3_ES" to="ES_EN" fromLane="2" toLane="0" via=":ES_3_0" dir="l" state="m"/>
    <connection from="EN_ES" to="ES_SEc" fromLane="0" toLane="0" via=":ES_0_0" dir="s" state="m"/>
    <connection from="EN_NEc" to="NEc_N1" fromLane="0" toLane="0" via=":NEc_0_0" dir="l" state="M"/>
    <connection from="EN_W0" to="W0_W1" fromLane="0" toLane="0" via=":W0_0_0" dir="s" state="M"/>
    <connection from="EN_W0" to="W0_W1" fromLane="1" toLane="1" via=":W0_0_1" dir="s" state="M"/>
    <connection from="EN_W0" to="W0_W1" fromLane="2" toLane="2" via=":W0_0_2" dir="s" state="M"/>
    <connection from="ES_EN" to="EN_NEc" fromLane="0" toLane="0" via=":EN_2_0" dir="s" state="M"/>
    <connection from="ES_EN" to="EN_W0" fromLane="0" toLane="1" via=":EN_3_0" dir="l" state="m"/>
    <connection from="ES_EN" to="EN_W0" fromLane="0" toLane="2" via=":EN_3_1" dir="l" state="m"/>
    <connection from="ES_SEc" to="SEc_S2" fromLane="0" toLane="0" via=":SEc_0_0" dir="r" state="M"/>
    <connection from="Ed_E2" to="E2_E3" fromLane="0" toLane="1" via=":E2_1_0" dir="s" state="M"/>
    <connection from="Ed_E2" to="E2_E3" fromLane="1" toLane="2" via=":E2_1_1" dir="s" state="M"/>
    <connection from="Ed_E2" to="E2_E3" fromLane="2" toLane="3" via=":E2_1_2" dir="s" state="M"/>
    <connection from="Ed_Soff" to="Soff_S1" fromLane="0" toLane="0" via=":Soff_2_0" dir="r" state="M"/>
    <connection from="Ed_Soff" to="Soff_Son" fromLane="0" toLane="0" via=":Soff_3_0" dir="l" state="M"/>
    <connection from="N1_NEc" to="NEc_EN" fromLane="0" toLane="0" via=":NEc_1_0" dir="r" state="M"/>
    <connection from="N1_Noff" to="Noff_Non" fromLane="0" toLane="0" via=":Noff_0_0" dir="s" state="m"/>
    <connection from="N1x_N1" to="N1_Noff" fromLane="0" toLane="0" via=":N1_0_0" dir="r" state="m"/>
    <connection from="N1x_N1" to="N1_NEc" fromLane="0" toLane="0" via=":N1_1_0" dir="l" state="m"/>
    <connection from="N2_NWc" to="NWc_WN" fromLane="0" toLane="0" via=":NWc_0_0" dir="l" state="M"/>
    <connection from="N2_Non" to="Non_W2" fromLane="0" toLane="0" via=":Non_2_0" dir="r" state="M"/>
    <connection from="N2_Non" to="Non_Noff" fromLane="0" toLane="0" via=":Non_3_0" dir="s" state="M"/>
    <connection from="N2x_N2" to="N2_NWc" fromLane="0" toLane="0" via=":N2_0_0" dir="r" state="m"/>
    <connection from="N2x_N2" to="N2_Non" fromLane="0" toLane="0" via=":N2_1_0" dir="l" state="m"/>
    <connection from="NEc_EN" to="EN_W0" fromLane="0" toLane="0" via=":EN_0_0" dir="r" state="M"/>
    <connection from="NEc_EN" to="EN_ES" fromLane="0" toLane="0" via=":EN_1_0" dir="s" state="M"/>
    <connection from="NEc_N1" to="N1_N1x" fromLane="0" toLane="0" via=":N1_2_0" dir="r" state="M"/>
    <connection from="NEc_N1" to="N1_Noff" fromLane="0" toLane="0" via=":N1_3_0" dir="s" state="M"/>
    <connection from="NWc_N2" to="N2_Non" fromLane="0" toLane="0" via=":N2_4_0" dir="s" state="M"/>
    <connection from="NWc_N2" to="N2_N2x" fromLane="0" toLane="0" via=":N2_5_0" dir="l" state="m"/>
    <connection from="NWc_WN" to="WN_WS" fromLane="0" toLane="0" via=":WN_0_0" dir="s" state="M"/>
    <connection from="Noff_N1" to="N1_NEc" fromLane="0" toLane="0" via=":N1_4_0" dir="s" state="M"/>
    <connection from="Noff_N1" to="N1_N1x" fromLane="0" toLane="0" via=":N1_5_0" dir="l" state="m"/>
    <connection from="Noff_Non" to="Non_N2" fromLane="0" toLane="0" via=":Non_0_0" dir="s" state="M"/>
    <connection from="Noff_Non" to="Non_W2" fromLane="0" toLane="0" via=":Non_1_0" dir="l" state="m"/>
    <connection from="Non_N2" to="N2_N2x" fromLane="0" toLane="0" via=":N2_2_0" dir="r" state="M"/>
    <connection from="Non_N2" to="N2_NWc" fromLane="0" toLane="0" via=":N2_3_0" dir="s" state="M"/>
    <connection from="Non_Noff" to="Noff_N1" fromLane="0" toLane="0" via=":Noff_3_0" dir="s" state="m"/>
    <connection from="Non_W2" to="W2_W3" fromLane="0" toLane="0" via=":W2_0_0" dir="s" state="M"/>
    <connection from="S1_SWc" to="SWc_WS" fromLane="0" toLane="0" via=":SWc_1_0" dir="r" state="M"/>
    <connection from="S1_Soff" to="Soff_Son" fromLane="0" toLane="0" via=":Soff_1_0" dir="s" state="m"/>
    <connection from="S1x_S1" to="S1_Soff" fromLane="0" toLane="0" via=":S1_2_0" dir="r" state="m"/>
    <connection from="S1x_S1" to="S1_SWc" fromLane="0" toLane="0" via=":S1_3_0" dir="l" state="m"/>
    <connection from="S2_SEc" to="SEc_ES" fromLane="0" toLane="0" via=":SEc_1_0" dir="l" state="M"/>
    <connection from="S2_Son" to="Son_E2" fromLane="0" toLane="0" via=":Son_0_0" dir="r" state="M"/>
    <connection from="S2_Son" to="Son_Soff" fromLane="0" toLane="0" via=":Son_1_0" dir="s" state="M"/>
    <connection from="S2x_S2" to="S2_SEc" fromLane="0" toLane="0" via=":S2_2_0" dir="r" state="m"/>
    <connection from="S2x_S2" to="S2_Son" fromLane="0" toLane="0" via=":S2_3_0" dir="l" state="m"/>
    <connection from="SEc_ES" to="ES_EN" fromLane="0" toLane="0" via=":ES_1_0" dir="s" state="M"/>
    <connection from="SEc_S2" to="S2_Son" fromLane="0" toLane="0" via=":S2_0_0" dir="s" state="M"/>
    <connection from="SEc_S2" to="S2_S2x" fromLane="0" toLane="0" via=":S2_1_0" dir="l" state="m"/>
    <connection from="SWc_S1" to="S1_S1x" fromLane="0" toLane="0" via=":S1_4_0" dir="r" state="M"/>
    <connection from="SWc_S1" to="S1_Soff" fromLane="0" toLane="0" via=":S1_5_0" dir="s" state="M"/>
    <connection from="SWc_WS" to="WS_E0" fromLane="0" toLane="0" via=":WS_3_0" dir="r" state="M"/>
    <connection from="SWc_WS" to="WS_WN" fromLane="0" toLane="0" via=":WS_4_0" dir="s" state="M"/>
    <connection from="Soff_S1" to="S1_SWc" fromLane="0" toLane="0" via=":S1_0_0" dir="s" state="M"/>
    <connection from="Soff_S1" to="S1_S1x" fromLane="0" toLane="0" via=":S1_1_0" dir="l" state="m"/>
    <connection from="Soff_Son" to="Son_S2" fromLane="0" toLane="0" via=":Son_2_0" dir="s" state="M"/>
    <connection from="Soff_Son" to="Son_E2" fromLane="0" toLane="0" via=":Son_3_0" dir="l" state="m"/>
    <connection from="Son_E2" to="E2_E3" fromLane="0" toLane="0" via=":E2_0_0" dir="s" state="M"/>
    <connection from="Son_S2" to="S2_S2x" fromLane="0" toLane="0" via=":S2_4_0" dir="r" state="M"/>
    <connection from="Son_S2" to="S2_SEc" fromLane="0" toLane="0" via=":S2_5_0" dir="s" state="M"/>
    <connection from="Son_Soff" to="Soff_S1" fromLane="0" toLane="0" via=":Soff_0_0" dir="s" state="m"/>
    <connection from="W0_W1" to="W1_Wd" fromLane="0" toLane="0" via=":W1_0_0" dir="s" state="M"/>
    <connection from="W0_W1" to="W1_Wd" fromLane="0" toLane="1" via=":W1_0_1" dir="s" state="M"/>
    <connection from="W0_W1" to="W1_Wd" fromLane="1" toLane="2" via=":W1_0_2" dir="s" state="M"/>
    <connection from="W0_W1" to="W1_Wd" fromLane="2" toLane="3" via=":W1_0_3" dir="s" state="M"/>
    <connection from="W1_Wd" to="Wd_Noff" fromLane="0" toLane="0" via=":Wd_0_0" dir="R" state="M"/>
    <connection from="W1_Wd" to="Wd_W2" fromLane="1" toLane="0" via=":Wd_1_0" dir="s" state="M"/>
    <connection from="W1_Wd" to="Wd_W2" fromLane="2" toLane="1" via=":Wd_1_1" dir="s" state="M"/>
    <connection from="W1_Wd" to="Wd_W2" fromLane="3" toLane="2" via=":Wd_1_2" dir="s" state="M"/>
    <connection from="W2_W3" to="W3_WN" fromLane="1" toLane="0" via=":W3_0_0" dir="s" state="M"/>
    <connection from="W2_W3" to="W3_WN" fromLane="2" toLane="1" via=":W3_0_1" dir="s" state="M"/>
    <connection from="W2_W3" to="W3_WN" fromLane="3" toLane="2" via=":W3_0_2" dir="s" state="M"/>
    <connection from="W3_WN" to="WN_NWc" fromLane="0" toLane="0" via=":WN_1_0" dir="s" state="M"/>
    <connection from="W3_WN" to="WN_WS" fromLane="2" toLane="0" via=":WN_2_0" dir="l" state="m"/>
    <connection from="WN_NWc" to="NWc_N2" fromLane="0" toLane="0" via=":NWc_1_0" dir="r" state="M"/>
    <connection from="WN_WS" to="WS_SWc" fromLane="0" toLane="0" via=":WS_0_0" dir="s" state="M"/>
    <connection from="WN_WS" to="WS_E0" fromLane="0" toLane="1" via=":WS_1_0" dir="l" state="m"/>
    <connection from="WN_WS" to="WS_E0" fromLane="0" toLane="2" via=":WS_1_1" dir="l" state="m"/>
    <connection from="WS_E0" to="E0_E1" fromLane="0" toLane="0" via=":E0_0_0" dir="s" state="M"/>
    <connection from="WS_E0" to="E0_E1" fromLane="1" toLane="1" via=":E0_0_1" dir="s" state="M"/>
    <connection from="WS_E0" to="E0_E1" fromLane="2" toLane="2" via=":E0_0_2" dir="s" state="M"/>
    <connection from="WS_SWc" to="SWc_S1" fromLane="0" toLane="0" via=":SWc_0_0" dir="l" state="M"/>
    <connection from="WS_WN" to="WN_NWc" fromLane="0" toLane="0" via=":WN_3_0" dir="s" state="m"/>
    <connection from="Wd_Noff" to="Noff_N1" fromLane="0" toLane="0" via=":Noff_1_0" dir="r" state="M"/>
    <connection from="Wd_Noff" to="Noff_Non" fromLane="0" toLane="0" via=":Noff_2_0" dir="l" state="M"/>
    <connection from="Wd_W2" to="W2_W3" fromLane="0" toLane="1" via=":W2_1_0" dir="s" state="M"/>
    <connection from="Wd_W2" to="W2_W3" fromLane="1" toLane="2" via=":W2_1_1" dir="s" state="M"/>
    <connection from="Wd_W2" to="W2_W3" fromLane="2" toLane="3" via=":W2_1_2" dir="s" state="M"/>

    <connection from=":E0_0" to="E0_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_0" to="E0_E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0_E1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1_0" to="E1_Ed" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_0" to="E1_Ed" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_0" to="E1_Ed" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1_0" to="E1_Ed" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":E2_0" to="E2_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2_E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_1" to="E2_E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_1" to="E2_E3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":E3_0" to="E3_ES" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_0" to="E3_ES" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_0" to="E3_ES" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EN_0" to="EN_W0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":EN_1" to="EN_ES" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EN_2" to="EN_NEc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EN_3" to="EN_W0" fromLane="0" toLane="1" via=":EN_5_0" dir="l" state="m"/>
    <connection from=":EN_5" to="EN_W0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":EN_3" to="EN_W0" fromLane="1" toLane="2" via=":EN_5_1" dir="l" state="m"/>
    <connection from=":EN_5" to="EN_W0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":ES_0" to="ES_SEc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ES_1" to="ES_EN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ES_2" to="ES_SEc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ES_3" to="ES_EN" fromLane="0" toLane="0" via=":ES_4_0" dir="l" state="m"/>
    <connection from=":ES_4" to="ES_EN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Ed_0" to="Ed_Soff" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":Ed_1" to="Ed_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Ed_1" to="Ed_E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":Ed_1" to="Ed_E2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":N1_0" to="N1_Noff" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N1_1" to="N1_NEc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":N1_2" to="N1_N1x" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N1_3" to="N1_Noff" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N1_4" to="N1_NEc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N1_5" to="N1_N1x" fromLane="0" toLane="0" via=":N1_6_0" dir="l" state="m"/>
    <connection from=":N1_6" to="N1_N1x" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":N2_0" to="N2_NWc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N2_1" to="N2_Non" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":N2_2" to="N2_N2x" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N2_3" to="N2_NWc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N2_4" to="N2_Non" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N2_5" to="N2_N2x" fromLane="0" toLane="0" via=":N2_6_0" dir="l" state="m"/>
    <connection from=":N2_6" to="N2_N2x" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":NEc_0" to="NEc_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":NEc_1" to="NEc_EN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":NWc_0" to="NWc_WN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":NWc_1" to="NWc_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Noff_0" to="Noff_Non" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Noff_1" to="Noff_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Noff_2" to="Noff_Non" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Noff_3" to="Noff_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Non_0" to="Non_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Non_1" to="Non_W2" fromLane="0" toLane="0" via=":Non_4_0" dir="l" state="m"/>
    <connection from=":Non_4" to="Non_W2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Non_2" to="Non_W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Non_3" to="Non_Noff" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S1_0" to="S1_SWc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S1_1" to="S1_S1x" fromLane="0" toLane="0" via=":S1_6_0" dir="l" state="m"/>
    <connection from=":S1_6" to="S1_S1x" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":S1_2" to="S1_Soff" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S1_3" to="S1_SWc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":S1_4" to="S1_S1x" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S1_5" to="S1_Soff" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S2_0" to="S2_Son" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S2_1" to="S2_S2x" fromLane="0" toLane="0" via=":S2_6_0" dir="l" state="m"/>
    <connection from=":S2_6" to="S2_S2x" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":S2_2" to="S2_SEc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S2_3" to="S2_Son" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":S2_4" to="S2_S2x" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S2_5" to="S2_SEc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":SEc_0" to="SEc_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":SEc_1" to="SEc_ES" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":SWc_0" to="SWc_S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":SWc_1" to="SWc_WS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Soff_0" to="Soff_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Soff_1" to="Soff_Son" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Soff_2" to="Soff_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Soff_3" to="Soff_Son" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Son_0" to="Son_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Son_1" to="Son_Soff" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Son_2" to="Son_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Son_3" to="Son_E2" fromLane="0" toLane="0" via=":Son_4_0" dir="l" state="m"/>
    <connection from=":Son_4" to="Son_E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":W0_0" to="W0_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W0_0" to="W0_W1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W0_0" to="W0_W1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":W1_0" to="W1_Wd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W1_0" to="W1_Wd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W1_0" to="W1_Wd" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":W1_0" to="W1_Wd" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":W2_0" to="W2_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W2_1" to="W2_W3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":W2_1" to="W2_W3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":W2_1" to="W2_W3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":W3_0" to="W3_WN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W3_0" to="W3_WN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W3_0" to="W3_WN" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":WN_0" to="WN_WS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WN_1" to="WN_NWc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WN_2" to="WN_WS" fromLane="0" toLane="0" via=":WN_4_0" dir="l" state="m"/>
    <connection from=":WN_4" to="WN_WS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":WN_3" to="WN_NWc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WS_0" to="WS_SWc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WS_1" to="WS_E0" fromLane="0" toLane="1" via=":WS_5_0" dir="l" state="m"/>
    <connection from=":WS_5" to="WS_E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":WS_1" to="WS_E0" fromLane="1" toLane="2" via=":WS_5_1" dir="l" state="m"/>
    <connection from=":WS_5" to="WS_E0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":WS_3" to="WS_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":WS_4" to="WS_WN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Wd_0" to="Wd_Noff" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":Wd_1" to="Wd_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Wd_1" to="Wd_W2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":Wd_1" to="Wd_W2" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
