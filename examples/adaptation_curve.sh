#!/usr/bin/env bash
# The few-example adaptation of docs/perception.md (P13): from N labeled pictures of a photograph
# set (one picture each of N objects of the four colors, drawn at random), the shipped models
# adapted (`hybridcat train --adapt`, seconds) and trained anew on the renders and those
# pictures (`hybridcat train --photos`, about a minute), each measured on the pictures of every
# other object of the set (never the same object in both), against the shipped models on the
# same pictures; medians over DRAWS draws. Needs python3 and the cut-out photograph sets of
# tools/cutout_photos/make.sh in DIR.
#
#   examples/adaptation_curve.sh DIR [LABELS [SIZES [DRAWS [SCRATCH [SITE_SCALE]]]]]
#   e.g. examples/adaptation_curve.sh cutout-photos labels.csv 5,10,20 5 yes 0.5
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${HYBRIDCAT:-$here/../build/tools/hybridcat/hybridcat}"
cd "$1"
python3 - "$cli" "${2:-labels.csv}" "${3:-5,10,20}" "${4:-5}" "${5:-yes}" "${6:-0.5}" <<'PY'
import csv, json, os, random, shutil, statistics, subprocess, sys, tempfile

cli, labels, sizes, draws, scratch, site_scale = sys.argv[1:7]
rows = list(csv.DictReader(open(labels)))
# The labels files written below lie elsewhere: their pictures are named by full path.
for row in rows:
    for column in ("file", "mask"):
        if row.get(column):
            row[column] = os.path.abspath(row[column])
known = {"red", "green", "yellow", "brown"}
objects = sorted({r["group"] for r in rows if r["color"] in known})
work = tempfile.mkdtemp(prefix="hybridcat_adaptation_")


def write(path, chosen):
    with open(path, "w", newline="") as f:
        out = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        out.writeheader()
        out.writerows(chosen)


def measure(models, test):
    """Known-color pictures: color accuracy, and the share answered right and not unknown."""
    command = [cli, "perception-eval", "-q", "--json", "--labels", test]
    if models:
        command += ["--models", models]
    answers = json.loads(subprocess.run(command, capture_output=True, text=True,
                                        check=True).stdout)["answers"]
    answers = [a for a in answers if a["color"] in known]
    right = [a["color_answer"] == a["color"] for a in answers]
    kept = [r and not (a.get("color_novelty") or 0) > 1 for r, a in zip(right, answers)]
    return sum(right) / len(right), sum(kept) / len(kept)


rng = random.Random(1)
print(f"{labels}: {len(objects)} objects of the four colors; medians over {draws} draws")
print("pictures  models     color accuracy  known answered right (open set)")
for n in map(int, sizes.split(",")):
    results = {"shipped": [], "adapted": [], "retrained": []}
    for draw in range(int(draws)):
        chosen = rng.sample(objects, n)
        train = [rng.choice([r for r in rows if r["group"] == g]) for g in chosen]
        test = [r for r in rows if r["group"] not in chosen]
        tag = f"{work}/n{n}_d{draw}"
        write(f"{tag}_train.csv", train)
        write(f"{tag}_test.csv", test)
        subprocess.run([cli, "train", "-q", "--adapt", "--site-scale", site_scale, "--photos",
                        f"{tag}_train.csv", "-o", f"{tag}_adapted"], capture_output=True,
                       check=True)
        results["shipped"].append(measure(None, f"{tag}_test.csv"))
        results["adapted"].append(measure(f"{tag}_adapted", f"{tag}_test.csv"))
        if scratch == "yes":
            subprocess.run([cli, "train", "-q", "--photos", f"{tag}_train.csv",
                            "-o", f"{tag}_retrained"], capture_output=True, check=True)
            results["retrained"].append(measure(f"{tag}_retrained", f"{tag}_test.csv"))
        print(f"  drawn {n} pictures, draw {draw + 1}", file=sys.stderr)
    for name, values in results.items():
        if values:
            accuracy = statistics.median(v[0] for v in values)
            kept = statistics.median(v[1] for v in values)
            print(f"{n:8}  {name:9}  {accuracy:14.3f}  {kept:.3f}")
shutil.rmtree(work)
PY
