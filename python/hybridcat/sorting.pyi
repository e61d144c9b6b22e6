from typing import Any, Sequence

from . import LearnerOptions, Perception

def run(
    variant: str = "exact",
    *,
    objects: int = 100,
    permutations: int = 50,
    seed: int = 1,
    family: str = "sorting",
    frequencies: Sequence[float] | None = None,
    miscolor: float = 0.0,
    second_best: float = 0.0,
    options: LearnerOptions | str = "default",
    redraw: bool = False,
    rule_change: str | None = None,
    flip_rewards: float = 0.0,
    baseline_alpha: float = 0.25,
    threads: int = 0,
    steps: bool = False,
    perception: Perception | None = None,
) -> dict[str, Any]: ...
def run_stream(
    path: str,
    *,
    options: LearnerOptions | str = "default",
    seed: int = 1,
    permutations: int | None = None,
    rule_change: str | None = None,
    flip_rewards: float = 0.0,
    baseline_alpha: float = 0.25,
    threads: int = 0,
    steps: bool = False,
) -> dict[str, Any]: ...
def make_stream(
    variant: str = "exact",
    *,
    objects: int = 100,
    seed: int = 1,
    family: str = "sorting",
    frequencies: Sequence[float] | None = None,
    miscolor: float = 0.0,
    second_best: float = 0.0,
    order: int = 1,
    redraw: bool = False,
    rule_change: str | None = None,
    perception: Perception | None = None,
) -> dict[str, Any]: ...
def learner_seed(seed: int, run: int) -> int: ...
def variants() -> list[str]: ...
def families() -> dict[str, str]: ...
