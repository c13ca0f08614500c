#!/usr/bin/env bash
# wrft scenarios show writes a scenario file that wrft render loads into the same scenario: a
# navval scenario (a suite render does not search by default) is refused by name alone with the
# way to find it, then rendered by --suite and from its shown file, and the frames must be equal.
#   tests/show_then_render.sh WRFT OUT_DIR
set -euo pipefail
WRFT=${1:?usage: show_then_render.sh WRFT OUT_DIR}
D=${2:?usage: show_then_render.sh WRFT OUT_DIR}
rm -rf "$D" && mkdir -p "$D"
if refusal=$("$WRFT" render --scenario rural_curves_3000 --out "$D/x" 2>&1); then
  echo "FAIL: a scenario render does not search was rendered"; exit 1
fi
grep -q "for another suite's scenario add --suite SUITE" <<<"$refusal" ||
  { echo "FAIL: the refusal does not say what to do: $refusal"; exit 1; }
"$WRFT" render --suite navval --scenario rural_curves_3000 --time 0.5 --scale 0.0625 \
  --out "$D/by-suite"
"$WRFT" scenarios show rural_curves_3000 --suite navval > "$D/rc.yaml"
"$WRFT" render --scenario "$D/rc.yaml" --time 0.5 --scale 0.0625 --out "$D/from-file"
for f in front_rgb front_depth front_semantic mosaic; do
  cmp "$D/by-suite/$f.png" "$D/from-file/$f.png"
done
echo "show_then_render: the shown file renders the same frames"
