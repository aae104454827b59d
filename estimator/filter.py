"""The error-state EKF loop (Section II): propagate at the IMU rate, fuse what has arrived."""

import math

import numpy as np
from scipy.stats import chi2

from . import atmosphere as isa
from . import layout as L
from .airdata import air_velocity_jacobian, angle_gradients, angles
from .config import EkfConfig
from .data import EstimateResult, InitialState, SensorData
from .health import EV_RECOVERED, HS_BLOCKED, HS_REASON, RS_PROBATION, health_init, health_step
from .initialisation import initial_state
from .measurements import (
    DynamicPressure,
    EnergyPolar,
    GpsPosition,
    SideForce,
    SpeedPolar,
    StaticPressure,
    energy_polar_accel_variance,
    polar_load_variance,
    side_force_variance,
)
from .process import Gravity, discrete_noise_diag, error_jacobian, propagate_state
from .quaternion import quat_to_dcm
from .records import RJ_BLOCKED, RJ_IMPLAUSIBLE, SENSOR_CODE, FusionLog
from .update import scalar_update, vector_update

_EV_GPS, _EV_STATIC, _EV_DYNAMIC = 0, 1, 2
_PD_CHECK_EVERY = 100


def _gate(probability: float, dof: int) -> float:
    """Chi-square gate on the NIS; probability 1 disables gating."""
    return math.inf if probability >= 1.0 else float(chi2.ppf(probability, dof))


def _merged_events(data: SensorData, config: EkfConfig) -> tuple[np.ndarray, np.ndarray,
                                                                    np.ndarray]:
    """Times, stream codes and sample indices of all measurements, in time order."""
    parts = []
    for use, code, t in ((config.use_static, _EV_STATIC, data.static_t),
                         (config.use_dynamic, _EV_DYNAMIC, data.dynamic_t),
                         (config.use_gps, _EV_GPS, data.gps_t)):
        if use and t.size:
            parts.append((t, np.full(t.size, code), np.arange(t.size)))
    if not parts:
        return np.zeros(0), np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    t = np.concatenate([p[0] for p in parts])
    order = np.argsort(t, kind="stable")
    return (t[order], np.concatenate([p[1] for p in parts])[order],
            np.concatenate([p[2] for p in parts])[order])


def _repair_covariance(p: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Nearest symmetric positive definite matrix (eigenvalue floor), or the fallback."""
    if not np.all(np.isfinite(p)):
        return fallback.copy()
    w, v = np.linalg.eigh(0.5 * (p + p.T))
    w = np.maximum(w, max(1e-12, 1e-12 * float(np.max(np.abs(w)))))
    return (v * w) @ v.T


def _pd_per_lift_force(config: EkfConfig) -> float:
    """p_d below which the wing cannot carry a normal specific force f (as p_d < k·(−f_z)).

    Lift = p_d S C_L ≤ p_d S C_L,max·factor must balance m·(−f_z); 0 disables the check.
    """
    ac, hm = config.aircraft, config.health
    if not (hm.enabled and ac.cl_max > 0.0):
        return 0.0
    return ac.mass_kg / (ac.wing_area_m2 * ac.cl_max * hm.lift_plausibility_factor)


def run_filter(data: SensorData, config: EkfConfig, *,
               initial: InitialState | None = None) -> EstimateResult:
    """Run the 19-state EKF over the sensor streams; see docs/estimator.md.

    For each IMU sample k > 0 the state is propagated from t[k-1] to t[k] with
    sample k-1 (Euler forward), then every measurement with time <= t[k] is fused
    in time order, each once. The aerodynamic constraints are applied at each
    dynamic-pressure sample (static samples if there is no dynamic stream),
    using the accelerometer sample k. A gap in the IMU stream (longer than
    health.imu_gap_factor nominal periods) is crossed in sub-steps of the nominal
    period holding sample k-1, fusing the measurements inside it at their own time;
    config.health also blocks and recovers the pressure sensors, resets the position
    after a streak of rejected GPS fixes and guards against implausible IMU samples
    (docs/estimator.md, "Faults and sensor health").
    """
    if not isinstance(data, SensorData):
        raise TypeError("run_filter: data must be a SensorData")
    if not isinstance(config, EkfConfig):
        raise TypeError("run_filter: config must be an EkfConfig")
    if config.backend == "fast":  # compiled equivalent (estimator/fast, docs: "Fast path")
        from .fast import run_filter_fast, supports
        if supports(data, config):
            return run_filter_fast(data, config, initial=initial)
    x, p = initial_state(data, config, initial)
    x0, p0 = x.copy(), p.copy()

    imu_t = data.imu_t
    n = imu_t.size
    hm = config.health
    # guard: IMU samples beyond the sensor's range are replaced by the last good one
    gyro, accel, imu_bad = _clean_imu(data.gyro_radps, data.accel_mps2, hm.imu_max_gyro_radps,
                                      hm.imu_max_accel_mps2)
    # propagation steps: one per IMU sample, plus sub-steps of the nominal period in gaps
    step_t, step_src, step_cur, step_row, step_hold = _propagation_steps(imu_t,
                                                                          hm.imu_gap_factor)
    # extra process noise while an IMU gap is crossed on a held sample (rad²/s, m²/s³)
    q_hold_att, q_hold_vel = hm.imu_hold_gyro_density**2, hm.imu_hold_accel_density**2
    gravity = Gravity.from_config(config)
    tau = config.process.accel_bias_tau_s
    rotating = config.earth_rotation
    q_rate = discrete_noise_diag(config.process, 1.0)
    meas, gates, ac, cv = config.measurement, config.gating, config.aircraft, config.constraints
    gps_r = np.array(meas.gps_sigma_ned_m) ** 2
    static_r, dynamic_r = meas.static_sigma_pa**2, meas.dynamic_sigma_pa**2
    gate_gps = _gate(gates.gps_probability, 3)
    gate_static, gate_dynamic = _gate(gates.static_probability, 1), _gate(
        gates.dynamic_probability, 1)
    gate_side, gate_polar = _gate(gates.side_force_probability, 1), _gate(
        gates.polar_probability, 1)
    gps_model, static_model, dynamic_model = GpsPosition(), StaticPressure(), DynamicPressure()
    side_model = SideForce(ac)
    energy_polar = ac.polar_form == "energy"
    polar_model = EnergyPolar(ac) if energy_polar else SpeedPolar(ac)
    # white accelerometer noise of one sample, entering the energy polar through v_a·f / g
    accel_sample_var = config.process.accel_noise_density**2 / float(np.median(np.diff(imu_t)))
    constraint_stream = _EV_DYNAMIC if (config.use_dynamic and data.dynamic_t.size) else _EV_STATIC
    use_side, use_polar = ac.use_side_force, ac.use_polar
    code_gps, code_static, code_dyn = SENSOR_CODE["gps"], SENSOR_CODE["static"], \
        SENSOR_CODE["dynamic"]
    code_side, code_polar = SENSOR_CODE["side_force"], SENSOR_CODE["polar"]

    ev_t, ev_code, ev_idx = _merged_events(data, config)
    n_ev = ev_t.size
    log = FusionLog(capacity=4 * n_ev + 16)
    skipped = {"side_force": 0, "polar": 0}
    reset_t: list[float] = []
    reset_reason: list[str] = []

    dec = config.cov_decimation
    out_state = np.empty((n, L.N_STATE))
    out_pdiag = np.empty((n, L.N_ERR))
    out_air = np.empty((n, 3))
    out_air_sig = np.empty((n, 3))
    n_cov = (n - 1) // dec + 1
    cov_t = np.empty(n_cov)
    cov_pva = np.empty((n_cov, 9, 9))

    a_mat = np.zeros((L.N_ERR, L.N_ERR))
    f_mat = np.empty((L.N_ERR, L.N_ERR))
    eye = np.eye(L.N_ERR)
    diag = np.diag_indices(L.N_ERR)
    x_next = np.empty(L.N_STATE)
    j_va = np.zeros((3, L.N_ERR))
    ev = 0

    def record_reset(t_now: float, reason: str) -> None:
        reset_t.append(t_now)
        reset_reason.append(reason)

    for i in np.flatnonzero(imu_bad):
        record_reset(float(imu_t[i]), "imu_sample_implausible")
    if not (np.all(np.isfinite(p0)) and _is_pd(p0)):  # e.g. an infinite InitialState.p_diag
        record_reset(float(imu_t[0]), "initial_covariance_invalid")
        p0 = _fallback_covariance(config)
        p = p0.copy()
    # sensor-health monitor: one row per pressure stream (0 static, 1 dynamic = code - 1)
    monitor = hm.enabled
    health = np.stack([health_init(), health_init()])
    stuck_s = (hm.static_stuck_time_s, hm.dynamic_stuck_time_s)
    gps_reset_s = hm.gps_reset_timeout_s if monitor else 0.0
    pd_per_lift_force = _pd_per_lift_force(config)
    gps_fail_since = math.nan  # time of the first rejected fix of the current streak
    lockout_s = hm.pitot_lockout_s if monitor else 0.0
    # streak of gated-out pitot updates: start time, Σ(p_d ratio − 1), Σ(load ratio − 1),
    # count (−1 once decided)
    streak = np.array([math.nan, 0.0, 0.0, 0.0])

    for s_i in range(step_t.size):
        # k: the IMU sample that is current at this step's end (the held one inside a gap)
        k, t_k = step_cur[s_i], step_t[s_i]
        if s_i:
            j = step_src[s_i]
            dt = t_k - step_t[s_i - 1]
            g_k, _, _ = gravity.evaluate(x[0], x[2])
            error_jacobian(x, gyro[j], accel[j], gravity, tau, out=a_mat, rotating=rotating)
            propagate_state(x, gyro[j], accel[j], dt, g_k, tau, x_next, rotating)
            x, x_next = x_next, x  # x_next now holds the state before this step
            np.multiply(a_mat, dt, out=f_mat)
            f_mat += eye
            p = f_mat @ p @ f_mat.T
            p[diag] += q_rate * dt
            if step_hold[s_i]:  # the held sample's error: rates and forces keep changing
                p[diag[0][6:9], diag[1][6:9]] += q_hold_att * dt
                p[diag[0][3:6], diag[1][3:6]] += q_hold_vel * dt
            p = 0.5 * (p + p.T)
            if not math.isfinite(float(x @ x)):
                record_reset(t_k, "state_nonfinite")
                x = x_next.copy()
                p = p0.copy()
            elif not p[diag].min() > 0.0 or (s_i % _PD_CHECK_EVERY == 0 and not _is_pd(p)):
                record_reset(t_k, "covariance_not_pd")
                p = _repair_covariance(p, p0)

        while ev < n_ev and ev_t[ev] <= t_k:
            code, i, te = ev_code[ev], ev_idx[ev], ev_t[ev]
            ev += 1
            if code == _EV_GPS:
                z, h = gps_model.residual(x, data.gps_lla[i])
                x_new, p_new, s, nis, fused = vector_update(x, p, z, h, gps_r, gate_gps)
                log.add(te, code_gps, z, np.diag(s), nis, nis / gate_gps, fused)
                # every fix rejected for gps_reset_s: the state is wrong, not the GPS
                if fused or not gps_reset_s > 0.0:
                    gps_fail_since = math.nan
                elif not math.isfinite(gps_fail_since):
                    gps_fail_since = te
                elif te - gps_fail_since >= gps_reset_s:
                    x, p = _reset_position(x, p, data.gps_lla[i], gps_r)
                    record_reset(te, "gps_position_reset")
                    gps_fail_since = math.nan
            else:
                # pressures: gated update unless the health monitor has the sensor blocked
                if code == _EV_STATIC:
                    y = data.p_static_pa[i]
                    z, h = static_model.residual(x, y)
                    r_var, gate, rec = static_r, gate_static, code_static
                else:
                    y = data.p_dynamic_pa[i]
                    z, h = dynamic_model.residual(x, y)
                    r_var, gate, rec = dynamic_r, gate_dynamic, code_dyn
                # lift plausibility: can the wing carry the measured normal force at this p_d?
                implausible = (code == _EV_DYNAMIC and pd_per_lift_force > 0.0
                               and y < pd_per_lift_force * -(accel[k, 2] - x[18]))
                row = health[code - 1]
                held = monitor and (row[HS_BLOCKED] != 0.0 or implausible)
                if held:  # not fused, kept
                    s = float(h @ p @ h) + r_var
                    nis = z * z / s if s > 0.0 else math.inf
                    fused = False
                    log.add(te, rec, z, s, nis, nis / gate, False,
                            RJ_BLOCKED if row[HS_BLOCKED] != 0.0 else RJ_IMPLAUSIBLE)
                else:
                    x_new, p_new, s, nis, fused = scalar_update(x, p, z, h, r_var, gate)
                    log.add(te, rec, z, s, nis, nis / gate, fused)
                if monitor:
                    ratio = math.inf if implausible else nis / gate
                    event = health_step(row, te, y, ratio, hm.window_s, hm.fail_fraction,
                                        stuck_s[code - 1], hm.stuck_tolerance_pa,
                                        hm.probation_s)
                    if event:
                        log.add_health(te, rec, event, RS_PROBATION if event == EV_RECOVERED
                                       else int(row[HS_REASON]))
                # a pitot gated out by a gust the wind state could not follow: reopen it
                if code == _EV_DYNAMIC and lockout_s > 0.0:
                    if (fused or held  # the TAS only for the rare gated-out sample
                            or np.linalg.norm(x[L.VEL] - x[L.WIND]) < cv.min_tas_mps):
                        streak[:] = (math.nan, 0.0, 0.0, 0.0)
                    else:
                        if not math.isfinite(streak[0]):
                            streak[:] = (te, 0.0, 0.0, 0.0)
                        _streak_add(streak, x, accel[k], y, z, gravity)
                        if te - streak[0] >= lockout_s and streak[3] >= 0.0:
                            ok = _gust_corroborates(streak, hm.gust_min_load_deviation)
                            streak[3] = -1.0  # decided once per streak
                            if ok:
                                p = _reopen_wind(x, p, z)
                                record_reset(te, "wind_reopened_gust")
                                streak[:] = (math.nan, 0.0, 0.0, 0.0)
            if fused:
                x, p = _accept(x, p, x_new, p_new, te, record_reset)
            if code != constraint_stream or not (use_side or use_polar or ac.use_lift):
                continue
            # aerodynamic constraints (eqs. 11, 12), only near steady flight
            c_nb = quat_to_dcm(x[L.QUAT])
            va_b = c_nb.T @ (x[L.VEL] - x[L.WIND])
            aoa, ssa, tas = angles(va_b)
            g_now, _, _ = gravity.evaluate(x[0], x[2])
            load = -(accel[k, 2] - x[L.BA][2]) / g_now
            steady = tas >= cv.min_tas_mps and abs(load - 1.0) <= cv.max_load_factor_deviation
            # >>> lift-model constraint (issue 10; measurements.LiftModel, docs/estimator.md)
            if ac.use_lift:
                if tas >= cv.min_tas_mps and cv.lift_min_aoa_rad <= aoa <= cv.lift_max_aoa_rad:
                    from .measurements import LiftModel  # local: keeps this block self-contained
                    lift = LiftModel(ac)
                    z, h = lift.residual(x, accel[k, 2])
                    gate_lift = LiftModel.gate(gates.lift_probability)
                    x_new, p_new, s, nis, fused = scalar_update(
                        x, p, z, h, lift.noise_var(x, meas.lift_sigma_mps2, meas.lift_sigma_cl),
                        gate_lift)
                    log.add(te, SENSOR_CODE["lift"], z, s, nis, nis / gate_lift, fused)
                    if fused:
                        x, p = _accept(x, p, x_new, p_new, te, record_reset)
                else:
                    skipped["lift"] = skipped.get("lift", 0) + 1
            # <<< lift-model constraint
            if use_side:
                if steady and abs(ssa) <= cv.max_ssa_rad:
                    z, h = side_model.residual(x, accel[k, 1])
                    r_side = side_force_variance(meas, gyro[k, 0] - x[13], gyro[k, 2] - x[15])
                    x_new, p_new, s, nis, fused = scalar_update(x, p, z, h, r_side, gate_side)
                    log.add(te, code_side, z, s, nis, nis / gate_side, fused)
                    if fused:
                        x, p = _accept(x, p, x_new, p_new, te, record_reset)
                else:
                    skipped["side_force"] += 1
            if use_polar:
                if (steady and cv.polar_min_tas_mps <= va_b[0] <= cv.polar_max_tas_mps
                        and cv.polar_min_aoa_rad <= aoa <= cv.polar_max_aoa_rad):
                    r_polar = polar_load_variance(meas, load)
                    if energy_polar:
                        z, h = polar_model.residual(x, load, accel[k], g_now)
                        r_polar += energy_polar_accel_variance(tas, accel_sample_var, g_now)
                        # accel bias as a consider term: its variance goes into R and the
                        # constraint does not update through it (docs/estimator.md)
                        h_ba = h[L.D_BA]
                        r_polar += float(h_ba @ p[L.D_BA, L.D_BA] @ h_ba)
                        h[L.D_BA] = 0.0
                    else:
                        z, h = polar_model.residual(x, load)
                        # V V'/g = (v_a·f + g (v - d)_D) / g for a steady air mass
                        f_b = accel[k] - x[L.BA]
                        e_rate = (va_b @ f_b) / g_now + (x[5] - x[12])
                        s_e = meas.polar_sigma_per_energy_rate * e_rate
                        r_polar += s_e * s_e
                    if monitor and health[1, HS_BLOCKED] != 0.0:
                        # pitot blocked: TAS becomes a consider term of the polar, which
                        # would otherwise pull TAS to wherever its model error fits
                        r_polar += _tas_consider(h, p, (x[L.VEL] - x[L.WIND]) / tas)
                    x_new, p_new, s, nis, fused = scalar_update(x, p, z, h, r_polar,
                                                                gate_polar)
                    log.add(te, code_polar, z, s, nis, nis / gate_polar, fused)
                    if fused:
                        x, p = _accept(x, p, x_new, p_new, te, record_reset)
                else:
                    skipped["polar"] += 1

        if step_row[s_i] < 0:  # a sub-step inside an IMU gap: no output row
            continue
        # outputs at this IMU sample
        out_state[k] = x
        out_pdiag[k] = p[diag]
        c_nb = quat_to_dcm(x[L.QUAT])
        va_b = c_nb.T @ (x[L.VEL] - x[L.WIND])
        out_air[k] = angles(va_b)
        jac = angle_gradients(va_b) @ air_velocity_jacobian(va_b, c_nb, out=j_va)
        out_air_sig[k] = np.sqrt(np.maximum(((jac @ p) * jac).sum(axis=1), 0.0))
        if k % dec == 0:
            if not _is_pd(p):  # guard what is output, not only what is propagated
                record_reset(t_k, "covariance_not_pd")
                p = _repair_covariance(p, p0)
            j = k // dec
            cov_t[j] = t_k
            cov_pva[j] = p[L.PVA, L.PVA]

    return EstimateResult(
        t=imu_t.copy(), state=out_state, p_diag=out_pdiag,
        aoa_rad=out_air[:, 0], ssa_rad=out_air[:, 1], tas_mps=out_air[:, 2],
        aoa_sigma_rad=out_air_sig[:, 0], ssa_sigma_rad=out_air_sig[:, 1],
        tas_sigma_mps=out_air_sig[:, 2], cov_t=cov_t, cov_pva=cov_pva, fusion=log.finish(),
        reset_t=np.array(reset_t), reset_reason=np.array(reset_reason, dtype=object),
        initial_state=x0, initial_p_diag=np.diag(p0).copy(), skipped=skipped,
    )


def _is_pd(p: np.ndarray) -> bool:
    try:
        np.linalg.cholesky(p)
    except np.linalg.LinAlgError:
        return False
    return True


def _accept(x, p, x_new, p_new, t_now, record_reset):
    """Take a fused state unless it is non-finite or its covariance lost positivity."""
    d = np.diagonal(p_new)
    if not math.isfinite(float(x_new @ x_new)) or not math.isfinite(float(d.sum())):
        record_reset(t_now, "update_nonfinite")
        return x, p
    if not d.min() > 0.0:
        record_reset(t_now, "update_covariance_not_pd")
        return x_new, _repair_covariance(p_new, p)
    return x_new, p_new


# --- fault handling (issue 7; docs/estimator.md, "Faults and sensor health") -------------

def _clean_imu(gyro: np.ndarray, accel: np.ndarray, max_gyro: float,
               max_accel: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """IMU samples beyond the sensor's range replaced by the last good sample (or the
    first good one at the start); returns gyro, accel (copies only if changed) and the
    bad-sample mask."""
    bad = (np.abs(gyro) > max_gyro).any(axis=1) | (np.abs(accel) > max_accel).any(axis=1)
    if not bad.any():
        return gyro, accel, bad
    good = np.flatnonzero(~bad)
    if good.size == 0:
        raise ValueError("every IMU sample is beyond health.imu_max_gyro_radps / "
                         "imu_max_accel_mps2")
    idx = np.maximum.accumulate(np.where(bad, -1, np.arange(bad.size)))
    idx[idx < 0] = good[0]
    return gyro[idx], accel[idx], bad


def _propagation_steps(imu_t: np.ndarray, gap_factor: float) -> tuple[np.ndarray, ...]:
    """Propagation steps: end time, IMU sample held over the step, IMU sample that is
    'current' at its end (for the constraints), output row (-1 inside a gap) and
    whether the step crosses a gap.

    Without gaps the steps are the IMU samples (step k ends at t[k], holds sample k-1).
    An interval longer than gap_factor nominal periods (median spacing) is crossed in
    sub-steps of the nominal period, holding the last sample before the gap, so that the
    measurements inside the gap are fused at their own time.
    """
    n = imu_t.size
    dt = np.diff(imu_t)
    period = float(np.median(dt))
    n_sub = np.where(dt > gap_factor * period, np.ceil(dt / period - 1e-9), 1.0).astype(int)
    counts = np.concatenate([[1], n_sub])
    ends = np.cumsum(counts) - 1
    interval = np.repeat(np.arange(n), counts)
    src = interval - 1
    row = np.full(ends[-1] + 1, -1)
    row[ends] = np.arange(n)
    j = np.arange(ends[-1] + 1) - np.repeat(ends - counts + 1, counts) + 1
    t = np.where(row >= 0, imu_t[interval], imu_t[np.maximum(src, 0)] + j * period)
    cur = np.where(row >= 0, row, src)
    hold = counts[interval] > 1
    return t, src, cur, row, hold


def _fallback_covariance(config: EkfConfig) -> np.ndarray:
    """Diagonal start covariance from config.initialisation: the reset target when the
    given initial covariance is not finite or not positive definite."""
    ic = config.initialisation
    return np.diag(np.concatenate([
        ic.sigma_pos_ned_m, [ic.sigma_vel_mps] * 3,
        [ic.sigma_roll_pitch_rad] * 2, [ic.sigma_yaw_rad],
        [ic.sigma_wind_horizontal_mps] * 2, [ic.sigma_wind_vertical_mps],
        [ic.sigma_gyro_bias_radps] * 3, [ic.sigma_accel_bias_mps2] * 3,
    ]) ** 2)


def _reset_position(x: np.ndarray, p: np.ndarray, lla: np.ndarray,
                    r_var: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position set to a GPS fix: its variance R, cross-covariances zeroed (PX4 style)."""
    x_new = x.copy()
    x_new[L.POS] = lla
    p_new = p.copy()
    p_new[L.D_POS, :] = 0.0
    p_new[:, L.D_POS] = 0.0
    p_new[L.D_POS, L.D_POS] = np.diag(r_var)
    return x_new, p_new


def _streak_add(streak: np.ndarray, x: np.ndarray, accel_b: np.ndarray, y_pa: float,
                z_pa: float, gravity: Gravity) -> None:
    """Add one gated-out pitot sample to the streak: the pressure ratio the pitot claims
    (measured / predicted p_d) and the load ratio the accelerometer shows (n / 1/cos φ)."""
    g_now, _, _ = gravity.evaluate(x[0], x[2])
    load = -(accel_b[2] - x[L.BA][2]) / g_now
    c_nb = quat_to_dcm(x[L.QUAT])
    cos_roll = c_nb[2, 2] / math.hypot(c_nb[2, 1], c_nb[2, 2])  # cos θ cos φ / cos θ
    streak[1] += y_pa / (y_pa - z_pa) - 1.0
    streak[2] += load * max(cos_roll, 0.5) - 1.0
    if streak[3] >= 0.0:
        streak[3] += 1.0


def _gust_corroborates(streak: np.ndarray, min_deviation: float) -> bool:
    """Does the lift say the airspeed changed the way the pitot says?

    A gust that changes p_d at the same AoA changes the lift in proportion: the mean load
    ratio n cos φ − 1 over the streak follows the mean pressure ratio p_d/p̂_d − 1 (same
    sign, at least half its size, and at least min_deviation). A pitot that is wrong by a
    factor leaves the lift where it was: its load ratio stays near 0.
    """
    n = max(streak[3], 1.0)
    dp, dn = streak[1] / n, streak[2] / n
    return abs(dn) >= min_deviation and dn * dp > 0.0 and abs(dn) >= 0.5 * abs(dp)


def _reopen_wind(x: np.ndarray, p: np.ndarray, z_pa: float) -> np.ndarray:
    """P with the wind variance along the air velocity u raised by the airspeed mismatch
    the pitot implies, ΔV = z / (ρ V) (from p_d = ½ρV²): its next update passes the gate."""
    va = x[L.VEL] - x[L.WIND]
    tas = math.sqrt(float(va @ va))
    dv = z_pa / (isa.density_kgpm3(x[2]) * tas)
    u = va / tas
    p_new = p.copy()
    p_new[L.D_WIND, L.D_WIND] += (dv * dv) * np.outer(u, u)
    return p_new


def _tas_consider(h: np.ndarray, p: np.ndarray, u_n: np.ndarray) -> float:
    """Remove the true-airspeed direction from a constraint row h (in place) and return the
    variance it carried, c² u^T P_(v-d) u, to be added to R (TAS as a consider term).

    u_n is the unit air velocity in NED. For a constraint that sees v and d only through
    v_a, d TAS / d dx is u_n on dv and -u_n on dwind, and c = h_v · u_n is its weight.
    """
    c = float(h[L.D_VEL] @ u_n)
    h[L.D_VEL] -= c * u_n
    h[L.D_WIND] += c * u_n
    p_va = p[L.D_VEL, L.D_VEL] - p[L.D_VEL, L.D_WIND] - p[L.D_WIND, L.D_VEL] + p[L.D_WIND, L.D_WIND]
    return c * c * float(u_n @ p_va @ u_n)
