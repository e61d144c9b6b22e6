"""Perception on numpy images and files, as OpenCV's Python hands them over."""

import json
import pathlib

import numpy as np
import pytest

import hybridcat
from conftest import run_cli


@pytest.fixture(scope="module")
def perception():
    return hybridcat.Perception.load_default()


def read_png(path: str) -> np.ndarray:
    """The photo as OpenCV's Python would read it (H x W x 3, uint8, BGR), without cv2."""
    import matplotlib.image

    rgb = matplotlib.image.imread(path)  # float in [0, 1], RGB(A)
    return np.ascontiguousarray((rgb[:, :, 2::-1] * 255).round().astype(np.uint8))


def test_a_numpy_image_gives_what_the_command_line_gives_for_its_file(cli, perception, renders):
    for row in renders[:4]:
        from_array = perception.perceive(read_png(row["path"]))
        from_path = perception.perceive(row["path"])
        assert from_array.to_dict() == from_path.to_dict()
        classified = json.loads(run_cli(cli, "classify", row["path"], "--json"))
        entry = classified["images"][0]
        for feature in ("color", "shape"):
            for name, share in from_path.percentages[feature].items():
                assert share == pytest.approx(entry[feature][name], abs=1e-4)


def test_the_shipped_models_see_the_rendered_objects(perception, renders):
    right = 0
    for row in renders:
        percept = perception.perceive(pathlib.Path(row["path"]))
        color = max(percept.percentages["color"], key=percept.percentages["color"].get)
        shape = max(percept.percentages["shape"], key=percept.percentages["shape"].get)
        right += color == row["color"] and shape == row["shape"]
        assert sum(percept.percentages["color"].values()) == pytest.approx(1.0)
        assert percept.values.shape == (6,)
        assert len(percept.inputs["color"]) == 8 and len(percept.inputs["shape"]) == 2
    assert right >= 6, f"{right} of {len(renders)} renders perceived right"


def test_mask_and_box_refer_to_the_image_given(perception):
    image = np.full((240, 320, 3), 190, np.uint8)
    image[80:160, 100:220] = (30, 40, 200)  # a red (BGR) block
    percept = perception.perceive(image)
    assert percept.mask.shape == (240, 320) and percept.mask.dtype == np.uint8
    x, y, w, h = percept.box
    assert abs(x - 100) <= 3 and abs(y - 80) <= 3 and abs(w - 120) <= 4 and abs(h - 80) <= 4
    inside = percept.mask[85:155, 105:215]
    assert (inside == 255).mean() > 0.95
    assert (percept.mask[:60] == 0).all()
    assert max(percept.percentages["shape"], key=percept.percentages["shape"].get) == "rectangular"
    learner = hybridcat.Learner()
    assert learner.perceive(percept.values).step == 1


def test_every_object_of_a_table_is_perceived_left_to_right(perception):
    image = np.full((240, 320, 3), 160, np.uint8)
    image[60:110, 20:80] = (40, 160, 60)  # a green block (BGR)
    image[150:200, 130:180] = (40, 190, 210)  # a yellow one
    image[90:140, 230:300] = (40, 40, 200)  # a red one
    percepts = perception.perceive_all(image)
    assert [max(p.percentages["color"], key=p.percentages["color"].get) for p in percepts] == [
        "green",
        "yellow",
        "red",
    ]
    lefts = [p.box[0] for p in percepts]
    assert lefts == sorted(lefts)
    for percept in percepts:
        assert percept.solidity > 0.9
        assert percept.mask.shape == (240, 320)
    # Each mask holds its own object and none of the others.
    assert (percepts[0].mask[60:110, 20:80] == 255).mean() > 0.9
    assert (percepts[0].mask[:, 120:] == 0).all()
    with pytest.raises(hybridcat.NoObjectError):
        perception.perceive_all(np.full((240, 320, 3), 160, np.uint8))


def test_a_grey_image_is_taken_and_bad_images_are_named(perception):
    grey = np.full((120, 160), 200, np.uint8)
    grey[40:80, 60:100] = 20
    assert perception.perceive(grey).box[2] > 30
    with pytest.raises(hybridcat.InvalidInputError, match="expected dtype uint8, got float32"):
        perception.perceive(np.zeros((64, 64, 3), np.float32))
    with pytest.raises(hybridcat.InvalidInputError, match="expected H x W x 3"):
        perception.perceive(np.zeros((64, 64, 4), np.uint8))
    with pytest.raises(hybridcat.NoObjectError):
        perception.perceive(np.full((64, 64, 3), 128, np.uint8))
    with pytest.raises(hybridcat.IoError, match="no-such-photo.png"):
        perception.perceive("no-such-photo.png")
    with pytest.raises(hybridcat.InvalidInputError, match="expected a numpy array or a path"):
        perception.perceive(42)


def test_trained_models_load_from_their_directory(cli, tmp_path, renders):
    models = tmp_path / "models"
    with pytest.raises(hybridcat.IoError):
        hybridcat.Perception.load(models)
    run_cli(cli, "train", "-o", str(models), "--scenes", "16", "--iterations", "20", "--quiet")
    trained = hybridcat.Perception.load(models, mode="fast")
    assert trained.schema == hybridcat.Perception.load_default().schema
    assert trained.perceive(renders[0]["path"]).values.shape == (6,)


def test_a_blue_object_is_unknown_and_a_red_one_is_not(perception):
    image = np.full((240, 320, 3), 190, np.uint8)
    image[80:160, 100:220] = (200, 60, 30)  # a blue (BGR) block: none of the four colors
    blue = perception.perceive(image)
    assert blue.unknown == ["color"]
    assert blue.novelty["color"] > 1.0
    assert "shape" not in blue.novelty  # the shape model cannot tell
    assert blue.to_dict()["unknown"] == ["color"]
    image[80:160, 100:220] = (30, 40, 200)
    red = perception.perceive(image)
    assert red.unknown == [] and red.novelty["color"] < 1.0
    # The limit decides the verdict, not the percentages.
    lenient = hybridcat.Perception.load_default(unknown_above=float("inf"))
    image[80:160, 100:220] = (200, 60, 30)
    assert lenient.perceive(image).unknown == []
    assert lenient.perceive(image).percentages == blue.percentages
    with pytest.raises(hybridcat.InvalidArgumentError, match="unknown"):
        hybridcat.Perception.load_default(unknown_above=0.0)


def test_an_unknown_color_can_be_a_value_of_its_own(perception):
    own = hybridcat.Perception.load_default(unknown_as_value=True)
    assert own.schema["color"] == ["red", "green", "yellow", "brown", "unknown"]
    image = np.full((240, 320, 3), 190, np.uint8)
    image[80:160, 100:220] = (200, 60, 30)  # blue
    seen = own.perceive(image)
    assert list(seen.values[:5]) == [0, 0, 0, 0, 1]
    assert seen.percentages == perception.perceive(image).percentages  # the network's, as read
    learner = hybridcat.Learner(own.schema)
    learner.perceive(seen.values)
