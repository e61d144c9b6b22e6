#!/usr/bin/env bash
# Draws the pictures of docs/perception.md, "Several objects in one frame" (P14): the first
# held-out table of seed 99 with at least six objects, all of them found, numbered left to right
# with their answers (docs/images/scene_objects.png), and the first two scenes with a miss that
# scene-eval draws (docs/images/scene_errors_*.png: found objects numbered, missed ones
# outlined in red). Needs python3.
#
#   examples/scene_figures.sh [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${HYBRIDCAT:-$here/../build/tools/hybridcat/hybridcat}"
out="${1:-$here/../docs/images}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
size=(--width 480 --height 360)
"$cli" scene-eval -q -n 40 --seed 99 "${size[@]}" --json --figures "$work/errors" \
  --figures-limit 2 >"$work/eval.json" 2>/dev/null
table="$(python3 - "$work/eval.json" <<'PY'
import json, sys
answers = json.load(open(sys.argv[1]))["answers"]
scenes = {}
for a in answers:
    scenes.setdefault(a["scene"], []).append(a)
print(next(s for s, objects in sorted(scenes.items())
           if len(objects) >= 6 and all(o["found"] for o in objects)))
PY
)"
"$cli" render -q --max-objects 8 --seed 99 -n $((table + 1)) "${size[@]}" -o "$work/tables" \
  >/dev/null
name="$(printf 'table_%05d' "$table")"
"$cli" classify --all-objects "$work/tables/$name.png" --debug "$work/debug" >/dev/null
cp "$work/debug/${name}_objects.png" "$out/scene_objects.png"
i=1
for figure in $(ls "$work/errors" | sort -t_ -k2 -n); do
  cp "$work/errors/$figure" "$out/scene_errors_$i.png"
  i=$((i + 1))
done
echo "wrote $out/scene_objects.png (table $table) and $((i - 1)) pictures of errors"
