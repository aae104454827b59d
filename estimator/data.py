"""Estimator inputs and outputs: SensorData, InitialState and EstimateResult."""

from dataclasses import dataclass, field

import numpy as np

from .records import FusionRecords


def _empty() -> np.ndarray:
    return np.zeros(0)


def _empty3() -> np.ndarray:
    return np.zeros((0, 3))


def _as_times(name: str, t) -> np.ndarray:
    t = np.asarray(t, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"SensorData.{name} must be a 1-D array of times, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError(f"SensorData.{name} contains non-finite times")
    if t.size > 1 and np.any(np.diff(t) < 0.0):
        raise ValueError(f"SensorData.{name} must be non-decreasing")
    return t


def _as_values(name: str, v, n: int, width: int | None) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    shape = (n,) if width is None else (n, width)
    if v.shape != shape:
        raise ValueError(f"SensorData.{name} must have shape {shape}, got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"SensorData.{name} contains NaN or infinite values")
    return v


@dataclass
class SensorData:
    """Time-stamped sensor streams, each with its own clock (s), SI units.

    gyro_radps and accel_mps2 (N x 3) are body-axis rates and specific force;
    gps_lla (M x 3) is latitude, longitude (rad) and height (m, WGS84).
    """

    imu_t: np.ndarray
    gyro_radps: np.ndarray
    accel_mps2: np.ndarray
    static_t: np.ndarray = field(default_factory=_empty)
    p_static_pa: np.ndarray = field(default_factory=_empty)
    dynamic_t: np.ndarray = field(default_factory=_empty)
    p_dynamic_pa: np.ndarray = field(default_factory=_empty)
    gps_t: np.ndarray = field(default_factory=_empty)
    gps_lla: np.ndarray = field(default_factory=_empty3)

    def __post_init__(self) -> None:
        self.imu_t = _as_times("imu_t", self.imu_t)
        if self.imu_t.size < 2:
            raise ValueError("SensorData.imu_t needs at least 2 IMU samples")
        if np.any(np.diff(self.imu_t) <= 0.0):
            raise ValueError("SensorData.imu_t must be strictly increasing")
        n = self.imu_t.size
        self.gyro_radps = _as_values("gyro_radps", self.gyro_radps, n, 3)
        self.accel_mps2 = _as_values("accel_mps2", self.accel_mps2, n, 3)
        self.static_t = _as_times("static_t", self.static_t)
        self.p_static_pa = _as_values("p_static_pa", self.p_static_pa, self.static_t.size, None)
        self.dynamic_t = _as_times("dynamic_t", self.dynamic_t)
        self.p_dynamic_pa = _as_values("p_dynamic_pa", self.p_dynamic_pa, self.dynamic_t.size,
                                       None)
        self.gps_t = _as_times("gps_t", self.gps_t)
        self.gps_lla = _as_values("gps_lla", self.gps_lla, self.gps_t.size, 3)


@dataclass
class InitialState:
    """Optional start values; anything left None is initialised from the data (Section II.C).

    p_diag (18,) overrides the initial error-state variances.
    """

    lla: np.ndarray | None = None
    vel_ned_mps: np.ndarray | None = None
    q_nb: np.ndarray | None = None
    wind_ned_mps: np.ndarray | None = None
    gyro_bias_radps: np.ndarray | None = None
    accel_bias_mps2: np.ndarray | None = None
    p_diag: np.ndarray | None = None


@dataclass
class EstimateResult:
    """Filter output at every IMU sample (see docs/estimator.md for the columns)."""

    t: np.ndarray  # (N,)
    state: np.ndarray  # (N, 19): lat, lon, h, v_ned, q_nb (w, x, y, z), wind_ned, b_g, b_a
    p_diag: np.ndarray  # (N, 18) error-state variances
    aoa_rad: np.ndarray
    ssa_rad: np.ndarray
    tas_mps: np.ndarray
    aoa_sigma_rad: np.ndarray
    ssa_sigma_rad: np.ndarray
    tas_sigma_mps: np.ndarray
    cov_t: np.ndarray  # (K,) times of the stored covariance blocks
    cov_pva: np.ndarray  # (K, 9, 9) covariance of dr, dv, dθ
    fusion: FusionRecords
    reset_t: np.ndarray  # times of covariance/state guards that fired
    reset_reason: np.ndarray  # their reasons (str)
    initial_state: np.ndarray  # (19,) state the filter started from
    initial_p_diag: np.ndarray  # (18,)
    skipped: dict[str, int] = field(default_factory=dict)  # constraints outside validity
    backend: str = "reference"  # the loop that ran: "reference" (numpy) or "fast" (compiled)

    @property
    def lla(self) -> np.ndarray:
        return self.state[:, 0:3]

    @property
    def vel_ned_mps(self) -> np.ndarray:
        return self.state[:, 3:6]

    @property
    def q_nb(self) -> np.ndarray:
        return self.state[:, 6:10]

    @property
    def wind_ned_mps(self) -> np.ndarray:
        return self.state[:, 10:13]

    @property
    def gyro_bias_radps(self) -> np.ndarray:
        return self.state[:, 13:16]

    @property
    def accel_bias_mps2(self) -> np.ndarray:
        return self.state[:, 16:19]
