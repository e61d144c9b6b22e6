"""hybridcat: online object categories and actions from rewards.

The learner of the paper's knowledge unit (Learner, LearnerOptions), its perception
(Perception), the knowledge file and the supervisor session (KnowledgeStore, Session), and the
paper's experiments (hybridcat.sorting, hybridcat.wcst). Errors are hybridcat.Error subclasses
carrying the library's message.
"""

from ._hybridcat import (
    Category,
    Decision,
    Error,
    InvalidArgumentError,
    InvalidInputError,
    IoError,
    KnowledgeStore,
    Learner,
    LearnerOptions,
    NoObjectError,
    ParseError,
    Percept,
    Perception,
    Session,
    UnsupportedError,
    __version__,
)
from . import sorting, wcst

__all__ = [
    "Category",
    "Decision",
    "Error",
    "InvalidArgumentError",
    "InvalidInputError",
    "IoError",
    "KnowledgeStore",
    "Learner",
    "LearnerOptions",
    "NoObjectError",
    "ParseError",
    "Percept",
    "Perception",
    "Session",
    "UnsupportedError",
    "__version__",
    "sorting",
    "wcst",
]
