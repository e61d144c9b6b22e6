#!/usr/bin/env bash
# Evaluates perception on photographs of real objects, the cut-out photograph set of
# tools/cutout_photos/make.sh (92 objects, 276 images), as reported in docs/perception.md. The
# shipped models were trained on these photographs, so the first evaluation measures how well
# they fit them; the cross-validation (five folds by object) measures what the same training
# does on objects it has not seen, next to the same training without photographs. Needs
# Debian's package registry and ImageMagick; writes into ${1:-cutout-photos}.
#
#   examples/cutout_photos.sh [DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${HYBRIDCAT:-$here/../build/tools/hybridcat/hybridcat}"
dir="${1:-cutout-photos}"
"$here/../tools/cutout_photos/make.sh" "$dir"
cd "$dir"
"$cli" perception-eval --labels labels.csv -q
# The three pictures of an object share its group, so they are held out together.
"$cli" perception-eval --labels labels.csv -q --cross-validate 5
