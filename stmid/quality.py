"""Quality figures of a joint input-output division (SPEC §2).

G1 and G2 estimate the same plant from two different sweeps; their
disagreement measures noise, nonlinearity and drift. K1 and K2 against the
declared PI validate the whole measurement chain.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .frd import FrequencyResponse
from .loop import ControllerEstimate, PlantEstimate

__all__ = ["Agreement", "ControllerCheck", "agreement", "controller_check", "Z_SCORE_LIMIT", "SNR_MIN_DB",
           "CONTROLLER_WARN_DB", "CONTROLLER_WARN_DEG", "OFFSET_SHARE", "OFFSET_MIN_DB"]

#: G1 and G2 "disagree beyond their variance" where |G1 - G2| / sqrt(v1 + v2) exceeds this.
Z_SCORE_LIMIT = 3.0
#: The dB/deg statistics use only points where both G1 and G2 have at least this SNR.
SNR_MIN_DB = 20.0
#: A median |K - K_declared| above either of these says the declared PI is not
#: the controller that ran (the example campaigns: 0.006 dB / 0.04 deg; a 2x ki
#: is 6 dB at low frequency, a sign error 180 deg).
CONTROLLER_WARN_DB = 1.0
CONTROLLER_WARN_DEG = 10.0
#: G1/G2 differ by a constant factor ("systematic offset") when at least this
#: share of the compared points has ``20 log10|G1/G2|`` of one sign, their
#: median is at least :data:`OFFSET_MIN_DB` and (with variances) that share
#: of them also disagrees beyond :data:`Z_SCORE_LIMIT` sigma.
OFFSET_SHARE = 0.8
OFFSET_MIN_DB = 0.5


@dataclass(frozen=True)
class Agreement:
    """Summary of G1 versus G2.

    ``median_db``/``p95_db`` are the median and 95th percentile of
    ``|20 log10 |G1/G2||``; likewise ``*_deg`` for the phase difference.
    Where variances are known these use only the ``n_used`` points at which
    both G1 and G2 have an SNR of at least :data:`SNR_MIN_DB`.
    ``n_beyond`` counts the points among those ``n_used`` with z-score above
    :data:`Z_SCORE_LIMIT` (None without variances) and ``beyond_hz`` gives
    their frequency span: below 20 dB SNR the first-order variance of a ratio
    understates its tails (the z-score of a 11 dB point is not Gaussian), so a
    flag there says little. The fit's guard (:mod:`stmid.fit.guard`) still
    looks at every point.
    """

    n_points: int
    n_used: int
    median_db: float
    p95_db: float
    median_deg: float
    p95_deg: float
    n_beyond: int | None
    beyond_hz: tuple[float, float] | None
    offset_db: float = 0.0
    offset_share: float = 0.0

    @property
    def warning(self) -> str:
        """A constant gain offset between G1 and G2 over most of the band
        (see :data:`OFFSET_SHARE`), else ''. Noise and tip wander do not
        move every point the same way; a calibration does (an attenuator or
        probe setting, a dB reference, a channel gain in one sweep)."""
        significant = self.n_beyond is None or self.n_beyond >= OFFSET_SHARE * self.n_used
        if not (abs(self.offset_db) >= OFFSET_MIN_DB and self.offset_share >= OFFSET_SHARE and significant):
            return ""
        return (
            f"G1 and G2 differ by a constant {self.offset_db:+.2f} dB (median of 20 log10|G1/G2|; "
            f"{100 * self.offset_share:.0f} % of {self.n_used} points on that side): a gain calibration "
            "differs between the u- and the r-sweep (attenuator, probe, dB reference or channel gain), "
            "not noise or tip wander; the combined G lies between the two"
        )

    def describe(self) -> str:
        text = (
            f"G1 vs G2: median |diff| {self.median_db:.3f} dB / {self.median_deg:.2f} deg, "
            f"95th percentile {self.p95_db:.3f} dB / {self.p95_deg:.2f} deg"
        )
        if self.n_used < self.n_points:
            text += f" (over the {self.n_used} points with SNR >= {SNR_MIN_DB:g} dB in both)"
        if self.n_beyond is None:
            text += " (no variances: significance unknown)"
        elif self.n_beyond:
            lo, hi = self.beyond_hz  # type: ignore[misc]
            text += (
                f"; {self.n_beyond} of {self.n_used} points disagree beyond "
                f"{Z_SCORE_LIMIT:g} sigma ({lo:g}-{hi:g} Hz)"
            )
        else:
            text += f"; all {'these ' if self.n_used < self.n_points else ''}points agree within {Z_SCORE_LIMIT:g} sigma"
        return text


@dataclass(frozen=True)
class ControllerCheck:
    """K1/K2 against the declared PI: median and largest deviation in dB/deg,
    over the points where K1 (K2) has an SNR of at least :data:`SNR_MIN_DB`
    when its variance is known."""

    median_db: float
    max_db: float
    median_deg: float
    max_deg: float
    declared: str = ""

    @property
    def warning(self) -> str:
        """Why the declared PI does not look like the controller that ran
        (:data:`CONTROLLER_WARN_DB`, :data:`CONTROLLER_WARN_DEG`), else ''.
        The division does not use the declaration; a PI map or design
        compared with it does."""
        if self.median_deg > 150.0:
            return (
                f"K1, K2 have the opposite sign of the declared PI (median phase deviation "
                f"{self.median_deg:.0f} deg): the sign of [controller] ki in campaign.toml does not match "
                "the controller that ran (SPEC §1)"
            )
        if self.median_db > CONTROLLER_WARN_DB or self.median_deg > CONTROLLER_WARN_DEG:
            return (
                f"K1, K2 differ from the declared PI by a median {self.median_db:.2f} dB / {self.median_deg:.1f} deg: "
                "[controller] in campaign.toml (ki, wc, integrator, hold) does not describe the controller that ran"
            )
        return ""

    def describe(self) -> str:
        pi = f" ({self.declared})" if self.declared else ""
        return (
            f"K1, K2 vs declared PI{pi}: median |dev| {self.median_db:.3f} dB / {self.median_deg:.2f} deg, "
            f"largest {self.max_db:.2f} dB / {self.max_deg:.1f} deg (points with SNR >= {SNR_MIN_DB:g} dB)"
        )


def _well_measured(fr: FrequencyResponse) -> NDArray[np.bool_]:
    """Points of ``fr`` with SNR >= :data:`SNR_MIN_DB` (all True without a variance)."""
    if fr.variance is None:
        return np.ones(len(fr), dtype=bool)
    return np.abs(fr.h) ** 2 >= 10.0 ** (SNR_MIN_DB / 10.0) * fr.variance


def agreement(est: PlantEstimate) -> Agreement:
    """Summarise :attr:`PlantEstimate.delta_db`, ``delta_deg`` and ``z_score``."""
    use = np.ones(len(est.g), dtype=bool)
    if est.g1.variance is not None and est.g2.variance is not None:
        use = _well_measured(est.g1) & _well_measured(est.g2)
        if not use.any():
            use[:] = True
    adb, adeg = np.abs(est.delta_db[use]), np.abs(est.delta_deg[use])
    offset_db = float(np.median(est.delta_db[use]))
    share = float(np.mean(np.sign(est.delta_db[use]) == np.sign(offset_db))) if offset_db else 0.0
    n_beyond = beyond = None
    if est.z_score is not None:
        sel = use & (est.z_score > Z_SCORE_LIMIT)
        n_beyond = int(sel.sum())
        if n_beyond:
            f = est.g.f_hz[sel]
            beyond = (float(f.min()), float(f.max()))
    return Agreement(
        n_points=len(est.g),
        n_used=int(use.sum()),
        median_db=float(np.median(adb)),
        p95_db=float(np.percentile(adb, 95)),
        median_deg=float(np.median(adeg)),
        p95_deg=float(np.percentile(adeg, 95)),
        n_beyond=n_beyond,
        beyond_hz=beyond,
        offset_db=offset_db,
        offset_share=share,
    )


def controller_check(ctl: ControllerEstimate) -> ControllerCheck | None:
    """Deviation of K1 and K2 from the declared PI, or None if none is declared."""
    if ctl.dev_db is None or ctl.dev_deg is None:
        return None
    use = np.vstack([_well_measured(ctl.k1), _well_measured(ctl.k2)])
    if not use.any():
        use[:] = True
    adb, adeg = np.abs(ctl.dev_db[use]), np.abs(ctl.dev_deg[use])
    return ControllerCheck(
        median_db=float(np.median(adb)),
        max_db=float(adb.max()),
        median_deg=float(np.median(adeg)),
        max_deg=float(adeg.max()),
        declared=ctl.declared.describe() if ctl.declared is not None else "",
    )
