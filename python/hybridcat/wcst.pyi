from typing import Any

from . import LearnerOptions

def run(
    tests: int = 1000,
    *,
    first_seed: int = 1,
    protocol: str = "paper",
    agent: str = "learner",
    options: LearnerOptions | str = "relearning",
    key_cards: str = "shown",
    cap: int = 0,
    threads: int = 0,
    per_test: bool = False,
) -> dict[str, Any]: ...
