<edges>
    <edge id="W_NW" from="W" to="NW" numLanes="1" priority="3" speed="13.89"/>
    <edge id="NW_W" from="NW" to="W" numLanes="1" priority="3" speed="13.89"/>
    <edge id="NW_N" from="NW" to="N" numLanes="1" priority="3" speed="13.89"/>
    <edge id="N_NW" from="N" to="NW" numLanes="1" priority="3" speed="13.89"/>
    <edge id="N_NE" from="N" to="NE" numLanes="1" priority="3" speed="13.89"/>
    <edge id="NE_N" from="NE" to="N" numLanes="1" priority="3" speed="13.89"/>
    <edge id="NE_E" from="NE" to="E" numLanes="1" priority="3" speed="13.89"/>
    <edge id="E_NE" from="E" to="NE" numLanes="1" priority="3" speed="13.89"/>
    <edge id="E_SE" from="E" to="SE" numLanes="1" priority="3" speed="13.89"/>
    <edge id="SE_E" from="SE" to="E" numLanes="1" priority="3" speed="13.89"/>
    <edge id="SE_Sm" from="SE" to="Sm" numLanes="1" priority="3" speed="13.89"/>
    <edge id="Sm_SE" from="Sm" to="SE" numLanes="1" priority="3" speed="13.89"/>
    <edge id="Sm_S" from="Sm" to="S" numLanes="1" priority="3" speed="13.89"/>
    <edge id="S_Sm" from="S" to="Sm" numLanes="1" priority="3" speed="13.89"/>
    <edge id="S_SW" from="S" to="SW" numLanes="1" priority="3" speed="13.89"/>
    <edge id="SW_S" from="SW" to="S" numLanes="1" priority="3" speed="13.89"/>
    <edge id="SW_Wm" from="SW" to="Wm" numLanes="1" priority="3" speed="13.89"/>
    <edge id="Wm_SW" from="Wm" to="SW" numLanes="1" priority="3" speed="13.89"/>
    <edge id="Wm_W" from="Wm" to="W" numLanes="1" priority="3" speed="13.89"/>
    <edge id="W_Wm" from="W" to="Wm" numLanes="1" priority="3" speed="13.89"/>
    <edge id="NW_NWx" from="NW" to="NWx" numLanes="1" priority="2" speed="13.89"/>
    <edge id="NWx_NW" from="NWx" to="NW" numLanes="1" priority="2" speed="13.89"/>
    <edge id="SE_SEx" from="SE" to="SEx" numLanes="1" priority="2" speed="13.89"/>
    <edge id="SEx_SE" from="SEx" to="SE" numLanes="1" priority="2" speed="13.89"/>
    <edge id="rN_N" from="rN" to="N" numLanes="1" priority="2" speed="11.11"/>
    <edge id="N_rN" from="N" to="rN" numLanes="1" priority="2" speed="11.11"/>
    <edge id="rNE_NE" from="rNE" to="NE" numLanes="1" priority="2" speed="11.11"/>
    <edge id="NE_rNE" from="NE" to="rNE" numLanes="1" priority="2" speed="11.11"/>
    <edge id="rE_E" from="rE" to="E" numLanes="1" priority="2" speed="11.11"/>
    <edge id="E_rE" from="E" to="rE" numLanes="1" priority="2" speed="11.11"/>
    <edge id="rS_aS" from="rS" to="aS" numLanes="1" priority="2" speed="11.11"/>
    <edge id="aS_rS" from="aS" to="rS" numLanes="1" priority="2" speed="11.11"/>
    <edge id="aS_S" from="aS" to="S" numLanes="1" priority="2" speed="11.11"/>
    <edge id="S_aS" from="S" to="aS" numLanes="1" priority="2" speed="11.11"/>
    <edge id="rW_aW" from="rW" to="aW" numLanes="1" priority="2" speed="11.11"/>
    <edge id="aW_rW" from="aW" to="rW" numLanes="1" priority="2" speed="11.11"/>
    <edge id="aW_W" from="aW" to="W" numLanes="1" priority="2" speed="11.11"/>
    <edge id="W_aW" from="W" to="aW" numLanes="1" priority="2" speed="11.11"/>
    <edge id="Q_Wm" from="Q" to="Wm" numLanes="1" priority="1" speed="11.11"/>
    <edge id="Wm_Q" from="Wm" to="Q" numLanes="1" priority="1" speed="11.11"/>
    <edge id="Q_Sm" from="Q" to="Sm" numLanes="1" priority="1" speed="11.11"/>
    <edge id="Sm_Q" from="Sm" to="Q" numLanes="1" priority="1" speed="11.11"/>
    <edge id="Q_aW" from="Q" to="aW" numLanes="1" priority="1" speed="11.11"/>
    <edge id="aW_Q" from="aW" to="Q" numLanes="1" priority="1" speed="11.11"/>
    <edge id="Q_aS" from="Q" to="aS" numLanes="1" priority="1" speed="11.11"/>
    <edge id="aS_Q" from="aS" to="Q" numLanes="1" priority="1" speed="11.11"/>
    <edge id="rE_rNE" from="rE" to="rNE" numLanes="1" priority="4" speed="8.33" shape="274.00,250.00 273.88,252.35 273.54,254.68 272.97,256.97 272.17,259.18 271.17,261.31 269.96,263.33 268.55,265.23 266.97,266.97"/>
    <edge id="rNE_rN" from="rNE" to="rN" numLanes="1" priority="4" speed="8.33" shape="266.97,266.97 265.23,268.55 263.33,269.96 261.31,271.17 259.18,272.17 256.97,272.97 254.68,273.54 252.35,273.88 250.00,274.00"/>
    <edge id="rN_rW" from="rN" to="rW" numLanes="1" priority="4" speed="8.33" shape="250.00,274.00 245.32,273.54 240.82,272.17 236.67,269.96 233.03,266.97 230.04,263.33 227.83,259.18 226.46,254.68 226.00,250.00"/>
    <edge id="rW_rS" from="rW" to="rS" numLanes="1" priority="4" speed="8.33" shape="226.00,250.00 226.46,245.32 227.83,240.82 230.04,236.67 233.03,233.03 236.67,230.04 240.82,227.83 245.32,226.46 250.00,226.00"/>
    <edge id="rS_rE" from="rS" to="rE" numLanes="1" priority="4" speed="8.33" shape="250.00,226.00 254.68,226.46 259.18,227.83 263.33,230.04 266.97,233.03 269.96,236.67 272.17,240.82 273.54,245.32 274.00,250.00"/>
    <roundabout nodes="rE rNE rN rW rS" edges="rE_rNE rNE_rN rN_rW rW_rS rS_rE"/>
</edges>
