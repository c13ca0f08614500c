<!-- Unsignalised T-junction: an east-west priority road, a side road from the south yielding. -->
<nodes>
    <node id="j" x="0" y="0" type="priority"/>
    <node id="w" x="-200" y="0" type="priority"/>
    <node id="e" x="200" y="0" type="priority"/>
    <node id="s" x="0" y="-200" type="priority"/>
</nodes>
