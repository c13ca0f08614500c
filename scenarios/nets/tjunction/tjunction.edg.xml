<edges>
    <edge id="w_in" from="w" to="j" numLanes="1" speed="13.89" priority="2"/>
    <edge id="w_out" from="j" to="w" numLanes="1" speed="13.89" priority="2"/>
    <edge id="e_in" from="e" to="j" numLanes="1" speed="13.89" priority="2"/>
    <edge id="e_out" from="j" to="e" numLanes="1" speed="13.89" priority="2"/>
    <edge id="s_in" from="s" to="j" numLanes="1" speed="11.11" priority="1"/>
    <edge id="s_out" from="j" to="s" numLanes="1" speed="11.11" priority="1"/>
</edges>
