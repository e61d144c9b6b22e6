#!/usr/bin/env bash
# Evaluates perception on photographs of real objects, the cut-out photograph sets of
# tools/cutout_photos/make.sh (92 objects on plain and on textured backgrounds), as reported in
# docs/perception.md: first the shipped models, which never saw these photographs, in both
# segmentation modes; how well the features alone separate the labels (nearest pictures); then
# what training on them buys, by cross-validation in five folds by object and by training on
# one of the plain set's two halves and testing on the other. Needs Debian's package registry
# and ImageMagick; writes into ${1:-cutout-photos}.
#
#   examples/cutout_photos.sh [DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${HYBRIDCAT:-$here/../build/tools/hybridcat/hybridcat}"
dir="${1:-cutout-photos}"
"$here/../tools/cutout_photos/make.sh" "$dir"
cd "$dir"
for mode in accurate fast; do
  "$cli" perception-eval --labels labels.csv -q --mode "$mode"
  "$cli" perception-eval --labels textured.csv -q --mode "$mode"
done
# How far the features alone separate the labels: each picture by its nearest pictures of other
# objects.
for k in 1 3 5 9 25; do
  "$cli" perception-eval --labels labels.csv -q --neighbours "$k"
  "$cli" perception-eval --labels textured.csv -q --neighbours "$k"
done
# The three pictures of an object share its group, so they are held out together.
"$cli" perception-eval --labels labels.csv -q --cross-validate 5
# Train on one part (the first: fruit, vegetables and nuts; the second: everything else) and
# perceive the other.
for part in 1 2; do
  awk -F, -v part="$part" 'NR == 1 || $6 == part' labels.csv >"part$part.csv"
done
for part in 1 2; do
  other=$((3 - part))
  "$cli" train -q --photos "part$part.csv" -o "models-part$part" >/dev/null
  "$cli" perception-eval --labels "part$other.csv" --models "models-part$part" -q
done
