"""Quality figures of a joint input-output division (SPEC §2).

G1 and G2 estimate the same plant from two different sweeps; their
disagreement measures noise, nonlinearity and drift. K1 and K2 against the
declared PI validate the whole measurement chain.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .loop import ControllerEstimate, PlantEstimate

__all__ = ["Agreement", "ControllerCheck", "agreement", "controller_check", "Z_SCORE_LIMIT"]

#: G1 and G2 "disagree beyond their variance" where |G1 - G2| / sqrt(v1 + v2) exceeds this.
Z_SCORE_LIMIT = 3.0


@dataclass(frozen=True)
class Agreement:
    """Summary of G1 versus G2.

    ``median_db``/``p95_db`` are the median and 95th percentile of
    ``|20 log10 |G1/G2||``; likewise ``*_deg`` for the phase difference.
    ``n_beyond`` counts points with z-score above :data:`Z_SCORE_LIMIT`
    (None without variances) and ``beyond_hz`` gives their frequency span.
    """

    n_points: int
    median_db: float
    p95_db: float
    median_deg: float
    p95_deg: float
    n_beyond: int | None
    beyond_hz: tuple[float, float] | None

    def describe(self) -> str:
        text = (
            f"G1 vs G2: median |diff| {self.median_db:.3f} dB / {self.median_deg:.2f} deg, "
            f"95th percentile {self.p95_db:.3f} dB / {self.p95_deg:.2f} deg"
        )
        if self.n_beyond is None:
            text += " (no variances: significance unknown)"
        elif self.n_beyond:
            lo, hi = self.beyond_hz  # type: ignore[misc]
            text += (
                f"; {self.n_beyond} of {self.n_points} points disagree beyond "
                f"{Z_SCORE_LIMIT:g} sigma ({lo:g}-{hi:g} Hz)"
            )
        else:
            text += f"; all points agree within {Z_SCORE_LIMIT:g} sigma"
        return text


@dataclass(frozen=True)
class ControllerCheck:
    """K1/K2 against the declared PI: median and largest deviation in dB/deg."""

    median_db: float
    max_db: float
    median_deg: float
    max_deg: float

    def describe(self) -> str:
        return (
            f"K1, K2 vs declared PI: median |dev| {self.median_db:.3f} dB / {self.median_deg:.2f} deg, "
            f"largest {self.max_db:.2f} dB / {self.max_deg:.1f} deg"
        )


def agreement(est: PlantEstimate) -> Agreement:
    """Summarise :attr:`PlantEstimate.delta_db`, ``delta_deg`` and ``z_score``."""
    adb, adeg = np.abs(est.delta_db), np.abs(est.delta_deg)
    n_beyond = beyond = None
    if est.z_score is not None:
        sel = est.z_score > Z_SCORE_LIMIT
        n_beyond = int(sel.sum())
        if n_beyond:
            f = est.g.f_hz[sel]
            beyond = (float(f.min()), float(f.max()))
    return Agreement(
        n_points=len(est.g),
        median_db=float(np.median(adb)),
        p95_db=float(np.percentile(adb, 95)),
        median_deg=float(np.median(adeg)),
        p95_deg=float(np.percentile(adeg, 95)),
        n_beyond=n_beyond,
        beyond_hz=beyond,
    )


def controller_check(ctl: ControllerEstimate) -> ControllerCheck | None:
    """Deviation of K1 and K2 from the declared PI, or None if none is declared."""
    if ctl.dev_db is None or ctl.dev_deg is None:
        return None
    adb, adeg = np.abs(ctl.dev_db), np.abs(ctl.dev_deg)
    return ControllerCheck(
        median_db=float(np.median(adb)),
        max_db=float(adb.max()),
        median_deg=float(np.median(adeg)),
        max_deg=float(adeg.max()),
    )
