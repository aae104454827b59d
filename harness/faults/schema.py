"""Pydantic schema of a scenario's `faults:` list (docs/faults.md).

Each entry is one fault of one sensor, chosen by its `type`. Window faults
have `start_s` and `end_s`; step faults have either `at_s` (the step stays to
the end of the flight) or `start_s` with an optional `end_s`. Times are
seconds since scenario start. Unknown keys are refused, like everywhere else.
"""

from __future__ import annotations

import math
from typing import Annotated, ClassVar, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    ValidationInfo,
    field_validator,
)

#: Latest time a fault may start or end, s (a day; no scenario flies longer).
MAX_TIME_S = 86_400.0

Time = Annotated[float, Field(ge=0.0, le=MAX_TIME_S)]


def _excluding(bad: float, message: str) -> AfterValidator:
    """A validator refusing one value (the one that would mean "no fault")."""

    def check(v: float) -> float:
        if v == bad:
            raise ValueError(message)
        return v

    return AfterValidator(check)


Vec3 = tuple[float, float, float]


class _FaultBase(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    #: Which sensor stream the fault acts on (class constant, not a YAML key).
    SENSOR: ClassVar[str] = ""

    @property
    def window(self) -> tuple[float, float]:
        """(start, end) in s; end is +inf for a step that lasts to the end of the flight."""
        raise NotImplementedError


class _WindowFault(_FaultBase):
    """A fault active on [start_s, end_s)."""

    start_s: Time
    end_s: Time

    @field_validator("end_s")
    @classmethod
    def _after_start(cls, v: float, info: ValidationInfo) -> float:
        start = info.data.get("start_s")
        if start is not None and not v > start:
            raise ValueError(f"must be after start_s ({start:g} s), got {v:g} s")
        return v

    @property
    def window(self) -> tuple[float, float]:
        return (self.start_s, self.end_s)


class _StepFault(_FaultBase):
    """A step at `at_s` (to the end of the flight), or on [start_s, end_s) / from start_s."""

    at_s: Time | None = None
    start_s: Time | None = Field(None, validate_default=True)
    end_s: Time | None = None

    @field_validator("start_s")
    @classmethod
    def _one_start(cls, v: float | None, info: ValidationInfo) -> float | None:
        has_at = info.data.get("at_s") is not None
        if v is not None and has_at:
            raise ValueError("give either at_s or start_s, not both")
        if v is None and not has_at and "at_s" in info.data:
            raise ValueError("missing: give at_s, or start_s with an optional end_s")
        return v

    @field_validator("end_s")
    @classmethod
    def _after_start(cls, v: float | None, info: ValidationInfo) -> float | None:
        if v is None:
            return v
        if info.data.get("at_s") is not None:
            raise ValueError("end_s goes with start_s, not with at_s")
        start = info.data.get("start_s")
        if start is None:
            raise ValueError("end_s needs start_s")
        if not v > start:
            raise ValueError(f"must be after start_s ({start:g} s), got {v:g} s")
        return v

    @property
    def window(self) -> tuple[float, float]:
        start = self.at_s if self.at_s is not None else self.start_s
        return (float(start), math.inf if self.end_s is None else self.end_s)


def _step_vector(limit: float, unit: str) -> AfterValidator:
    """A validator for a fault's vector: not zero, magnitude at most `limit`."""

    def check(v: Vec3) -> Vec3:
        norm = math.sqrt(sum(c * c for c in v))
        if norm == 0.0:
            raise ValueError("must not be the zero vector")
        if norm > limit:
            raise ValueError(f"magnitude {norm:g} {unit} is above the limit of {limit:g} {unit}")
        return v

    return AfterValidator(check)


class GpsOutage(_WindowFault):
    """No GPS fixes in the window (the rows are dropped)."""

    type: Literal["gps_outage"]
    SENSOR: ClassVar[str] = "gps"


class GpsOutlier(_WindowFault):
    """Spikes of `size_m` in a random direction, `rate_hz` of them per second."""

    type: Literal["gps_outlier"]
    size_m: float = Field(gt=0.0, le=10_000.0)
    rate_hz: float = Field(gt=0.0, le=100.0)
    SENSOR: ClassVar[str] = "gps"


class GpsJump(_StepFault):
    """A step of `offset_ned_m` in every fix from the start (to end_s if given)."""

    type: Literal["gps_jump"]
    offset_ned_m: Annotated[Vec3, _step_vector(10_000.0, "m")]
    SENSOR: ClassVar[str] = "gps"


class PitotBlocked(_WindowFault):
    """Blocked pitot: `frozen` holds the last good dynamic pressure, `drain` decays it."""

    type: Literal["pitot_blocked"]
    mode: Literal["frozen", "drain"]
    tau_s: float | None = Field(None, gt=0.0, le=3600.0, validate_default=True,
                                description="drain time constant, s")
    SENSOR: ClassVar[str] = "dynamic"

    @field_validator("tau_s")
    @classmethod
    def _tau_for_drain(cls, v: float | None, info: ValidationInfo) -> float | None:
        mode = info.data.get("mode")
        if mode == "drain" and v is None:
            raise ValueError("missing: mode drain needs tau_s (the decay time constant, s)")
        if mode == "frozen" and v is not None:
            raise ValueError("applies to mode drain only")
        return v


class PitotScaleError(_WindowFault):
    """The dynamic pressure multiplied by `scale` in the window: a partly obstructed or
    mis-calibrated pitot that still moves with the airspeed (a gust does not look like
    it to the lift; docs/estimator.md, "Faults and sensor health")."""

    type: Literal["pitot_scale_error"]
    scale: Annotated[float, Field(gt=0.0, le=5.0), _excluding(1.0, "must not be 1 (no error)")]
    SENSOR: ClassVar[str] = "dynamic"


class StaticPortError(_WindowFault):
    """A constant offset `offset_pa` on the static pressure in the window."""

    type: Literal["static_port_error"]
    offset_pa: Annotated[float, Field(ge=-20_000.0, le=20_000.0),
                         _excluding(0.0, "must not be zero")]
    SENSOR: ClassVar[str] = "static"


class ImuDropout(_WindowFault):
    """No IMU samples in the window (the rows are dropped; the estimator coasts)."""

    type: Literal["imu_dropout"]
    SENSOR: ClassVar[str] = "imu"


class GyroBiasStep(_StepFault):
    """A step `step_radps` [x, y, z] added to the gyro bias."""

    type: Literal["gyro_bias_step"]
    step_radps: Annotated[Vec3, _step_vector(1.0, "rad/s")]
    SENSOR: ClassVar[str] = "imu"


class AccelBiasStep(_StepFault):
    """A step `step_mps2` [x, y, z] added to the accelerometer bias."""

    type: Literal["accel_bias_step"]
    step_mps2: Annotated[Vec3, _step_vector(50.0, "m/s^2")]
    SENSOR: ClassVar[str] = "imu"


FAULT_CLASSES = (GpsOutage, GpsOutlier, GpsJump, PitotBlocked, PitotScaleError,
                 StaticPortError, ImuDropout, GyroBiasStep, AccelBiasStep)
#: The `type` tags (error messages drop them from key paths).
FAULT_TYPES: frozenset[str] = frozenset(
    c.model_fields["type"].annotation.__args__[0] for c in FAULT_CLASSES)

Fault = Annotated[
    GpsOutage | GpsOutlier | GpsJump | PitotBlocked | PitotScaleError | StaticPortError
    | ImuDropout | GyroBiasStep | AccelBiasStep,
    Field(discriminator="type"),
]
