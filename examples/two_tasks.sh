#!/usr/bin/env bash
# Two tasks in one knowledge file (docs/algorithm.md, D57 and D59): the sorting scenario learnt
# from a stream, then a second task on the same objects, handing over the red ones, started
# from the categories sorting formed, and beside it the same task learnt from nothing. Prints
# what each task learnt.
#
#   examples/two_tasks.sh [hybridcat binary]
set -euo pipefail
hybridcat="$(realpath "${1:-build/tools/hybridcat/hybridcat}")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

"$hybridcat" stream --seed 3 -o sorting.csv
"$hybridcat" session --quiet --kb lab.db --task sorting --stream sorting.csv >/dev/null
"$hybridcat" kb --kb lab.db new-task --name hand-over --actions hand-over,leave
# The same objects in the same order, the red ones to be handed over.
awk -F, -v OFS=, '
  /^# actions:/ { print "# actions: hand-over,leave"; next }
  /^#/ || /^type,/ { print; next }
  { $NF = ($1 ~ /^red-/) ? "hand-over" : "leave"; print }
' sorting.csv >hand-over.csv
"$hybridcat" session --quiet --kb lab.db --task hand-over --stream hand-over.csv >/dev/null
"$hybridcat" kb --kb lab.db new-task --name from-nothing --actions hand-over,leave --from-nothing
"$hybridcat" session --quiet --kb lab.db --task from-nothing --stream hand-over.csv >/dev/null
echo
"$hybridcat" kb --kb lab.db tasks
echo
"$hybridcat" kb --kb lab.db --task hand-over show
