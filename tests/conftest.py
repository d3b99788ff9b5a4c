"""Shared fixtures: where the read-only reference data lives (the same rule as the Rust tests'
``squeal_core::reference``)."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def reference_root() -> Path:
    """The reference root, holding ``contact-benchmarks/``, ``contact-squeal/`` and
    ``contact-transient/``: ``$SQUEAL_REFERENCE``, or ``../shared/reference`` beside the repo."""
    return Path(os.environ.get("SQUEAL_REFERENCE", ROOT.parent / "shared" / "reference"))


def reference_dir(name: str = "contact-benchmarks") -> Path:
    """One data set of the reference root. A missing directory is an error, not a skip:
    validation tests must run."""
    d = reference_root() / name
    if not d.is_dir():
        raise FileNotFoundError(f"reference data not found at {d}; set SQUEAL_REFERENCE to the reference root")
    return d


@pytest.fixture(scope="session")
def refdir() -> Path:
    return reference_dir()


@pytest.fixture(scope="session")
def squeal_refdir() -> Path:
    """CONTACT's exact solutions for the paper's Case 1 patch (``contact-squeal``)."""
    return reference_dir("contact-squeal")
