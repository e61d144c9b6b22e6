#!/usr/bin/env bash
# Draws the open-set trade-off of docs/perception.md (P12) into docs/images/open_set_curve.png:
# for every limit on the color novelty, the share of known-color objects still answered right
# against the share of other-color objects called unknown, on 1000 held-out renders with
# unknown colors (seed 7) and, when the cut-out photograph sets of tools/cutout_photos/make.sh
# are in DIR, on their plain and textured pictures. Needs gnuplot and python3.
#
#   examples/open_set_curve.sh [DIR] [OUT.png]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${HYBRIDCAT:-$here/../build/tools/hybridcat/hybridcat}"
photos="${1:-cutout-photos}"
out="${2:-$here/../docs/images/open_set_curve.png}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$cli" perception-eval -q --json --other -n 1000 >"$work/renders.json"
sets=(renders)
if [[ -f "$photos/labels.csv" ]]; then
  (cd "$photos" && "$cli" perception-eval -q --json --labels labels.csv) >"$work/plain.json"
  (cd "$photos" && "$cli" perception-eval -q --json --labels textured.csv) >"$work/textured.json"
  sets+=(plain textured)
fi
# One line per limit: share of others called unknown, share of known colors answered right.
for set in "${sets[@]}"; do
  python3 - "$work/$set.json" >"$work/$set.dat" <<'PY'
import json, sys
answers = json.load(open(sys.argv[1]))["answers"]
known = {"red", "green", "yellow", "brown"}
for step in range(0, 201):
    limit = 0.25 + step * 0.025
    right = others = rejected = total = 0
    for a in answers:
        unknown = a.get("color_novelty") is not None and a["color_novelty"] > limit
        if a["color"] in known:
            total += 1
            right += (not unknown) and a["color_answer"] == a["color"]
        else:
            others += 1
            rejected += unknown
    print(f"{limit:.3f} {rejected / others:.4f} {right / total:.4f}")
PY
done
plot="'$work/renders.dat' using 2:3 with lines lw 2 lc 1 title 'renders, seed 7 (1000)'"
plot+=", '$work/renders.dat' every ::30::30 using 2:3 with points pt 7 ps 1.5 lc 1 notitle"
if [[ ${#sets[@]} -gt 1 ]]; then
  plot+=", '$work/plain.dat' using 2:3 with lines lw 2 lc 2 title 'cut-out photographs, plain (276)'"
  plot+=", '$work/plain.dat' every ::30::30 using 2:3 with points pt 7 ps 1.5 lc 2 notitle"
  plot+=", '$work/textured.dat' using 2:3 with lines lw 2 lc 3 title 'cut-out photographs, textured (460)'"
  plot+=", '$work/textured.dat' every ::30::30 using 2:3 with points pt 7 ps 1.5 lc 3 notitle"
fi
gnuplot <<GP
set terminal pngcairo size 800,560 font ',11'
set output '$out'
set title "Unknown colors: every limit on the color novelty (dots: the default limit, 1)"
set xlabel "share of other-color objects called unknown"
set ylabel "share of known-color objects answered right"
set xrange [0:1]
set yrange [0:1]
set grid
set key bottom left
plot $plot
GP
echo "wrote $out"
