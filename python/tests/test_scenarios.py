"""The experiments through Python give what the command line gives on the same streams."""

import csv
import json

import numpy as np
import pytest

import hybridcat
from conftest import run_cli


def read_stream(path):
    """A stream CSV file: its actions, and per row the values and the correct action."""
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    actions = next(l for l in lines if l.startswith("# actions: "))[len("# actions: "):].split(",")
    rows = list(csv.DictReader(l for l in lines if not l.startswith("#")))
    value_columns = [c for c in rows[0] if c not in ("type", "correct_action")]
    return actions, [([float(r[c]) for c in value_columns], r["correct_action"]) for r in rows]


@pytest.mark.parametrize("variant", ["exact", "continuous"])
def test_the_same_stream_gives_the_same_wrong_actions_as_sort_stream(cli, tmp_path, variant):
    path = tmp_path / "stream.csv"
    run_cli(cli, "stream", "--variant", variant, "--seed", "4", "--permutation", "3",
            "-o", str(path))
    from_cli = json.loads(run_cli(cli, "sort", "--stream", str(path), "--json"))
    wrong_cli = from_cli["runs"][0]["wrong_actions"]

    # The learner driven step by step from Python, as `sort --stream` drives it.
    actions, rows = read_stream(path)
    learner = hybridcat.Learner(actions=actions, seed=hybridcat.sorting.learner_seed(1, 0))
    wrong = 0
    for values, correct in rows:
        decision = learner.perceive(values)
        learner.reward(decision.action == correct)
        wrong += decision.action != correct
    assert wrong == wrong_cli

    from_python = hybridcat.sorting.run_stream(path)
    assert from_python["runs"] == from_cli["runs"]
    assert from_python["summary"] == from_cli["summary"]


def test_make_stream_is_the_stream_the_command_line_writes(cli, tmp_path):
    path = tmp_path / "stream.csv"
    run_cli(cli, "stream", "--variant", "uncertain", "--family", "five-actions", "--seed", "9",
            "--permutation", "2", "--rule-change", "40:red-block=red-box", "-o", str(path))
    actions, rows = read_stream(path)
    stream = hybridcat.sorting.make_stream("uncertain", family="five-actions", seed=9, order=2,
                                           rule_change="40:red-block=red-box")
    assert stream["actions"] == actions
    assert stream["values"].shape == (len(rows), len(rows[0][0]))
    assert np.allclose(stream["values"], np.array([v for v, _ in rows]), atol=1e-12)
    assert stream["correct_actions"] == [c for _, c in rows]


def test_sorting_run_gives_the_summary_and_runs_of_sort_json(cli):
    flags = ["--variant", "uncertain", "--permutations", "6", "--seed", "3", "--set",
             "theta_mc=0.4", "--rule-change", "50:brown-apple=fruit-basket"]
    from_cli = json.loads(run_cli(cli, "sort", *flags, "--json", "--quiet"))
    options = hybridcat.LearnerOptions({"theta_mc": 0.4})
    from_python = hybridcat.sorting.run("uncertain", permutations=6, seed=3, options=options,
                                        rule_change="50:brown-apple=fruit-basket")
    assert from_python["summary"] == from_cli["summary"]
    assert from_python["runs"] == from_cli["runs"]
    assert from_python["learner"] == from_cli["learner"]
    assert from_python["rule_change"] == "50:brown-apple=fruit-basket"
    assert "wrong_before" in from_python["summary"]["rule_change"]


def test_flipped_rewards_are_the_ones_sort_flips(cli):
    flags = ["--permutations", "4", "--seed", "5", "--flip-rewards", "0.1"]
    from_cli = json.loads(run_cli(cli, "sort", *flags, "--json", "--trace", "--quiet"))
    from_python = hybridcat.sorting.run(permutations=4, seed=5, flip_rewards=0.1, steps=True)
    assert from_python["runs"] == from_cli["runs"]
    assert from_python["reward_flip_rate"] == 0.1
    flipped = [step for run in from_python["runs"] for step in run["trace"]
               if step.get("reward_flipped")]
    assert 0 < len(flipped) < 100
    with pytest.raises(hybridcat.InvalidArgumentError, match="flip_rewards"):
        hybridcat.sorting.run(flip_rewards=1.5)


def test_miscolored_objects_are_the_ones_sort_miscolors(cli):
    flags = ["--variant", "continuous", "--objects", "300", "--permutations", "3", "--seed", "2",
             "--miscolor", "0.05"]
    from_cli = json.loads(run_cli(cli, "sort", *flags, "--json", "--quiet"))
    from_python = hybridcat.sorting.run("continuous", objects=300, permutations=3, seed=2,
                                        miscolor=0.05)
    assert from_python["summary"] == from_cli["summary"]
    assert from_python["miscolor"] == 0.05
    assert "miscolored_categories" in from_python["summary"]
    stream = hybridcat.sorting.make_stream("continuous", objects=300, seed=2, miscolor=0.05)
    seen_wrong = [t for t in stream["types"] if "-seen-" in t]
    assert 0 < len(seen_wrong) < 60
    # Seen in a wrong color (its red no longer the largest), rewarded for the true action.
    apple = next(i for i, t in enumerate(stream["types"]) if t.startswith("red-apple-seen-"))
    assert stream["correct_actions"][apple] == "fruit-basket"
    assert stream["values"][apple][0] < max(stream["values"][apple][:4])
    with pytest.raises(hybridcat.InvalidArgumentError, match="miscolored"):
        hybridcat.sorting.run("images", miscolor=0.1)


def test_families_variants_and_their_errors():
    assert {"exact", "uncertain", "continuous", "images"} <= set(hybridcat.sorting.variants())
    families = hybridcat.sorting.families()
    assert "conjunction" in families and families["sorting"]
    result = hybridcat.sorting.run("continuous", family="sizes", permutations=3, objects=40)
    assert len(result["runs"]) == 3
    with pytest.raises(hybridcat.InvalidArgumentError, match="noisy"):
        hybridcat.sorting.run("noisy")
    with pytest.raises(hybridcat.InvalidArgumentError, match="six values"):
        hybridcat.sorting.run(frequencies=[1, 2])
    with pytest.raises(hybridcat.Error, match="rule_change"):
        hybridcat.sorting.run(rule_change="50:purple-apple=toy-box", permutations=2)
    with pytest.raises(hybridcat.IoError):
        hybridcat.sorting.run_stream("no-such-stream.csv")


def test_wcst_run_gives_the_summary_of_wcst_json(cli):
    for flags, kwargs in (
        (["--seeds", "30"], {"tests": 30}),
        (["--seeds", "20", "--protocol", "standard", "--config", "default", "--key-cards",
          "hidden"], {"tests": 20, "protocol": "standard", "options": "default",
                      "key_cards": "hidden"}),
        (["--seeds", "10", "--agent", "ideal"], {"tests": 10, "agent": "ideal"}),
    ):
        from_cli = json.loads(run_cli(cli, "wcst", *flags, "--json", "--quiet"))
        from_python = hybridcat.wcst.run(**kwargs, per_test=True)
        assert from_python["summary"] == from_cli["summary"]
        assert from_python["tests"] == from_cli["tests"]
    with pytest.raises(hybridcat.InvalidArgumentError):
        hybridcat.wcst.run(5, protocol="shortest")


def test_long_runs_let_other_python_threads_run():
    import threading

    result = {}
    worker = threading.Thread(target=lambda: result.update(hybridcat.wcst.run(400, threads=1)))
    worker.start()
    spins = 0
    while worker.is_alive():
        spins += 1
    worker.join()
    assert result["summary"]["cards"]["median"] > 0
    # Holding the interpreter lock, the run would leave this thread a few turns at most.
    assert spins > 1000, spins
