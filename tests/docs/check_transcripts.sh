#!/usr/bin/env bash
# Reruns every transcript in README.md and docs/*.md and compares it with what the command
# prints now, so that no document shows output the tool no longer gives.
#
#   tests/docs/check_transcripts.sh <hybridcat binary> [markdown files...]
#
# A transcript is a fenced block whose first line is "$ <command>" and which shows output. The
# line before its fence says how it is checked:
#   <!-- transcript -->                 the block is the command's standard output, exactly
#   <!-- transcript: with stderr -->    ... its standard output and error, as a terminal shows
#   <!-- transcript: head -->           the block, but for its last line "...", is how the
#                                       output begins (the rest is shown in tables below it)
#   <!-- not a transcript: <reason> --> not compared (measurements, or inputs the repository
#                                       does not have), and the reason is said
# A block with a "$ " line and output but no such line fails the check, so a new transcript
# cannot go unchecked. Commands run in a scratch folder where `hybridcat` is the given binary
# and examples/ is the repository's.
set -euo pipefail

binary="$(realpath "$1")"
shift
repo="$(cd "$(dirname "$0")/../.." && pwd)"
if (($# == 0)); then set -- "$repo/README.md" "$repo"/docs/*.md; fi

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/bin" "$scratch/build/tools/hybridcat"
ln -s "$binary" "$scratch/bin/hybridcat"
ln -s "$binary" "$scratch/build/tools/hybridcat/hybridcat"
ln -s "$repo/examples" "$scratch/examples"

failures=0 checked=0
for doc in "$@"; do
  name="${doc#"$repo"/}"
  # Split the document into blocks: block N's marker, command and body in scratch/blocks/N.*
  rm -rf "$scratch/blocks" && mkdir "$scratch/blocks"
  awk -v dir="$scratch/blocks" '
    /^```/ {
      if (inside) { inside = 0; close(body); next }
      inside = 1; n++; body = dir "/" n ".body"; printf "" > body
      print previous > (dir "/" n ".marker"); print NR > (dir "/" n ".line"); next
    }
    inside { print > body; next }
    { if ($0 != "") previous = $0 }
  ' "$doc"
  for body in "$scratch"/blocks/*.body; do
    [[ -e "$body" ]] || continue
    n="${body%.body}"
    first="$(head -n 1 "$body")"
    [[ "$first" == '$ '* ]] || continue
    # Only a block with a single command and output below it is a transcript.
    if (($(grep -c '^\$ ' "$body") != 1)) || (($(wc -l <"$body") < 2)); then continue; fi
    marker="$(cat "$n.marker")"
    where="$name:$(cat "$n.line")"
    case "$marker" in
      '<!-- not a transcript:'*) continue ;;
      '<!-- transcript -->') mode=stdout ;;
      '<!-- transcript: with stderr -->') mode=stderr ;;
      '<!-- transcript: head -->') mode=head ;;
      *)
        echo "$where: a transcript without a <!-- transcript --> line before it" >&2
        failures=$((failures + 1))
        continue
        ;;
    esac
    command="${first#\$ }"
    command="${command%%  #*}"  # a trailing comment explains the command to the reader
    tail -n +2 "$body" >"$scratch/expected"
    echo "transcripts: $where: $command" >&2
    (
      cd "$scratch" && export PATH="$scratch/bin:$PATH"
      if [[ "$mode" == stderr ]]; then
        bash -c "$command" >"$scratch/actual" 2>&1
      else
        bash -c "$command" >"$scratch/actual" 2>/dev/null
      fi
    ) || {
      echo "$where: '$command' failed" >&2
      failures=$((failures + 1))
      continue
    }
    if [[ "$mode" == head ]]; then
      if [[ "$(tail -n 1 "$scratch/expected")" != "..." ]]; then
        echo "$where: a transcript: head block must end in a line '...'" >&2
        failures=$((failures + 1))
        continue
      fi
      head -n -1 "$scratch/expected" >"$scratch/expected.head"
      mv "$scratch/expected.head" "$scratch/expected"
      head -n "$(wc -l <"$scratch/expected")" "$scratch/actual" >"$scratch/actual.head"
      mv "$scratch/actual.head" "$scratch/actual"
    fi
    checked=$((checked + 1))
    if ! diff -u --label "$where (document)" --label "$command (now)" \
        "$scratch/expected" "$scratch/actual" >&2; then
      failures=$((failures + 1))
    fi
  done
done
echo "transcripts: $checked checked, $failures failing" >&2
((checked > 0)) || { echo "transcripts: none found" >&2; exit 1; }
((failures == 0))
