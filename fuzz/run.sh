#!/usr/bin/env bash
# Runs the libFuzzer harnesses of a fuzz build, each for a bounded time from its seed corpus in
# fuzz/corpus/<name> (read only: what a run finds goes to a scratch folder), and prints per
# harness the executions, the coverage reached and the result. A crash fails the run and keeps
# the input that caused it in build-fuzz-crashes/ (docs/reliability.md: each becomes a test).
#
#   fuzz/run.sh <fuzz build dir> <seconds per harness> [harness...]
#   fuzz/run.sh <fuzz build dir> runs:<executions per harness> [harness...]
#   fuzz/run.sh <fuzz build dir> ci [harness...]
#
# Harnesses run side by side, as many as there are cores. `ci` is what ./setup.sh test runs:
# each harness from seed 1 for the number of executions fuzz/ci_runs gives it (about 25 seconds
# on the development machine), so that a slower machine does as much fuzzing, only slower.
set -euo pipefail

build="$(realpath "$1")"
seconds="$2"
shift 2
seed=0  # 0: libFuzzer picks one
runs_each=-1  # -1: as many as the time allows
if [[ "$seconds" == ci ]]; then seconds=120 seed=1; fi
if [[ "$seconds" == runs:* ]]; then runs_each="${seconds#runs:}" seconds=0; fi  # 0: no time limit
here="$(cd "$(dirname "$0")" && pwd)"
if (($# == 0)); then
  set -- $(cd "$here/corpus" && ls)
fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

run_one() {  # run_one <name>: one harness, its log in scratch/<name>.log
  local name="$1" dir="$scratch/$1"
  mkdir -p "$dir/found" "$dir/artifacts"
  local runs="$runs_each"
  if ((seed)); then runs="$(awk -v n="$name" '$1 == n { print $2 }' "$here/ci_runs")"; fi
  if "$build/fuzz/fuzz_$name" -max_total_time="$seconds" -runs="${runs:--1}" -seed="$seed" \
    -print_final_stats=1 -timeout=20 \
    -rss_limit_mb=4096 -artifact_prefix="$dir/artifacts/" "$dir/found" "$here/corpus/$name" \
    >"$dir.log" 2>&1; then
    echo ok >"$dir.result"
  else
    echo failed >"$dir.result"
  fi
}
export -f run_one
export build seconds seed runs_each here scratch
printf '%s\n' "$@" | xargs -P "$(nproc)" -I{} bash -c 'run_one {}'

failures=0
printf '%-16s %8s %12s %10s %8s  %s\n' harness seconds executions coverage corpus result
for name in "$@"; do
  log="$scratch/$name.log"
  # A harness that failed before its first report has none of these lines: "?" then, and the
  # failure is still shown below.
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  cov="$( (grep -o 'cov: [0-9]*' "$log" || true) | tail -1 | cut -d' ' -f2)"
  secs="$( (grep -o 'Done [0-9]* runs in [0-9]* second' "$log" || true) | awk '{print $5}' | tail -1)"
  corpus="$(($(ls "$scratch/$name/found" | wc -l) + $(ls "$here/corpus/$name" | wc -l)))"
  result="$(cat "$scratch/$name.result" 2>/dev/null || echo failed)"
  printf '%-16s %8s %12s %10s %8s  %s\n' "$name" "${secs:-?}" "${runs:-?}" "${cov:-?}" "$corpus" \
    "$result"
  if [[ "$result" != ok ]]; then
    failures=$((failures + 1))
    mkdir -p "$here/../build-fuzz-crashes"
    cp "$scratch/$name/artifacts/"* "$here/../build-fuzz-crashes/" 2>/dev/null || true
    grep -E "libFuzzer|SUMMARY|==[0-9]+==" "$log" | head -20 >&2 || true
    tail -20 "$log" >&2
  fi
done
if ((failures)); then
  echo "fuzz: $failures harness(es) failed; the inputs are in build-fuzz-crashes/" >&2
  exit 1
fi
