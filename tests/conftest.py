"""Shared fixtures: where the read-only reference data lives."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def reference_dir() -> Path:
    """`../shared/reference/contact-benchmarks` beside the repo (or $SQUEAL_REFERENCE).

    A missing directory is an error, not a skip: validation tests must run.
    """
    d = Path(os.environ.get("SQUEAL_REFERENCE", ROOT.parent / "shared" / "reference" / "contact-benchmarks"))
    if not d.is_dir():
        raise FileNotFoundError(f"reference data not found at {d}; set SQUEAL_REFERENCE")
    return d


@pytest.fixture(scope="session")
def refdir() -> Path:
    return reference_dir()
