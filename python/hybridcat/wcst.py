"""The Wisconsin Card Sorting Test, as `hybridcat wcst` runs it."""

from ._hybridcat import wcst as _wcst

run = _wcst.run

__all__ = ["run"]
