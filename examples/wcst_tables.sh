#!/usr/bin/env bash
# Prints the two card-test tables of docs/results.md: every row is `hybridcat wcst --seeds 1000`
# with the flags shown (the standard protocol's with --protocol standard as well). Takes a few
# minutes on two cores.
#
#   examples/wcst_tables.sh [path/to/hybridcat]
set -euo pipefail
hybridcat="${1:-build/tools/hybridcat/hybridcat}"

# cell <output> <measure>: "median (p10-p90)" of one measure of wcst's summary table.
cell() {
  grep -E "^$2  " <<<"$1" | awk '{printf "%s (%s-%s)", $(NF - 2), $(NF - 1), $NF}'
}
completed() { grep -E '^completed ' <<<"$1" | awk '{print $2}'; }
highest() {
  local share
  share="$(grep -E 'highest feature weight' <<<"$1" | sed -E 's/.* at ([0-9.]+%).*/\1/')"
  echo "${share:--}"
}

rows=(
  ""
  "--key-cards hidden"
  "--set world_change_categories=keep"
  "--set world_change_weights=keep"
  "--set theta_wc=1"
  "--set weight_evidence=paper-cases"
  "--set delta_aw=0.05"
  "--set world_change=keep-others"
  "--config relearning --set delta_aw=0.05 --set theta_wc=1 --set weight_evidence=paper-cases"
  "--config relearning --set delta_aw=0.05 --set theta_wc=1 --set weight_evidence=paper-cases --key-cards hidden"
  "--config relearning --set delta_aw=0.05 --set theta_wc=1 --set weight_evidence=paper-cases --key-cards hidden --set world_change_weights=keep"
  "--config relearning --set delta_aw=0.05 --set weight_evidence=paper-cases --key-cards hidden --set world_change=keep-others"
  "--config relearning --set delta_aw=0.05 --set weight_evidence=paper-cases --key-cards hidden --set world_change=keep-others --set contradiction=split"
  "--config default"
  "--config default --key-cards hidden"
  "--config default --set weight_evidence=hypotheses"
  "--config default --set change_detection=contradiction --set world_change_categories=keep"
  "--config default --set volatility=ignore"
  "--config default --set volatility=ignore --key-cards hidden"
  "--config default --set volatile_after=1"
  "--config default --set change_attention=weights"
  "--config default --set change_attention=weights --key-cards hidden"
  "--config default --set change_alternative=even-odds"
  "--config default --set untried_ties=uniform"
  "--config relearning --set change_alternative=even-odds --set untried_ties=uniform"
  "--config default --set witness_prior=even"
  "--config default --set volatile_hazard=0"
  "--config default --set volatile_hazard=0 --key-cards hidden"
  "--config default --set lapses=believe"
  "--config default --set lapses=believe --key-cards hidden"
  "--config default --set identical_change=world"
  "--config default --set identical_change=world --key-cards hidden"
  "--config relearning --set identical_change=category"
  "--config relearning --set identical_change=category --key-cards hidden"
  "--config default --set failed_ties=uniform"
  "--config default --set failed_ties=uniform --key-cards hidden"
  "--config default --set repeated_surprise=counts"
  "--config default --set repeated_surprise=counts --key-cards hidden"
  "--config default --set doubted_surprise=counts"
  "--config default --set doubted_surprise=counts --key-cards hidden"
  "--config default --set failed_retry=last"
  "--config default --set failed_retry=last --key-cards hidden"
  "--config default --set doubt_settled_by=next-reward"
  "--config default --set doubt_settled_by=next-reward --key-cards hidden"
  "--config default --set failed_retry=likelier"
  "--config default --set failed_retry=likelier --key-cards hidden"
  "--config relearning --set witness_prior=even"
  "--config reference"
  "--config reference --key-cards hidden"
  "--agent ideal"
  "--agent random"
)
for protocol in paper standard; do
  echo
  if [[ "$protocol" == paper ]]; then
    echo "Paper protocol (60 cards reshuffled, 5 in a row, 9 categories, cap 1000 cards):"
  else
    echo "Standard protocol (two 64-card packs, 10 in a row, 6 categories; every row also has"
    echo "\`--protocol standard\`):"
  fi
  echo
  echo "| flags | cards | errors | perseverative errors | categories | trials to 1st category | completed | rule feature highest |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  for flags in "${rows[@]}"; do
    # shellcheck disable=SC2086
    out="$("$hybridcat" wcst --quiet --seeds 1000 --protocol "$protocol" $flags)"
    label="(none)"
    [[ -z "$flags" ]] || label="\`$flags\`"
    printf '| %s | %s | %s | %s | %s | %s | %s | %s |\n' "$label" \
      "$(cell "$out" cards)" "$(cell "$out" errors)" "$(cell "$out" 'perseverative errors')" \
      "$(cell "$out" 'categories completed')" "$(cell "$out" 'trials to first category')" \
      "$(completed "$out")" "$(highest "$out")"
  done
done
