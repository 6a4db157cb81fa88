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

import os

import numpy as np

from ..frd import FrequencyResponse
from ..loop import ControllerEstimate, PlantEstimate
from .atomic import atomic_write_text
from .column_csv import format_columns

__all__ = ["format_traces", "format_plant_table", "write_plant_table"]


def format_traces(traces: list[FrequencyResponse], comments: list[str]) -> str:
    """CSV text of several traces on one grid: magnitude, unwrapped phase and std
    each (:func:`~stmid.io.columns.format_columns`); the traces' names must differ."""
    columns: dict[str, np.ndarray] = {"f_hz": traces[0].f_hz}
    for t in traces:
        if f"{t.name}_mag_db" in columns:
            raise ValueError(f"two traces named {t.name!r}")
        columns[f"{t.name}_mag_db"], columns[f"{t.name}_phase_deg"] = t.mag_db, t.phase_deg_unwrapped
        if t.mag_db_std is not None and t.phase_deg_std is not None:
            columns[f"{t.name}_mag_db_std"], columns[f"{t.name}_phase_deg_std"] = t.mag_db_std, t.phase_deg_std
    notes = ("stmid plant_frf 1", *comments, "phase unwrapped, deg; *_std first-order standard deviations, only where known")
    return format_columns(columns, comments=notes)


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
