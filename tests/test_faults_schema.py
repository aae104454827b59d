"""The `faults:` list of a scenario: valid entries parse, bad ones give one line naming the key."""

from __future__ import annotations

import math

import pytest

from harness.errors import InputError
from harness.faults.schema import (
    AccelBiasStep,
    GpsJump,
    GpsOutage,
    GpsOutlier,
    GyroBiasStep,
    ImuDropout,
    PitotBlocked,
    PitotScaleError,
    StaticPortError,
)
from harness.scenario.loader import parse_scenario

VALID = [
    {"type": "gps_outage", "start_s": 300, "end_s": 320},
    {"type": "gps_outlier", "start_s": 400, "end_s": 460, "size_m": 100, "rate_hz": 1},
    {"type": "gps_jump", "start_s": 10, "offset_ned_m": [20, 0, -3]},
    {"type": "gps_jump", "start_s": 10, "end_s": 40, "offset_ned_m": [20, 0, -3]},
    {"type": "pitot_blocked", "start_s": 500, "end_s": 560, "mode": "frozen"},
    {"type": "pitot_blocked", "start_s": 500, "end_s": 560, "mode": "drain", "tau_s": 20},
    {"type": "static_port_error", "start_s": 5, "end_s": 6, "offset_pa": -80},
    {"type": "imu_dropout", "start_s": 100, "end_s": 101.5},
    {"type": "gyro_bias_step", "at_s": 200, "step_radps": [0, 0.001, 0]},
    {"type": "accel_bias_step", "start_s": 200, "end_s": 300, "step_mps2": [0.2, 0, 0]},
    {"type": "pitot_scale_error", "start_s": 5, "end_s": 6, "scale": 0.7},
]


def with_faults(scenario_dict: dict, faults) -> dict:
    scenario_dict["faults"] = faults
    return scenario_dict


def test_every_fault_type_parses_with_its_window(scenario_dict):
    sc = parse_scenario(with_faults(scenario_dict, VALID), "s.yaml")
    kinds = [type(f) for f in sc.faults]
    assert kinds == [GpsOutage, GpsOutlier, GpsJump, GpsJump, PitotBlocked, PitotBlocked,
                     StaticPortError, ImuDropout, GyroBiasStep, AccelBiasStep, PitotScaleError]
    assert sc.faults[0].window == (300.0, 320.0)
    assert sc.faults[2].window == (10.0, math.inf)
    assert sc.faults[8].window == (200.0, math.inf)
    assert sc.faults[9].window == (200.0, 300.0)
    assert [f.SENSOR for f in sc.faults] == ["gps"] * 4 + ["dynamic"] * 2 + ["static"] + \
        ["imu"] * 3 + ["dynamic"]
    assert parse_scenario(with_faults(scenario_dict, []), "s.yaml").faults == []


BAD = [
    ({"type": "gps_outage", "start_s": 320, "end_s": 300}, "faults[0].end_s", "after start_s"),
    ({"type": "gps_outage", "start_s": 300, "end_s": 300}, "faults[0].end_s", "after start_s"),
    ({"type": "gps_outage", "start_s": -1, "end_s": 300}, "faults[0].start_s", ">= 0|equal to 0"),
    ({"type": "gps_outage", "start_s": 1, "end_s": 1e6}, "faults[0].end_s", "less than"),
    ({"type": "gps_outage", "start_s": float("nan"), "end_s": 2}, "faults[0].start_s", "finite"),
    ({"type": "gps_outage", "start_s": "soon", "end_s": 2}, "faults[0].start_s", "number"),
    ({"type": "gps_outage", "start_s": 1}, "faults[0].end_s", "required"),
    ({"type": "gps_outage", "start_s": 1, "end_s": 2, "size_m": 5}, "faults[0].size_m",
     "unknown key"),
    ({"type": "gps_outlier", "start_s": 1, "end_s": 2, "size_m": 0, "rate_hz": 1},
     "faults[0].size_m", "greater than 0"),
    ({"type": "gps_outlier", "start_s": 1, "end_s": 2, "size_m": -5, "rate_hz": 1},
     "faults[0].size_m", "greater than 0"),
    ({"type": "gps_outlier", "start_s": 1, "end_s": 2, "size_m": 5, "rate_hz": 0},
     "faults[0].rate_hz", "greater than 0"),
    ({"type": "gps_outlier", "start_s": 1, "end_s": 2, "rate_hz": 1}, "faults[0].size_m",
     "required"),
    ({"type": "gps_outlier", "start_s": 1, "end_s": 2, "size_m": 5, "rate_Hz": 1},
     "faults[0].rate_", ""),
    ({"type": "gps_jump", "at_s": 5, "end_s": 9, "offset_ned_m": [1, 0, 0]},
     "faults[0].end_s", "with start_s"),
    ({"type": "gps_jump", "at_s": 5, "start_s": 5, "offset_ned_m": [1, 0, 0]},
     "faults[0].start_s", "not both"),
    ({"type": "gps_jump", "offset_ned_m": [1, 0, 0]}, "faults[0].start_s", "give at_s"),
    ({"type": "gps_jump", "at_s": 5, "offset_ned_m": [1, 0]}, "faults[0].offset_ned_m", ""),
    ({"type": "gps_jump", "at_s": 5, "offset_ned_m": [0, 0, 0]}, "faults[0].offset_ned_m",
     "zero vector"),
    ({"type": "pitot_blocked", "start_s": 1, "end_s": 2, "mode": "stuck"}, "faults[0].mode",
     "frozen"),
    ({"type": "pitot_blocked", "start_s": 1, "end_s": 2, "mode": "drain"}, "faults[0].tau_s",
     "needs tau_s"),
    ({"type": "pitot_blocked", "start_s": 1, "end_s": 2, "mode": "drain", "tau_s": -3},
     "faults[0].tau_s", "greater than 0"),
    ({"type": "pitot_blocked", "start_s": 1, "end_s": 2, "mode": "frozen", "tau_s": 3},
     "faults[0].tau_s", "drain only"),
    ({"type": "static_port_error", "start_s": 1, "end_s": 2, "offset_pa": 0},
     "faults[0].offset_pa", "zero"),
    ({"type": "pitot_scale_error", "start_s": 1, "end_s": 2, "scale": 1},
     "faults[0].scale", "must not be 1"),
    ({"type": "pitot_scale_error", "start_s": 1, "end_s": 2, "scale": 0},
     "faults[0].scale", "greater than 0"),
    ({"type": "static_port_error", "start_s": 1, "end_s": 2, "offset_hpa": 3},
     "faults[0].", ""),
    ({"type": "gyro_bias_step", "at_s": 1, "step_radps": [0, 0, 3]}, "faults[0].step_radps",
     "above the limit"),
    ({"type": "accel_bias_step", "at_s": 1, "step_mps2": "big"}, "faults[0].step_mps2", ""),
    ({"type": "gps_spoof", "start_s": 1, "end_s": 2}, "faults[0]", "unknown fault type"),
    ({"start_s": 1, "end_s": 2}, "faults[0]", "missing key 'type'"),
    ("gps_outage", "faults[0]", ""),
]


@pytest.mark.parametrize(("fault", "where", "what"), BAD)
def test_bad_fault_is_one_line_naming_the_key(scenario_dict, fault, where, what):
    with pytest.raises(InputError) as info:
        parse_scenario(with_faults(scenario_dict, [fault]), "s.yaml")
    msg = str(info.value)
    assert "\n" not in msg and msg.startswith(f"s.yaml: {where}"), msg
    if what:
        assert any(w in msg for w in what.split("|")), msg
    if "unknown fault" in what:
        assert "maneuver" not in msg


def test_second_entry_is_named_by_its_index(scenario_dict):
    bad = {"type": "gps_outlier", "start_s": 1, "end_s": 2, "size_m": -5, "rate_hz": 1}
    with pytest.raises(InputError, match=r"^s\.yaml: faults\[1\]\.size_m: "):
        parse_scenario(with_faults(scenario_dict, [VALID[0], bad]), "s.yaml")


def test_faults_must_be_a_list(scenario_dict):
    with pytest.raises(InputError, match=r"^s\.yaml: faults: .*list"):
        parse_scenario(with_faults(scenario_dict, VALID[0]), "s.yaml")
