#!/usr/bin/env bash
# Makes the cut-out photograph sets: the cut-out photographs (PNG with an alpha channel) that
# Debian ships as Tux Paint stamps (package tuxpaint-stamps-default), 92 objects, each placed on
# three plain backgrounds, two of them with a soft cast shadow (276 JPEG images, labels.csv),
# and on five mildly textured ones, tiles of GIMP's photographic patterns (package gimp-data),
# all with a shadow (460 images, textured.csv); their true masks (from the alpha channel) and
# the labels files (file,color,shape,mask,group,part) are for `hybridcat perception-eval
# --labels` and `hybridcat train --photos` (docs/perception.md, "Real photographs"). Needs
# Debian's package registry (the packages are about 175 MB) and ImageMagick; writes into
# ${1:-cutout-photos}, and does nothing if both sets are already there.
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
# name, what the background is (an ImageMagick color, or a tile of a GIMP pattern), whether the
# object casts a shadow, and the labels file the picture goes to: three plain backgrounds
# (labels.csv), then one textured background (textured.csv) per tile below.
backgrounds=("paper xc:#efece4 no labels" "grey xc:#a9aaa6 yes labels" "wood xc:#c9ab84 yes labels")
# tile, GIMP pattern: the photographic patterns of wood grain from light to dark, crinkled paper
# and slate; each object casts a shadow on them.
tiles=("oak Wood/wood1" "darkwood Wood/wood4" "palewood Wood/wood5" "crinkled Paper/crinklepaper"
  "slate Stone/slate")
for entry in "${tiles[@]}"; do
  read -r tile _ <<<"$entry"
  backgrounds+=("$tile tile:tiles/$tile.png yes textured")
done
header=file,color,shape,mask,group,part

complete() {  # labels file (without .csv): has it a row per object and background of its own?
  local count=0 background
  for background in "${backgrounds[@]}"; do
    [[ ${background##* } == "$1" ]] && count=$((count + 1))
  done
  [[ -f $1.csv && $(head -n 1 "$1.csv") == "$header" ]] &&
    (($(wc -l <"$1.csv") == ${#objects[@]} * count + 1))
}
if complete labels && complete textured; then
  exit 0
fi
# Each package is unpacked under another name first, so an interrupted run is redone.
unpack() {  # package, directory
  if [[ ! -d $2 ]]; then
    rm -rf "$2.partial" "$1"_*.deb
    apt-get download "$1" >/dev/null
    dpkg -x "$1"_*.deb "$2.partial"
    rm "$1"_*.deb
    mv "$2.partial" "$2"
  fi
}
unpack tuxpaint-stamps-default extracted
unpack gimp-data extracted-gimp
stamps=extracted/usr/share/tuxpaint/stamps

# A GIMP pattern (.pat) is a header of big-endian 32-bit fields (header size, version, width,
# height, bytes per pixel, magic, then the name) followed by the raw pixels.
field() { od -An -tu1 -j "$2" -N4 "$1" | awk '{ print (($1 * 256 + $2) * 256 + $3) * 256 + $4 }'; }
mkdir -p tiles
for entry in "${tiles[@]}"; do
  read -r tile pattern <<<"$entry"
  pat="extracted-gimp/usr/share/gimp/2.0/patterns/$pattern.pat"
  case $(field "$pat" 16) in
    1) format=gray ;;
    3) format=rgb ;;
    *) echo "$pat: not a gray or RGB pattern" >&2 && exit 1 ;;
  esac
  # Always saved as RGB: on a grey tile ImageMagick would otherwise write grey pictures.
  tail -c +$(($(field "$pat" 0) + 1)) "$pat" |
    convert -size "$(field "$pat" 8)x$(field "$pat" 12)" -depth 8 "$format:-" \
      -colorspace sRGB -type TrueColor "PNG24:tiles/$tile.png"
done

mkdir -p images masks
rm -f labels.csv textured.csv
echo "$header" >labels.csv.partial
echo "$header" >textured.csv.partial
for entry in "${objects[@]}"; do
  read -r stamp color shape part <<<"$entry"
  name=$(basename "$stamp")
  for background in "${backgrounds[@]}"; do
    read -r where fill shadow labels <<<"$background"
    out="images/${name}_$where.jpg"
    mask="masks/${name}_$where.png"
    object=(\( "$stamps/$stamp.png" -resize 300x240 \))
    if [[ $shadow == yes ]]; then
      convert -size 640x480 "$fill" \
        \( "${object[@]}" -background black -shadow 45x6+14+10 \) -gravity center \
        -geometry +14+10 -composite "${object[@]}" -gravity center -composite \
        -quality 92 "$out"
    else
      convert -size 640x480 "$fill" "${object[@]}" -gravity center -composite \
        -quality 92 "$out"
    fi
    convert -size 640x480 xc:black \( "$stamps/$stamp.png" -resize 300x240 -alpha extract \) \
      -gravity center -composite -threshold 50% -define png:exclude-chunks=date,time "$mask"
    echo "$out,$color,$shape,$mask,$name,${part:-1}" >>"$labels.csv.partial"
  done
done
mv labels.csv.partial labels.csv
mv textured.csv.partial textured.csv
rm -rf extracted extracted-gimp tiles
echo "cutout photographs: $(($(wc -l <labels.csv) - 1)) images on plain backgrounds" \
  "(labels.csv), $(($(wc -l <textured.csv) - 1)) on textured ones (textured.csv) in $PWD" >&2
