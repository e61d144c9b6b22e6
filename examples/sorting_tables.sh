#!/usr/bin/env bash
# Prints the sorting tables of docs/results.md (each option measured, the continuous variant,
# the task families, the other frequencies, an inconsistent supervisor, graded rewards, the rule
# changes), every row from one
# `hybridcat sort` run with the flags shown in it. Takes a few minutes on two cores.
#
#   examples/sorting_tables.sh [path/to/hybridcat]
set -euo pipefail
hybridcat="${1:-build/tools/hybridcat/hybridcat}"

# field <output> <row label> <column>: a column of one row of sort's summary table.
field() { grep -E "^$2  " <<<"$1" | awk -v c="$3" '{print $(NF - 3 + c)}'; }
reached() { grep -E 'reached in' <<<"$1" | awk '{print $5}'; }
cause() { grep -E 'by cause' <<<"$1" | sed -E "s/.*$2 ([0-9.]+).*/\1/"; }

# row <flags...>: wrong actions, reached, steps, causes and the baseline's wrong actions.
row() {
  local out
  out="$("$hybridcat" sort --quiet "$@")"
  printf '| `%s` | %s (%s-%s) | %s | %s | %s | %s | %s | %s | %s |\n' "$*" \
    "$(field "$out" 'wrong actions' 1)" "$(field "$out" 'wrong actions' 2)" \
    "$(field "$out" 'wrong actions' 3)" "$(reached "$out")" \
    "$(field "$out" 'steps to desired categories' 1)" "$(cause "$out" first-guess)" \
    "$(cause "$out" retry)" "$(cause "$out" analogy)" "$(cause "$out" own-experience)" \
    "$(field "$out" 'LinUCB baseline: wrong actions' 1)"
}
header() {
  echo
  echo "$1"
  echo
  echo "| flags | wrong actions median (p10-p90) | reached | steps to desired median | first guess | retry | analogy | own experience | LinUCB wrong |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
}

options=(
  "--config reference"
  "--config relearning"
  "--set feature_similarity=paper"
  "--set feature_similarity=expected"
  "--set feature_similarity=expected-nearest"
  "--set analogy_rule=most-similar-lender"
  "--set merge_evidence=similarity"
  "--set merge_evidence=same-positives"
  "--set theta_mn=0.7"
  "--set theta_mn=1"
  "--set merge_conflict=refuse"
  "--set merge_span=one-feature"
  "--set contradiction=overwrite-identical"
  "--set analogy_from=positive"
  "--set untried_choice=uniform"
  "--set untried_choice=unclaimed-first"
  "--set merge_adaption=always"
  "--set change_detection=contradiction"
  "--set world_change_categories=keep"
  "--set weight_evidence=hypotheses"
  "--set volatility=ignore"
  "--set change_attention=weights"
  "--set change_alternative=even-odds"
  "--set untried_ties=uniform"
  "--set witness_prior=even"
  "--set volatile_hazard=0"
  "--set lapses=believe"
  "--set identical_change=world"
  "--set failed_ties=uniform"
  "--set feature_merge=alike"
  "--set repeated_surprise=counts"
  "--set doubted_surprise=counts"
  "--set failed_retry=last"
  "--set doubt_settled_by=next-reward"
  "--set failed_retry=likelier"
  ""
)
for variant in exact uncertain "continuous --redraw"; do
  header "Variant ${variant%% *}:"
  for flags in "${options[@]}"; do
    # shellcheck disable=SC2086
    row --variant $variant $flags
  done
done

header "Other type frequencies (200 orders each):"
for frequencies in 1,1,0.2,1,1,1 3,1,1,1,1,3 1,1,1,3,0.3,0.3; do
  for variant in exact uncertain; do
    for config in reference default; do
      row --frequencies "$frequencies" --permutations 200 --variant "$variant" --config "$config"
    done
  done
done

header "Task families (docs/results.md, \"Task families\"):"
for family in sorting sizes five-actions conjunction late-type; do
  for variant in exact uncertain "continuous --redraw"; do
    for config in reference default "default --set lapses=believe"; do
      # shellcheck disable=SC2086
      row --family "$family" --variant $variant --config $config
    done
  done
done

header "Other orders: 500 orders of seed 7, a seed no other table uses (the default):"
for variant in exact uncertain "continuous --redraw"; do
  # shellcheck disable=SC2086
  row --permutations 500 --seed 7 --variant $variant
done
for frequencies in 1,1,0.2,1,1,1 3,1,1,1,1,3 1,1,1,3,0.3,0.3; do
  for variant in exact uncertain; do
    row --frequencies "$frequencies" --permutations 500 --seed 7 --variant "$variant"
  done
done
for family in sizes five-actions conjunction late-type; do
  for variant in exact uncertain "continuous --redraw"; do
    # shellcheck disable=SC2086
    row --family "$family" --permutations 500 --seed 7 --variant $variant
  done
done

header "An inconsistent supervisor: a share of rewards flipped at random (wrong actions against the true map):"
for rate in 0.05 0.1 0.2; do
  for variant in exact uncertain "continuous --redraw"; do
    for config in reference default "default --set lapses=believe" "default --set identical_change=world" "default --set failed_ties=uniform" "default --set repeated_surprise=counts" "default --set doubted_surprise=counts" "default --set failed_retry=last" "default --set doubt_settled_by=next-reward" "default --set failed_retry=likelier" relearning; do
      # shellcheck disable=SC2086
      row --flip-rewards "$rate" --variant $variant --config $config
    done
  done
done

header "Graded rewards: each object's second-best action rewarded R, the correct one 1 (wrong actions: any but the correct one):"
for reward in 0.25 0.5 0.75; do
  for variant in exact uncertain "continuous --redraw"; do
    for config in reference default "default --set reward_values=sign"; do
      # shellcheck disable=SC2086
      row --second-best "$reward" --variant $variant --config $config
    done
  done
done

echo
echo "Rule changes at object 75 of 150 (50 orders each):"
echo
echo "| flags | wrong actions median (p10-p90) | before | after | objects to stable | LinUCB wrong | LinUCB after | LinUCB to stable |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
changes=(
  "75:red-apple=rubbish-bin,red-block=fruit-basket,yellow-block=rubbish-bin"
  "75:brown-apple=fruit-basket"
  "75:red-apple=toy-box,green-apple=toy-box,red-block=fruit-basket,green-block=fruit-basket,yellow-block=fruit-basket"
)
# The previous default is the default with a world change marked only by contradictions and
# keeping the categories (docs/algorithm.md, D37 and D38).
configs=("--config reference" "--config default" "--config default --set lapses=believe"
  "--config default --set change_detection=contradiction --set world_change_categories=keep"
  "--config default --set volatile_after=1"
  "--config default --set change_attention=weights"
  "--config default --set identical_change=world"
  "--config default --set failed_ties=uniform"
  "--config default --set repeated_surprise=counts"
  "--config default --set doubted_surprise=counts"
  "--config default --set failed_retry=last"
  "--config default --set doubt_settled_by=next-reward"
  "--config default --set failed_retry=likelier"
  "--config relearning")
for change in "${changes[@]}"; do
  for variant in exact uncertain "continuous --redraw"; do
    for config in "${configs[@]}"; do
      # shellcheck disable=SC2086
      out="$("$hybridcat" sort --quiet --objects 150 --variant $variant $config --rule-change "$change")"
      printf '| `--objects 150 --variant %s %s --rule-change %s` | %s (%s-%s) | %s | %s | %s | %s | %s | %s |\n' \
        "$variant" "$config" "$change" \
        "$(field "$out" 'wrong actions' 1)" "$(field "$out" 'wrong actions' 2)" \
        "$(field "$out" 'wrong actions' 3)" \
        "$(field "$out" 'wrong actions before the rule change' 1)" \
        "$(field "$out" 'wrong actions after it' 1)" \
        "$(field "$out" 'objects to stable again' 1)" \
        "$(field "$out" 'LinUCB baseline: wrong actions' 1)" \
        "$(field "$out" 'LinUCB baseline: wrong after the change' 1)" \
        "$(field "$out" 'LinUCB baseline: objects to stable' 1)"
    done
  done
done
