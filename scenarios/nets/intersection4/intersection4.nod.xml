<!-- Signalised four-way intersection, two lanes per direction on every arm. -->
<nodes>
    <node id="c" x="0" y="0" type="traffic_light"/>
    <node id="n" x="0" y="200" type="priority"/>
    <node id="e" x="200" y="0" type="priority"/>
    <node id="s" x="0" y="-200" type="priority"/>
    <node id="w" x="-200" y="0" type="priority"/>
</nodes>
