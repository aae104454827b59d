"""``run_filter_fast``: the compiled EKF behind the same interface as estimator.run_filter.

Initialisation (Section II.C), the chi-square gates and the event merge run in Python
exactly as in the reference; the loop runs in estimator/fast/loop.py.
"""


import numpy as np

from .. import layout as L
from ..config import EkfConfig
from ..data import EstimateResult, InitialState, SensorData
from ..health import EVENTS, REASONS, health_init
from ..initialisation import initial_state
from ..measurements import LiftModel
from ..process import discrete_noise_diag
from ..records import REJECT_REASONS, SENSOR_CODE, SENSORS, FusionRecords, HealthEvents
from .loop import EV_DYNAMIC, EV_STATIC, RESET_REASONS, LoopConfig, run_loop


def loop_config(data: SensorData, config: EkfConfig) -> LoopConfig:
    """The scalar settings of one run, in the order the compiled loop expects."""
    from ..filter import _gate, _pd_per_lift_force
    meas, gates, ac, cv = config.measurement, config.gating, config.aircraft, config.constraints
    hm = config.health
    return LoopConfig(
        rotating=bool(config.earth_rotation), normal_gravity=config.gravity_model == "normal",
        g_const=float(config.gravity_mps2), tau=float(config.process.accel_bias_tau_s),
        use_side=bool(ac.use_side_force), use_polar=bool(ac.use_polar),
        energy_polar=ac.polar_form == "energy",
        constraint_stream=EV_DYNAMIC if (config.use_dynamic and data.dynamic_t.size)
        else EV_STATIC,
        dec=int(config.cov_decimation),
        static_r=float(meas.static_sigma_pa**2), dynamic_r=float(meas.dynamic_sigma_pa**2),
        side_r=float(meas.side_force_sigma_mps2**2),
        side_k_roll=float(meas.side_force_sigma_per_roll_rate),
        side_k_yaw=float(meas.side_force_sigma_per_yaw_rate),
        gate_gps=_gate(gates.gps_probability, 3), gate_static=_gate(gates.static_probability, 1),
        gate_dynamic=_gate(gates.dynamic_probability, 1),
        gate_side=_gate(gates.side_force_probability, 1),
        gate_polar=_gate(gates.polar_probability, 1),
        k_side=float(ac.wing_area_m2 * ac.c_y_beta_per_rad / ac.mass_kg),
        polar_a0=float(ac.polar_a0), polar_a1=float(ac.polar_a1), polar_a2=float(ac.polar_a2),
        accel_sample_var=float(config.process.accel_noise_density**2
                               / float(np.median(np.diff(data.imu_t)))),
        polar_sigma=float(meas.polar_sigma_mps),
        polar_sigma_per_load=float(meas.polar_sigma_per_load_mps),
        polar_sigma_per_energy_rate=float(meas.polar_sigma_per_energy_rate),
        min_tas=float(cv.min_tas_mps), max_load_dev=float(cv.max_load_factor_deviation),
        max_ssa=float(cv.max_ssa_rad), polar_min_tas=float(cv.polar_min_tas_mps),
        polar_max_tas=float(cv.polar_max_tas_mps), polar_min_aoa=float(cv.polar_min_aoa_rad),
        polar_max_aoa=float(cv.polar_max_aoa_rad),
        code_gps=SENSOR_CODE["gps"], code_static=SENSOR_CODE["static"],
        code_dynamic=SENSOR_CODE["dynamic"], code_side=SENSOR_CODE["side_force"],
        code_polar=SENSOR_CODE["polar"],
        monitor=bool(hm.enabled), hm_window=float(hm.window_s),
        hm_fail_fraction=float(hm.fail_fraction),
        hm_stuck_tolerance=float(hm.stuck_tolerance_pa), hm_probation=float(hm.probation_s),
        static_stuck_s=float(hm.static_stuck_time_s),
        dynamic_stuck_s=float(hm.dynamic_stuck_time_s),
        gps_reset_s=float(hm.gps_reset_timeout_s) if hm.enabled else 0.0,
        q_hold_att=float(hm.imu_hold_gyro_density**2),
        q_hold_vel=float(hm.imu_hold_accel_density**2),
        pd_per_lift_force=float(_pd_per_lift_force(config)),
        use_lift=bool(ac.use_lift), k_lift=float(ac.wing_area_m2 / ac.mass_kg),
        c_l0=float(ac.c_l0), c_la=float(ac.c_l_alpha_per_rad),
        lift_sigma_a=float(meas.lift_sigma_mps2), lift_sigma_cl=float(meas.lift_sigma_cl),
        gate_lift=float(LiftModel.gate(gates.lift_probability)),
        lift_min_aoa=float(cv.lift_min_aoa_rad), lift_max_aoa=float(cv.lift_max_aoa_rad),
        code_lift=SENSOR_CODE["lift"],
        lockout_s=float(hm.pitot_lockout_s) if hm.enabled else 0.0,
        gust_min_load_dev=float(hm.gust_min_load_deviation),
    )


def run_filter_fast(data: SensorData, config: EkfConfig, *,
                    initial: InitialState | None = None) -> EstimateResult:
    """The compiled equivalent of estimator.run_filter (same inputs, same EstimateResult)."""
    if not isinstance(data, SensorData):
        raise TypeError("run_filter: data must be a SensorData")
    if not isinstance(config, EkfConfig):
        raise TypeError("run_filter: config must be an EkfConfig")
    # Python-side preparation exactly as in filter.run_filter (shared helpers)
    from ..filter import (
        _clean_imu,
        _fallback_covariance,
        _is_pd,
        _merged_events,
        _propagation_steps,
    )

    x0, p0 = initial_state(data, config, initial)
    x0 = np.ascontiguousarray(x0, dtype=float)
    hm = config.health
    gyro, accel, imu_bad = _clean_imu(data.gyro_radps, data.accel_mps2, hm.imu_max_gyro_radps,
                                      hm.imu_max_accel_mps2)
    step_t, step_src, step_cur, step_row, step_hold = _propagation_steps(data.imu_t,
                                                                          hm.imu_gap_factor)
    pre_t = [float(data.imu_t[i]) for i in np.flatnonzero(imu_bad)]
    pre_reason = ["imu_sample_implausible"] * len(pre_t)
    if not (np.all(np.isfinite(p0)) and _is_pd(p0)):
        pre_t.append(float(data.imu_t[0]))
        pre_reason.append("initial_covariance_invalid")
        p0 = _fallback_covariance(config)
    p0 = np.ascontiguousarray(p0, dtype=float)
    cfg = loop_config(data, config)
    health = np.stack([health_init(), health_init()])
    ev_t, ev_code, ev_idx = _merged_events(data, config)
    n = data.imu_t.size
    n_cov = (n - 1) // cfg.dec + 1
    cap = 4 * ev_t.size + 16
    out_state = np.empty((n, L.N_STATE))
    out_pdiag = np.empty((n, L.N_ERR))
    out_air = np.empty((n, 3))
    out_air_sig = np.empty((n, 3))
    cov_t = np.empty(n_cov)
    cov_pva = np.empty((n_cov, 9, 9))
    lt, lcode = np.empty(cap), np.empty(cap, dtype=np.int8)
    linn, lvar = np.full((cap, 3), np.nan), np.full((cap, 3), np.nan)
    lnis, lratio, lfused = np.empty(cap), np.empty(cap), np.empty(cap, dtype=np.bool_)
    lreason = np.empty(cap, dtype=np.int8)
    n_res = 2 * step_t.size + cap
    reset_t, reset_code = np.empty(n_res), np.empty(n_res, dtype=np.int8)
    ht, hcode = np.empty(ev_t.size + 1), np.empty(ev_t.size + 1, dtype=np.int64)
    hevent, hreason = np.empty_like(hcode), np.empty_like(hcode)
    c = np.ascontiguousarray
    i64 = np.int64
    n_log, n_reset, n_health, skip_side, skip_polar, skip_lift = run_loop(
        cfg, c(data.imu_t), c(gyro), c(accel), x0, p0, c(step_t, dtype=float),
        c(step_src, dtype=i64), c(step_cur, dtype=i64), c(step_row, dtype=i64),
        c(step_hold, dtype=np.bool_),
        ev_t, ev_code, ev_idx, c(data.gps_lla).reshape(-1, 3), c(data.p_static_pa),
        c(data.p_dynamic_pa), discrete_noise_diag(config.process, 1.0),
        np.array(config.measurement.gps_sigma_ned_m, dtype=float) ** 2, health,
        out_state, out_pdiag, out_air, out_air_sig, cov_t, cov_pva,
        lt, lcode, linn, lvar, lnis, lratio, lfused, lreason, reset_t, reset_code,
        ht, hcode, hevent, hreason)
    events = HealthEvents(
        t=ht[:n_health].copy(), sensor=np.array(SENSORS, dtype=object)[hcode[:n_health]],
        event=np.array(EVENTS, dtype=object)[hevent[:n_health]],
        reason=np.array(REASONS, dtype=object)[hreason[:n_health]])
    fusion = FusionRecords(
        t=lt[:n_log].copy(), sensor=np.array(SENSORS, dtype=object)[lcode[:n_log]],
        innovation=linn[:n_log].copy(), innovation_var=lvar[:n_log].copy(),
        nis=lnis[:n_log].copy(), test_ratio=lratio[:n_log].copy(), fused=lfused[:n_log].copy(),
        reason=np.array(REJECT_REASONS, dtype=object)[lreason[:n_log]], health=events)
    reasons = np.array(pre_reason + [RESET_REASONS[i] for i in reset_code[:n_reset]],
                       dtype=object)
    skipped = {"side_force": int(skip_side), "polar": int(skip_polar)}
    if skip_lift:  # the reference counts the lift only where it skipped one
        skipped["lift"] = int(skip_lift)
    return EstimateResult(
        t=data.imu_t.copy(), state=out_state, p_diag=out_pdiag,
        aoa_rad=out_air[:, 0], ssa_rad=out_air[:, 1], tas_mps=out_air[:, 2],
        aoa_sigma_rad=out_air_sig[:, 0], ssa_sigma_rad=out_air_sig[:, 1],
        tas_sigma_mps=out_air_sig[:, 2], cov_t=cov_t, cov_pva=cov_pva, fusion=fusion,
        reset_t=np.concatenate([pre_t, reset_t[:n_reset]]), reset_reason=reasons,
        initial_state=x0, initial_p_diag=np.diag(p0).copy(),
        skipped=skipped, backend="fast",
    )
