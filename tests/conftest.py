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


def simulated_flight(scenario_file: str, duration_s: float, seed: int | None = None):
    """A shipped scenario flown in JSBSim for duration_s with its sensors simulated:
    (truth table, sensor streams, the scenario's EkfConfig). Sensor seed: the scenario's
    own unless given."""
    from harness.runner import prepare
    from harness.scenario.loader import load_scenario
    from harness.seeds import seed_streams
    from harness.sensors.generate import generate_sensors
    from harness.sim.flight import fly

    scenario = load_scenario(SCENARIOS / scenario_file)
    prep = prepare(scenario)
    truth = fly(scenario, duration_s=duration_s).truth
    sensor_seed = scenario.seed if seed is None else seed
    streams = generate_sensors(truth, prep.sensors, seed_streams(sensor_seed)["sensors"])
    return truth, streams, prep.ekf
