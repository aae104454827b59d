"""Shared fixtures: project paths and small scenario builders."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"
SHARED_DATA = ROOT.parent / "shared" / "data"
FLIGHT75 = SHARED_DATA / "umn_thor_flight75_2012-10-10.mat"  # the real UMN Thor log


@pytest.fixture
def scenario_dict() -> dict:
    """A valid scenario mapping (a copy of thermal_gust) to break in tests."""
    with (SCENARIOS / "thermal_gust.yaml").open() as fh:
        return copy.deepcopy(yaml.safe_load(fh))


def write_yaml(path: Path, data: dict) -> Path:
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path
