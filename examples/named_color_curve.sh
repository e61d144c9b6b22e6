#!/usr/bin/env bash
# Naming a color the models do not know (docs/perception.md, P15): from N renders of one of the
# renderer's other colors (blue, orange, purple, grey), labeled with that color's name as a
# person would in `session --corrections` or the page, `hybridcat train --adapt` adds it as a
# class; measured on held-out renders of another seed: the named color's objects answered
# with its name, the other unknown colors' objects taken for it, and the four colors still
# answered right; medians over DRAWS draws of the N renders. N=0 is the shipped models.
#
#   examples/named_color_curve.sh [SIZES [DRAWS [POOL_SEED [TEST_SEED [COUNT]]]]]
#   e.g. examples/named_color_curve.sh 5,10,20 3 11 12 800
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${HYBRIDCAT:-$here/../build/tools/hybridcat/hybridcat}"
work="$(mktemp -d -t hybridcat_named_XXXXXX)"
trap 'rm -rf "$work"' EXIT
sizes="${1:-5,10,20}"
count="${5:-800}"
"$cli" render -q --other -o "$work/pool" -n "$count" --seed "${3:-11}" > /dev/null
"$cli" render -q --other -o "$work/test" -n "$count" --seed "${4:-12}" > /dev/null
python3 - "$cli" "$work" "$sizes" "${2:-3}" <<'PY'
import csv, json, os, random, statistics, subprocess, sys

cli, work, sizes = sys.argv[1], sys.argv[2], [int(s) for s in sys.argv[3].split(",")]
draws = int(sys.argv[4])
known = {"red", "green", "yellow", "brown"}


def rows(directory):
    lines = [line for line in open(f"{directory}/labels.csv") if not line.startswith("#")]
    return [dict(r, file=os.path.join(directory, r["file"])) for r in csv.DictReader(lines)]


def truth(row):
    return row["color"] if row["color"] != "other" else row["color_range"]


pool, test = rows(f"{work}/pool"), rows(f"{work}/test")


def answers(models):
    """Each test render's color answer: a class, 'unknown', or None without an object."""
    command = [cli, "classify", "--json"] + (["--models", models] if models else [])
    out = subprocess.run(command + [r["file"] for r in test], capture_output=True, text=True)
    found = {}
    for image in json.loads(out.stdout)["images"]:
        if "color" in image:
            unknown = "color" in image.get("unknown", [])
            found[image["file"]] = "unknown" if unknown else max(image["color"],
                                                                 key=image["color"].get)
    return [found.get(r["file"]) for r in test]


def share(pairs, right):
    pairs = [p for p in pairs if p[0] is not None]
    return sum(right(*p) for p in pairs) / len(pairs), len(pairs)


def measure(given, color):
    same, n_same = share([(a, r) for a, r in zip(given, test) if truth(r) == color],
                         lambda a, r: a == color)
    taken, n_taken = share([(a, r) for a, r in zip(given, test)
                            if r["color"] == "other" and truth(r) != color],
                           lambda a, r: a == color)
    right, n_known = share([(a, r) for a, r in zip(given, test) if r["color"] in known],
                           lambda a, r: a == r["color"])
    return (same, taken, right), (n_same, n_taken, n_known)


rng = random.Random(1)
shipped = answers(None)
print(f"{len(pool)} pool renders, {len(test)} held-out renders; medians over {draws} draws",
      flush=True)
print("| color | pictures named | its objects answered with the name | other unknown colors "
      "taken for it | four colors answered right |")
print("| --- | --- | --- | --- | --- |")
for color in ["blue", "orange", "purple", "grey"]:
    for n in [0] + sizes:
        figures = []
        for _ in range(1 if n == 0 else draws):
            if n == 0:
                given = shipped
            else:
                chosen = rng.sample([r for r in pool if truth(r) == color], n)
                labels = f"{work}/named.csv"
                with open(labels, "w") as f:
                    f.write("file,color,shape\n")
                    f.writelines(f"{r['file']},{color},{r['shape']}\n" for r in chosen)
                subprocess.run([cli, "train", "--adapt", "--photos", labels, "-o", f"{work}/m"],
                               capture_output=True, check=True)
                given = answers(f"{work}/m")
            shares, counts = measure(given, color)
            figures.append(shares)
        same, taken, right = (statistics.median(f[k] for f in figures) for k in range(3))
        print(f"| {color} | {n if n else '0 (shipped)'} | {same:.3f} of {counts[0]} | "
              f"{taken:.3f} of {counts[1]} | {right:.3f} of {counts[2]} |", flush=True)
PY
