<nodes>
    <node id="A0" x="0" y="60"/>
    <node id="A1" x="220" y="150" type="traffic_light"/>
    <node id="P" x="330" y="205"/>
    <node id="A2" x="440" y="260" type="traffic_light"/>
    <node id="A3" x="630" y="300"/>
    <node id="B0" x="170" y="420"/>
    <node id="Bm" x="250" y="60"/>
    <node id="B1" x="280" y="-40"/>
    <node id="C0" x="400" y="500"/>
    <node id="Cm" x="480" y="150"/>
    <node id="C1" x="520" y="40"/>
    <node id="W" x="0" y="430"/>
    <node id="Em" x="400" y="-20"/>
    <node id="M" x="360" y="100"/>
    <node id="N3" x="630" y="480"/>
</nodes>
