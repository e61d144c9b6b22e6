#!/usr/bin/env bash
# Evaluates perception on the real photographs that Debian ships with OpenCV (package
# opencv-doc, OpenCV's sample images), as reported in docs/perception.md. Needs Debian's package
# registry; writes into ${1:-real-photos}.
#
#   examples/real_photos.sh [DIR]
set -euo pipefail
cli="${HYBRIDCAT:-$(dirname "$0")/../build/tools/hybridcat/hybridcat}"
dir="${1:-real-photos}"
mkdir -p "$dir"
cd "$dir"
if [[ ! -d extracted ]]; then
  apt-get download opencv-doc >/dev/null
  dpkg -x opencv-doc_*.deb extracted
fi
data=extracted/usr/share/doc/opencv-doc/examples/data
# One object each, on a plain background. box.png and basketball1.png are grayscale photos, kept
# to show that perception refuses them.
cat >labels.csv <<CSV
file,color,shape,note
$data/apple.jpg,red,circular,red apple on green cloth
$data/orange.jpg,other,circular,an orange: not one of the four colors
$data/box.png,other,rectangular,grayscale photograph of a box
$data/basketball1.png,other,circular,grayscale photograph with a basketball
CSV
"$cli" perception-eval --labels labels.csv -q
"$cli" classify "$data/apple.jpg" "$data/orange.jpg" --debug debug || true
