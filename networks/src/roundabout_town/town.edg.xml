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
    <edge id="rE_rNE" from="rE" to="rNE" numLanes="1" priority="4" speed="8.33" shape="282.00,250.00 281.85,253.14 281.39,256.24 280.62,259.29 279.56,262.25 278.22,265.08 276.61,267.78 274.74,270.30 272.63,272.63"/>
    <edge id="rNE_rN" from="rNE" to="rN" numLanes="1" priority="4" speed="8.33" shape="272.63,272.63 270.30,274.74 267.78,276.61 265.08,278.22 262.25,279.56 259.29,280.62 256.24,281.39 253.14,281.85 250.00,282.00"/>
    <edge id="rN_rW" from="rN" to="rW" numLanes="1" priority="4" speed="8.33" shape="250.00,282.00 243.76,281.39 237.75,279.56 232.22,276.61 227.37,272.63 223.39,267.78 220.44,262.25 218.61,256.24 218.00,250.00"/>
    <edge id="rW_rS" from="rW" to="rS" numLanes="1" priority="4" speed="8.33" shape="218.00,250.00 218.61,243.76 220.44,237.75 223.39,232.22 227.37,227.37 232.22,223.39 237.75,220.44 243.76,218.61 250.00,218.00"/>
    <edge id="rS_rE" from="rS" to="rE" numLanes="1" priority="4" speed="8.33" shape="250.00,218.00 256.24,218.61 262.25,220.44 267.78,223.39 272.63,227.37 276.61,232.22 279.56,237.75 281.39,243.76 282.00,250.00"/>
    <roundabout nodes="rE rNE rN rW rS" edges="rE_rNE rNE_rN rN_rW rW_rS rS_rE"/>
</edges>
