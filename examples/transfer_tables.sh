#!/usr/bin/env bash
# Prints the table of docs/results.md ("Two tasks on the same objects") that sums up every
# second task of every task family: `hybridcat transfer --family F --variant V` for the five
# families and the exact, uncertain and continuous features, with the default learner and with
# each of D58's options set to the paper's reading. Per configuration and features: the second
# tasks in which the transferred learner's median of wrong actions is below, at or above
# learning from nothing, the mean over the tasks of the mean gain per order, and the tasks in
# which the transferred learner reached the desired categories in fewer than all orders. Takes
# about a minute on two cores. Needs python3.
#
#   examples/transfer_tables.sh [path/to/hybridcat]
set -euo pipefail
hybridcat="${1:-build/tools/hybridcat/hybridcat}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

configurations=("" "--set untried_analogy=category" "--set implied_positive=off"
  "--set untried_analogy=category --set implied_positive=off")
for c in "${!configurations[@]}"; do
  for variant in exact uncertain continuous; do
    for family in sorting sizes five-actions conjunction late-type; do
      # shellcheck disable=SC2086  # the configuration is several flags
      "$hybridcat" transfer --quiet --json --family "$family" --variant "$variant" \
        ${configurations[$c]} >"$work/$c-$variant-$family.json"
    done
  done
done

python3 - "$work" "${configurations[@]}" <<'PY'
import json, pathlib, sys
work, configurations = pathlib.Path(sys.argv[1]), sys.argv[2:]
print("| configuration | features | second tasks | ahead | level | behind | mean gain per order |"
      " transferred reached in < 100% of orders |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for c, flags in enumerate(configurations):
    for variant in ("exact", "uncertain", "continuous"):
        tasks = []
        for path in sorted(work.glob(f"{c}-{variant}-*.json")):
            tasks += json.loads(path.read_text())["tasks"]
        transferred = [t["transferred_wrong_actions"]["median"] for t in tasks]
        scratch = [t["from_scratch_wrong_actions"]["median"] for t in tasks]
        ahead = sum(a < b for a, b in zip(transferred, scratch))
        behind = sum(a > b for a, b in zip(transferred, scratch))
        gain = sum(t["mean_gain"]["mean"] for t in tasks) / len(tasks)
        short = sum(t["transferred_reached_fraction"] < 1.0 for t in tasks)
        name = f"`{flags}`" if flags else "default"
        print(f"| {name} | {variant} | {len(tasks)} | {ahead} | {len(tasks) - ahead - behind} |"
              f" {behind} | {gain:.2f} | {short} |")
PY
