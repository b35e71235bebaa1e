<edges>
    <edge id="SWc_S1" from="SWc" to="S1" numLanes="1" speed="13.89" priority="3"/>
    <edge id="S1_SWc" from="S1" to="SWc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="S1_Soff" from="S1" to="Soff" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Soff_S1" from="Soff" to="S1" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Soff_Son" from="Soff" to="Son" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Son_Soff" from="Son" to="Soff" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Son_S2" from="Son" to="S2" numLanes="1" speed="13.89" priority="3"/>
    <edge id="S2_Son" from="S2" to="Son" numLanes="1" speed="13.89" priority="3"/>
    <edge id="S2_SEc" from="S2" to="SEc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="SEc_S2" from="SEc" to="S2" numLanes="1" speed="13.89" priority="3"/>
    <edge id="S1_S1x" from="S1" to="S1x" numLanes="1" speed="13.89" priority="2"/>
    <edge id="S1x_S1" from="S1x" to="S1" numLanes="1" speed="13.89" priority="2"/>
    <edge id="S2_S2x" from="S2" to="S2x" numLanes="1" speed="13.89" priority="2"/>
    <edge id="S2x_S2" from="S2x" to="S2" numLanes="1" speed="13.89" priority="2"/>
    <edge id="SWc_WS" from="SWc" to="WS" numLanes="1" speed="13.89" priority="3"/>
    <edge id="WS_SWc" from="WS" to="SWc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="WS_WN" from="WS" to="WN" numLanes="1" speed="13.89" priority="3"/>
    <edge id="WN_WS" from="WN" to="WS" numLanes="1" speed="13.89" priority="3"/>
    <edge id="WN_NWc" from="WN" to="NWc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="NWc_WN" from="NWc" to="WN" numLanes="1" speed="13.89" priority="3"/>
    <edge id="WS_E0" from="WS" to="E0" numLanes="3" speed="16.67" priority="6" shape="0,-40 20,-25 45,-10 75,-4 100,-3"/>
    <edge id="E0_E1" from="E0" to="E1" numLanes="3" speed="27.78" priority="10"/>
    <edge id="E1_Ed" from="E1" to="Ed" numLanes="4" speed="27.78" priority="10"/>
    <edge id="Ed_E2" from="Ed" to="E2" numLanes="3" speed="27.78" priority="10"/>
    <edge id="E2_E3" from="E2" to="E3" numLanes="4" speed="27.78" priority="10"/>
    <edge id="E3_ES" from="E3" to="ES" numLanes="3" speed="16.67" priority="6" shape="700,-3 740,-4 770,-12 790,-25 800,-40"/>
    <edge id="Ed_Soff" from="Ed" to="Soff" numLanes="1" speed="16.67" priority="5" shape="332,-15 355,-20 375,-32 390,-55 398,-85 400,-120"/>
    <edge id="Son_E2" from="Son" to="E2" numLanes="1" speed="16.67" priority="5" shape="470,-120 473,-85 483,-55 500,-32 525,-18 558,-13.5"/>
    <edge id="NEc_N1" from="NEc" to="N1" numLanes="1" speed="13.89" priority="3"/>
    <edge id="N1_NEc" from="N1" to="NEc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="N1_Noff" from="N1" to="Noff" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Noff_N1" from="Noff" to="N1" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Noff_Non" from="Noff" to="Non" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Non_Noff" from="Non" to="Noff" numLanes="1" speed="13.89" priority="3"/>
    <edge id="Non_N2" from="Non" to="N2" numLanes="1" speed="13.89" priority="3"/>
    <edge id="N2_Non" from="N2" to="Non" numLanes="1" speed="13.89" priority="3"/>
    <edge id="N2_NWc" from="N2" to="NWc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="NWc_N2" from="NWc" to="N2" numLanes="1" speed="13.89" priority="3"/>
    <edge id="N1_N1x" from="N1" to="N1x" numLanes="1" speed="13.89" priority="2"/>
    <edge id="N1x_N1" from="N1x" to="N1" numLanes="1" speed="13.89" priority="2"/>
    <edge id="N2_N2x" from="N2" to="N2x" numLanes="1" speed="13.89" priority="2"/>
    <edge id="N2x_N2" from="N2x" to="N2" numLanes="1" speed="13.89" priority="2"/>
    <edge id="NEc_EN" from="NEc" to="EN" numLanes="1" speed="13.89" priority="3"/>
    <edge id="EN_NEc" from="EN" to="NEc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="EN_ES" from="EN" to="ES" numLanes="1" speed="13.89" priority="3"/>
    <edge id="ES_EN" from="ES" to="EN" numLanes="1" speed="13.89" priority="3"/>
    <edge id="ES_SEc" from="ES" to="SEc" numLanes="1" speed="13.89" priority="3"/>
    <edge id="SEc_ES" from="SEc" to="ES" numLanes="1" speed="13.89" priority="3"/>
    <edge id="EN_W0" from="EN" to="W0" numLanes="3" speed="16.67" priority="6" shape="800,40 780,25 755,10 725,4 700,3"/>
    <edge id="W0_W1" from="W0" to="W1" numLanes="3" speed="27.78" priority="10"/>
    <edge id="W1_Wd" from="W1" to="Wd" numLanes="4" speed="27.78" priority="10"/>
    <edge id="Wd_W2" from="Wd" to="W2" numLanes="3" speed="27.78" priority="10"/>
    <edge id="W2_W3" from="W2" to="W3" numLanes="4" speed="27.78" priority="10"/>
    <edge id="W3_WN" from="W3" to="WN" numLanes="3" speed="16.67" priority="6" shape="100,3 60,4 30,12 10,25 0,40"/>
    <edge id="Wd_Noff" from="Wd" to="Noff" numLanes="1" speed="16.67" priority="5" shape="468,15 445,20 425,32 410,55 402,85 400,120"/>
    <edge id="Non_W2" from="Non" to="W2" numLanes="1" speed="16.67" priority="5" shape="330,120 327,85 317,55 300,32 275,18 242,13.5"/>
</edges>
