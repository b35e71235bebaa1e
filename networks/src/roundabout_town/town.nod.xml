<nodes>
    <node id="N" x="250.00" y="450.00"/>
    <node id="NE" x="420.00" y="420.00"/>
    <node id="E" x="450.00" y="250.00"/>
    <node id="S" x="250.00" y="60.00"/>
    <node id="W" x="60.00" y="250.00"/>
    <node id="NW" x="60.00" y="450.00"/>
    <node id="SE" x="450.00" y="60.00"/>
    <node id="SW" x="60.00" y="60.00"/>
    <node id="NWx" x="60.00" y="540.00"/>
    <node id="SEx" x="540.00" y="60.00"/>
    <node id="Wm" x="60.00" y="150.00"/>
    <node id="Sm" x="150.00" y="60.00"/>
    <node id="Q" x="150.00" y="150.00"/>
    <node id="aW" x="150.00" y="250.00"/>
    <node id="aS" x="250.00" y="150.00"/>
    <node id="rE" x="282.00" y="250.00"/>
    <node id="rNE" x="272.63" y="272.63"/>
    <node id="rN" x="250.00" y="282.00"/>
    <node id="rW" x="218.00" y="250.00"/>
    <node id="rS" x="250.00" y="218.00"/>
</nodes>
