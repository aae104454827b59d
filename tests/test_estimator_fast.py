"""The compiled fast path (estimator/fast) against the readable reference (issue 8).

Kernels: every njit kernel against its reference function on seeded random states, to
1e-12 of the quantity's scale. Loop: the whole run (states, P diagonals, air data and
their σ, covariance blocks, fusion records, resets, skips) against estimator/filter.py
to 1e-9 on a 400 s JSBSim cruise_turns flight and on synthetic flights with the other
configuration branches (flat earth, steady polar, normal gravity, constraints on the
static stream, GPS outlier, no gating, faults, the lift-model constraint), and on the real
Thor flight 75 with the lift model. Tolerances are stated in ``assert_equivalent``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from conftest import FLIGHT75, simulated_flight
from kinematic_flight import fly as fly_kinematic
from kinematic_flight import sensors as kinematic_sensors

from estimator import (
    AircraftConstants,
    ConstraintValidity,
    EkfConfig,
    Gating,
    InitialState,
    SensorData,
    airdata,
    atmosphere,
    earth,
    measurements,
    process,
    quaternion,
    run_filter,
    state,
    update,
)
from estimator import fast as fast_path
from estimator import filter as ref_filter
from estimator.fast import kernels_math as km
from estimator.fast import kernels_measure as kz
from estimator.fast import kernels_process as kp
from estimator.fast import kernels_update as ku
from estimator.fast import run_filter_fast, unsupported

KERNEL_TOL = 1e-12
LOOP_TOL = 1e-9
N_RANDOM = 40


def close(fast, ref, tol: float = KERNEL_TOL) -> None:
    """|fast - ref| <= tol · max|ref| (the array's own scale; exact if ref is all zero)."""
    fast, ref = np.asarray(fast, dtype=float), np.asarray(ref, dtype=float)
    assert fast.shape == ref.shape
    scale = float(np.max(np.abs(ref))) if ref.size else 0.0
    err = float(np.max(np.abs(fast - ref))) if ref.size else 0.0
    assert err <= tol * scale, f"max |diff| {err:.3e} > {tol:g} x scale {scale:.3e}"


def rng_for(name: str) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([8, *name.encode()]))


def random_state(rng: np.random.Generator) -> np.ndarray:
    """A flying state: air-relative speed 20-60 m/s mostly along body x, any attitude."""
    x = np.empty(19)
    x[0] = rng.uniform(-1.2, 1.2)
    x[1] = rng.uniform(-3.1, 3.1)
    x[2] = rng.uniform(0.0, 5000.0)
    q = rng.normal(size=4)
    x[6:10] = q / np.linalg.norm(q)
    x[10:13] = rng.normal(0.0, 5.0, 3) * [1.0, 1.0, 0.3]
    va_b = np.array([rng.uniform(20.0, 60.0), *rng.normal(0.0, 4.0, 2)])
    x[3:6] = x[10:13] + quaternion.quat_to_dcm(x[6:10]) @ va_b
    x[13:16] = rng.normal(0.0, 0.01, 3)
    x[16:19] = rng.normal(0.0, 0.2, 3)
    return x


def random_imu(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    return rng.normal(0.0, 0.5, 3), np.array([0.0, 0.0, -9.81]) + rng.normal(0.0, 2.0, 3)


def random_cov(rng: np.random.Generator) -> np.ndarray:
    a = rng.normal(size=(18, 18))
    return a @ a.T / 18.0 + np.diag(rng.uniform(0.01, 1.0, 18))


# ------------------------------------------------------------------ math kernels
def test_quaternion_and_dcm_kernels():
    rng = rng_for("quat")
    for _ in range(N_RANDOM):
        p, q = rng.normal(size=4), rng.normal(size=4)
        close(km.quat_mul(p, q), quaternion.quat_mul(p, q))
        for scale in (1.0, 1e-3, 1e-9):  # the exact branch and the small-angle series
            v = rng.normal(size=3) * scale
            close(km.quat_exp(v), quaternion.quat_exp(v))
        q /= np.linalg.norm(q)
        close(km.quat_to_dcm(q), quaternion.quat_to_dcm(q))


def test_earth_and_isa_kernels():
    rng = rng_for("earth")
    for _ in range(N_RANDOM):
        lat, h = rng.uniform(-1.4, 1.4), rng.uniform(0.0, 10000.0)
        close(km.radii(lat), earth.radii(lat))
        close(km.d_r_lambda_d_lat(lat), earth.d_r_lambda_d_lat(lat))
        close(km.normal_gravity(lat, h), earth.normal_gravity(lat, h))
        v = rng.normal(0.0, 30.0, 3)
        r_phi, r_lambda = earth.radii(lat)
        ie, en = km.frame_rates(lat, h, v[0], v[1], r_phi, r_lambda)
        ie_ref, en_ref = process.frame_rates(lat, h, v, r_phi, r_lambda)
        close(ie, ie_ref)
        close(en, en_ref)
        for fast, ref in ((km.geopotential, atmosphere.geopotential_m),
                          (km.dgeopotential_dh, atmosphere.dgeopotential_dh),
                          (km.pressure, atmosphere.pressure_pa),
                          (km.dpressure_dh, atmosphere.dpressure_dh),
                          (km.density, atmosphere.density_kgpm3),
                          (km.ddensity_dh, atmosphere.ddensity_dh)):
            close(fast(h), ref(h))


# ------------------------------------------------------------------ process kernels
@pytest.mark.parametrize("rotating", [True, False], ids=["rotating", "flat"])
@pytest.mark.parametrize("gravity_model", ["constant", "normal"])
def test_propagation_and_error_jacobian_kernels(rotating, gravity_model):
    rng = rng_for(f"process{rotating}{gravity_model}")
    grav = process.Gravity(gravity_model, 9.81)
    for _ in range(N_RANDOM):
        x = random_state(rng)
        gyro, accel = random_imu(rng)
        g = grav.evaluate(x[0], x[2])
        close(km.gravity(gravity_model == "normal", 9.81, x[0], x[2]), g)
        ref = process.propagate_state(x, gyro, accel, 0.01, g[0], 300.0, np.empty(19),
                                      rotating)
        fast = kp.propagate_state(x, gyro, accel, 0.01, g[0], 300.0, rotating)
        close(fast[3:], ref[3:])
        # positions: lat/lon to 1e-12 of their step, height to 1e-12 of its value
        close(fast[0:2] - x[0:2], ref[0:2] - x[0:2])
        close(fast[2], ref[2])
        a_ref = process.error_jacobian(x, gyro, accel, grav, 300.0, rotating=rotating)
        a_fast = kp.error_jacobian(x, gyro, accel, gravity_model == "normal", 9.81, 300.0,
                                   rotating)
        # each block on its own scale: transport and earth-rate terms are ~1e-6 of the rest
        for rows in (slice(0, 3), slice(3, 6), slice(6, 9), slice(9, 18)):
            for cols in (slice(0, 3), slice(3, 6), slice(6, 9), slice(9, 18)):
                close(a_fast[rows, cols], a_ref[rows, cols])


def test_covariance_prediction_kernel():
    rng = rng_for("predict")
    q_rate = process.discrete_noise_diag(EkfConfig().process, 1.0)
    for _ in range(N_RANDOM):
        x = random_state(rng)
        gyro, accel = random_imu(rng)
        p = random_cov(rng)
        a = process.error_jacobian(x, gyro, accel, process.Gravity(), 300.0, rotating=True)
        dt = rng.uniform(0.001, 0.05)
        f = np.eye(18) + a * dt
        ref = f @ p @ f.T
        ref[np.diag_indices(18)] += q_rate * dt
        ref = 0.5 * (ref + ref.T)
        out = np.empty((18, 18))
        kp.predict_covariance_into(p, a, dt, q_rate, np.empty((18, 18)), np.empty((18, 18)),
                                   out)
        close(out, ref)
        assert np.array_equal(out, out.T)


# ------------------------------------------------------------------ measurement kernels
def _scratch(x):
    c = km.quat_to_dcm(x[6:10])
    va = km.body_air_velocity_into(x, c, np.empty(3))
    return c, va


def test_measurement_residual_kernels():
    rng = rng_for("measure")
    ac = AircraftConstants()
    side, steady, energy = (measurements.SideForce(ac), measurements.SpeedPolar(ac),
                            measurements.EnergyPolar(ac))
    polar = (ac.polar_a0, ac.polar_a1, ac.polar_a2)
    h = np.empty(18)
    jac = np.empty((3, 18))
    for _ in range(N_RANDOM):
        x = random_state(rng)
        _, accel = random_imu(rng)
        load, g = rng.uniform(0.6, 1.5), rng.uniform(9.7, 9.9)
        y_lla = earth.lla_plus_ned(x[0:3], rng.normal(0.0, 5.0, 3))
        z_ref, _ = measurements.GpsPosition().residual(x, y_lla)
        close(kz.gps_residual_into(x, y_lla, np.empty(3)), z_ref)
        for model, kernel, y in (
                (measurements.StaticPressure(), kz.static_residual,
                 atmosphere.pressure_pa(x[2]) + rng.normal(0.0, 10.0)),
                (measurements.DynamicPressure(), kz.dynamic_residual, rng.uniform(200.0, 900.0))):
            z_ref, h_ref = model.residual(x, y)
            z = kernel(x, y, h)
            close(z, z_ref)
            close(h, h_ref)
        c, va = _scratch(x)
        z_ref, h_ref = side.residual(x, accel[1])
        close(kz.side_force_residual(x, accel[1], side.k, c, va, jac, h), z_ref)
        close(h, h_ref)
        z_ref, h_ref = steady.residual(x, load)
        close(kz.steady_polar_residual(x, load, *polar, c, va, h), z_ref)
        close(h, h_ref)
        z_ref, h_ref = energy.residual(x, load, accel, g)
        close(kz.energy_polar_residual(x, load, accel, g, *polar, c, va, jac, h), z_ref)
        close(h, h_ref)
        close(kz.sink(*polar, va[0], x[2], load), steady.sink(va[0], x[2], load))
        lift_ac = dataclasses.replace(ac, use_lift=True, c_l0=0.3, c_l_alpha_per_rad=5.5)
        lift = measurements.LiftModel(lift_ac)
        z_ref, h_ref = lift.residual(x, accel[2])
        close(kz.lift_residual(x, accel[2], lift.k, lift.c_l0, lift.c_la, c, va, jac, h), z_ref)
        close(h, h_ref)
        close(kz.lift_noise_var(x, 0.5, 0.03, lift.k), lift.noise_var(x, 0.5, 0.03))


def test_air_data_kernels():
    rng = rng_for("air")
    for _ in range(N_RANDOM):
        x = random_state(rng)
        p = random_cov(rng)
        values, jac_ref = airdata.air_data(x)
        c, va = _scratch(x)
        close(kz.angles(va), values)
        sig = kz.air_data_sigma_into(va, c, p, np.empty((3, 3)), np.empty((3, 18)),
                                     np.empty(18), np.empty(3))
        close(sig, np.sqrt(np.maximum(((jac_ref @ p) * jac_ref).sum(axis=1), 0.0)))
    assert kz.angles(np.zeros(3))[1] == 0.0  # SSA defined as 0 at zero airspeed


# ------------------------------------------------------------------ update kernels
def _fast_scalar(x, p, z, h, r, gate):
    x_new, p_new = np.empty(19), np.empty((18, 18))
    s, nis, fused = ku.scalar_update_into(x, p, z, h, r, gate, x_new, p_new, np.empty(18),
                                          np.empty(18), np.empty(4), np.empty(4),
                                          np.empty((18, 18)))
    return x_new, p_new, s, nis, fused


def _check_scalar(x, p, z, h, r, gate):
    ref = update.scalar_update(x, p, z, h, r, gate)
    fast = _fast_scalar(x, p, z, h, r, gate)
    assert fast[4] == ref[4]
    close(fast[2], ref[2])
    assert (math.isinf(fast[3]) and math.isinf(ref[3])) or abs(fast[3] - ref[3]) <= (
        KERNEL_TOL * abs(ref[3]))
    if ref[4]:
        close(fast[0][3:], ref[0][3:])
        close(fast[0][0:2] - x[0:2], ref[0][0:2] - x[0:2])
        close(fast[1], ref[1])
    return ref[4]


def test_scalar_update_kernel_fuses_gates_and_falls_back_to_joseph():
    rng = rng_for("scalar")
    for _ in range(N_RANDOM):
        x, p = random_state(rng), random_cov(rng)
        h = rng.normal(size=18)
        s = h @ p @ h + 0.5
        assert _check_scalar(x, p, 0.7 * math.sqrt(s), h, 0.5, 10.83)  # fused
        assert not _check_scalar(x, p, 5.0 * math.sqrt(s), h, 0.5, 10.83)  # gated out
    x, p = random_state(rng), random_cov(rng)
    assert not _check_scalar(x, p, math.nan, rng.normal(size=18), 0.5, 10.83)
    # a perfect sensor on one state: P - (Ph)(Ph)ᵀ/s leaves exactly 0 on that diagonal
    p = np.diag(rng.uniform(0.5, 2.0, 18))
    p[4, 4] = 1.0
    e4 = np.zeros(18)
    e4[4] = 1.0
    assert not (p - np.outer(p @ e4, p @ e4))[4, 4] > 0.0  # so the Joseph branch runs
    assert _check_scalar(x, p, 0.3, e4, 1e-20, math.inf)


def test_vector_update_kernel():
    rng = rng_for("vector")
    h = np.zeros((3, 18))
    h[:, 0:3] = np.eye(3)
    r = np.array([2.2, 2.2, 10.0]) ** 2
    n_fused = 0
    for trial in range(N_RANDOM):
        x, p = random_state(rng), random_cov(rng)
        z = rng.normal(0.0, 3.0, 3) * (1.0 if trial % 2 else 6.0)  # odd trials fused
        ref = update.vector_update(x, p, z, h, r, 16.27)
        buf = [np.empty(19), np.empty((18, 18)), np.empty((3, 3)), np.empty((18, 3)),
               np.empty((18, 3)), np.empty((3, 18)), np.empty((18, 18)), np.empty(18),
               np.empty(4), np.empty(4)]
        nis, fused = ku.vector_update_into(x, p, z, h, r, 16.27, *buf)
        assert fused == ref[4]
        close(nis, ref[3])
        close(buf[2], ref[2])
        if fused:
            close(buf[0][3:], ref[0][3:])
            close(buf[0][0:2] - x[0:2], ref[0][0:2] - x[0:2])
            close(buf[1], ref[1])
            n_fused += 1
    assert 0 < n_fused < N_RANDOM


def test_injection_and_covariance_guard_kernels():
    rng = rng_for("guards")
    for _ in range(N_RANDOM):
        x = random_state(rng)
        dx = rng.normal(0.0, 1.0, 18) * np.repeat([5.0, 1.0, 0.05, 1.0, 0.001, 0.05], 3)
        ref = state.inject(x, dx)
        fast = ku.inject(x, dx)
        close(fast[2:], ref[2:])
        close(fast[0:2] - x[0:2], ref[0:2] - x[0:2])
        p = random_cov(rng)
        w = np.ones(18)
        w[rng.integers(18)] = -0.1
        v, _ = np.linalg.qr(rng.normal(size=(18, 18)))
        bad = (v * w) @ v.T
        work = np.zeros((18, 18))
        assert ku.is_pd(p, work) and ref_filter._is_pd(p)
        assert not ku.is_pd(bad, work) and not ref_filter._is_pd(bad)
        close(ku.repair_covariance(bad, p), ref_filter._repair_covariance(bad, p))
    nan_p = p.copy()
    nan_p[3, 4] = math.nan
    assert np.array_equal(ku.repair_covariance(nan_p, p), p)


@pytest.mark.parametrize("case", ["ok", "nonfinite", "not_pd"])
def test_accept_kernel_matches_filter_accept(case):
    rng = rng_for(f"accept{case}")
    x, p, x_new, p_new = random_state(rng), random_cov(rng), random_state(rng), random_cov(rng)
    if case == "nonfinite":
        x_new[4] = math.inf
    elif case == "not_pd":
        p_new[7, 7] = -1e-3
    resets: list[str] = []
    x_ref, p_ref = ref_filter._accept(x, p, x_new, p_new, 1.0,
                                      lambda t, reason: resets.append(reason))
    xf, pf = x.copy(), p.copy()
    verdict = ku.accept_into(xf, pf, x_new, p_new)
    expected = {"ok": (ku.ACCEPTED, []), "nonfinite": (ku.UPDATE_NONFINITE,
                                                       ["update_nonfinite"]),
                "not_pd": (ku.UPDATE_NOT_PD, ["update_covariance_not_pd"])}[case]
    assert (verdict, resets) == expected
    assert np.array_equal(xf, x_ref)
    close(pf, p_ref)


# ------------------------------------------------------------------ the whole loop
def _column_scaled(name: str, ref: np.ndarray, fast: np.ndarray, tol: float) -> None:
    """|fast - ref| <= tol · max over the run of |ref| in the same column."""
    ref, fast = ref.reshape(ref.shape[0], -1), fast.reshape(fast.shape[0], -1)
    assert np.array_equal(np.isnan(ref), np.isnan(fast)), name
    ref, fast = ref[:, ~np.all(np.isnan(ref), axis=0)], fast[:, ~np.all(np.isnan(ref), axis=0)]
    if not ref.size:
        return
    scale = np.nanmax(np.abs(ref), axis=0)
    err = np.nanmax(np.abs(fast - ref), axis=0)
    worst = int(np.argmax(err - tol * scale))
    assert np.all(err <= tol * scale), (
        f"{name}[{worst}]: max |diff| {err[worst]:.3e} > {tol:g} x {scale[worst]:.3e}")


def _relative(name: str, ref: np.ndarray, fast: np.ndarray, tol: float) -> None:
    """Element-wise relative agreement of positive quantities (variances, σ)."""
    ok = np.isnan(ref)
    assert np.array_equal(ok, np.isnan(fast)), name
    err = np.abs(fast[~ok] - ref[~ok])
    assert np.all(err <= tol * np.abs(ref[~ok])), f"{name}: relative {np.max(err / ref[~ok]):.3e}"


def assert_equivalent(ref, fast, tol: float = LOOP_TOL) -> None:
    """The fast EstimateResult equals the reference one.

    Exact: times, initial state and P, resets, skip counts, the sequence of fusion records
    (time, sensor, fused or why not) and their NaN slots, the health events. To ``tol``:
    positions in NED metres from the first reference position and the other states, AoA/SSA/TAS,
    innovations, NIS and test ratios relative to their column's largest magnitude over
    the run (per sensor for the fusion records); P diagonals, innovation variances and
    air-data σ element-wise relative; the 9x9 blocks as |ΔP_ij| <= tol sqrt(P_ii P_jj).
    """
    assert np.array_equal(fast.t, ref.t) and np.array_equal(fast.cov_t, ref.cov_t)
    assert np.array_equal(fast.initial_state, ref.initial_state)
    assert np.array_equal(fast.initial_p_diag, ref.initial_p_diag)
    assert fast.skipped == ref.skipped
    assert list(fast.reset_reason) == list(ref.reset_reason)
    assert np.array_equal(fast.reset_t, ref.reset_t)
    origin = np.repeat(ref.state[:1, 0:3], ref.t.size, axis=0)
    _column_scaled("position_ned_m", earth.ned_between_array(ref.state[:, 0:3], origin),
                   earth.ned_between_array(fast.state[:, 0:3], origin), tol)
    _column_scaled("state[3:]", ref.state[:, 3:], fast.state[:, 3:], tol)
    _relative("p_diag", ref.p_diag, fast.p_diag, tol)
    sd = np.sqrt(np.einsum("kii->ki", ref.cov_pva))
    bound = tol * sd[:, :, None] * sd[:, None, :]
    assert np.all(np.abs(fast.cov_pva - ref.cov_pva) <= bound), "cov_pva"
    for name in ("aoa_rad", "ssa_rad", "tas_mps"):
        _column_scaled(name, getattr(ref, name)[:, None], getattr(fast, name)[:, None], tol)
    for name in ("aoa_sigma_rad", "ssa_sigma_rad", "tas_sigma_mps"):
        _relative(name, getattr(ref, name), getattr(fast, name), tol)
    fr, ff = ref.fusion, fast.fusion
    assert np.array_equal(ff.t, fr.t) and np.array_equal(ff.sensor, fr.sensor)
    assert np.array_equal(ff.fused, fr.fused) and np.array_equal(ff.reason, fr.reason)
    for name in ("t", "sensor", "event", "reason"):
        assert np.array_equal(getattr(ff.health, name), getattr(fr.health, name)), name
    for sensor in np.unique(fr.sensor):
        m = fr.sensor == sensor
        _column_scaled(f"{sensor}.innovation", fr.innovation[m], ff.innovation[m], tol)
        _relative(f"{sensor}.innovation_var", fr.innovation_var[m], ff.innovation_var[m], tol)
        for name in ("nis", "test_ratio"):
            _column_scaled(f"{sensor}.{name}", getattr(fr, name)[m][:, None],
                           getattr(ff, name)[m][:, None], tol)


@pytest.fixture(scope="module")
def cruise_data():
    """400 s of cruise_turns (two turns, light turbulence, Table I sensor noise)."""
    from harness.estimation import sensor_data

    _, streams, ekf = simulated_flight("cruise_turns.yaml", 400.0)
    return sensor_data(streams), ekf


def test_fast_loop_equals_reference_on_jsbsim_cruise_turns(cruise_data):
    data, config = cruise_data
    assert config.backend == "fast" and not unsupported(data, config)
    ref = run_filter(data, dataclasses.replace(config, backend="reference"))
    fast = run_filter(data, config)  # the default backend dispatches to the fast path
    assert data.imu_t[-1] >= 399.0 and ref.fusion.t.size > 50_000
    assert ref.skipped["side_force"] > 0 and not ref.fusion.fused.all()  # both branches run
    assert_equivalent(ref, fast)


@pytest.fixture(scope="module")
def kinematic():
    f = fly_kinematic(duration_s=60.0)
    data, _ = kinematic_sensors(f, np.random.default_rng(np.random.SeedSequence(808)))
    return f, data


def _variant(name: str) -> EkfConfig:
    return {
        "flat_steady": EkfConfig(earth_rotation=False,
                                 aircraft=AircraftConstants(polar_form="steady")),
        "normal_gravity": EkfConfig(gravity_model="normal", cov_decimation=3),
        "no_gating": EkfConfig(gating=Gating(gps_probability=1.0, static_probability=1.0,
                                             dynamic_probability=1.0,
                                             side_force_probability=1.0,
                                             polar_probability=1.0)),
        "static_stream_constraints": EkfConfig(use_dynamic=False),
        "no_constraints_no_gps": EkfConfig(aircraft=AircraftConstants(use_polar=False,
                                                                      use_side_force=False),
                                           use_gps=False),
        # the lift model alone (a glider-like lift curve: every update fused), and with the
        # other constraints, a C_L0 too low and an AoA window that ends inside the flight's
        # range (gate rejections and skipped updates)
        "lift_only": EkfConfig(aircraft=AircraftConstants(
            use_polar=False, use_side_force=False, use_lift=True, c_l0=0.3,
            c_l_alpha_per_rad=5.5)),
        "lift_and_all": EkfConfig(
            aircraft=AircraftConstants(use_lift=True, c_l0=0.1, c_l_alpha_per_rad=5.5),
            constraints=ConstraintValidity(lift_max_aoa_rad=0.0865)),
    }[name]


@pytest.mark.parametrize("name", ["flat_steady", "normal_gravity", "no_gating",
                                  "static_stream_constraints", "no_constraints_no_gps",
                                  "lift_only", "lift_and_all"])
def test_fast_loop_equals_reference_on_config_branches(kinematic, name):
    f, data = kinematic
    config = _variant(name)
    start = InitialState(lla=f.lla[0], vel_ned_mps=f.vel_ned[0], q_nb=f.q_nb[0])
    ref = run_filter(data, dataclasses.replace(config, backend="reference"), initial=start)
    if config.aircraft.use_lift:  # the lift block ran: fused rows, and where it was skipped
        lift_rows = ref.fusion.sensor == "lift"
        print(f"{name}: {lift_rows.sum()} lift updates, {ref.fusion.fused[lift_rows].mean():.3f} "
              f"fused, skipped {ref.skipped.get('lift', 0)}")
        assert lift_rows.sum() > 1000
        if name == "lift_and_all":
            assert (~ref.fusion.fused[lift_rows]).sum() > 0 and ref.skipped["lift"] > 0
    assert_equivalent(ref, run_filter_fast(data, config, initial=start))


def test_gps_outlier_rejection_and_pressure_gaps_match(kinematic):
    f, data = kinematic
    lla = data.gps_lla.copy()
    lla[20] = earth.lla_plus_ned(lla[20], np.array([100.0, 0.0, 0.0]))
    keep = np.ones(data.static_t.size, dtype=bool)
    keep[500:900] = False  # a 8 s hole in both pressure streams
    gap = SensorData(imu_t=data.imu_t, gyro_radps=data.gyro_radps, accel_mps2=data.accel_mps2,
                     static_t=data.static_t[keep], p_static_pa=data.p_static_pa[keep],
                     dynamic_t=data.dynamic_t[keep], p_dynamic_pa=data.p_dynamic_pa[keep],
                     gps_t=data.gps_t, gps_lla=lla)
    ref = run_filter(gap, EkfConfig(backend="reference"))
    fast = run_filter(gap, EkfConfig())
    gps = ref.fusion.sensor == "gps"
    assert not ref.fusion.fused[gps][20]  # the outlier is gated out in both
    assert_equivalent(ref, fast)


def test_fault_handling_matches(kinematic):
    """Implausible IMU sample, 1 s IMU gap (sub-steps), frozen pitot (health monitor blocks
    and recovers it), 7 s of 200 m GPS offset (position reset), infinite start variance."""
    f, data = kinematic
    keep = np.ones(data.imu_t.size, dtype=bool)
    keep[2001:2100] = False
    accel = data.accel_mps2.copy()
    accel[1000, 0] = 1e300
    p_dyn = data.p_dynamic_pa.copy()
    p_dyn[1500:2000] = p_dyn[1500]
    lla = data.gps_lla.copy()
    for i in range(450, 520):
        lla[i] = earth.lla_plus_ned(lla[i], np.array([200.0, 0.0, 0.0]))
    faulty = SensorData(imu_t=data.imu_t[keep], gyro_radps=data.gyro_radps[keep],
                        accel_mps2=accel[keep], static_t=data.static_t,
                        p_static_pa=data.p_static_pa, dynamic_t=data.dynamic_t,
                        p_dynamic_pa=p_dyn, gps_t=data.gps_t, gps_lla=lla)
    p_diag = np.full(18, 0.01)
    p_diag[5] = math.inf
    start = InitialState(lla=f.lla[0], vel_ned_mps=f.vel_ned[0], q_nb=f.q_nb[0], p_diag=p_diag)
    ref = run_filter(faulty, EkfConfig(backend="reference"), initial=start)
    fast = run_filter(faulty, EkfConfig(), initial=start)
    for reason in ("imu_sample_implausible", "initial_covariance_invalid",
                   "gps_position_reset"):
        assert reason in ref.reset_reason
    assert set(ref.fusion.health.event) == {"blocked", "recovered"}
    assert "blocked" in ref.fusion.reason
    assert_equivalent(ref, fast)


# ------------------------------------------------------------------ dispatch
def test_backend_choice_and_fallback(kinematic, monkeypatch):
    f, data = kinematic
    with pytest.raises(ValueError, match="EkfConfig.backend must be") as info:
        EkfConfig(backend="numba")
    assert "\n" not in str(info.value)
    assert EkfConfig().backend == "fast"
    # a filter.py the compiled loop does not mirror (its fingerprint changed) runs the
    # reference loop instead
    config = EkfConfig()
    assert not unsupported(data, config)
    monkeypatch.setattr(fast_path, "MIRRORED_FILTER_SHA256", "0" * 64)
    assert unsupported(data, config)
    ref = run_filter(data, dataclasses.replace(config, backend="reference"))
    out = run_filter(data, config)
    assert np.array_equal(out.state, ref.state) and np.array_equal(out.p_diag, ref.p_diag)
    assert out.backend == ref.backend == "reference"  # the result says which loop ran
    monkeypatch.undo()
    assert run_filter(data, EkfConfig()).backend == "fast"


@pytest.mark.skipif(not FLIGHT75.is_file(), reason=f"real flight data not present: {FLIGHT75}")
def test_fast_loop_equals_reference_on_thor_flight75_with_lift():
    """The real log with the lift model: fused, gate-rejected and skipped lift updates."""
    from harness.replay.run import load_airborne, prepare_start
    from harness.replay.settings import replay_settings

    full, window = load_airborne(FLIGHT75, "thor")
    config, settings, _ = replay_settings("thor", use_lift=True)
    data = prepare_start(full, window, settings).sensor_data()
    assert config.aircraft.use_lift and not unsupported(data, config)
    ref = run_filter(data, dataclasses.replace(config, backend="reference"))
    fast = run_filter(data, config)
    lift_rows = ref.fusion.sensor == "lift"
    print(f"flight 75: {lift_rows.sum()} lift updates, {(~ref.fusion.fused[lift_rows]).sum()} "
          f"rejected, skipped {ref.skipped.get('lift', 0)}")
    assert (~ref.fusion.fused[lift_rows]).sum() > 0 and ref.skipped.get("lift", 0) > 0
    assert "wind_reopened_gust" in set(ref.reset_reason)  # the gust reopen runs here too
    assert fast.backend == "fast"
    assert_equivalent(ref, fast)
