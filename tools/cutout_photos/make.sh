#!/usr/bin/env bash
# Makes the cut-out photograph set: the cut-out photographs (PNG with an alpha channel) that
# Debian ships as Tux Paint stamps (package tuxpaint-stamps-default), each placed on three plain
# backgrounds, two of them with a soft cast shadow: 92 objects, 276 JPEG images, their true
# masks (from the alpha channel) and a labels file (file,color,shape,mask,group,part) for
# `hybridcat perception-eval --labels` and `hybridcat train --photos` (docs/perception.md, "Real
# photographs"). Needs Debian's package registry (the package is about 160 MB) and ImageMagick;
# writes into ${1:-cutout-photos}, and does nothing if the set is already there.
#
#   tools/cutout_photos/make.sh [DIR]
set -euo pipefail
dir="${1:-cutout-photos}"
mkdir -p "$dir"
cd "$dir"
# stamp, color, shape: every photograph of a single whole object among the fruit, vegetable and
# nut stamps, and the red toolbox and the rubber duck. Left out: stamps with several objects
# (cherries, grapes, garlic bulbs) and slices. The color is the everyday name of the object's
# color when it is one of the four classes, else "other" (orange, purple, white, black or
# mixed); "other" shapes are neither round nor box-like. After them, from the other
# photographed stamps (animals, plants, vehicles, tools, instruments, sports, seasonal), every
# object most of whose surface has one of the four colors by its everyday name; objects of
# several colors or of a color between two names (a tennis ball, a fox, a marigold, a ginger
# root) and drawings are left out. Objects of the second set are marked 2 (the labels' "part").
objects=(
  "food/fruit/apple_fuji red circular"
  "food/fruit/apple_red red circular"
  "food/fruit/pomegranate red circular"
  "food/fruit/raspberry red circular"
  "food/fruit/strawberry red other"
  "food/fruit/Strawberry2 red other"
  "food/vegetables/chilepepper red other"
  "food/vegetables/tomato red circular"
  "household/tools/toolbox red rectangular"
  "food/fruit/apple_granny_smith green circular"
  "food/fruit/apple_green green circular"
  "food/fruit/cherimoya green other"
  "food/vegetables/broccoli green other"
  "food/vegetables/lettuce green other"
  "food/vegetables/pepper green other"
  "food/fruit/banana yellow other"
  "food/fruit/lemon yellow circular"
  "food/vegetables/corn yellow other"
  "food/vegetables/yellowpepper yellow other"
  "household/rubberduck yellow other"
  "food/fruit/kiwi brown circular"
  "food/fruit/pear brown other"
  "food/vegetables/mushroom brown other"
  "food/vegetables/potato brown circular"
  "food/nuts/almond brown circular"
  "food/nuts/pecan brown other"
  "food/nuts/walnut brown other"
  "food/nuts/walnut_shelled brown circular"
  "sports/cricketball red circular 2"
  "sports/australian_rules_football red other 2"
  "town/uk_post_box red other 2"
  "plants/flowers/rose red other 2"
  "plants/flowers/anemone_red red other 2"
  "plants/flowers/flower10 red other 2"
  "vehicles/auto/beetle red other 2"
  "vehicles/auto/sportscar2 red other 2"
  "vehicles/emergency/firetruck red other 2"
  "household/cylinder red other 2"
  "animals/lizards/iguana green other 2"
  "animals/insects/grasshopper green other 2"
  "household/wheelie_bin green other 2"
  "vehicles/masstransit/green_korean_bus green other 2"
  "plants/trees/holly_leaves green other 2"
  "plants/lettuce_bolted green other 2"
  "plants/flowers/daffodil yellow other 2"
  "plants/flowers/flower2 yellow other 2"
  "plants/flowers/flower3 yellow other 2"
  "plants/flowers/yellow-flower yellow other 2"
  "military/ammunition/old_naval_shell yellow other 2"
  "animals/amphibians/frog-1 brown other 2"
  "animals/insects/Brown_slug brown other 2"
  "animals/mammals/aquatic/otter brown other 2"
  "animals/mammals/bears/bear brown other 2"
  "animals/mammals/bears/european-bear brown other 2"
  "animals/mammals/bears/toys/edward_bear brown other 2"
  "animals/mammals/bovines/cow brown other 2"
  "animals/mammals/bovines/gnu-baby brown other 2"
  "animals/mammals/camel/camel brown other 2"
  "animals/mammals/deer/deer brown other 2"
  "animals/mammals/deer/wapiti brown other 2"
  "animals/mammals/equines/donkey brown other 2"
  "animals/mammals/equines/horse brown other 2"
  "animals/mammals/rodents/beaver brown other 2"
  "animals/mammals/rodents/marmot brown other 2"
  "animals/mammals/rodents/mouse brown other 2"
  "animals/mammals/rodents/rat brown other 2"
  "animals/marsupials/kangaroo brown other 2"
  "hobbies/music/string/cello brown other 2"
  "hobbies/music/string/guitar2 brown other 2"
  "hobbies/music/string/violin brown other 2"
  "household/dishes/utensils/pepper_grinder brown other 2"
  "plants/trees/pinecone brown other 2"
  "seasonal/christmas/Mince_Pie brown other 2"
  "seasonal/christmas/Roast_turkey brown other 2"
  "sports/football brown other 2"
  "food/fruit/Apricot_whole other circular"
  "food/fruit/apricot other circular"
  "food/fruit/avocado other other"
  "food/fruit/apple_sierra_beauty other circular"
  "food/fruit/mandarine other circular"
  "food/fruit/mango other other"
  "food/fruit/orange other circular"
  "food/fruit/orange_seville other circular"
  "food/fruit/pineapple other other"
  "food/vegetables/carrot other other"
  "food/vegetables/eggplant other other"
  "food/vegetables/garlic other other"
  "food/vegetables/onion other circular"
  "food/vegetables/pattypan_squash other other"
  "food/vegetables/pumpkin_small other circular"
  "food/vegetables/redlettuce other other"
  "food/vegetables/yam other other"
)
# name, background color, whether the object casts a shadow
backgrounds=("paper #efece4 no" "grey #a9aaa6 yes" "wood #c9ab84 yes")

if [[ -f labels.csv && $(head -n 1 labels.csv) == file,color,shape,mask,group,part ]] &&
  (($(wc -l <labels.csv) == ${#objects[@]} * ${#backgrounds[@]} + 1)); then
  exit 0
fi
if [[ ! -d extracted ]]; then  # unpacked under another name first, so a broken run is redone
  rm -rf extracted.partial tuxpaint-stamps-default_*.deb
  apt-get download tuxpaint-stamps-default >/dev/null
  dpkg -x tuxpaint-stamps-default_*.deb extracted.partial
  rm tuxpaint-stamps-default_*.deb
  mv extracted.partial extracted
fi
stamps=extracted/usr/share/tuxpaint/stamps

mkdir -p images masks
rm -f labels.csv
echo "file,color,shape,mask,group,part" >labels.csv.partial
for entry in "${objects[@]}"; do
  read -r stamp color shape part <<<"$entry"
  name=$(basename "$stamp")
  for background in "${backgrounds[@]}"; do
    read -r where fill shadow <<<"$background"
    out="images/${name}_$where.jpg"
    mask="masks/${name}_$where.png"
    object=(\( "$stamps/$stamp.png" -resize 300x240 \))
    if [[ $shadow == yes ]]; then
      convert -size 640x480 "xc:$fill" \
        \( "${object[@]}" -background black -shadow 45x6+14+10 \) -gravity center \
        -geometry +14+10 -composite "${object[@]}" -gravity center -composite \
        -quality 92 "$out"
    else
      convert -size 640x480 "xc:$fill" "${object[@]}" -gravity center -composite \
        -quality 92 "$out"
    fi
    convert -size 640x480 xc:black \( "$stamps/$stamp.png" -resize 300x240 -alpha extract \) \
      -gravity center -composite -threshold 50% -define png:exclude-chunks=date,time "$mask"
    echo "$out,$color,$shape,$mask,$name,${part:-1}" >>labels.csv.partial
  done
done
mv labels.csv.partial labels.csv
rm -rf extracted
echo "cutout photographs: $(($(wc -l <labels.csv) - 1)) images in $PWD" >&2
