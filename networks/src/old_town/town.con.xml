<connections>
    <connection from="A0_A1" to="A1_Bm" fromLane="1" toLane="1"/>
    <connection from="A0_A1" to="A1_P" fromLane="1" toLane="1"/>
    <connection from="A0_A1" to="A1_P" fromLane="2" toLane="2"/>
    <connection from="A0_A1" to="A1_P" fromLane="2" toLane="3"/>
    <connection from="A0_A1" to="A1_B0" fromLane="3" toLane="1"/>
    <connection from="P_A1" to="A1_B0" fromLane="1" toLane="1"/>
    <connection from="P_A1" to="A1_A0" fromLane="1" toLane="1"/>
    <connection from="P_A1" to="A1_A0" fromLane="2" toLane="2"/>
    <connection from="P_A1" to="A1_A0" fromLane="2" toLane="3"/>
    <connection from="P_A1" to="A1_Bm" fromLane="3" toLane="1"/>
    <connection from="P_A2" to="A2_Cm" fromLane="1" toLane="1"/>
    <connection from="P_A2" to="A2_A3" fromLane="1" toLane="1"/>
    <connection from="P_A2" to="A2_A3" fromLane="2" toLane="2"/>
    <connection from="P_A2" to="A2_A3" fromLane="2" toLane="3"/>
    <connection from="P_A2" to="A2_C0" fromLane="3" toLane="1"/>
    <connection from="A3_A2" to="A2_C0" fromLane="1" toLane="1"/>
    <connection from="A3_A2" to="A2_P" fromLane="1" toLane="1"/>
    <connection from="A3_A2" to="A2_P" fromLane="2" toLane="2"/>
    <connection from="A3_A2" to="A2_P" fromLane="2" toLane="3"/>
    <connection from="A3_A2" to="A2_Cm" fromLane="3" toLane="1"/>
</connections>
