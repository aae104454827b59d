"""A healthy pitot in sharp gusts is not shut out (docs/estimator.md, "Faults and sensor
health"): thermal_gust's two 6 m/s body-x gusts (400 s and 420 s) outrun the wind state;
before the gust reopen, every pitot update was gated out for 2 s and the health monitor
then blocked the pitot for 6-8 s."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import simulated_flight
from test_estimator_fast import assert_equivalent

from estimator import run_filter

GUST_WINDOW_S = (398.0, 440.0)


@pytest.fixture(scope="module")
def gust_flight():
    from harness.estimation import sensor_data

    truth, streams, ekf = simulated_flight("thermal_gust.yaml", 450.0)
    return truth, sensor_data(streams), ekf


def _gust_tas_rms(result, truth) -> float:
    m = (result.t > GUST_WINDOW_S[0]) & (result.t < GUST_WINDOW_S[1])
    err = result.tas_mps[m] - np.interp(result.t[m], truth["t"], truth["tas_mps"])
    return float(np.sqrt(np.mean(err**2)))


def test_gusts_reopen_the_wind_instead_of_blocking_the_pitot(gust_flight):
    truth, data, config = gust_flight
    result = run_filter(data, config)
    off = dataclasses.replace(config, health=dataclasses.replace(config.health,
                                                                 pitot_lockout_s=0.0))
    without = run_filter(data, off)
    reopened = result.reset_t[result.reset_reason == "wind_reopened_gust"]
    blocked_off = without.fusion.health.t[without.fusion.health.event == "blocked"]
    rms, rms_off = _gust_tas_rms(result, truth), _gust_tas_rms(without, truth)
    print(f"wind reopened at {np.round(reopened, 2)} s; TAS RMS over the gusts {rms:.2f} m/s "
          f"(without the reopen {rms_off:.2f} m/s, pitot blocked at {np.round(blocked_off, 2)})")
    assert set(result.reset_reason) == {"wind_reopened_gust"}
    # inside each 3 s gust (up to 3 s late), or in the first second: there the first pitot
    # update, with the start's 5 m/s wind σ, overshoots and the next ones are gated out
    # while the trimmed glider still settles (n 0.87)
    in_gust = ((reopened > 400.0) & (reopened < 406.0)) | ((reopened > 420.0)
                                                           & (reopened < 426.0))
    assert np.all(in_gust | (reopened < 1.0))
    assert np.any((reopened > 400.0) & (reopened < 406.0))
    assert np.any((reopened > 420.0) & (reopened < 426.0))
    assert len(result.fusion.health.event) == 0  # the healthy pitot is never blocked
    assert blocked_off.size > 0  # the situation the reopen is for
    assert rms < rms_off


def test_fast_loop_equals_reference_through_the_gusts(gust_flight):
    _, data, config = gust_flight
    ref = run_filter(data, dataclasses.replace(config, backend="reference"))
    fast = run_filter(data, config)
    assert fast.backend == "fast" and "wind_reopened_gust" in set(ref.reset_reason)
    assert_equivalent(ref, fast)
