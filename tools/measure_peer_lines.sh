#!/usr/bin/env bash
# Ink lines against Blender 3.4 EEVEE + Freestyle on the peer scene (tests/data/peers/: the
# Blender script and its glTF export at level 2), side by side in one run: Suzanne at
# subdivision level 2, 1280x720, outlines (silhouette, border) and
# creases at Freestyle's crease angle 134° (ours: creaseAngle 46°), 2 px lines; and each without
# lines. Blender renders 16 samples; ours renders --supersample 4 (the peer figures' match) and 1
# (the lines are anti-aliased at one sample). Rounds alternate the renderers; prints each one's
# median s/frame over frames 2..N.
# Usage: tools/measure_peer_lines.sh HDSTYLIZED [FRAMES] [ROUNDS]   (needs Debian's blender)
set -euo pipefail
hd=$(realpath "${1:?hdstylized binary}")
peers=$(cd "$(dirname "${BASH_SOURCE[0]}")/../tests/data/peers" && pwd)
level=2; frames=${2:-6}; rounds=${3:-1}
out=$(mktemp -d "${TMPDIR:-/tmp}/hds-peer-lines.XXXXXX")
trap 'rm -rf "$out"' EXIT
stage="$out/toon_scene_L${level}_lines.usda"
cat >"$stage" <<USDA
#usda 1.0
(
    defaultPrim = "toon_scene_L$level"
    subLayers = [@$peers/toon_scene_L${level}_peer.usda@]
)

over "toon_scene_L$level"
{
    over "PeerLooks"
    {
        over "Toon"
        {
            over "Shader"
            {
                bool inputs:lines:outline = 1
                bool inputs:lines:crease = 1
                float inputs:lines:creaseAngle = 46
                float inputs:lines:width = 3
            }
        }
    }
}
USDA
median() { /usr/bin/python3 -c "import sys,statistics; print(f'{statistics.median(float(x) for x in sys.argv[1:]):.3f}')" "$@"; }
for round in $(seq "$rounds"); do
  for lines in --freestyle ""; do
    (cd "$peers" && env -u DISPLAY blender -b --factory-startup --python toon_scene.py -- \
       --engine EEVEE --subdiv "$level" --res 1280x720 --frames "$frames" --samples 16 $lines \
       --line-thickness 2 --outdir "$out" --prefix eevee_ --json "$out/eevee.json" >"$out/eevee.log" 2>&1)
    t=$(/usr/bin/python3 -c "import json,sys; v=[f['render_s'] for f in json.load(open(sys.argv[1]))['frames']]; print(' '.join(map(str, v[1:])))" "$out/eevee.json")
    echo "round $round EEVEE ${lines:-(no lines)} L$level s/frame median(2..$frames): $(median $t)"
  done
  for ss in 4 1; do
    for input in "$stage" "$peers/toon_scene_L${level}_peer.usda"; do
      "$hd" render "$input" -o "$out/ours_x$ss.####.png" --res 1280x720 --supersample $ss \
        --frames "1-$frames" --camera "/toon_scene_L$level/Camera/Camera" --stats "$out/ours.json" >"$out/ours.log" 2>&1
      t=$(/usr/bin/python3 -c "import json,sys; f=json.load(open(sys.argv[1]))['frames']; print(' '.join(str(sum(x['ms'].values())/1000) for x in f[1:]))" "$out/ours.json")
      l=$(/usr/bin/python3 -c "import json,sys; f=json.load(open(sys.argv[1]))['frames']; print(' '.join(str(x['ms'].get('lines',0)/1000) for x in f[1:]))" "$out/ours.json")
      [ "$input" = "$stage" ] && what="lines" || what="no lines"
      echo "round $round ours $what --supersample $ss L$level s/frame median(2..$frames): $(median $t) (line pass $(median $l))"
    done
  done
done
