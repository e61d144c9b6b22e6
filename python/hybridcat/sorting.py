"""The paper's sorting scenario and its task families, as `hybridcat sort` and `stream` run them."""

from ._hybridcat import sorting as _sorting

families = _sorting.families
learner_seed = _sorting.learner_seed
make_stream = _sorting.make_stream
run = _sorting.run
run_stream = _sorting.run_stream
variants = _sorting.variants

__all__ = ["families", "learner_seed", "make_stream", "run", "run_stream", "variants"]
