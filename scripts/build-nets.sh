#!/usr/bin/env bash
# Rebuilds every shipped SUMO network in scenarios/nets/ from the sources kept next to it (plain
# XML nodes/edges for netconvert, or a netgenerate configuration), with the installed SUMO.
set -euo pipefail
cd "$(dirname "$0")/../scenarios/nets"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
common=(--default.lanewidth 3.5 --no-turnarounds true --offset.disable-normalization true --output.street-names false
        --no-warnings true --xml-validation never)
for name in merge intersection4 tjunction rural_curvy; do
  netconvert -n "$name/$name.nod.xml" -e "$name/$name.edg.xml" -o "$name/$name.net.xml" "${common[@]}"
done
netconvert -n roundabout/roundabout.nod.xml -e roundabout/roundabout.edg.xml \
  -o roundabout/roundabout.net.xml --roundabouts.guess true "${common[@]}"
netgenerate -c grid_town/netgenerate.cfg -o grid_town/grid_town.net.xml --no-warnings true \
  --default.lanewidth 3.5 \
  --xml-validation never
echo "built: $(ls */*.net.xml | tr '\n' ' ')"
