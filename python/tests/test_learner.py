"""The learner and its options, through Python."""

import copy
import pickle

import numpy as np
import pytest

import hybridcat

RED_APPLE = {"color": [1, 0, 0, 0], "shape": [1, 0]}
GREEN_APPLE = {"color": [0, 1, 0, 0], "shape": [1, 0]}
RED_BLOCK = {"color": [1, 0, 0, 0], "shape": [0, 1]}


def test_version_is_the_librarys():
    major, minor, patch = hybridcat.__version__.split(".")
    assert all(part.isdigit() for part in (major, minor, patch))


def test_options_by_name():
    options = hybridcat.LearnerOptions.preset("relearning")
    assert options["theta_mc"] == 1.0
    options["theta_mc"] = 0.5
    options["merge_evidence"] = "similarity"
    assert options["theta_mc"] == 0.5
    assert options["merge_evidence"] == "similarity"
    assert options != hybridcat.LearnerOptions.preset("relearning")
    assert set(hybridcat.LearnerOptions.presets()) >= {"default", "reference", "relearning"}
    assert hybridcat.LearnerOptions() == hybridcat.LearnerOptions.preset("default")
    assert list(options) == hybridcat.LearnerOptions.names()
    assert "theta_mc" in options and "nonsense" not in options
    described = {p["name"]: p for p in hybridcat.LearnerOptions.parameters()}
    assert described["theta_mc"]["numeric"] and described["theta_mc"]["max"] == 1.0
    assert "similarity" in described["merge_evidence"]["choices"]


def test_options_errors_are_the_librarys_and_change_nothing():
    options = hybridcat.LearnerOptions()
    with pytest.raises(hybridcat.InvalidArgumentError, match=r"theta_mc = 5 is outside \[-1, 1\]"):
        options["theta_mc"] = 5
    with pytest.raises(ValueError, match="merge_evidence: 'often' is not one of"):
        options["merge_evidence"] = "often"
    with pytest.raises(hybridcat.InvalidArgumentError, match="expected a number"):
        options["theta_mc"] = "high"
    with pytest.raises(hybridcat.Error) as raised:
        options["no_such_option"] = 1
    assert raised.value.code == "invalid-argument"
    with pytest.raises(hybridcat.InvalidArgumentError):
        hybridcat.LearnerOptions.preset("fastest")
    with pytest.raises(hybridcat.InvalidArgumentError):
        options.update({"theta_mc": 0.4, "delta_aw": -1})
    assert options == hybridcat.LearnerOptions()


def test_options_copy_and_pickle():
    options = hybridcat.LearnerOptions({"theta_mc": 0.7, "analogy_rule": "most-similar-lender"})
    assert pickle.loads(pickle.dumps(options)) == options
    duplicate = copy.copy(options)
    duplicate["theta_mc"] = 0.2
    assert options["theta_mc"] == 0.7


def test_one_step_decides_and_learns():
    learner = hybridcat.Learner(seed=3)
    decision = learner.perceive(RED_APPLE)
    assert decision.step == 1 and decision.new_category and decision.rule == "untried"
    assert decision.action in learner.actions
    assert learner.pending == decision
    events = learner.events
    assert [e["kind"] for e in events] == ["created"]
    summary = learner.reward("+")
    assert summary["experience_changed"] and summary["object_category"] == decision.category
    assert learner.pending is None
    # The same object again fits its category, which now knows its action (rule 1).
    again = learner.perceive(np.array([1.0, 0, 0, 0, 1, 0]))
    assert again.category == decision.category and not again.new_category
    assert again.rule == "own-experience" and again.action == decision.action
    category = learner.category(decision.category)
    assert category.objects == 2
    assert category.experiences[decision.action] == "positive"
    assert category.features["color"][0]["lower"] == [1.0, 0.0, 0.0, 0.0]
    assert category.fits(RED_APPLE) and not category.fits(RED_BLOCK)
    # The default remembers which vectors went together (fit_test = joint-first).
    assert category.joints == [{"count": 2, "vectors": [0, 0]}]
    reference = hybridcat.Learner(options="reference", seed=1)
    reference.perceive(RED_APPLE)
    reference.reward("+")
    assert reference.categories[0].joints == []


def test_a_wrong_action_is_not_repeated_and_the_performed_action_is_learnt():
    learner = hybridcat.Learner(seed=1)
    first = learner.perceive(RED_APPLE)
    learner.reward("-")
    second = learner.perceive(RED_APPLE)
    assert second.action != first.action
    learner.reward(1, performed="fruit-basket")
    third = learner.perceive(RED_APPLE)
    assert third.action == "fruit-basket" and third.rule == "own-experience"


def test_analogy_names_its_lender():
    learner = hybridcat.Learner(seed=2)
    learner.perceive(RED_APPLE)
    learner.reward(-1, performed="toy-box")
    learner.perceive(RED_APPLE)
    learner.reward(True, performed="fruit-basket")
    decision = learner.perceive(GREEN_APPLE)
    assert decision.rule == "analogy"
    assert decision.action == "fruit-basket"
    assert decision.lender in learner.category_ids
    assert decision.lender_similarity == pytest.approx(
        learner.similarity(decision.category, decision.lender))


def test_bad_input_raises_and_leaves_the_learner_unchanged():
    learner = hybridcat.Learner()
    learner.perceive(RED_APPLE)
    learner.reward("+")
    before = learner.state()
    with pytest.raises(hybridcat.InvalidInputError, match="feature 'shape': expected 2 values"):
        learner.perceive({"color": [1, 0, 0, 0], "shape": [1]})
    with pytest.raises(hybridcat.InvalidInputError, match="unknown feature 'size'"):
        learner.perceive({**RED_APPLE, "size": [1]})
    with pytest.raises(hybridcat.InvalidInputError, match="feature 'color' is missing"):
        learner.perceive({"shape": [1, 0]})
    with pytest.raises(hybridcat.InvalidInputError, match="not a number"):
        learner.perceive(["a", 0, 0, 0, 1, 0])
    with pytest.raises(hybridcat.InvalidInputError):
        learner.perceive([2.0, 0, 0, 0, 1, 0])
    with pytest.raises(hybridcat.InvalidInputError, match="no decision awaits a reward"):
        learner.reward("+")
    assert learner.state() == before
    learner.perceive(RED_APPLE)
    with pytest.raises(hybridcat.InvalidArgumentError, match=r"a reward is a number in \[-1, 1\]"):
        learner.reward(1.5)
    with pytest.raises(hybridcat.InvalidInputError, match="'1.5' is outside"):
        learner.reward("1.5")
    with pytest.raises(hybridcat.InvalidInputError, match="unknown action 'the-floor'"):
        learner.reward("+", performed="the-floor")
    assert learner.pending is not None


def test_own_schema_and_actions():
    learner = hybridcat.Learner(schema={"size": ["small", "large"]}, actions=["keep", "drop"],
                                options="reference", seed=5)
    assert learner.schema == {"size": ["small", "large"]}
    assert learner.actions == ["keep", "drop"]
    assert learner.options == hybridcat.LearnerOptions.preset("reference")
    decision = learner.perceive({"size": [0.2, 0.8]})
    assert decision.action in ("keep", "drop")
    with pytest.raises(hybridcat.InvalidArgumentError):
        hybridcat.Learner(actions=[])


def test_a_world_that_changed_twice_is_volatile():
    # Every reward believed, and a contradiction on the object itself news of the whole world:
    # lapses=doubt would doubt it, and identical_change=category would leave the world to the
    # change detector.
    options = hybridcat.LearnerOptions({"lapses": "believe", "identical_change": "world"})
    learner = hybridcat.Learner(schema={"size": ["small", "large"]}, actions=["keep", "drop"],
                                options=options, seed=5)
    small = {"size": [1.0, 0.0]}
    # The same object rewarded, then punished, then rewarded for one action: two world changes.
    for reward in ("+", "-", "+"):
        learner.perceive(small)
        learner.reward(reward, performed="keep")
    assert learner.world_changes == 2
    assert learner.options["theta_mc"] == 0.3
    assert learner.active_options["theta_mc"] == 1
    assert learner.active_options["weight_evidence"] == "every-witness"


def test_a_lapse_is_doubted_and_then_shown_to_be_one():
    learner = hybridcat.Learner(schema={"size": ["small", "large"]}, actions=["keep", "drop"],
                                seed=5)
    small = {"size": [1.0, 0.0]}
    for _ in range(3):
        learner.perceive(small)
        learner.reward("+", performed="keep")
    learner.perceive(small)
    summary = learner.reward("-", performed="keep")
    assert summary["doubted"] and not summary["experience_changed"]
    assert [event["kind"] for event in learner.events] == ["doubted"]
    assert learner.category(summary["object_category"]).experiences["keep"] == "positive"
    learner.perceive(small)
    assert not learner.reward("+", performed="keep")["doubted"]
    assert learner.state()["lapses_seen"] == 1
    assert learner.world_changes == 0


def test_a_category_seen_once_fades_when_unseen_for_long():
    learner = hybridcat.Learner(schema={"size": ["small", "large"]}, actions=["keep", "drop"],
                                seed=5)
    small, large, odd = {"size": [1.0, 0.0]}, {"size": [0.0, 1.0]}, {"size": [0.5, 0.5]}
    learner.perceive(odd)
    learner.reward("-", performed="drop")
    lone = learner.category_ids[0]
    assert learner.category(lone).last_seen == 1
    faded = []
    for step in range(200):
        learner.perceive(small if step % 2 else large)
        summary = learner.reward("+", performed="keep" if step % 2 else "drop")
        if summary["faded"]:
            faded = [event for event in learner.events if event["kind"] == "faded"]
            break
    assert faded == [{"kind": "faded", "category": lone, "objects": 1}]
    assert lone not in learner.category_ids
    # Without decay it stays.
    options = hybridcat.LearnerOptions.preset("default")
    options["decay"] = "off"
    keeper = hybridcat.Learner(schema={"size": ["small", "large"]}, actions=["keep", "drop"],
                               options=options, seed=5)
    keeper.perceive(odd)
    keeper.reward("-", performed="drop")
    for step in range(200):
        keeper.perceive(small if step % 2 else large)
        assert keeper.reward("+", performed="keep" if step % 2 else "drop")["faded"] == 0
    assert keeper.category(lone).last_seen is None


def test_state_round_trip_and_copies():
    learner = hybridcat.Learner(seed=4)
    for values, action in ((RED_APPLE, "fruit-basket"), (RED_BLOCK, "toy-box"),
                           (GREEN_APPLE, "fruit-basket")):
        decision = learner.perceive(values)
        learner.reward(decision.action == action)
    state = learner.state()
    assert state["format"] == "hybridcat-knowledge"
    restored = hybridcat.Learner.from_state(state)
    assert restored.state() == state
    assert restored.weights == learner.weights
    twin = copy.deepcopy(learner)
    assert twin.perceive(RED_BLOCK) == learner.perceive(RED_BLOCK)
    damaged = dict(state, step=-5)
    with pytest.raises(hybridcat.ParseError, match="step is -5, not a whole number >= 0"):
        hybridcat.Learner.from_state(damaged)


def test_similarities_as_numpy():
    learner = hybridcat.Learner(options="relearning")
    for values in (RED_APPLE, RED_BLOCK, GREEN_APPLE):
        learner.perceive(values)
        learner.reward("-")
    matrix = learner.similarity_matrix()
    ids = learner.category_ids
    assert matrix.shape == (len(ids), len(ids))
    assert np.allclose(np.diag(matrix), 1.0)
    assert matrix[0, 1] == pytest.approx(learner.similarity(ids[0], ids[1]))
    with pytest.raises(hybridcat.InvalidArgumentError, match="category 999 does not exist"):
        learner.similarity(ids[0], 999)
    assert sum(learner.weights.values()) == pytest.approx(3.0)


def test_a_graded_reward_is_kept_as_a_mean_and_a_better_action_sought():
    # Red apples are good in the toy box and best in the fruit basket.
    rating = {"toy-box": 0.5, "fruit-basket": 1.0, "rubbish-bin": -1.0}
    learner = hybridcat.Learner(seed=5)
    learner.perceive(RED_APPLE)
    learner.reward(0.5, performed="toy-box")
    category = learner.category(learner.category_ids[0])
    assert category.estimates == {"toy-box": {"mean": 0.5, "rewards": 1}}
    chosen = []
    for _ in range(6):
        decision = learner.perceive(RED_APPLE)
        chosen.append(decision.action)
        learner.reward(rating[decision.action])
    assert chosen[-1] == "fruit-basket"
    assert chosen.count("toy-box") == 0, "a good action is not taken again while a better may exist"
    best = learner.category(learner.category_ids[0]).estimates["fruit-basket"]
    assert best["mean"] == 1.0 and best["rewards"] >= 1
    # The sign alone keeps the first good action.
    options = hybridcat.LearnerOptions.preset("default")
    options["reward_values"] = "sign"
    content = hybridcat.Learner(options=options, seed=5)
    content.perceive(RED_APPLE)
    content.reward("0.5", performed="toy-box")
    assert all(content.perceive(RED_APPLE).action == "toy-box" and content.reward(0.5) for _ in range(3))


def test_make_stream_gives_what_each_action_is_rewarded():
    stream = hybridcat.sorting.make_stream(objects=12, second_best=0.5)
    actions = stream["actions"]
    for row, correct in zip(stream["rewards"], stream["correct_actions"]):
        best = actions.index(correct)
        assert row[best] == 1.0
        assert row[(best + 1) % len(actions)] == 0.5
        assert sorted(row) == [-1.0, 0.5, 1.0]
    plain = hybridcat.sorting.make_stream(objects=12)
    assert all(sorted(row) == [-1.0, -1.0, 1.0] for row in plain["rewards"])


def test_a_new_task_starts_from_the_categories_and_leaves_the_first_alone():
    sorting = hybridcat.Learner(seed=3)
    shown = [(RED_APPLE, "fruit-basket"), (GREEN_APPLE, "fruit-basket"), (RED_BLOCK, "toy-box")]
    for values, action in shown * 2:
        sorting.perceive(values)
        sorting.reward(1, performed=action)
    before = sorting.state()
    hand_over = sorting.for_new_task(["hand-over", "leave"])
    assert hand_over.actions == ["hand-over", "leave"]
    assert hand_over.step == sorting.step
    # Each combination of vectors is a category: the red and green apples apart again.
    assert hand_over.category_count == 3 > sorting.category_count
    assert all(
        category.experiences == {"hand-over": "none", "leave": "none"}
        for category in hand_over.categories
    )
    decision = hand_over.perceive(RED_APPLE)
    assert not decision.new_category
    hand_over.reward(-1, performed="leave")
    assert sorting.state() == before
    as_formed = sorting.for_new_task(["hand-over", "leave"], categories="as-formed")
    assert as_formed.category_count == sorting.category_count
    with pytest.raises(hybridcat.InvalidArgumentError, match="transfer categories"):
        sorting.for_new_task(["hand-over", "leave"], categories="all")
