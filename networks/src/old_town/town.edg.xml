<edges>
    <edge id="A0_A1" from="A0" to="A1" numLanes="4" speed="13.89" priority="5" shape="0,60 110,95 220,150">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="A1_A0" from="A1" to="A0" numLanes="4" speed="13.89" priority="5" shape="220,150 110,95 0,60">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="A1_P" from="A1" to="P" numLanes="4" speed="13.89" priority="5">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="P_A1" from="P" to="A1" numLanes="4" speed="13.89" priority="5">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="P_A2" from="P" to="A2" numLanes="4" speed="13.89" priority="5">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="A2_P" from="A2" to="P" numLanes="4" speed="13.89" priority="5">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="A2_A3" from="A2" to="A3" numLanes="4" speed="13.89" priority="5" shape="440,260 500,285 560,300 630,300">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="A3_A2" from="A3" to="A2" numLanes="4" speed="13.89" priority="5" shape="630,300 560,300 500,285 440,260">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="B0_A1" from="B0" to="A1" numLanes="2" speed="11.11" priority="2" shape="170,420 172,330 190,240 220,150">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A1_B0" from="A1" to="B0" numLanes="2" speed="11.11" priority="2" shape="220,150 190,240 172,330 170,420">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A1_Bm" from="A1" to="Bm" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Bm_A1" from="Bm" to="A1" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Bm_B1" from="Bm" to="B1" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="B1_Bm" from="B1" to="Bm" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="C0_A2" from="C0" to="A2" numLanes="2" speed="11.11" priority="2" shape="400,500 405,400 440,260">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A2_C0" from="A2" to="C0" numLanes="2" speed="11.11" priority="2" shape="440,260 405,400 400,500">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A2_Cm" from="A2" to="Cm" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Cm_A2" from="Cm" to="A2" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Cm_C1" from="Cm" to="C1" numLanes="2" speed="11.11" priority="2" shape="480,150 505,95 520,40">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="C1_Cm" from="C1" to="Cm" numLanes="2" speed="11.11" priority="2" shape="520,40 505,95 480,150">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="B0_C0" from="B0" to="C0" numLanes="2" speed="11.11" priority="2" shape="170,420 260,480 400,500">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="C0_B0" from="C0" to="B0" numLanes="2" speed="11.11" priority="2" shape="400,500 260,480 170,420">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="W_B0" from="W" to="B0" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="B0_W" from="B0" to="W" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A0_W" from="A0" to="W" numLanes="2" speed="11.11" priority="2" shape="0,60 -20,250 0,430">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="W_A0" from="W" to="A0" numLanes="2" speed="11.11" priority="2" shape="0,430 -20,250 0,60">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A0_B1" from="A0" to="B1" numLanes="2" speed="11.11" priority="2" shape="0,60 100,-20 280,-40">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="B1_A0" from="B1" to="A0" numLanes="2" speed="11.11" priority="2" shape="280,-40 100,-20 0,60">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="B1_Em" from="B1" to="Em" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Em_B1" from="Em" to="B1" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Em_C1" from="Em" to="C1" numLanes="2" speed="11.11" priority="2" shape="400,-20 470,0 520,40">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="C1_Em" from="C1" to="Em" numLanes="2" speed="11.11" priority="2" shape="520,40 470,0 400,-20">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="C1_A3" from="C1" to="A3" numLanes="2" speed="11.11" priority="2" shape="520,40 610,120 650,210 630,300">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A3_C1" from="A3" to="C1" numLanes="2" speed="11.11" priority="2" shape="630,300 650,210 610,120 520,40">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="A3_N3" from="A3" to="N3" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="N3_A3" from="N3" to="A3" numLanes="2" speed="11.11" priority="2">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="N3_C0" from="N3" to="C0" numLanes="2" speed="11.11" priority="2" shape="630,480 520,520 400,500">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="C0_N3" from="C0" to="N3" numLanes="2" speed="11.11" priority="2" shape="400,500 520,520 630,480">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="P_M" from="P" to="M" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="M_P" from="M" to="P" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="M_Em" from="M" to="Em" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Em_M" from="Em" to="M" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="M_Bm" from="M" to="Bm" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Bm_M" from="Bm" to="M" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="M_Cm" from="M" to="Cm" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="Cm_M" from="Cm" to="M" numLanes="2" speed="11.11" priority="1">
        <lane index="0" allow="pedestrian" width="2.5"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
</edges>
