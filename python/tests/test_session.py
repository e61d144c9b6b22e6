"""The knowledge file and the supervisor session, as a Python robot or script uses them."""

import json

import pytest

import hybridcat
from conftest import run_cli

RED_APPLE = {"color": [1, 0, 0, 0], "shape": [1, 0]}
RED_BLOCK = [1, 0, 0, 0, 0, 1]


def test_steps_are_stored_and_read_back_by_the_command_line(cli, tmp_path):
    path = tmp_path / "kb.db"
    with hybridcat.Session.create(path, seed=7) as session:
        decision = session.present(RED_APPLE, source="camera:1")
        assert session.pending == decision
        episode = session.answer(correct="fruit-basket")
        assert episode["id"] == 1 and episode["source"] == "camera:1"
        assert episode["reward"] == ("positive" if decision.action == "fruit-basket" else "negative")
        session.present(RED_BLOCK)
        session.answer("toy-box")
        session.present(RED_APPLE)
        session.answer("+")
        assert session.episode_count == 3
        learner = session.learner
    assert session.closed
    history = json.loads(run_cli(cli, "kb", "--kb", str(path), "history", "--json"))
    episodes = history["episodes"]
    assert [e["source"] for e in episodes] == ["camera:1", "python", "python"]
    store = hybridcat.KnowledgeStore.open(path)
    assert store.episodes() == hybridcat.Session.open(path).episodes()
    assert store.learner().state() == learner.state()
    assert store.knowledge()["episodes"] == 3


def test_undo_discard_and_answers_in_every_form(tmp_path):
    with hybridcat.Session.create(tmp_path / "kb.db", options="relearning") as session:
        assert session.learner.options == hybridcat.LearnerOptions.preset("relearning")
        for answer in ("+", "-", "neutral", 1, -1, True, "rubbish-bin", 0.5, "-0.25"):
            session.present(RED_APPLE)
            session.answer(answer)
        assert session.episode_count == 9
        assert [e["reward"] for e in session.episodes()[-2:]] == ["0.5", "-0.25"]
        assert session.undo() == 8
        assert session.undo() == 7
        assert session.undo() == 6
        session.present(RED_BLOCK)
        session.discard()
        assert session.pending is None and session.learner.step == 6


def test_bad_answers_are_refused_and_nothing_is_stored(tmp_path):
    path = tmp_path / "kb.db"
    with hybridcat.Session.create(path) as session:
        with pytest.raises(hybridcat.InvalidInputError, match="no decision awaits an answer"):
            session.answer("+")
        session.present(RED_APPLE)
        with pytest.raises(hybridcat.InvalidInputError):
            session.present(RED_APPLE)
        with pytest.raises(hybridcat.Error, match="maybe"):
            session.answer("maybe")
        with pytest.raises(hybridcat.InvalidArgumentError, match="not both"):
            session.answer("+", correct="toy-box")
        with pytest.raises(hybridcat.InvalidInputError):
            session.answer(correct="the-floor")
        with pytest.raises(hybridcat.InvalidInputError, match="expected 2 values"):
            hybridcat.Learner().perceive({"color": [1, 0, 0, 0], "shape": [1]})
        assert session.episode_count == 0
        session.answer("-")
        assert session.episode_count == 1
    with pytest.raises(hybridcat.InvalidInputError, match="closed"):
        session.present(RED_APPLE)


def test_one_writer_per_file_and_readers_beside_it(tmp_path):
    path = tmp_path / "kb.db"
    session = hybridcat.Session.create(path)
    with pytest.raises(hybridcat.IoError, match="in use by process"):
        hybridcat.Session.open(path)
    session.present(RED_APPLE)
    session.answer("+")
    assert hybridcat.KnowledgeStore.open(path).episode_count == 1
    session.close()
    with hybridcat.Session.open(path) as again:
        assert again.episode_count == 1


def test_an_object_sent_again_is_learnt_once(tmp_path):
    with hybridcat.Session.create(tmp_path / "kb.db") as session:
        decision = session.present(RED_APPLE, request_id="robot-1")
        session.answer("+")
        with pytest.raises(hybridcat.InvalidInputError, match="'robot-1' was answered already"):
            session.present(RED_APPLE, request_id="robot-1")
        stored = session.episode_for_request("robot-1")
        assert stored["decision"] == decision.to_dict() and stored["reward"] == "positive"
        assert session.episode_for_request("robot-2") is None
        assert session.episode_count == 1 and session.pending is None


def test_open_or_create_and_its_refusals(tmp_path):
    path = tmp_path / "kb.db"
    with pytest.raises(hybridcat.InvalidArgumentError):
        hybridcat.Session.open_or_create(path, options="fastest")
    assert not path.exists()
    with hybridcat.Session.open_or_create(path, actions=["keep", "drop"]) as session:
        assert session.learner.actions == ["keep", "drop"]
    with hybridcat.Session.open_or_create(path) as session:
        assert session.learner.actions == ["keep", "drop"]
    with pytest.raises(hybridcat.Error):
        hybridcat.Session.open_or_create(path, options="reference")
    with pytest.raises(hybridcat.Error):
        hybridcat.Session.create(path)
    with pytest.raises(hybridcat.IoError):
        hybridcat.Session.open(tmp_path / "missing.db")


def test_a_second_writer_may_wait_for_the_first_to_close(tmp_path):
    import threading
    import time

    path = tmp_path / "kb.db"
    first = hybridcat.Session.create(path)
    started = time.monotonic()
    with pytest.raises(hybridcat.IoError, match="in use by process"):
        hybridcat.Session.open(path, wait=0.2)
    assert time.monotonic() - started >= 0.2
    closer = threading.Timer(0.3, first.close)
    closer.start()
    with hybridcat.Session.open(path, wait=30) as second:  # waits without holding the GIL
        assert second.episode_count == 0
    closer.join()
    with pytest.raises(hybridcat.InvalidArgumentError):
        hybridcat.Session.open(path, wait=-1)


def test_a_named_color_widens_the_file_and_keeps_every_decision(tmp_path):
    path = tmp_path / "kb.db"
    with hybridcat.Session.create(path, seed=3) as session:
        for values, action in [(RED_APPLE, "fruit-basket"), (RED_BLOCK, "toy-box")] * 3:
            session.present(values)
            session.answer(correct=action)
        before = [e["decision"] for e in session.episodes()]
        wider = {"color": ["red", "green", "yellow", "brown", "orange"],
                 "shape": ["circular", "rectangular"]}
        with pytest.raises(hybridcat.InvalidInputError, match="does not widen"):
            session.widen_schema({"color": ["green", "red", "yellow", "brown"],
                                  "shape": ["circular", "rectangular"]})
        session.widen_schema(wider)
        assert session.schema == wider
        episodes = session.episodes()
        assert [e["decision"] for e in episodes] == before
        assert all(len(e["features"]) == 7 and e["features"][4] == 0 for e in episodes)
        decision = session.present({"color": [0, 0, 0, 0, 1], "shape": [1, 0]})
        assert decision.new_category
    with hybridcat.Session.open(path) as again:
        assert again.schema == wider


def test_a_second_task_in_the_same_file_learns_without_touching_the_first(cli, tmp_path):
    path = tmp_path / "kb.db"
    with hybridcat.Session.create(path, seed=3, task="sorting") as session:
        for _ in range(4):
            session.present(RED_APPLE)
            session.answer(correct="fruit-basket")
            session.present(RED_BLOCK)
            session.answer(correct="toy-box")
        sorting = session.learner.state()
    writer = hybridcat.KnowledgeStore.open(path, read_only=False)
    writer.add_task("hand-over", ["hand-over", "leave"])
    writer.add_task("scratch", ["hand-over", "leave"], from_nothing=True)
    with pytest.raises(hybridcat.InvalidArgumentError, match="already holds a task 'hand-over'"):
        writer.add_task("hand-over", ["hand-over", "leave"])
    with pytest.raises(hybridcat.InvalidArgumentError, match="actions"):
        writer.add_task("empty", [])
    del writer
    with hybridcat.Session.open(path, task="hand-over") as session:
        assert session.task == "hand-over"
        assert session.learner.actions == ["hand-over", "leave"]
        session.present(RED_APPLE)
        session.answer(correct="hand-over")
    tasks = hybridcat.KnowledgeStore.open(path).tasks()
    assert [(t["name"], t["episodes"]) for t in tasks] == [
        ("sorting", 8), ("hand-over", 1), ("scratch", 0)]
    assert tasks[1]["categories"] > 0 and tasks[2]["categories"] == 0
    assert hybridcat.KnowledgeStore.open(path).learner().state() == sorting
    listed = json.loads(run_cli(cli, "kb", "--kb", str(path), "tasks", "--json"))["tasks"]
    assert [t["name"] for t in listed] == ["sorting", "hand-over", "scratch"]
    tasks_named = "its tasks: sorting, hand-over, scratch"
    with pytest.raises(hybridcat.InvalidArgumentError, match=tasks_named):
        hybridcat.Session.open(path, task="leave-it")
