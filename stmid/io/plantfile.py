"""``plant_frf.csv``: the nonparametric result of ``stmid fit``.

Layout: ``#`` comment lines (what each column is, the combination rule and the
alignment), then a header row and one row per frequency::

    f_hz, G1_mag_db, G1_phase_deg, G1_mag_db_std, G1_phase_deg_std, G2_..., G_..., K1_..., K2_...

Phases are unwrapped degrees; ``*_std`` are first-order standard deviations,
written only for the traces whose variance is known (an empty cell would not
read back). stmid.read_frf reads one trace back with ``channel="G"`` (or G1,
G2, K1, K2), its variance included, to float rounding.
"""

from __future__ import annotations

import io
import os

import numpy as np

from ..frd import FrequencyResponse
from ..loop import ControllerEstimate, PlantEstimate
from .atomic import atomic_write_text

__all__ = ["format_traces", "format_plant_table", "write_plant_table"]


def format_traces(traces: list[FrequencyResponse], comments: list[str]) -> str:
    """CSV text of several traces on one grid: magnitude, unwrapped phase and std each."""
    f = traces[0].f_hz
    buf = io.StringIO()
    buf.write("# stmid plant_frf 1\n")
    for c in comments:
        buf.write(f"# {c}\n")
    buf.write("# phase unwrapped, deg; *_std first-order standard deviations, only where known\n")
    head = ["f_hz"]
    cols: list[np.ndarray] = [f]
    for t in traces:
        head += [f"{t.name}_mag_db", f"{t.name}_phase_deg"]
        cols += [t.mag_db, t.phase_deg_unwrapped]
        if t.mag_db_std is not None and t.phase_deg_std is not None:
            head += [f"{t.name}_mag_db_std", f"{t.name}_phase_deg_std"]
            cols += [t.mag_db_std, t.phase_deg_std]
    buf.write(",".join(head) + "\n")
    for k in range(len(f)):
        buf.write(",".join(repr(float(c[k])) for c in cols) + "\n")
    return buf.getvalue()


def format_plant_table(est: PlantEstimate, ctl: ControllerEstimate) -> str:
    """CSV text of G1, G2, G, K1 and K2 on the common grid."""
    comments = [
        "G1 = u2y/u2w/z (3.9), G2 = r2y/r2w/z (3.10), K1 = r2w/u2w (3.11), K2 = r2y/u2y (3.12)",
        f"G: {est.rule}",
        f"grid: {est.alignment.describe()}",
    ]
    return format_traces([est.g1, est.g2, est.g, ctl.k1, ctl.k2], comments)


def write_plant_table(est: PlantEstimate, ctl: ControllerEstimate, path: str | os.PathLike[str]) -> None:
    """Write :func:`format_plant_table` atomically."""
    atomic_write_text(path, format_plant_table(est, ctl))
