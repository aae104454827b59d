"""Compiled (numba) fast path of the EKF: the same filter as estimator/filter.py.

``run_filter_fast(data, config, *, initial=None) -> EstimateResult`` mirrors the reference
loop step for step (docs/estimator.md, "Fast path"). estimator.run_filter dispatches here
when ``EkfConfig.backend == "fast"`` and ``supports(data, config)``; features the compiled
loop does not mirror (listed in ``unsupported``) run the reference loop instead.
The kernels are cached on disk (``cache=True``): the first run compiles them once.
"""

from __future__ import annotations

import hashlib
import importlib.util
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from ..config import EkfConfig
    from ..data import EstimateResult, InitialState, SensorData


# sha256 of the estimator/filter.py + health.py the compiled loop mirrors: any edit of the
# reference loop or the health monitor switches the fast path off (and fails
# tests/test_estimator_fast.py) until the compiled loop is brought level and this updated
MIRRORED_FILTER_SHA256 = "6442817b63ee4e3ff34113b907316759a82f4718e8db7e47318da02f826bd110"


def filter_fingerprint() -> str:
    """sha256 of the current estimator/filter.py followed by estimator/health.py."""
    root = Path(__file__).resolve().parent.parent
    return hashlib.sha256((root / "filter.py").read_bytes()
                          + (root / "health.py").read_bytes()).hexdigest()


def unsupported(data: SensorData, config: EkfConfig) -> list[str]:
    """Reasons the compiled loop cannot mirror this run (empty: it can)."""
    reasons = []
    if filter_fingerprint() != MIRRORED_FILTER_SHA256:
        reasons.append("estimator/filter.py or health.py changed since the fast path "
                       "mirrored them")
    if importlib.util.find_spec("numba") is None:
        reasons.append("numba is not installed")
    return reasons


def supports(data: SensorData, config: EkfConfig) -> bool:
    """True if run_filter_fast reproduces the reference loop for this data and config."""
    return not unsupported(data, config)


def run_filter_fast(data: SensorData, config: EkfConfig, *,
                    initial: InitialState | None = None) -> EstimateResult:
    """The compiled equivalent of estimator.run_filter; see estimator/fast/run.py."""
    from .run import run_filter_fast as _run

    return _run(data, config, initial=initial)


__all__ = ["run_filter_fast", "supports", "unsupported"]
