<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T04:39:59.307526+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/roundabout_town/town.nod.xml"/>
        <edge-files value="src/roundabout_town/town.edg.xml"/>
    </input>

    <output>
        <output-file value="roundabout_town.net.xml"/>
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

    <location netOffset="-60.00,-60.00" convBoundary="0.00,0.00,480.00,480.00" origBoundary="60.00,60.00,540.00,540.00" projParameter="!"/>

    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="13.89" length="15.93" width="3.50" shape="391.75,182.50 391.65,186.39 391.35,190.45 390.90,194.50 390.30,198.35"/>
    </edge>
    <edge id=":E_1" function="internal">
        <lane id=":E_1_0" index="0" speed="8.35" length="4.64" width="3.50" shape="391.75,182.50 391.13,186.55 390.83,187.01"/>
    </edge>
    <edge id=":E_6" function="internal">
        <lane id=":E_6_0" index="0" speed="8.35" length="10.82" width="3.50" shape="390.83,187.01 389.27,189.44 386.17,191.17 381.83,191.75"/>
    </edge>
    <edge id=":E_2" function="internal">
        <lane id=":E_2_0" index="0" speed="6.79" length="9.82" width="3.50" shape="381.83,188.25 384.64,187.89 386.64,186.81 387.85,185.02 388.25,182.50"/>
    </edge>
    <edge id=":E_3" function="internal">
        <lane id=":E_3_0" index="0" speed="7.94" length="15.72" width="3.50" shape="381.83,188.25 386.20,188.88 389.08,190.78 390.44,193.93 390.30,198.35"/>
    </edge>
    <edge id=":E_4" function="internal">
        <lane id=":E_4_0" index="0" speed="6.28" length="9.33" width="3.50" shape="386.86,197.74 386.94,195.12 386.13,193.25 384.42,192.12 381.83,191.75"/>
    </edge>
    <edge id=":E_5" function="internal">
        <lane id=":E_5_0" index="0" speed="13.89" length="15.32" width="3.50" shape="386.86,197.74 387.44,193.99 387.88,190.15 388.15,186.30 388.25,182.50"/>
    </edge>
    <edge id=":N_0" function="internal">
        <lane id=":N_0_0" index="0" speed="13.89" length="15.93" width="3.50" shape="198.35,390.30 194.50,390.90 190.45,391.35 186.39,391.65 182.50,391.75"/>
    </edge>
    <edge id=":N_1" function="internal">
        <lane id=":N_1_0" index="0" speed="7.94" length="4.91" width="3.50" shape="198.35,390.30 193.93,390.44 193.48,390.25"/>
    </edge>
    <edge id=":N_6" function="internal">
        <lane id=":N_6_0" index="0" speed="7.94" length="10.81" width="3.50" shape="193.48,390.25 190.78,389.08 188.88,386.20 188.25,381.83"/>
    </edge>
    <edge id=":N_2" function="internal">
        <lane id=":N_2_0" index="0" speed="6.28" length="9.33" width="3.50" shape="191.75,381.83 192.12,384.42 193.25,386.13 195.12,386.94 197.74,386.86"/>
    </edge>
    <edge id=":N_3" function="internal">
        <lane id=":N_3_0" index="0" speed="8.35" length="15.46" width="3.50" shape="191.75,381.83 191.17,386.17 189.44,389.27 186.55,391.13 182.50,391.75"/>
    </edge>
    <edge id=":N_4" function="internal">
        <lane id=":N_4_0" index="0" speed="6.79" length="9.82" width="3.50" shape="182.50,388.25 185.02,387.85 186.81,386.64 187.89,384.64 188.25,381.83"/>
    </edge>
    <edge id=":N_5" function="internal">
        <lane id=":N_5_0" index="0" speed="13.89" length="15.32" width="3.50" shape="182.50,388.25 186.30,388.15 190.15,387.88 193.99,387.44 197.74,386.86"/>
    </edge>
    <edge id=":NE_0" function="internal">
        <lane id=":NE_0_0" index="0" speed="11.19" length="20.99" width="3.50" shape="363.59,349.74 361.94,355.02 359.09,359.09 355.02,361.94 349.74,363.59"/>
    </edge>
    <edge id=":NE_1" function="internal">
        <lane id=":NE_1_0" index="0" speed="7.63" length="8.73" width="3.50" shape="363.59,349.74 361.89,355.19 359.68,357.26"/>
    </edge>
    <edge id=":NE_6" function="internal">
        <lane id=":NE_6_0" index="0" speed="7.63" length="9.89" width="3.50" shape="359.68,357.26 359.26,357.66 355.69,357.15 351.18,353.66"/>
    </edge>
    <edge id=":NE_2" function="internal">
        <lane id=":NE_2_0" index="0" speed="5.72" length="9.73" width="3.50" shape="353.66,351.18 356.01,353.00 357.88,353.27 359.26,351.98 360.14,349.14"/>
    </edge>
    <edge id=":NE_3" function="internal">
        <lane id=":NE_3_0" index="0" speed="7.63" length="18.62" width="3.50" shape="353.66,351.18 357.15,355.69 357.66,359.26 355.19,361.89 349.74,363.59"/>
    </edge>
    <edge id=":NE_4" function="internal">
        <lane id=":NE_4_0" index="0" speed="5.72" length="9.73" width="3.50" shape="349.14,360.14 351.98,359.26 353.27,357.88 353.00,356.01 351.18,353.66"/>
    </edge>
    <edge id=":NE_5" function="internal">
        <lane id=":NE_5_0" index="0" speed="10.02" length="16.69" width="3.50" shape="349.14,360.14 353.33,358.83 356.56,356.56 358.83,353.33 360.14,349.14"/>
    </edge>
    <edge id=":NW_0" function="internal">
        <lane id=":NW_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-1.75,397.50 -1.75,382.50"/>
    </edge>
    <edge id=":NW_1" function="internal">
        <lane id=":NW_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="-1.75,397.50 -1.17,393.45 0.56,390.56 3.45,388.83 7.50,388.25"/>
    </edge>
    <edge id=":NW_2" function="internal">
        <lane id=":NW_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,391.75 4.98,392.11 3.19,393.19 2.11,394.98 1.75,397.50"/>
    </edge>
    <edge id=":NW_3" function="internal">
        <lane id=":NW_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="7.50,391.75 3.45,391.17 0.56,389.44 -1.17,386.55 -1.75,382.50"/>
    </edge>
    <edge id=":NW_4" function="internal">
        <lane id=":NW_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,382.50 2.11,385.02 3.19,386.81 4.98,387.89 7.50,388.25"/>
    </edge>
    <edge id=":NW_5" function="internal">
        <lane id=":NW_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="1.75,382.50 1.75,397.50"/>
    </edge>
    <edge id=":Q_0" function="internal">
        <lane id=":Q_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="88.25,97.50 87.89,94.98 86.81,93.19 85.02,92.11 82.50,91.75"/>
    </edge>
    <edge id=":Q_1" function="internal">
        <lane id=":Q_1_0" index="0" speed="11.11" length="15.00" width="3.50" shape="88.25,97.50 88.25,82.50"/>
    </edge>
    <edge id=":Q_2" function="internal">
        <lane id=":Q_2_0" index="0" speed="8.01" length="14.13" width="3.50" shape="88.25,97.50 89.08,94.22 91.24,91.24 94.22,89.08 97.50,88.25"/>
    </edge>
    <edge id=":Q_3" function="internal">
        <lane id=":Q_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="97.50,91.75 94.98,92.11 93.19,93.19 92.11,94.98 91.75,97.50"/>
    </edge>
    <edge id=":Q_4" function="internal">
        <lane id=":Q_4_0" index="0" speed="11.11" length="15.00" width="3.50" shape="97.50,91.75 82.50,91.75"/>
    </edge>
    <edge id=":Q_5" function="internal">
        <lane id=":Q_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="97.50,91.75 94.22,90.92 91.24,88.76 89.08,85.78 88.25,82.50"/>
    </edge>
    <edge id=":Q_6" function="internal">
        <lane id=":Q_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="91.75,82.50 92.11,85.02 93.19,86.81 94.98,87.89 97.50,88.25"/>
    </edge>
    <edge id=":Q_7" function="internal">
        <lane id=":Q_7_0" index="0" speed="11.11" length="15.00" width="3.50" shape="91.75,82.50 91.75,97.50"/>
    </edge>
    <edge id=":Q_8" function="internal">
        <lane id=":Q_8_0" index="0" speed="8.01" length="14.13" width="3.50" shape="91.75,82.50 90.92,85.78 88.76,88.76 85.78,90.92 82.50,91.75"/>
    </edge>
    <edge id=":Q_9" function="internal">
        <lane id=":Q_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="82.50,88.25 85.02,87.89 86.81,86.81 87.89,85.02 88.25,82.50"/>
    </edge>
    <edge id=":Q_10" function="internal">
        <lane id=":Q_10_0" index="0" speed="11.11" length="15.00" width="3.50" shape="82.50,88.25 97.50,88.25"/>
    </edge>
    <edge id=":Q_11" function="internal">
        <lane id=":Q_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="82.50,88.25 85.78,89.08 88.76,91.24 90.92,94.22 91.75,97.50"/>
    </edge>
    <edge id=":S_0" function="internal">
        <lane id=":S_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="188.25,7.50 187.89,4.98 186.81,3.19 185.02,2.11 182.50,1.75"/>
    </edge>
    <edge id=":S_1" function="internal">
        <lane id=":S_1_0" index="0" speed="6.62" length="9.27" width="3.50" shape="188.25,7.50 187.89,4.98 186.81,3.19 185.02,2.11 182.50,1.75"/>
    </edge>
    <edge id=":S_2" function="internal">
        <lane id=":S_2_0" index="0" speed="8.22" length="1.90" width="3.50" shape="182.50,-1.75 184.38,-1.48"/>
    </edge>
    <edge id=":S_3" function="internal">
        <lane id=":S_3_0" index="0" speed="3.39" length="3.50" width="3.50" shape="182.50,-1.75 182.50,1.75"/>
    </edge>
    <edge id=":S_6" function="internal">
        <lane id=":S_6_0" index="0" speed="8.22" length="13.02" width="3.50" shape="184.38,-1.48 186.55,-1.17 189.44,0.56 191.17,3.45 191.75,7.50"/>
    </edge>
    <edge id=":S_4" function="internal">
        <lane id=":S_4_0" index="0" speed="8.22" length="1.90" width="3.50" shape="182.50,-1.75 184.38,-1.48"/>
    </edge>
    <edge id=":S_5" function="internal">
        <lane id=":S_5_0" index="0" speed="3.39" length="1.90" width="3.50" shape="182.50,-1.75 182.50,0.15"/>
    </edge>
    <edge id=":S_7" function="internal">
        <lane id=":S_7_0" index="0" speed="8.22" length="13.02" width="3.50" shape="184.38,-1.48 186.55,-1.17 189.44,0.56 191.17,3.45 191.75,7.50"/>
    </edge>
    <edge id=":S_8" function="internal">
        <lane id=":S_8_0" index="0" speed="3.39" length="1.60" width="3.50" shape="182.50,0.15 182.50,1.75"/>
    </edge>
    <edge id=":SE_0" function="internal">
        <lane id=":SE_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="388.25,7.50 387.89,4.98 386.81,3.19 385.02,2.11 382.50,1.75"/>
    </edge>
    <edge id=":SE_1" function="internal">
        <lane id=":SE_1_0" index="0" speed="8.22" length="3.04" width="3.50" shape="388.25,7.50 388.68,4.49"/>
    </edge>
    <edge id=":SE_6" function="internal">
        <lane id=":SE_6_0" index="0" speed="8.22" length="11.88" width="3.50" shape="388.68,4.49 388.83,3.45 390.56,0.56 393.45,-1.17 397.50,-1.75"/>
    </edge>
    <edge id=":SE_2" function="internal">
        <lane id=":SE_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="397.50,1.75 394.98,2.11 393.19,3.19 392.11,4.98 391.75,7.50"/>
    </edge>
    <edge id=":SE_3" function="internal">
        <lane id=":SE_3_0" index="0" speed="13.89" length="15.00" width="3.50" shape="397.50,1.75 382.50,1.75"/>
    </edge>
    <edge id=":SE_4" function="internal">
        <lane id=":SE_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="382.50,-1.75 397.50,-1.75"/>
    </edge>
    <edge id=":SE_5" function="internal">
        <lane id=":SE_5_0" index="0" speed="8.22" length="14.92" width="3.50" shape="382.50,-1.75 386.55,-1.17 389.44,0.56 391.17,3.45 391.75,7.50"/>
    </edge>
    <edge id=":SW_0" function="internal">
        <lane id=":SW_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="-1.75,3.50 -1.42,1.20 -0.44,-0.44 1.20,-1.42 3.50,-1.75"/>
    </edge>
    <edge id=":SW_1" function="internal">
        <lane id=":SW_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="3.50,1.75 2.73,1.86 2.19,2.19 1.86,2.73 1.75,3.50"/>
    </edge>
    <edge id=":Sm_0" function="internal">
        <lane id=":Sm_0_0" index="0" speed="8.22" length="14.92" width="3.50" shape="88.25,7.50 88.83,3.45 90.56,0.56 93.45,-1.17 97.50,-1.75"/>
    </edge>
    <edge id=":Sm_1" function="internal">
        <lane id=":Sm_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="88.25,7.50 88.83,3.45 90.56,0.56 93.45,-1.17 97.50,-1.75"/>
    </edge>
    <edge id=":Sm_2" function="internal">
        <lane id=":Sm_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="97.50,1.75 94.98,2.11 93.19,3.19 92.11,4.98 91.75,7.50"/>
    </edge>
    <edge id=":Sm_3" function="internal">
        <lane id=":Sm_3_0" index="0" speed="3.39" length="3.50" width="3.50" shape="97.50,1.75 97.50,-1.75"/>
    </edge>
    <edge id=":Sm_4" function="internal">
        <lane id=":Sm_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="97.50,1.75 94.98,2.11 93.19,3.19 92.11,4.98 91.75,7.50"/>
    </edge>
    <edge id=":Sm_5" function="internal">
        <lane id=":Sm_5_0" index="0" speed="3.39" length="3.50" width="3.50" shape="97.50,1.75 97.50,-1.75"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-1.75,197.50 -1.75,182.50"/>
    </edge>
    <edge id=":W_1" function="internal">
        <lane id=":W_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="-1.75,197.50 -1.17,193.45 -0.96,193.10"/>
    </edge>
    <edge id=":W_6" function="internal">
        <lane id=":W_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="-0.96,193.10 0.56,190.56 3.45,188.83 7.50,188.25"/>
    </edge>
    <edge id=":W_2" function="internal">
        <lane id=":W_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,191.75 4.98,192.11 3.19,193.19 2.11,194.98 1.75,197.50"/>
    </edge>
    <edge id=":W_3" function="internal">
        <lane id=":W_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="7.50,191.75 3.45,191.17 0.56,189.44 -1.17,186.55 -1.75,182.50"/>
    </edge>
    <edge id=":W_4" function="internal">
        <lane id=":W_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,182.50 2.11,185.02 3.19,186.81 4.98,187.89 7.50,188.25"/>
    </edge>
    <edge id=":W_5" function="internal">
        <lane id=":W_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="1.75,182.50 1.75,197.50"/>
    </edge>
    <edge id=":Wm_0" function="internal">
        <lane id=":Wm_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-1.75,97.50 -1.75,82.50"/>
    </edge>
    <edge id=":Wm_1" function="internal">
        <lane id=":Wm_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="-1.75,97.50 -1.17,93.45 -0.96,93.10"/>
    </edge>
    <edge id=":Wm_6" function="internal">
        <lane id=":Wm_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="-0.96,93.10 0.56,90.56 3.45,88.83 7.50,88.25"/>
    </edge>
    <edge id=":Wm_2" function="internal">
        <lane id=":Wm_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,91.75 4.98,92.11 3.19,93.19 2.11,94.98 1.75,97.50"/>
    </edge>
    <edge id=":Wm_3" function="internal">
        <lane id=":Wm_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="7.50,91.75 3.45,91.17 0.56,89.44 -1.17,86.55 -1.75,82.50"/>
    </edge>
    <edge id=":Wm_4" function="internal">
        <lane id=":Wm_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,82.50 2.11,85.02 3.19,86.81 4.98,87.89 7.50,88.25"/>
    </edge>
    <edge id=":Wm_5" function="internal">
        <lane id=":Wm_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="1.75,82.50 1.75,97.50"/>
    </edge>
    <edge id=":aS_0" function="internal">
        <lane id=":aS_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="188.25,97.50 187.89,94.98 186.81,93.19 185.02,92.11 182.50,91.75"/>
    </edge>
    <edge id=":aS_1" function="internal">
        <lane id=":aS_1_0" index="0" speed="11.11" length="15.00" width="3.50" shape="188.25,97.50 188.25,82.50"/>
    </edge>
    <edge id=":aS_2" function="internal">
        <lane id=":aS_2_0" index="0" speed="11.11" length="15.00" width="3.50" shape="191.75,82.50 191.75,97.50"/>
    </edge>
    <edge id=":aS_3" function="internal">
        <lane id=":aS_3_0" index="0" speed="8.22" length="4.50" width="3.50" shape="191.75,82.50 191.17,86.55 190.96,86.90"/>
    </edge>
    <edge id=":aS_6" function="internal">
        <lane id=":aS_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="190.96,86.90 189.44,89.44 186.55,91.17 182.50,91.75"/>
    </edge>
    <edge id=":aS_4" function="internal">
        <lane id=":aS_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="182.50,88.25 185.02,87.89 186.81,86.81 187.89,85.02 188.25,82.50"/>
    </edge>
    <edge id=":aS_5" function="internal">
        <lane id=":aS_5_0" index="0" speed="8.22" length="14.92" width="3.50" shape="182.50,88.25 186.55,88.83 189.44,90.56 191.17,93.45 191.75,97.50"/>
    </edge>
    <edge id=":aW_0" function="internal">
        <lane id=":aW_0_0" index="0" speed="11.11" length="15.00" width="3.50" shape="97.50,191.75 82.50,191.75"/>
    </edge>
    <edge id=":aW_1" function="internal">
        <lane id=":aW_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="97.50,191.75 93.45,191.17 93.10,190.96"/>
    </edge>
    <edge id=":aW_6" function="internal">
        <lane id=":aW_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="93.10,190.96 90.56,189.44 88.83,186.55 88.25,182.50"/>
    </edge>
    <edge id=":aW_2" function="internal">
        <lane id=":aW_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="91.75,182.50 92.11,185.02 93.19,186.81 94.98,187.89 97.50,188.25"/>
    </edge>
    <edge id=":aW_3" function="internal">
        <lane id=":aW_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="91.75,182.50 91.17,186.55 89.44,189.44 86.55,191.17 82.50,191.75"/>
    </edge>
    <edge id=":aW_4" function="internal">
        <lane id=":aW_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="82.50,188.25 85.02,187.89 86.81,186.81 87.89,185.02 88.25,182.50"/>
    </edge>
    <edge id=":aW_5" function="internal">
        <lane id=":aW_5_0" index="0" speed="11.11" length="15.00" width="3.50" shape="82.50,188.25 97.50,188.25"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" speed="7.15" length="8.95" width="3.50" shape="229.15,191.75 226.95,192.09 225.19,193.11 223.86,194.80 222.96,197.18"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" speed="7.26" length="8.83" width="3.50" shape="222.96,182.90 223.95,185.24 225.32,186.91 227.05,187.92 229.15,188.25"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" speed="8.33" length="14.46" width="3.50" shape="222.96,182.90 223.74,186.46 223.96,190.01 223.68,193.57 222.96,197.18"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" speed="7.26" length="8.83" width="3.50" shape="188.25,229.15 187.92,227.05 186.91,225.32 185.24,223.95 182.90,222.96"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" speed="7.15" length="8.95" width="3.50" shape="197.18,222.96 194.80,223.86 193.11,225.19 192.09,226.95 191.75,229.15"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" speed="8.33" length="14.46" width="3.50" shape="197.18,222.96 193.57,223.68 190.01,223.96 186.46,223.74 182.90,222.96"/>
    </edge>
    <edge id=":rNE_0" function="internal">
        <lane id=":rNE_0_0" index="0" speed="7.15" length="8.94" width="3.50" shape="216.44,218.91 214.65,217.60 212.69,217.08 210.55,217.33 208.24,218.37"/>
    </edge>
    <edge id=":rNE_1" function="internal">
        <lane id=":rNE_1_0" index="0" speed="7.15" length="8.94" width="3.50" shape="218.37,208.24 217.33,210.55 217.08,212.69 217.60,214.65 218.91,216.44"/>
    </edge>
    <edge id=":rNE_2" function="internal">
        <lane id=":rNE_2_0" index="0" speed="8.33" length="14.48" width="3.50" shape="218.37,208.24 216.31,211.27 213.96,213.96 211.27,216.31 208.24,218.37"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" speed="7.09" length="8.37" width="3.50" shape="191.75,151.20 192.07,153.14 193.04,154.75 194.66,156.04 196.93,156.99"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" speed="7.09" length="8.37" width="3.50" shape="183.07,156.99 185.34,156.04 186.96,154.75 187.93,153.14 188.25,151.20"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" speed="8.33" length="14.06" width="3.50" shape="183.07,156.99 186.58,156.17 190.00,155.90 193.42,156.17 196.93,156.99"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" speed="7.09" length="8.37" width="3.50" shape="156.99,196.93 156.04,194.66 154.75,193.04 153.14,192.07 151.20,191.75"/>
    </edge>
    <edge id=":rW_1" function="internal">
        <lane id=":rW_1_0" index="0" speed="8.33" length="14.06" width="3.50" shape="156.99,196.93 156.17,193.42 155.90,190.00 156.17,186.58 156.99,183.07"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" speed="7.09" length="8.37" width="3.50" shape="151.20,188.25 153.14,187.93 154.75,186.96 156.04,185.34 156.99,183.07"/>
    </edge>

    <edge id="E_NE" from="E" to="NE" priority="3">
        <lane id="E_NE_0" index="0" speed="13.89" length="153.73" width="3.50" shape="390.30,198.35 363.59,349.74"/>
    </edge>
    <edge id="E_SE" from="E" to="SE" priority="3">
        <lane id="E_SE_0" index="0" speed="13.89" length="175.00" width="3.50" shape="388.25,182.50 388.25,7.50"/>
    </edge>
    <edge id="E_rE" from="E" to="rE" priority="2">
        <lane id="E_rE_0" index="0" speed="11.11" length="152.68" width="3.50" shape="381.83,191.75 229.15,191.75"/>
    </edge>
    <edge id="NE_E" from="NE" to="E" priority="3">
        <lane id="NE_E_0" index="0" speed="13.89" length="153.73" width="3.50" shape="360.14,349.14 386.86,197.74"/>
    </edge>
    <edge id="NE_N" from="NE" to="N" priority="3">
        <lane id="NE_N_0" index="0" speed="13.89" length="153.73" width="3.50" shape="349.74,363.59 198.35,390.30"/>
    </edge>
    <edge id="NE_rNE" from="NE" to="rNE" priority="2">
        <lane id="NE_rNE_0" index="0" speed="11.11" length="190.55" width="3.50" shape="351.18,353.66 216.44,218.91"/>
    </edge>
    <edge id="NW_N" from="NW" to="N" priority="3">
        <lane id="NW_N_0" index="0" speed="13.89" length="175.00" width="3.50" shape="7.50,388.25 182.50,388.25"/>
    </edge>
    <edge id="NW_NWx" from="NW" to="NWx" priority="2">
        <lane id="NW_NWx_0" index="0" speed="13.89" length="82.50" width="3.50" shape="1.75,397.50 1.75,480.00"/>
    </edge>
    <edge id="NW_W" from="NW" to="W" priority="3">
        <lane id="NW_W_0" index="0" speed="13.89" length="185.00" width="3.50" shape="-1.75,382.50 -1.75,197.50"/>
    </edge>
    <edge id="NWx_NW" from="NWx" to="NW" priority="2">
        <lane id="NWx_NW_0" index="0" speed="13.89" length="82.50" width="3.50" shape="-1.75,480.00 -1.75,397.50"/>
    </edge>
    <edge id="N_NE" from="N" to="NE" priority="3">
        <lane id="N_NE_0" index="0" speed="13.89" length="153.73" width="3.50" shape="197.74,386.86 349.14,360.14"/>
    </edge>
    <edge id="N_NW" from="N" to="NW" priority="3">
        <lane id="N_NW_0" index="0" speed="13.89" length="175.00" width="3.50" shape="182.50,391.75 7.50,391.75"/>
    </edge>
    <edge id="N_rN" from="N" to="rN" priority="2">
        <lane id="N_rN_0" index="0" speed="11.11" length="152.68" width="3.50" shape="188.25,381.83 188.25,229.15"/>
    </edge>
    <edge id="Q_Sm" from="Q" to="Sm" priority="1">
        <lane id="Q_Sm_0" index="0" speed="11.11" length="75.00" width="3.50" shape="88.25,82.50 88.25,7.50"/>
    </edge>
    <edge id="Q_Wm" from="Q" to="Wm" priority="1">
        <lane id="Q_Wm_0" index="0" speed="11.11" length="75.00" width="3.50" shape="82.50,91.75 7.50,91.75"/>
    </edge>
    <edge id="Q_aS" from="Q" to="aS" priority="1">
        <lane id="Q_aS_0" index="0" speed="11.11" length="85.00" width="3.50" shape="97.50,88.25 182.50,88.25"/>
    </edge>
    <edge id="Q_aW" from="Q" to="aW" priority="1">
        <lane id="Q_aW_0" index="0" speed="11.11" length="85.00" width="3.50" shape="91.75,97.50 91.75,182.50"/>
    </edge>
    <edge id="SE_E" from="SE" to="E" priority="3">
        <lane id="SE_E_0" index="0" speed="13.89" length="175.00" width="3.50" shape="391.75,7.50 391.75,182.50"/>
    </edge>
    <edge id="SE_SEx" from="SE" to="SEx" priority="2">
        <lane id="SE_SEx_0" index="0" speed="13.89" length="82.50" width="3.50" shape="397.50,-1.75 480.00,-1.75"/>
    </edge>
    <edge id="SE_Sm" from="SE" to="Sm" priority="3">
        <lane id="SE_Sm_0" index="0" speed="13.89" length="285.00" width="3.50" shape="382.50,1.75 97.50,1.75"/>
    </edge>
    <edge id="SEx_SE" from="SEx" to="SE" priority="2">
        <lane id="SEx_SE_0" index="0" speed="13.89" length="82.50" width="3.50" shape="480.00,1.75 397.50,1.75"/>
    </edge>
    <edge id="SW_S" from="SW" to="S" priority="3">
        <lane id="SW_S_0" index="0" speed="13.89" length="179.00" width="3.50" shape="3.50,-1.75 182.50,-1.75"/>
    </edge>
    <edge id="SW_Wm" from="SW" to="Wm" priority="3">
        <lane id="SW_Wm_0" index="0" speed="13.89" length="79.00" width="3.50" shape="1.75,3.50 1.75,82.50"/>
    </edge>
    <edge id="S_SW" from="S" to="SW" priority="3">
        <lane id="S_SW_0" index="0" speed="13.89" length="179.00" width="3.50" shape="182.50,1.75 3.50,1.75"/>
    </edge>
    <edge id="S_Sm" from="S" to="Sm" priority="3">
        <lane id="S_Sm_0" index="0" speed="13.89" length="85.00" width="3.50" shape="182.50,1.75 97.50,1.75"/>
    </edge>
    <edge id="S_aS" from="S" to="aS" priority="2">
        <lane id="S_aS_0" index="0" speed="11.11" length="75.00" width="3.50" shape="191.75,7.50 191.75,82.50"/>
    </edge>
    <edge id="Sm_Q" from="Sm" to="Q" priority="1">
        <lane id="Sm_Q_0" index="0" speed="11.11" length="75.00" width="3.50" shape="91.75,7.50 91.75,82.50"/>
    </edge>
    <edge id="Sm_S" from="Sm" to="S" priority="3">
        <lane id="Sm_S_0" index="0" speed="13.89" length="85.00" width="3.50" shape="97.50,-1.75 182.50,-1.75"/>
    </edge>
    <edge id="Sm_SE" from="Sm" to="SE" priority="3">
        <lane id="Sm_SE_0" index="0" speed="13.89" length="285.00" width="3.50" shape="97.50,-1.75 382.50,-1.75"/>
    </edge>
    <edge id="W_NW" from="W" to="NW" priority="3">
        <lane id="W_NW_0" index="0" speed="13.89" length="185.00" width="3.50" shape="1.75,197.50 1.75,382.50"/>
    </edge>
    <edge id="W_Wm" from="W" to="Wm" priority="3">
        <lane id="W_Wm_0" index="0" speed="13.89" length="85.00" width="3.50" shape="-1.75,182.50 -1.75,97.50"/>
    </edge>
    <edge id="W_aW" from="W" to="aW" priority="2">
        <lane id="W_aW_0" index="0" speed="11.11" length="75.00" width="3.50" shape="7.50,188.25 82.50,188.25"/>
    </edge>
    <edge id="Wm_Q" from="Wm" to="Q" priority="1">
        <lane id="Wm_Q_0" index="0" speed="11.11" length="75.00" width="3.50" shape="7.50,88.25 82.50,88.25"/>
    </edge>
    <edge id="Wm_SW" from="Wm" to="SW" priority="3">
        <lane id="Wm_SW_0" index="0" speed="13.89" length="79.00" width="3.50" shape="-1.75,82.50 -1.75,3.50"/>
    </edge>
    <edge id="Wm_W" from="Wm" to="W" priority="3">
        <lane id="Wm_W_0" index="0" speed="13.89" length="85.00" width="3.50" shape="1.75,97.50 1.75,182.50"/>
    </edge>
    <edge id="aS_Q" from="aS" to="Q" priority="1">
        <lane id="aS_Q_0" index="0" speed="11.11" length="85.00" width="3.50" shape="182.50,91.75 97.50,91.75"/>
    </edge>
    <edge id="aS_S" from="aS" to="S" priority="2">
        <lane id="aS_S_0" index="0" speed="11.11" length="75.00" width="3.50" shape="188.25,82.50 188.25,7.50"/>
    </edge>
    <edge id="aS_rS" from="aS" to="rS" priority="2">
        <lane id="aS_rS_0" index="0" speed="11.11" length="53.70" width="3.50" shape="191.75,97.50 191.75,151.20"/>
    </edge>
    <edge id="aW_Q" from="aW" to="Q" priority="1">
        <lane id="aW_Q_0" index="0" speed="11.11" length="85.00" width="3.50" shape="88.25,182.50 88.25,97.50"/>
    </edge>
    <edge id="aW_W" from="aW" to="W" priority="2">
        <lane id="aW_W_0" index="0" speed="11.11" length="75.00" width="3.50" shape="82.50,191.75 7.50,191.75"/>
    </edge>
    <edge id="aW_rW" from="aW" to="rW" priority="2">
        <lane id="aW_rW_0" index="0" speed="11.11" length="53.70" width="3.50" shape="97.50,188.25 151.20,188.25"/>
    </edge>
    <edge id="rE_E" from="rE" to="E" priority="2">
        <lane id="rE_E_0" index="0" speed="11.11" length="152.68" width="3.50" shape="229.15,188.25 381.83,188.25"/>
    </edge>
    <edge id="rE_rNE" from="rE" to="rNE" priority="4" shape="222.00,190.00 221.85,193.14 221.39,196.24 220.62,199.29 219.56,202.25 218.22,205.08 216.61,207.78 214.74,210.30 212.63,212.63">
        <lane id="rE_rNE_0" index="0" speed="8.33" length="12.04" width="3.50" shape="222.96,197.18 222.30,199.80 221.18,202.92 219.77,205.90 218.37,208.24"/>
    </edge>
    <edge id="rNE_NE" from="rNE" to="NE" priority="2">
        <lane id="rNE_NE_0" index="0" speed="11.11" length="190.55" width="3.50" shape="218.91,216.44 353.66,351.18"/>
    </edge>
    <edge id="rNE_rN" from="rNE" to="rN" priority="4" shape="212.63,212.63 210.30,214.74 207.78,216.61 205.08,218.22 202.25,219.56 199.29,220.62 196.24,221.39 193.14,221.85 190.00,222.00">
        <lane id="rNE_rN_0" index="0" speed="8.33" length="12.04" width="3.50" shape="208.24,218.37 205.90,219.77 202.92,221.18 199.80,222.30 197.18,222.96"/>
    </edge>
    <edge id="rN_N" from="rN" to="N" priority="2">
        <lane id="rN_N_0" index="0" speed="11.11" length="152.68" width="3.50" shape="191.75,229.15 191.75,381.83"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="4" shape="190.00,222.00 183.76,221.39 177.75,219.56 172.22,216.61 167.37,212.63 163.39,207.78 160.44,202.25 158.61,196.24 158.00,190.00">
        <lane id="rN_rW_0" index="0" speed="8.33" length="38.81" width="3.50" shape="182.90,222.96 177.08,221.18 171.24,218.07 166.13,213.87 161.93,208.76 158.82,202.92 156.99,196.93"/>
    </edge>
    <edge id="rS_aS" from="rS" to="aS" priority="2">
        <lane id="rS_aS_0" index="0" speed="11.11" length="53.70" width="3.50" shape="188.25,151.20 188.25,97.50"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="4" shape="190.00,158.00 196.24,158.61 202.25,160.44 207.78,163.39 212.63,167.37 216.61,172.22 219.56,177.75 221.39,183.76 222.00,190.00">
        <lane id="rS_rE_0" index="0" speed="8.33" length="38.81" width="3.50" shape="196.93,156.99 202.92,158.82 208.76,161.93 213.87,166.13 218.07,171.24 221.18,177.08 222.96,182.90"/>
    </edge>
    <edge id="rW_aW" from="rW" to="aW" priority="2">
        <lane id="rW_aW_0" index="0" speed="11.11" length="53.70" width="3.50" shape="151.20,191.75 97.50,191.75"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="4" shape="158.00,190.00 158.61,183.76 160.44,177.75 163.39,172.22 167.37,167.37 172.22,163.39 177.75,160.44 183.76,158.61 190.00,158.00">
        <lane id="rW_rS_0" index="0" speed="8.33" length="39.00" width="3.50" shape="156.99,183.07 158.82,177.08 161.93,171.24 166.13,166.13 171.24,161.93 177.08,158.82 183.07,156.99"/>
    </edge>

    <junction id="E" type="priority" x="390.00" y="190.00" incLanes="SE_E_0 rE_E_0 NE_E_0" intLanes=":E_0_0 :E_6_0 :E_2_0 :E_3_0 :E_4_0 :E_5_0" shape="393.50,182.50 386.50,182.50 385.98,184.72 385.33,185.50 384.42,186.06 383.26,186.39 381.83,186.50 381.83,193.50 383.97,193.94 384.65,194.48 385.07,195.25 385.23,196.24 385.13,197.44 392.03,198.66 392.63,195.25 393.04,192.72 393.29,190.62 393.43,188.52 393.49,185.96">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="N" type="priority" x="190.00" y="390.00" incLanes="NE_N_0 rN_N_0 NW_N_0" intLanes=":N_0_0 :N_6_0 :N_2_0 :N_3_0 :N_4_0 :N_5_0" shape="198.66,392.03 197.44,385.13 195.25,385.07 194.48,384.65 193.94,383.97 193.61,383.03 193.50,381.83 186.50,381.83 186.06,384.42 185.50,385.33 184.72,385.98 183.72,386.37 182.50,386.50 182.50,393.50 185.96,393.49 188.52,393.43 190.62,393.29 192.72,393.04 195.25,392.63">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="NE" type="priority" x="360.00" y="360.00" incLanes="E_NE_0 rNE_NE_0 N_NE_0" intLanes=":NE_0_0 :NE_6_0 :NE_2_0 :NE_3_0 :NE_4_0 :NE_5_0" shape="365.31,350.05 358.42,348.83 357.72,350.71 357.19,351.08 356.54,351.08 355.78,350.70 354.89,349.94 349.94,354.89 351.08,356.54 351.08,357.19 350.71,357.72 349.96,358.13 348.83,358.42 350.05,365.31 354.08,364.25 357.51,362.60 360.35,360.35 362.60,357.51 364.25,354.08">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="NW" type="priority" x="0.00" y="390.00" incLanes="NWx_NW_0 N_NW_0 W_NW_0" intLanes=":NW_0_0 :NW_1_0 :NW_2_0 :NW_3_0 :NW_4_0 :NW_5_0" shape="-3.50,397.50 3.50,397.50 3.94,395.28 4.50,394.50 5.28,393.94 6.28,393.61 7.50,393.50 7.50,386.50 5.28,386.06 4.50,385.50 3.94,384.72 3.61,383.72 3.50,382.50 -3.50,382.50">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="NWx" type="dead_end" x="0.00" y="480.00" incLanes="NW_NWx_0" intLanes="" shape="0.00,480.00 3.50,480.00 0.00,480.00"/>
    <junction id="Q" type="right_before_left" x="90.00" y="90.00" incLanes="aW_Q_0 aS_Q_0 Sm_Q_0 Wm_Q_0" intLanes=":Q_0_0 :Q_1_0 :Q_2_0 :Q_3_0 :Q_4_0 :Q_5_0 :Q_6_0 :Q_7_0 :Q_8_0 :Q_9_0 :Q_10_0 :Q_11_0" shape="86.50,97.50 93.50,97.50 93.94,95.28 94.50,94.50 95.28,93.94 96.28,93.61 97.50,93.50 97.50,86.50 95.28,86.06 94.50,85.50 93.94,84.72 93.61,83.72 93.50,82.50 86.50,82.50 86.06,84.72 85.50,85.50 84.72,86.06 83.72,86.39 82.50,86.50 82.50,93.50 84.72,93.94 85.50,94.50 86.06,95.28 86.39,96.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="S" type="priority" x="190.00" y="0.00" incLanes="aS_S_0 SW_S_0 Sm_S_0" intLanes=":S_0_0 :S_1_0 :S_6_0 :S_3_0 :S_7_0 :S_8_0" shape="186.50,7.50 193.50,7.50 193.19,4.14 192.28,1.39 190.75,-0.75 188.61,-2.28 185.86,-3.19 182.50,-3.50 182.50,3.50 184.72,3.94 185.50,4.50 186.06,5.28 186.39,6.28">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="110000" cont="1"/>
        <request index="3" response="000000" foes="010011" cont="0"/>
        <request index="4" response="001100" foes="001110" cont="1"/>
        <request index="5" response="000000" foes="000110" cont="1"/>
    </junction>
    <junction id="SE" type="priority" x="390.00" y="0.00" incLanes="E_SE_0 SEx_SE_0 Sm_SE_0" intLanes=":SE_0_0 :SE_6_0 :SE_2_0 :SE_3_0 :SE_4_0 :SE_5_0" shape="386.50,7.50 393.50,7.50 393.94,5.28 394.50,4.50 395.28,3.94 396.28,3.61 397.50,3.50 397.50,-3.50 382.50,-3.50 382.50,3.50 384.72,3.94 385.50,4.50 386.06,5.28 386.39,6.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="SEx" type="dead_end" x="480.00" y="0.00" incLanes="SE_SEx_0" intLanes="" shape="480.00,0.00 480.00,-3.50 480.00,0.00"/>
    <junction id="SW" type="priority" x="0.00" y="0.00" incLanes="Wm_SW_0 S_SW_0" intLanes=":SW_0_0 :SW_1_0" shape="-3.50,3.50 3.50,3.50 3.50,-3.50 1.36,-3.31 -0.39,-2.72 -1.75,-1.75 -2.72,-0.39 -3.31,1.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="Sm" type="priority" x="90.00" y="0.00" incLanes="Q_Sm_0 SE_Sm_0 S_Sm_0" intLanes=":Sm_0_0 :Sm_1_0 :Sm_2_0 :Sm_3_0 :Sm_4_0 :Sm_5_0" shape="86.50,7.50 93.50,7.50 93.94,5.28 94.50,4.50 95.28,3.94 96.28,3.61 97.50,3.50 97.50,-3.50 94.14,-3.19 91.39,-2.28 89.25,-0.75 87.72,1.39 86.81,4.14">
        <request index="0" response="101000" foes="101000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="010000" cont="0"/>
        <request index="3" response="000000" foes="110011" cont="0"/>
        <request index="4" response="001100" foes="001100" cont="0"/>
        <request index="5" response="001000" foes="001011" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="0.00" y="190.00" incLanes="NW_W_0 aW_W_0 Wm_W_0" intLanes=":W_0_0 :W_6_0 :W_2_0 :W_3_0 :W_4_0 :W_5_0" shape="-3.50,197.50 3.50,197.50 3.94,195.28 4.50,194.50 5.28,193.94 6.28,193.61 7.50,193.50 7.50,186.50 5.28,186.06 4.50,185.50 3.94,184.72 3.61,183.72 3.50,182.50 -3.50,182.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="Wm" type="priority" x="0.00" y="90.00" incLanes="W_Wm_0 Q_Wm_0 SW_Wm_0" intLanes=":Wm_0_0 :Wm_6_0 :Wm_2_0 :Wm_3_0 :Wm_4_0 :Wm_5_0" shape="-3.50,97.50 3.50,97.50 3.94,95.28 4.50,94.50 5.28,93.94 6.28,93.61 7.50,93.50 7.50,86.50 5.28,86.06 4.50,85.50 3.94,84.72 3.61,83.72 3.50,82.50 -3.50,82.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="aS" type="priority" x="190.00" y="90.00" incLanes="rS_aS_0 S_aS_0 Q_aS_0" intLanes=":aS_0_0 :aS_1_0 :aS_2_0 :aS_6_0 :aS_4_0 :aS_5_0" shape="186.50,97.50 193.50,97.50 193.50,82.50 186.50,82.50 186.06,84.72 185.50,85.50 184.72,86.06 183.72,86.39 182.50,86.50 182.50,93.50 184.72,93.94 185.50,94.50 186.06,95.28 186.39,96.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="aW" type="priority" x="90.00" y="190.00" incLanes="rW_aW_0 Q_aW_0 W_aW_0" intLanes=":aW_0_0 :aW_6_0 :aW_2_0 :aW_3_0 :aW_4_0 :aW_5_0" shape="97.50,193.50 97.50,186.50 95.28,186.06 94.50,185.50 93.94,184.72 93.61,183.72 93.50,182.50 86.50,182.50 86.06,184.72 85.50,185.50 84.72,186.06 83.72,186.39 82.50,186.50 82.50,193.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="rE" type="priority" x="222.00" y="190.00" incLanes="E_rE_0 rS_rE_0" intLanes=":rE_0_0 :rE_1_0 :rE_2_0" shape="229.15,193.50 229.15,186.50 227.21,186.08 226.41,185.55 225.73,184.82 225.17,183.87 224.73,182.72 221.18,183.07 222.01,185.97 222.47,188.18 222.59,190.05 222.39,191.92 221.91,194.15 221.18,197.09 224.74,197.27 225.65,195.17 226.32,194.44 227.12,193.92 228.07,193.60">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="190.00" y="222.00" incLanes="N_rN_0 rNE_rN_0" intLanes=":rN_0_0 :rN_1_0 :rN_2_0" shape="186.50,229.15 193.50,229.15 193.92,227.12 194.44,226.32 195.17,225.65 196.11,225.13 197.27,224.74 197.09,221.18 194.15,221.91 191.92,222.39 190.05,222.59 188.18,222.47 185.97,222.01 183.07,221.18 182.72,224.73 184.82,225.73 185.55,226.41 186.08,227.21 186.39,228.12">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rNE" type="priority" x="212.63" y="212.63" incLanes="NE_rNE_0 rE_rNE_0" intLanes=":rNE_0_0 :rNE_1_0 :rNE_2_0" shape="215.20,220.15 220.15,215.20 219.02,213.48 218.82,212.54 218.87,211.55 219.16,210.52 219.70,209.43 217.05,207.04 215.47,209.64 214.19,211.53 212.97,212.97 211.53,214.19 209.64,215.47 207.04,217.05 209.43,219.70 211.55,218.87 212.54,218.82 213.48,219.02 214.36,219.46">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="190.00" y="158.00" incLanes="aS_rS_0 rW_rS_0" intLanes=":rS_0_0 :rS_1_0 :rS_2_0" shape="196.75,158.77 197.10,155.21 195.10,154.28 194.40,153.66 193.90,152.94 193.60,152.12 193.50,151.20 186.50,151.20 186.10,152.94 185.60,153.66 184.90,154.28 184.00,154.80 182.90,155.21 183.25,158.77 186.04,157.95 188.19,157.45 190.00,157.29 191.81,157.45 193.96,157.95">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="158.00" y="190.00" incLanes="rN_rW_0 aW_rW_0" intLanes=":rW_0_0 :rW_1_0 :rW_2_0" shape="155.21,197.10 158.77,196.75 157.95,193.96 157.45,191.81 157.29,190.00 157.45,188.19 157.95,186.04 158.77,183.25 155.21,182.90 154.28,184.90 153.66,185.60 152.94,186.10 152.12,186.40 151.20,186.50 151.20,193.50 152.94,193.90 153.66,194.40 154.28,195.10 154.80,196.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>

    <junction id=":E_6_0" type="internal" x="390.83" y="187.01" incLanes=":E_1_0 NE_E_0" intLanes=":E_3_0 :E_4_0 :E_5_0"/>
    <junction id=":N_6_0" type="internal" x="193.48" y="390.25" incLanes=":N_1_0 NW_N_0" intLanes=":N_3_0 :N_4_0 :N_5_0"/>
    <junction id=":NE_6_0" type="internal" x="359.68" y="357.26" incLanes=":NE_1_0 N_NE_0" intLanes=":NE_3_0 :NE_4_0 :NE_5_0"/>
    <junction id=":S_6_0" type="internal" x="184.38" y="-1.48" incLanes=":S_2_0 :S_5_0" intLanes=":S_8_0 :S_4_0 :S_5_0"/>
    <junction id=":S_7_0" type="internal" x="184.38" y="-1.48" incLanes=":S_4_0 SW_S_0" intLanes=":S_1_0 :S_2_0 :S_3_0"/>
    <junction id=":S_8_0" type="internal" x="182.50" y="0.15" incLanes=":S_5_0" intLanes=":S_1_0 :S_2_0"/>
    <junction id=":SE_6_0" type="internal" x="388.68" y="4.49" incLanes=":SE_1_0 Sm_SE_0" intLanes=":SE_3_0 :SE_4_0 :SE_5_0"/>
    <junction id=":W_6_0" type="internal" x="-0.96" y="193.10" incLanes=":W_1_0 Wm_W_0" intLanes=":W_3_0 :W_4_0 :W_5_0"/>
    <junction id=":Wm_6_0" type="internal" x="-0.96" y="93.10" incLanes=":Wm_1_0 SW_Wm_0" intLanes=":Wm_3_0 :Wm_4_0 :Wm_5_0"/>
    <junction id=":aS_6_0" type="internal" x="190.96" y="86.90" incLanes=":aS_3_0 rS_aS_0" intLanes=":aS_0_0 :aS_1_0 :aS_5_0"/>
    <junction id=":aW_6_0" type="internal" x="93.10" y="190.96" incLanes=":aW_1_0 W_aW_0" intLanes=":aW_3_0 :aW_4_0 :aW_5_0"/>

    <connection from="E_NE" to="NE_N" fromLane="0" toLane="0" via=":NE_0_0" dir="L" state="M"/>
    <connection from="E_NE" to="NE_rNE" fromLane="0" toLane="0" via=":NE_1_0" dir="l" state="m"/>
    <connection from="E_SE" to="SE_Sm" fromLane="0" toLane="0" via=":SE_0_0" dir="r" state="M"/>
    <connection from="E_SE" to="SE_SEx" fromLane="0" toLane="0" via=":SE_1_0" dir="l" state="m"/>
    <connection from="E_rE" to="rE_rNE" fromLane="0" toLane="0" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="NE_E" to="E_rE" fromLane="0" toLane="0" via=":E_4_0" dir="r" state="M"/>
    <connection from="NE_E" to="E_SE" fromLane="0" toLane="0" via=":E_5_0" dir="s" state="M"/>
    <connection from="NE_N" to="N_NW" fromLane="0" toLane="0" via=":N_0_0" dir="s" state="M"/>
    <connection from="NE_N" to="N_rN" fromLane="0" toLane="0" via=":N_1_0" dir="l" state="m"/>
    <connection from="NE_rNE" to="rNE_rN" fromLane="0" toLane="0" via=":rNE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="NW_N" to="N_rN" fromLane="0" toLane="0" via=":N_4_0" dir="r" state="M"/>
    <connection from="NW_N" to="N_NE" fromLane="0" toLane="0" via=":N_5_0" dir="s" state="M"/>
    <connection from="NW_W" to="W_Wm" fromLane="0" toLane="0" via=":W_0_0" dir="s" state="M"/>
    <connection from="NW_W" to="W_aW" fromLane="0" toLane="0" via=":W_1_0" dir="l" state="m"/>
    <connection from="NWx_NW" to="NW_W" fromLane="0" toLane="0" via=":NW_0_0" dir="s" state="m"/>
    <connection from="NWx_NW" to="NW_N" fromLane="0" toLane="0" via=":NW_1_0" dir="l" state="m"/>
    <connection from="N_NE" to="NE_rNE" fromLane="0" toLane="0" via=":NE_4_0" dir="r" state="M"/>
    <connection from="N_NE" to="NE_E" fromLane="0" toLane="0" via=":NE_5_0" dir="R" state="M"/>
    <connection from="N_NW" to="NW_NWx" fromLane="0" toLane="0" via=":NW_2_0" dir="r" state="M"/>
    <connection from="N_NW" to="NW_W" fromLane="0" toLane="0" via=":NW_3_0" dir="l" state="M"/>
    <connection from="N_rN" to="rN_rW" fromLane="0" toLane="0" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="Q_Sm" to="Sm_SE" fromLane="0" toLane="0" via=":Sm_0_0" dir="L" state="m"/>
    <connection from="Q_Sm" to="Sm_S" fromLane="0" toLane="0" via=":Sm_1_0" dir="l" state="m"/>
    <connection from="Q_Wm" to="Wm_W" fromLane="0" toLane="0" via=":Wm_2_0" dir="r" state="m"/>
    <connection from="Q_Wm" to="Wm_SW" fromLane="0" toLane="0" via=":Wm_3_0" dir="l" state="m"/>
    <connection from="Q_aS" to="aS_S" fromLane="0" toLane="0" via=":aS_4_0" dir="r" state="m"/>
    <connection from="Q_aS" to="aS_rS" fromLane="0" toLane="0" via=":aS_5_0" dir="l" state="m"/>
    <connection from="Q_aW" to="aW_rW" fromLane="0" toLane="0" via=":aW_2_0" dir="r" state="m"/>
    <connection from="Q_aW" to="aW_W" fromLane="0" toLane="0" via=":aW_3_0" dir="l" state="m"/>
    <connection from="SE_E" to="E_NE" fromLane="0" toLane="0" via=":E_0_0" dir="s" state="M"/>
    <connection from="SE_E" to="E_rE" fromLane="0" toLane="0" via=":E_1_0" dir="l" state="m"/>
    <connection from="SE_Sm" to="Sm_Q" fromLane="0" toLane="0" via=":Sm_2_0" dir="r" state="M"/>
    <connection from="SE_Sm" to="Sm_S" fromLane="0" toLane="0" via=":Sm_3_0" dir="l" state="M"/>
    <connection from="SEx_SE" to="SE_E" fromLane="0" toLane="0" via=":SE_2_0" dir="r" state="m"/>
    <connection from="SEx_SE" to="SE_Sm" fromLane="0" toLane="0" via=":SE_3_0" dir="s" state="m"/>
    <connection from="SW_S" to="S_aS" fromLane="0" toLane="0" via=":S_2_0" dir="L" state="m"/>
    <connection from="SW_S" to="S_Sm" fromLane="0" toLane="0" via=":S_3_0" dir="l" state="M"/>
    <connection from="SW_Wm" to="Wm_Q" fromLane="0" toLane="0" via=":Wm_4_0" dir="r" state="M"/>
    <connection from="SW_Wm" to="Wm_W" fromLane="0" toLane="0" via=":Wm_5_0" dir="s" state="M"/>
    <connection from="S_SW" to="SW_Wm" fromLane="0" toLane="0" via=":SW_1_0" dir="r" state="M"/>
    <connection from="S_Sm" to="Sm_Q" fromLane="0" toLane="0" via=":Sm_4_0" dir="r" state="m"/>
    <connection from="S_Sm" to="Sm_SE" fromLane="0" toLane="0" via=":Sm_5_0" dir="l" state="m"/>
    <connection from="S_aS" to="aS_rS" fromLane="0" toLane="0" via=":aS_2_0" dir="s" state="M"/>
    <connection from="S_aS" to="aS_Q" fromLane="0" toLane="0" via=":aS_3_0" dir="l" state="m"/>
    <connection from="Sm_Q" to="Q_aS" fromLane="0" toLane="0" via=":Q_6_0" dir="r" state="M"/>
    <connection from="Sm_Q" to="Q_aW" fromLane="0" toLane="0" via=":Q_7_0" dir="s" state="="/>
    <connection from="Sm_Q" to="Q_Wm" fromLane="0" toLane="0" via=":Q_8_0" dir="l" state="="/>
    <connection from="Sm_S" to="S_aS" fromLane="0" toLane="0" via=":S_4_0" dir="l" state="m"/>
    <connection from="Sm_S" to="S_SW" fromLane="0" toLane="0" via=":S_5_0" dir="l" state="M"/>
    <connection from="Sm_SE" to="SE_SEx" fromLane="0" toLane="0" via=":SE_4_0" dir="s" state="M"/>
    <connection from="Sm_SE" to="SE_E" fromLane="0" toLane="0" via=":SE_5_0" dir="l" state="M"/>
    <connection from="W_NW" to="NW_N" fromLane="0" toLane="0" via=":NW_4_0" dir="r" state="M"/>
    <connection from="W_NW" to="NW_NWx" fromLane="0" toLane="0" via=":NW_5_0" dir="s" state="m"/>
    <connection from="W_Wm" to="Wm_SW" fromLane="0" toLane="0" via=":Wm_0_0" dir="s" state="M"/>
    <connection from="W_Wm" to="Wm_Q" fromLane="0" toLane="0" via=":Wm_1_0" dir="l" state="m"/>
    <connection from="W_aW" to="aW_Q" fromLane="0" toLane="0" via=":aW_4_0" dir="r" state="M"/>
    <connection from="W_aW" to="aW_rW" fromLane="0" toLane="0" via=":aW_5_0" dir="s" state="M"/>
    <connection from="Wm_Q" to="Q_Sm" fromLane="0" toLane="0" via=":Q_9_0" dir="r" state="M"/>
    <connection from="Wm_Q" to="Q_aS" fromLane="0" toLane="0" via=":Q_10_0" dir="s" state="="/>
    <connection from="Wm_Q" to="Q_aW" fromLane="0" toLane="0" via=":Q_11_0" dir="l" state="="/>
    <connection from="Wm_SW" to="SW_S" fromLane="0" toLane="0" via=":SW_0_0" dir="l" state="M"/>
    <connection from="Wm_W" to="W_aW" fromLane="0" toLane="0" via=":W_4_0" dir="r" state="M"/>
    <connection from="Wm_W" to="W_NW" fromLane="0" toLane="0" via=":W_5_0" dir="s" state="M"/>
    <connection from="aS_Q" to="Q_aW" fromLane="0" toLane="0" via=":Q_3_0" dir="r" state="M"/>
    <connection from="aS_Q" to="Q_Wm" fromLane="0" toLane="0" via=":Q_4_0" dir="s" state="="/>
    <connection from="aS_Q" to="Q_Sm" fromLane="0" toLane="0" via=":Q_5_0" dir="l" state="="/>
    <connection from="aS_S" to="S_Sm" fromLane="0" toLane="0" via=":S_0_0" dir="r" state="m"/>
    <connection from="aS_S" to="S_SW" fromLane="0" toLane="0" via=":S_1_0" dir="R" state="m"/>
    <connection from="aS_rS" to="rS_rE" fromLane="0" toLane="0" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="aW_Q" to="Q_Wm" fromLane="0" toLane="0" via=":Q_0_0" dir="r" state="M"/>
    <connection from="aW_Q" to="Q_Sm" fromLane="0" toLane="0" via=":Q_1_0" dir="s" state="="/>
    <connection from="aW_Q" to="Q_aS" fromLane="0" toLane="0" via=":Q_2_0" dir="l" state="="/>
    <connection from="aW_W" to="W_NW" fromLane="0" toLane="0" via=":W_2_0" dir="r" state="m"/>
    <connection from="aW_W" to="W_Wm" fromLane="0" toLane="0" via=":W_3_0" dir="l" state="m"/>
    <connection from="aW_rW" to="rW_rS" fromLane="0" toLane="0" via=":rW_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="rE_E" to="E_SE" fromLane="0" toLane="0" via=":E_2_0" dir="r" state="m"/>
    <connection from="rE_E" to="E_NE" fromLane="0" toLane="0" via=":E_3_0" dir="l" state="m"/>
    <connection from="rE_rNE" to="rNE_NE" fromLane="0" toLane="0" via=":rNE_1_0" dir="r" state="M"/>
    <connection from="rE_rNE" to="rNE_rN" fromLane="0" toLane="0" via=":rNE_2_0" dir="s" state="M"/>
    <connection from="rNE_NE" to="NE_E" fromLane="0" toLane="0" via=":NE_2_0" dir="r" state="m"/>
    <connection from="rNE_NE" to="NE_N" fromLane="0" toLane="0" via=":NE_3_0" dir="l" state="m"/>
    <connection from="rNE_rN" to="rN_N" fromLane="0" toLane="0" via=":rN_1_0" dir="r" state="M"/>
    <connection from="rNE_rN" to="rN_rW" fromLane="0" toLane="0" via=":rN_2_0" dir="s" state="M"/>
    <connection from="rN_N" to="N_NE" fromLane="0" toLane="0" via=":N_2_0" dir="r" state="m"/>
    <connection from="rN_N" to="N_NW" fromLane="0" toLane="0" via=":N_3_0" dir="l" state="m"/>
    <connection from="rN_rW" to="rW_aW" fromLane="0" toLane="0" via=":rW_0_0" dir="r" state="M"/>
    <connection from="rN_rW" to="rW_rS" fromLane="0" toLane="0" via=":rW_1_0" dir="s" state="M"/>
    <connection from="rS_aS" to="aS_Q" fromLane="0" toLane="0" via=":aS_0_0" dir="r" state="M"/>
    <connection from="rS_aS" to="aS_S" fromLane="0" toLane="0" via=":aS_1_0" dir="s" state="M"/>
    <connection from="rS_rE" to="rE_E" fromLane="0" toLane="0" via=":rE_1_0" dir="r" state="M"/>
    <connection from="rS_rE" to="rE_rNE" fromLane="0" toLane="0" via=":rE_2_0" dir="s" state="M"/>
    <connection from="rW_aW" to="aW_W" fromLane="0" toLane="0" via=":aW_0_0" dir="s" state="M"/>
    <connection from="rW_aW" to="aW_Q" fromLane="0" toLane="0" via=":aW_1_0" dir="l" state="m"/>
    <connection from="rW_rS" to="rS_aS" fromLane="0" toLane="0" via=":rS_1_0" dir="r" state="M"/>
    <connection from="rW_rS" to="rS_rE" fromLane="0" toLane="0" via=":rS_2_0" dir="s" state="M"/>

    <connection from=":E_0" to="E_NE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_1" to="E_rE" fromLane="0" toLane="0" via=":E_6_0" dir="l" state="m"/>
    <connection from=":E_6" to="E_rE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E_2" to="E_SE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_3" to="E_NE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E_4" to="E_rE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_5" to="E_SE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_0" to="N_NW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_1" to="N_rN" fromLane="0" toLane="0" via=":N_6_0" dir="l" state="m"/>
    <connection from=":N_6" to="N_rN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":N_2" to="N_NE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N_3" to="N_NW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":N_4" to="N_rN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N_5" to="N_NE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":NE_0" to="NE_N" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":NE_1" to="NE_rNE" fromLane="0" toLane="0" via=":NE_6_0" dir="l" state="m"/>
    <connection from=":NE_6" to="NE_rNE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":NE_2" to="NE_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":NE_3" to="NE_N" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":NE_4" to="NE_rNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":NE_5" to="NE_E" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":NW_0" to="NW_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":NW_1" to="NW_N" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":NW_2" to="NW_NWx" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":NW_3" to="NW_W" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":NW_4" to="NW_N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":NW_5" to="NW_NWx" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q_0" to="Q_Wm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Q_1" to="Q_Sm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q_2" to="Q_aS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Q_3" to="Q_aW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Q_4" to="Q_Wm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q_5" to="Q_Sm" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Q_6" to="Q_aS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Q_7" to="Q_aW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q_8" to="Q_Wm" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Q_9" to="Q_Sm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Q_10" to="Q_aS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q_11" to="Q_aW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":S_0" to="S_Sm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S_1" to="S_SW" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":S_2" to="S_aS" fromLane="0" toLane="0" via=":S_6_0" dir="L" state="m"/>
    <connection from=":S_6" to="S_aS" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":S_3" to="S_Sm" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":S_4" to="S_aS" fromLane="0" toLane="0" via=":S_7_0" dir="l" state="m"/>
    <connection from=":S_7" to="S_aS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":S_5" to="S_SW" fromLane="0" toLane="0" via=":S_8_0" dir="l" state="m"/>
    <connection from=":S_8" to="S_SW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":SE_0" to="SE_Sm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":SE_1" to="SE_SEx" fromLane="0" toLane="0" via=":SE_6_0" dir="l" state="m"/>
    <connection from=":SE_6" to="SE_SEx" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":SE_2" to="SE_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":SE_3" to="SE_Sm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":SE_4" to="SE_SEx" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":SE_5" to="SE_E" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":SW_0" to="SW_S" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":SW_1" to="SW_Wm" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Sm_0" to="Sm_SE" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":Sm_1" to="Sm_S" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Sm_2" to="Sm_Q" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Sm_3" to="Sm_S" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Sm_4" to="Sm_Q" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Sm_5" to="Sm_SE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":W_0" to="W_Wm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_1" to="W_aW" fromLane="0" toLane="0" via=":W_6_0" dir="l" state="m"/>
    <connection from=":W_6" to="W_aW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":W_2" to="W_NW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":W_3" to="W_Wm" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":W_4" to="W_aW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":W_5" to="W_NW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Wm_0" to="Wm_SW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Wm_1" to="Wm_Q" fromLane="0" toLane="0" via=":Wm_6_0" dir="l" state="m"/>
    <connection from=":Wm_6" to="Wm_Q" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Wm_2" to="Wm_W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Wm_3" to="Wm_SW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Wm_4" to="Wm_Q" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Wm_5" to="Wm_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":aS_0" to="aS_Q" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":aS_1" to="aS_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":aS_2" to="aS_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":aS_3" to="aS_Q" fromLane="0" toLane="0" via=":aS_6_0" dir="l" state="m"/>
    <connection from=":aS_6" to="aS_Q" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":aS_4" to="aS_S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":aS_5" to="aS_rS" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":aW_0" to="aW_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":aW_1" to="aW_Q" fromLane="0" toLane="0" via=":aW_6_0" dir="l" state="m"/>
    <connection from=":aW_6" to="aW_Q" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":aW_2" to="aW_rW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":aW_3" to="aW_W" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":aW_4" to="aW_Q" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":aW_5" to="aW_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_0" to="rE_rNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_1" to="rE_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_2" to="rE_rNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_1" to="rN_N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_2" to="rN_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rNE_0" to="rNE_rN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNE_1" to="rNE_NE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rNE_2" to="rNE_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_1" to="rS_aS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_2" to="rS_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_0" to="rW_aW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW_1" to="rW_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_2" to="rW_rS" fromLane="0" toLane="0" dir="r" state="M"/>

    <roundabout nodes="rE rN rNE rS rW" edges="rE_rNE rNE_rN rN_rW rS_rE rW_rS"/>

</net>
