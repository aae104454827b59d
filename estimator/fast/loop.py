"""The compiled EKF loop: estimator/filter.py's run_filter step for step, in one njit function.

Inputs are plain arrays and a ``LoopConfig`` named tuple (built by estimator/fast/run.py);
outputs are written into preallocated arrays: per-sample state, P diagonal, air data
and σ, decimated covariance blocks, the fusion log and the guard resets.
"""

import math
from collections import namedtuple

import numpy as np
from numba import njit

from .. import health as _health
from .kernels_math import JIT, body_air_velocity_into, dcm_into, density, gravity
from .kernels_measure import (
    air_data_sigma_into,
    angles,
    dynamic_residual,
    energy_polar_residual,
    gps_residual_into,
    lift_noise_var,
    lift_residual,
    side_force_residual,
    static_residual,
    steady_polar_residual,
)
from .kernels_process import error_jacobian_into, predict_covariance_into, propagate_into
from .kernels_update import (
    ACCEPTED,
    accept_into,
    is_pd,
    repair_covariance,
    scalar_update_into,
    vector_update_into,
)

EV_GPS, EV_STATIC, EV_DYNAMIC = 0, 1, 2
# reset codes, in the order of RESET_REASONS
STATE_NONFINITE, COVARIANCE_NOT_PD = 0, 1
GPS_POSITION_RESET, WIND_REOPENED_GUST = 4, 5
RESET_REASONS = ("state_nonfinite", "covariance_not_pd", "update_nonfinite",
                 "update_covariance_not_pd", "gps_position_reset", "wind_reopened_gust")
# fusion-record reasons (records.REJECT_REASONS order) and health-monitor codes (health.py)
RJ_FUSED, RJ_GATE, RJ_BLOCKED, RJ_INVALID, RJ_IMPLAUSIBLE = 0, 1, 2, 3, 4
HS_BLOCKED, HS_REASON = _health.HS_BLOCKED, _health.HS_REASON
RS_PROBATION, EV_RECOVERED = _health.RS_PROBATION, _health.EV_RECOVERED
PD_CHECK_EVERY = 100

LoopConfig = namedtuple("LoopConfig", [
    "rotating", "normal_gravity", "g_const", "tau", "use_side", "use_polar", "energy_polar",
    "constraint_stream", "dec",
    "static_r", "dynamic_r", "side_r", "side_k_roll", "side_k_yaw",
    "gate_gps", "gate_static", "gate_dynamic", "gate_side", "gate_polar",
    "k_side", "polar_a0", "polar_a1", "polar_a2", "accel_sample_var",
    "polar_sigma", "polar_sigma_per_load", "polar_sigma_per_energy_rate",
    "min_tas", "max_load_dev", "max_ssa", "polar_min_tas", "polar_max_tas",
    "polar_min_aoa", "polar_max_aoa",
    "code_gps", "code_static", "code_dynamic", "code_side", "code_polar",
    "monitor", "hm_window", "hm_fail_fraction", "hm_stuck_tolerance", "hm_probation",
    "static_stuck_s", "dynamic_stuck_s", "gps_reset_s", "q_hold_att", "q_hold_vel",
    "pd_per_lift_force",
    "use_lift", "k_lift", "c_l0", "c_la", "lift_sigma_a", "lift_sigma_cl", "gate_lift",
    "lift_min_aoa", "lift_max_aoa", "code_lift",
    "lockout_s", "gust_min_load_dev",
])


# the reference monitor step compiled as it is: one definition for both loops
health_step = njit(**JIT)(_health.health_step)


@njit(**JIT)
def _log(lt, lcode, linn, lvar, lnis, lratio, lfused, lreason, i, t, code, z, s, nis, gate,
         fused, reason=-1):
    """Append a scalar record at row i (innovation slot 0, slots 1 and 2 stay NaN)."""
    if reason < 0:
        reason = RJ_FUSED if fused else (RJ_GATE if math.isfinite(nis) else RJ_INVALID)
    lreason[i] = reason
    lt[i] = t
    lcode[i] = code
    linn[i, 0] = z
    lvar[i, 0] = s
    lnis[i] = nis
    lratio[i] = nis / gate
    lfused[i] = fused
    return i + 1


@njit(**JIT)
def run_loop(cfg, imu_t, gyro, accel, x0, p0, step_t, step_src, step_cur, step_row,
             step_hold, ev_t, ev_code, ev_idx, gps_lla, p_static, p_dynamic, q_rate, gps_r, health,
             out_state, out_pdiag, out_air, out_air_sig, cov_t, cov_pva,
             lt, lcode, linn, lvar, lnis, lratio, lfused, lreason, reset_t, reset_code,
             ht, hcode, hevent, hreason):
    """Run the filter; returns (log rows, resets, health events, skipped side force,
    polar, lift).

    Steps as filter._propagation_steps (one per IMU sample, sub-steps inside IMU gaps);
    health (2 x 7) holds the static and dynamic monitor rows (health.health_init).
    """
    n_ev = ev_t.size
    x = x0.copy()
    p = p0.copy()
    x_prev = np.empty(19)
    x_next = np.empty(19)
    x_new = np.empty(19)
    p_next = np.empty((18, 18))
    p_new = np.empty((18, 18))
    a_mat = np.zeros((18, 18))
    f_mat = np.empty((18, 18))
    fp = np.empty((18, 18))
    work = np.zeros((18, 18))
    tmp = np.empty((18, 18))
    c = np.empty((3, 3))
    c_chk = np.empty((3, 3))
    va = np.empty(3)
    va_chk = np.empty(3)
    qa = np.empty(4)
    qb = np.empty(4)
    h = np.zeros(18)
    ph = np.empty(18)
    dx = np.empty(18)
    jac = np.zeros((3, 18))
    grad = np.zeros((3, 3))
    jrow = np.empty(18)
    sig3 = np.empty(3)
    z3 = np.empty(3)
    h_gps = np.zeros((3, 18))
    for i in range(3):
        h_gps[i, i] = 1.0
    s3 = np.empty((3, 3))
    ph3 = np.empty((18, 3))
    k3 = np.empty((18, 3))
    hp3 = np.empty((3, 18))
    ap = np.empty((18, 18))
    n_log = 0
    n_reset = 0
    n_health = 0
    skip_side = 0
    skip_polar = 0
    skip_lift = 0
    ev = 0
    gps_fail_since = math.nan
    streak = np.empty(4)  # filter.py's streak of gated-out pitot updates
    _streak_reset(streak, math.nan)
    normal, g_const, tau, rotating = cfg.normal_gravity, cfg.g_const, cfg.tau, cfg.rotating

    for s_i in range(step_t.size):
        k, t_k = step_cur[s_i], step_t[s_i]
        if s_i:
            j_src = step_src[s_i]
            dt = t_k - step_t[s_i - 1]
            g_k = gravity(normal, g_const, x[0], x[2])[0]
            error_jacobian_into(x, gyro[j_src], accel[j_src], normal, g_const, tau, a_mat,
                                rotating, c)
            propagate_into(x, gyro[j_src], accel[j_src], dt, g_k, tau, x_next, rotating, c,
                           qa, qb)
            x_prev[:] = x
            x[:] = x_next
            predict_covariance_into(p, a_mat, dt, q_rate, f_mat, fp, p_next, step_hold[s_i],
                                    cfg.q_hold_att, cfg.q_hold_vel)
            p[:, :] = p_next
            xx = 0.0
            for i in range(19):
                xx += x[i] * x[i]
            diag_ok = True
            for i in range(18):
                if not p[i, i] > 0.0:
                    diag_ok = False
            if not math.isfinite(xx):
                reset_t[n_reset] = t_k
                reset_code[n_reset] = STATE_NONFINITE
                n_reset += 1
                x[:] = x_prev
                p[:, :] = p0
            elif not diag_ok or (s_i % PD_CHECK_EVERY == 0 and not is_pd(p, work)):
                reset_t[n_reset] = t_k
                reset_code[n_reset] = COVARIANCE_NOT_PD
                n_reset += 1
                p[:, :] = repair_covariance(p, p0)

        while ev < n_ev and ev_t[ev] <= t_k:
            code, i_s, te = ev_code[ev], ev_idx[ev], ev_t[ev]
            ev += 1
            if code == EV_GPS:
                gps_residual_into(x, gps_lla[i_s], z3)
                nis, fused = vector_update_into(x, p, z3, h_gps, gps_r, cfg.gate_gps, x_new,
                                                p_new, s3, ph3, k3, hp3, ap, dx, qa, qb)
                lt[n_log] = te
                lcode[n_log] = cfg.code_gps
                for j in range(3):
                    linn[n_log, j] = z3[j]
                    lvar[n_log, j] = s3[j, j]
                lnis[n_log] = nis
                lratio[n_log] = nis / cfg.gate_gps
                lfused[n_log] = fused
                lreason[n_log] = RJ_FUSED if fused else (RJ_GATE if math.isfinite(nis)
                                                         else RJ_INVALID)
                n_log += 1
                # every fix rejected for gps_reset_s: the state is wrong, not the GPS
                if fused or not cfg.gps_reset_s > 0.0:
                    gps_fail_since = math.nan
                elif not math.isfinite(gps_fail_since):
                    gps_fail_since = te
                elif te - gps_fail_since >= cfg.gps_reset_s:
                    for j in range(3):
                        x[j] = gps_lla[i_s, j]
                    for j in range(3):
                        for m in range(18):
                            p[j, m] = 0.0
                            p[m, j] = 0.0
                        p[j, j] = gps_r[j]
                    reset_t[n_reset] = te
                    reset_code[n_reset] = GPS_POSITION_RESET
                    n_reset += 1
                    gps_fail_since = math.nan
            else:
                if code == EV_STATIC:
                    y = p_static[i_s]
                    z = static_residual(x, y, h)
                    r_var, gate, rec, stuck_s = (cfg.static_r, cfg.gate_static,
                                                 cfg.code_static, cfg.static_stuck_s)
                else:
                    y = p_dynamic[i_s]
                    z = dynamic_residual(x, y, h)
                    r_var, gate, rec, stuck_s = (cfg.dynamic_r, cfg.gate_dynamic,
                                                 cfg.code_dynamic, cfg.dynamic_stuck_s)
                implausible = (code == EV_DYNAMIC and cfg.pd_per_lift_force > 0.0
                               and y < cfg.pd_per_lift_force * -(accel[k, 2] - x[18]))
                row = health[code - 1]
                held = cfg.monitor and (row[HS_BLOCKED] != 0.0 or implausible)
                if held:  # not fused
                    s = 0.0
                    for i in range(18):
                        acc = 0.0
                        for j in range(18):
                            acc += p[i, j] * h[j]
                        s += h[i] * acc
                    s += r_var
                    nis = z * z / s if s > 0.0 else math.inf
                    fused = False
                    n_log = _log(lt, lcode, linn, lvar, lnis, lratio, lfused, lreason, n_log,
                                 te, rec, z, s, nis, gate, False,
                                 RJ_BLOCKED if row[HS_BLOCKED] != 0.0 else RJ_IMPLAUSIBLE)
                else:
                    s, nis, fused = scalar_update_into(x, p, z, h, r_var, gate, x_new, p_new,
                                                       ph, dx, qa, qb, tmp)
                    n_log = _log(lt, lcode, linn, lvar, lnis, lratio, lfused, lreason, n_log,
                                 te, rec, z, s, nis, gate, fused)
                if cfg.monitor:
                    ratio = math.inf if implausible else nis / gate
                    event = health_step(row, te, y, ratio, cfg.hm_window,
                                        cfg.hm_fail_fraction, stuck_s,
                                        cfg.hm_stuck_tolerance, cfg.hm_probation)
                    if event:
                        ht[n_health] = te
                        hcode[n_health] = rec
                        hevent[n_health] = event
                        hreason[n_health] = (RS_PROBATION if event == EV_RECOVERED
                                             else int(row[HS_REASON]))
                        n_health += 1
                # filter.py: a pitot gated out by a gust the wind state could not follow
                if code == EV_DYNAMIC and cfg.lockout_s > 0.0:
                    if fused or held or _tas_ned(x) < cfg.min_tas:
                        _streak_reset(streak, math.nan)
                    else:
                        if not math.isfinite(streak[0]):
                            _streak_reset(streak, te)
                        _streak_add(streak, x, accel[k, 2], y, z,
                                    gravity(normal, g_const, x[0], x[2])[0], c_chk)
                        if te - streak[0] >= cfg.lockout_s and streak[3] >= 0.0:
                            ok = _gust_corroborates(streak, cfg.gust_min_load_dev)
                            streak[3] = -1.0  # decided once per streak
                            if ok:
                                _reopen_wind(x, p, z)
                                reset_t[n_reset] = te
                                reset_code[n_reset] = WIND_REOPENED_GUST
                                n_reset += 1
                                _streak_reset(streak, math.nan)
            if fused:
                n_reset = _accept(x, p, x_new, p_new, te, reset_t, reset_code, n_reset)
            if code != cfg.constraint_stream or not (cfg.use_side or cfg.use_polar
                                                     or cfg.use_lift):
                continue
            # aerodynamic constraints (eqs. 11, 12 and the lift model); the validity checks
            # use the state before the first of them (lift), each model the current state
            dcm_into(x[6:10], c_chk)
            body_air_velocity_into(x, c_chk, va_chk)
            aoa, ssa, tas = angles(va_chk)
            g_now = gravity(normal, g_const, x[0], x[2])[0]
            load = -(accel[k, 2] - x[18]) / g_now
            steady = tas >= cfg.min_tas and abs(load - 1.0) <= cfg.max_load_dev
            if cfg.use_lift:  # filter.py "lift-model constraint" block
                if tas >= cfg.min_tas and cfg.lift_min_aoa <= aoa <= cfg.lift_max_aoa:
                    dcm_into(x[6:10], c)
                    body_air_velocity_into(x, c, va)
                    z = lift_residual(x, accel[k, 2], cfg.k_lift, cfg.c_l0, cfg.c_la, c, va,
                                      jac, h)
                    r_lift = lift_noise_var(x, cfg.lift_sigma_a, cfg.lift_sigma_cl, cfg.k_lift)
                    n_log, n_reset = _fuse_constraint(
                        x, p, z, h, r_lift, cfg.gate_lift, cfg.code_lift, te, x_new, p_new, ph,
                        dx, qa, qb, tmp, lt, lcode, linn, lvar, lnis, lratio, lfused, lreason,
                        n_log, reset_t, reset_code, n_reset)
                else:
                    skip_lift += 1
            if cfg.use_side:
                if steady and abs(ssa) <= cfg.max_ssa:
                    dcm_into(x[6:10], c)
                    body_air_velocity_into(x, c, va)
                    z = side_force_residual(x, accel[k, 1], cfg.k_side, c, va, jac, h)
                    sp = cfg.side_k_roll * (gyro[k, 0] - x[13])
                    sr = cfg.side_k_yaw * (gyro[k, 2] - x[15])
                    n_log, n_reset = _fuse_constraint(
                        x, p, z, h, cfg.side_r + sp * sp + sr * sr, cfg.gate_side,
                        cfg.code_side, te, x_new, p_new, ph, dx, qa, qb, tmp, lt, lcode, linn,
                        lvar, lnis, lratio, lfused, lreason, n_log, reset_t, reset_code, n_reset)
                else:
                    skip_side += 1
            if cfg.use_polar:
                if (steady and cfg.polar_min_tas <= va_chk[0] <= cfg.polar_max_tas
                        and cfg.polar_min_aoa <= aoa <= cfg.polar_max_aoa):
                    sig = cfg.polar_sigma + cfg.polar_sigma_per_load * abs(load - 1.0)
                    r_polar = sig * sig
                    dcm_into(x[6:10], c)
                    body_air_velocity_into(x, c, va)
                    if cfg.energy_polar:
                        z = energy_polar_residual(x, load, accel[k], g_now, cfg.polar_a0,
                                                  cfg.polar_a1, cfg.polar_a2, c, va, jac, h)
                        r_polar += tas * tas * cfg.accel_sample_var / (g_now * g_now)
                        # accel bias as a consider term (docs/estimator.md)
                        acc = 0.0
                        for i in range(3):
                            row = 0.0
                            for j in range(3):
                                row += h[15 + j] * p[15 + j, 15 + i]
                            acc += row * h[15 + i]
                        r_polar += acc
                        h[15] = 0.0
                        h[16] = 0.0
                        h[17] = 0.0
                    else:
                        z = steady_polar_residual(x, load, cfg.polar_a0, cfg.polar_a1,
                                                  cfg.polar_a2, c, va, h)
                        f0 = accel[k, 0] - x[16]
                        f1 = accel[k, 1] - x[17]
                        f2 = accel[k, 2] - x[18]
                        e_rate = ((va_chk[0] * f0 + va_chk[1] * f1 + va_chk[2] * f2) / g_now
                                  + (x[5] - x[12]))
                        s_e = cfg.polar_sigma_per_energy_rate * e_rate
                        r_polar += s_e * s_e
                    if cfg.monitor and health[1, HS_BLOCKED] != 0.0:
                        # pitot blocked: TAS as a consider term (filter._tas_consider)
                        r_polar += _tas_consider(h, p, x, tas)
                    n_log, n_reset = _fuse_constraint(
                        x, p, z, h, r_polar, cfg.gate_polar, cfg.code_polar, te, x_new, p_new,
                        ph, dx, qa, qb, tmp, lt, lcode, linn, lvar, lnis, lratio, lfused,
                        lreason, n_log, reset_t, reset_code, n_reset)
                else:
                    skip_polar += 1

        if step_row[s_i] < 0:  # a sub-step inside an IMU gap: no output row
            continue
        # outputs at this IMU sample
        out_state[k] = x
        for i in range(18):
            out_pdiag[k, i] = p[i, i]
        dcm_into(x[6:10], c)
        body_air_velocity_into(x, c, va)
        aoa, ssa, tas = angles(va)
        out_air[k, 0] = aoa
        out_air[k, 1] = ssa
        out_air[k, 2] = tas
        air_data_sigma_into(va, c, p, grad, jac, jrow, sig3)
        out_air_sig[k] = sig3
        if k % cfg.dec == 0:
            if not is_pd(p, work):  # guard what is output, not only what is propagated
                reset_t[n_reset] = t_k
                reset_code[n_reset] = COVARIANCE_NOT_PD
                n_reset += 1
                p[:, :] = repair_covariance(p, p0)
            j = k // cfg.dec
            cov_t[j] = t_k
            cov_pva[j] = p[0:9, 0:9]
    return n_log, n_reset, n_health, skip_side, skip_polar, skip_lift


@njit(**JIT)
def _streak_reset(streak, t_start):
    streak[0] = t_start
    streak[1] = 0.0
    streak[2] = 0.0
    streak[3] = 0.0


@njit(**JIT)
def _streak_add(streak, x, accel_z, y, z, g_now, c):
    """filter._streak_add; c is a 3x3 scratch for C_nb."""
    load = -(accel_z - x[18]) / g_now
    dcm_into(x[6:10], c)
    cos_roll = c[2, 2] / math.hypot(c[2, 1], c[2, 2])
    streak[1] += y / (y - z) - 1.0
    streak[2] += load * max(cos_roll, 0.5) - 1.0
    if streak[3] >= 0.0:
        streak[3] += 1.0


@njit(**JIT)
def _gust_corroborates(streak, min_dev):
    """filter._gust_corroborates."""
    n = max(streak[3], 1.0)
    dp, dn = streak[1] / n, streak[2] / n
    return abs(dn) >= min_dev and dn * dp > 0.0 and abs(dn) >= 0.5 * abs(dp)


@njit(**JIT)
def _tas_ned(x):
    va0, va1, va2 = x[3] - x[10], x[4] - x[11], x[5] - x[12]
    return math.sqrt(va0 * va0 + va1 * va1 + va2 * va2)


@njit(**JIT)
def _reopen_wind(x, p, z):
    """filter._reopen_wind, in place."""
    va0, va1, va2 = x[3] - x[10], x[4] - x[11], x[5] - x[12]
    tas = _tas_ned(x)
    dv = z / (density(x[2]) * tas)
    u = (va0 / tas, va1 / tas, va2 / tas)
    w = dv * dv
    for i in range(3):
        for j in range(3):
            p[9 + i, 9 + j] += w * (u[i] * u[j])


@njit(**JIT)
def _fuse_constraint(x, p, z, h, r, gate, code, te, x_new, p_new, ph, dx, qa, qb, tmp,
                     lt, lcode, linn, lvar, lnis, lratio, lfused, lreason, n_log,
                     reset_t, reset_code, n_reset):
    """One gated scalar constraint update, logged and accepted as in filter.py; returns
    (n_log, n_reset)."""
    s, nis, fused = scalar_update_into(x, p, z, h, r, gate, x_new, p_new, ph, dx, qa, qb, tmp)
    n_log = _log(lt, lcode, linn, lvar, lnis, lratio, lfused, lreason, n_log, te, code, z, s,
                 nis, gate, fused)
    if fused:
        n_reset = _accept(x, p, x_new, p_new, te, reset_t, reset_code, n_reset)
    return n_log, n_reset


@njit(**JIT)
def _accept(x, p, x_new, p_new, t_now, reset_t, reset_code, n_reset):
    """filter._accept: take the update unless non-finite; record a guard that fires."""
    verdict = accept_into(x, p, x_new, p_new)
    if verdict != ACCEPTED:
        reset_t[n_reset] = t_now
        reset_code[n_reset] = verdict
        n_reset += 1
    return n_reset


@njit(**JIT)
def _tas_consider(h, p, x, tas):
    """filter._tas_consider: take the TAS direction u out of h, return c² uᵀ P_(v-d) u."""
    u0, u1, u2 = (x[3] - x[10]) / tas, (x[4] - x[11]) / tas, (x[5] - x[12]) / tas
    cc = h[3] * u0 + h[4] * u1 + h[5] * u2
    u = (u0, u1, u2)
    for i in range(3):
        h[3 + i] -= cc * u[i]
        h[9 + i] += cc * u[i]
    quad = 0.0
    for j in range(3):
        col = 0.0
        for i in range(3):
            col += u[i] * (p[3 + i, 3 + j] - p[3 + i, 9 + j] - p[9 + i, 3 + j]
                           + p[9 + i, 9 + j])
        quad += col * u[j]
    return cc * cc * quad
