"""Shared, session-scoped analyses of the reference mechanisms (derived once per run)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import gasing  # noqa: E402


@pytest.fixture(scope="session")
def four_bar():
    return gasing.analyze(gasing.models.four_bar())


@pytest.fixture(scope="session")
def four_bar_numeric():
    return gasing.analyze(gasing.models.four_bar(), numeric=True)


@pytest.fixture(scope="session")
def four_bar_2s1():
    return gasing.analyze(gasing.models.four_bar(driven="2S1"), numeric=True)


@pytest.fixture(scope="session")
def rrprr():
    return gasing.analyze(gasing.models.rrprr_3sps())


@pytest.fixture(scope="session")
def rrprr_numeric():
    return gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
