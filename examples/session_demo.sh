#!/usr/bin/env bash
# A short supervisor session with typed feature vectors and rewards, then the knowledge graph
# of a finished sorting scenario. Produces the transcript and picture shown in README.md.
#   examples/session_demo.sh [path/to/hybridcat] [output folder]
set -euo pipefail
hybridcat="${1:-build/tools/hybridcat/hybridcat}"
out="${2:-session-demo}"
rm -rf "$out" && mkdir -p "$out"

# Objects (color red green yellow brown; shape circular rectangular), each followed by the
# supervisor's reward: the name of the right action, or a word (+, -, 0, good, bad, ...).
printf '%s\n' \
  "1 0 0 0 1 0" "fruit-basket" \
  "0.9 0 0 0.1 0.95 0.05" "fruit-basket" \
  "0 0.1 0.9 0 0.1 0.9" "toy-box" \
  "0 0.9 0.1 0 0.05 0.95" "toy-box" \
  "0.1 0 0 0.9 0.9 0.1" "rubbish-bin" \
  "undo" \
  "0.05 0 0 0.95 1 0" "rubbish-bin" \
  "0.85 0.05 0 0.1 0.9 0.1" "good" |
  "$hybridcat" session --kb "$out/demo.db" --seed 3

"$hybridcat" stream --seed 4 -o "$out/objects.csv"
"$hybridcat" session --kb "$out/sorting.db" --stream "$out/objects.csv" --quiet | tail -n 1
"$hybridcat" kb --kb "$out/sorting.db" graph -o "$out/knowledge_graph.png"
