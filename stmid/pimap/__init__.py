"""PI parameter-space maps (SPEC §5, seed §3.4).

Data flow: plant (model or FRD) -> :class:`~stmid.pimap.plant.PlantGrid` ->
exact per-frequency curves (:mod:`stmid.pimap.curves`) -> :class:`PIMap`
(families, robust region, JSON of SPEC §7). Drawing is in :mod:`stmid.plot.pimap`.
"""

from __future__ import annotations

from .controller import ControllerShape, Notch
from .curves import PIMapWarning, SparseGridWarning
from .family import (
    DEFAULT_WC_RAD_S,
    KiCritCurve,
    dc_gain_grid,
    ki_crit_vs_dc_gain,
    map_curves,
    pi_map,
    resonance_variants,
    wc_grid,
)
from .plant import PlantGrid, model_grid, plant_grid
from .result import BestPI, PICurves, PIMap

__all__ = [
    "pi_map",
    "PIMap",
    "PICurves",
    "BestPI",
    "ControllerShape",
    "Notch",
    "PlantGrid",
    "plant_grid",
    "model_grid",
    "map_curves",
    "wc_grid",
    "dc_gain_grid",
    "ki_crit_vs_dc_gain",
    "KiCritCurve",
    "resonance_variants",
    "PIMapWarning",
    "SparseGridWarning",
    "DEFAULT_WC_RAD_S",
]
