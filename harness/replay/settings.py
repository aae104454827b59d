"""Replay settings of an aircraft: aircraft/<name>/estimator.yaml (docs/replay.md).

The file has two sections, both optional:

- ``estimator:`` EkfConfig overrides for this aircraft's replays (the aircraft's tuning,
  not the code's defaults), merged over the constants of constants.yaml;
- ``replay:`` how a log is started and zeroed (`ReplaySettings`).

The lift-curve keys of constants.yaml (`c_l0`, `c_l_alpha_per_rad`) are passed to the
estimator here, so its lift-model constraint uses the published model.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from estimator import EkfConfig
from harness.aircraft import AircraftInfo, load_aircraft
from harness.config_files import read_yaml, validation_message
from harness.errors import InputError
from harness.estimation import aircraft_section, deep_merge, ekf_config

SETTINGS_FILE = "estimator.yaml"
LIFT_KEYS = ("c_l0", "c_l_alpha_per_rad")


class ReplaySettings(BaseModel):
    """How a log is prepared for the estimator (docs/replay.md, "Start and zeros")."""

    model_config = ConfigDict(extra="forbid")

    # "window": the first sample of the replay window; "steady": the first steady moment
    # (|‖f‖ − g| and ‖ω‖ small over steady_window_s) at least steady_after_takeoff_s after
    # the airborne start
    start: Literal["window", "steady"] = "window"
    steady_after_takeoff_s: float = 5.0
    steady_window_s: float = 0.5
    steady_max_accel_deviation_mps2: float = 0.5
    steady_max_rate_radps: float = 0.1
    # "ground": subtract the mean reading at rest on the ground before take-off
    dynamic_zero: Literal["none", "ground"] = "none"
    # "ground": subtract p_s − ISA p(GPS height) at rest before take-off (altimeter setting)
    static_zero: Literal["none", "ground"] = "none"


def _read(info: AircraftInfo) -> dict[str, Any]:
    path = info.directory / SETTINGS_FILE
    if not path.is_file():
        return {}
    raw = read_yaml(path, allow_empty=True)
    unknown = set(raw) - {"estimator", "replay"}
    if unknown:
        raise InputError(f"{path}: unknown section '{sorted(unknown)[0]}' "
                         "(known: estimator, replay)")
    return raw


def replay_settings(name: str, *, use_lift: bool | None = None,
                    extra: Mapping[str, Any] | None = None,
                    ) -> tuple[EkfConfig, ReplaySettings, dict[str, Any]]:
    """EkfConfig (defaults ← constants.yaml ← estimator.yaml ← use_lift ← extra, e.g. the
    command line's --set), the replay settings, and the merged estimator overrides as plain
    values (for replay.json)."""
    info = load_aircraft(name)
    raw = _read(info)
    path = info.directory / SETTINGS_FILE
    lift = {k: info.constants[k] for k in LIFT_KEYS if k in info.constants}
    overrides = deep_merge({"aircraft": lift}, raw.get("estimator") or {})
    if use_lift is not None:
        overrides = deep_merge(overrides, {"aircraft": {"use_lift": use_lift}})
    if extra:
        overrides = deep_merge(overrides, extra)
    config = ekf_config(info, overrides, source=str(path) if not extra else f"{path} + --set")
    try:
        settings = ReplaySettings.model_validate(raw.get("replay") or {})
    except ValidationError as err:
        raise InputError(validation_message(str(path), err, "replay.")) from None
    merged = deep_merge({"aircraft": aircraft_section(info)}, overrides)
    return config, settings, merged


def settings_path(name: str) -> Path:
    return load_aircraft(name).directory / SETTINGS_FILE


def parse_overrides(items: list[str]) -> dict[str, Any]:
    """`SECTION.KEY=VALUE` strings (the --set option) as a nested estimator override;
    VALUE is read as a YAML scalar (1.0, true, energy). Unknown keys are caught later by
    the EkfConfig validation, with the key's name."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        parts = key.strip().split(".")
        if not sep or len(parts) < 2 or not all(parts) or not text.strip():
            raise InputError(f"--set: expected SECTION.KEY=VALUE (e.g. "
                             f"process.wind_density=1.0), got '{item}'")
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError:
            raise InputError(f"--set {key}: cannot read the value '{text}'") from None
        if isinstance(value, (dict, list)) or value is None:
            raise InputError(f"--set {key}: the value must be a number, true/false or a word, "
                             f"got '{text}'")
        node = out
        for part in parts[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise InputError(f"--set {key}: '{part}' was already set to a value")
        node[parts[-1]] = value
    return out
