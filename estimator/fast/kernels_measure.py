"""njit kernels of the measurement models (eqs. 9-12) and the air data.

Each ``*_residual`` writes H (d h / d δx, 18) into ``h`` and returns the innovation
z = y - h(x), mirroring the ``residual`` methods of estimator/measurements.py
(GPS, static, dynamic, side force, lift model, steady and energy polar) and estimator/airdata.py.
"""

import math

from numba import njit

from .kernels_math import (
    JIT,
    RHO0,
    ddensity_dh,
    density,
    dpressure_dh,
    pressure,
    radii,
)


@njit(**JIT)
def ned_between_into(lla_to, lat, lon, h, out):
    """Local NED offset (m) of lla_to from (lat, lon, h), radii at the latter."""
    r_phi, r_lambda = radii(lat)
    dlon = (lla_to[1] - lon + math.pi) % (2.0 * math.pi) - math.pi
    out[0] = (lla_to[0] - lat) * (r_phi + h)
    out[1] = dlon * (r_lambda + h) * math.cos(lat)
    out[2] = -(lla_to[2] - h)
    return out


@njit(**JIT)
def gps_residual_into(x, y_lla, z):
    """GPS innovation y ⊖ h(x) in local NED metres (H = [I₃ 0], implied)."""
    return ned_between_into(y_lla, x[0], x[1], x[2], z)


@njit(**JIT)
def static_residual(x, y, h):
    h[:] = 0.0
    h[2] = -dpressure_dh(x[2])
    return y - pressure(x[2])


@njit(**JIT)
def dynamic_residual(x, y, h):
    va0, va1, va2 = x[3] - x[10], x[4] - x[11], x[5] - x[12]
    vv = va0 * va0 + va1 * va1 + va2 * va2
    rho = density(x[2])
    h[:] = 0.0
    h[3], h[4], h[5] = rho * va0, rho * va1, rho * va2
    h[9], h[10], h[11] = -rho * va0, -rho * va1, -rho * va2
    h[2] = -0.5 * ddensity_dh(x[2]) * vv
    return y - 0.5 * density(x[2]) * vv


@njit(**JIT)
def air_velocity_jacobian_into(va, c, jac):
    """d v_a,b / d δx (3x18): Cᵀ for δv, [v_a]× for δθ, -Cᵀ for δd (airdata)."""
    jac[:, :] = 0.0
    for i in range(3):
        for j in range(3):
            jac[i, 3 + j] = c[j, i]
            jac[i, 9 + j] = -c[j, i]
    vx, vy, vz = va[0], va[1], va[2]
    jac[0, 6], jac[0, 7], jac[0, 8] = 0.0, -vz, vy
    jac[1, 6], jac[1, 7], jac[1, 8] = vz, 0.0, -vx
    jac[2, 6], jac[2, 7], jac[2, 8] = -vy, vx, 0.0
    return jac


@njit(**JIT)
def _row_times_jac(g0, g1, g2, jac, h):
    for j in range(18):
        h[j] = g0 * jac[0, j] + g1 * jac[1, j] + g2 * jac[2, j]


@njit(**JIT)
def side_force_residual(x, accel_y, k_side, c, va, jac, h):
    """Side-force constraint (eq. 11) in lateral specific force; c, va, jac are scratch
    holding C_nb and v_a,b of x on entry (the caller computes them once)."""
    vx, vy, vz = va[0], va[1], va[2]
    v2 = vx * vx + vy * vy + vz * vz
    vxz = math.sqrt(vx * vx + vz * vz)
    beta = math.asin(max(-1.0, min(1.0, vy / math.sqrt(v2))))
    rho = density(x[2])
    pred = x[17] + k_side * 0.5 * rho * v2 * beta
    g0 = (2.0 * beta) * vx - (vy / vxz) * vx
    g1 = (2.0 * beta) * vy - (vy / vxz) * vy
    g2 = (2.0 * beta) * vz - (vy / vxz) * vz
    g1 += v2 / vxz
    air_velocity_jacobian_into(va, c, jac)
    s = k_side * 0.5 * rho
    for j in range(18):
        h[j] = s * (g0 * jac[0, j] + g1 * jac[1, j] + g2 * jac[2, j])
    h[2] = -k_side * 0.5 * ddensity_dh(x[2]) * v2 * beta
    h[16] += 1.0
    return accel_y - pred


@njit(**JIT)
def lift_residual(x, accel_z, k_lift, c_l0, c_la, c, va, jac, h):
    """Lift-model constraint (measurements.LiftModel) in normal specific force; c, va, jac
    as in side_force_residual."""
    vx, vy, vz = va[0], va[1], va[2]
    v2 = vx * vx + vy * vy + vz * vz
    vxz2 = vx * vx + vz * vz
    c_l = c_l0 + c_la * math.atan2(vz, vx)
    rho = density(x[2])
    pred = x[18] - k_lift * 0.5 * rho * v2 * c_l
    # d(½ρ V² C_L)/d va = ½ρ (2 C_L va + V² C_Lα dα/dva), dα/dva = (−vz, 0, vx) / (vx²+vz²)
    g0 = (2.0 * c_l) * vx - v2 * c_la * vz / vxz2
    g1 = (2.0 * c_l) * vy
    g2 = (2.0 * c_l) * vz + v2 * c_la * vx / vxz2
    air_velocity_jacobian_into(va, c, jac)
    s = -k_lift * 0.5 * rho
    for j in range(18):
        h[j] = s * (g0 * jac[0, j] + g1 * jac[1, j] + g2 * jac[2, j])
    h[2] = k_lift * 0.5 * ddensity_dh(x[2]) * v2 * c_l
    h[17] += 1.0
    return accel_z - pred


@njit(**JIT)
def lift_noise_var(x, sigma_a, sigma_cl, k_lift):
    """measurements.LiftModel.noise_var: σ_a² + (σ_CL p_d S / m)²."""
    va0, va1, va2 = x[3] - x[10], x[4] - x[11], x[5] - x[12]
    s_cl = sigma_cl * k_lift * 0.5 * density(x[2]) * (va0 * va0 + va1 * va1 + va2 * va2)
    return sigma_a * sigma_a + s_cl * s_cl


@njit(**JIT)
def sink(a0, a1, a2, v_tx, height, load):
    """Polar sink at the flight condition (measurements.SpeedPolar.sink)."""
    c = math.sqrt(RHO0 / density(height))
    sn = math.sqrt(load)
    return a2 * sn * v_tx * v_tx / c + a1 * load * v_tx + a0 * c * load * sn


@njit(**JIT)
def _sink_derivatives(a0, a1, a2, v_tx, height, load):
    rho = density(height)
    c = math.sqrt(RHO0 / rho)
    sn = math.sqrt(load)
    dsink_dv = 2.0 * a2 * sn * v_tx / c + a1 * load
    dsink_dc = -a2 * sn * v_tx * v_tx / (c * c) + a0 * load * sn
    dc_dh = -0.5 * c * ddensity_dh(height) / rho
    return dsink_dv, dsink_dc, dc_dh


@njit(**JIT)
def steady_polar_residual(x, load, a0, a1, a2, c, va, h):
    """Eq. 12 as printed: 0 = (v - d)_D - sink(v_tx); c, va hold C_nb, v_a,b of x."""
    van0, van1, van2 = x[3] - x[10], x[4] - x[11], x[5] - x[12]
    v_tx_eval = c[0, 0] * van0 + c[1, 0] * van1 + c[2, 0] * van2
    value = van2 - sink(a0, a1, a2, v_tx_eval, x[2], load)
    dsink_dv, dsink_dc, dc_dh = _sink_derivatives(a0, a1, a2, va[0], x[2], load)
    h[:] = 0.0
    for i in range(3):
        h[3 + i] = -dsink_dv * c[i, 0]
        h[9 + i] = dsink_dv * c[i, 0]
    h[7] = dsink_dv * va[2]
    h[8] = -dsink_dv * va[1]
    h[5] += 1.0
    h[11] -= 1.0
    h[2] = dsink_dc * dc_dh
    return -value


@njit(**JIT)
def energy_polar_residual(x, load, accel, g, a0, a1, a2, c, va, jac, h):
    """Energy form: 0 = -v_a,b·(ã - b_a)/g - sink(v_tx), with the accel-bias column in H."""
    f0, f1, f2 = accel[0] - x[16], accel[1] - x[17], accel[2] - x[18]
    vdotf = va[0] * f0 + va[1] * f1 + va[2] * f2
    value = -vdotf / g - sink(a0, a1, a2, va[0], x[2], load)
    dsink_dv, dsink_dc, dc_dh = _sink_derivatives(a0, a1, a2, va[0], x[2], load)
    g0, g1, g2 = -f0 / g, -f1 / g, -f2 / g
    g0 -= dsink_dv
    air_velocity_jacobian_into(va, c, jac)
    _row_times_jac(g0, g1, g2, jac, h)
    h[15] += va[0] / g
    h[16] += va[1] / g
    h[17] += va[2] / g
    h[2] = dsink_dc * dc_dh
    return -value


@njit(**JIT)
def angles(va):
    """AoA, SSA (rad) and TAS (m/s) of a body-axis air velocity."""
    vx, vy, vz = va[0], va[1], va[2]
    tas = math.sqrt(vx * vx + vy * vy + vz * vz)
    aoa = math.atan2(vz, vx)
    ssa = math.asin(max(-1.0, min(1.0, vy / tas))) if tas > 0.0 else 0.0
    return aoa, ssa, tas


@njit(**JIT)
def angle_gradients_into(va, grad):
    """d(AoA, SSA, TAS) / d v_a,b (3x3); zero rows where undefined."""
    vx, vy, vz = va[0], va[1], va[2]
    vxz2 = vx * vx + vz * vz
    v2 = vxz2 + vy * vy
    grad[:, :] = 0.0
    if v2 < 1e-12:
        return grad
    tas = math.sqrt(v2)
    for i in range(3):
        grad[2, i] = va[i] / tas
    if vxz2 > 1e-12:
        vxz = math.sqrt(vxz2)
        grad[0, 0], grad[0, 2] = -vz / vxz2, vx / vxz2
        for i in range(3):
            grad[1, i] = -vy * va[i] / (v2 * vxz)
        grad[1, 1] += 1.0 / vxz
    return grad


@njit(**JIT)
def air_data_sigma_into(va, c, p, grad, jac, jrow, out):
    """First-order σ of (AoA, SSA, TAS): sqrt(max(diag(J P Jᵀ), 0)), J = grad · J_va."""
    angle_gradients_into(va, grad)
    air_velocity_jacobian_into(va, c, jac)
    for r in range(3):
        for j in range(18):
            jrow[j] = grad[r, 0] * jac[0, j] + grad[r, 1] * jac[1, j] + grad[r, 2] * jac[2, j]
        acc = 0.0
        for j in range(18):
            pj = 0.0
            for m in range(18):
                pj += jrow[m] * p[m, j]
            acc += pj * jrow[j]
        out[r] = math.sqrt(max(acc, 0.0))
    return out
