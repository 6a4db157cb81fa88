"""stmid: frequency-domain closed-loop identification of STM Z-axis control loops.

Data flow: analyzer files -> :class:`FrequencyResponse` -> closed-loop division
(:class:`Campaign`) -> fit -> :class:`ResonantModel` -> PI maps -> plots/CLI.
See SPEC.md for the equations each function implements.

Importing is cheap (STYLE rule 11): only the error classes are loaded here;
every other public name is resolved on first access by the module
``__getattr__`` of PEP 562, which imports the sub-module that defines it. So
``import stmid`` costs numpy at most. SciPy is imported only by the parts
that use it (the LBH and lithography filters, the simulator's reference
path); ``stmid.fit_plant`` runs SciPy's LAPACK without importing SciPy where
it can (:mod:`stmid.scipy_lapack`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

__version__ = "0.1.0"

from ._lazy import lazy_attributes
from .errors import (
    CampaignError,
    DivisionError,
    FormatError,
    GridError,
    InputError,
    OutputError,
    StmidError,
    TipCrash,
)

#: Public name -> the sub-module (relative to this package) that defines it.
_LAZY: dict[str, str] = {
    "FrequencyResponse": ".frd",
    "variance_from_coherence": ".frd",
    "read_frf": ".io.read",
    "write_frf": ".io.read",
    "load_campaign": ".io.campaign",
    "Campaign": ".loop",
    "Hold": ".loop",
    "PIController": ".loop",
    "Pair": ".model",
    "ResonantModel": ".model",
    "RobustDesign": ".design",
    "robust_pi_design": ".design",
    "FitResult": ".fit.result",
    "FitWarning": ".errors",
    "fit_plant": ".fit.pipeline",
    "PIMap": ".pimap.result",
    "pi_map": ".pimap.family",
    "StmLoop": ".sim.loop",
    "SweepPlan": ".sim.plan",
    "simulate_campaign": ".sim.campaign",
}

if TYPE_CHECKING:  # pragma: no cover - for type checkers and IDEs only
    from .design import RobustDesign, robust_pi_design
    from .errors import FitWarning
    from .fit.pipeline import fit_plant
    from .fit.result import FitResult
    from .frd import FrequencyResponse, variance_from_coherence
    from .io.campaign import load_campaign
    from .io.read import read_frf, write_frf
    from .loop import Campaign, Hold, PIController
    from .model import Pair, ResonantModel
    from .pimap.family import pi_map
    from .pimap.result import PIMap
    from .sim.campaign import simulate_campaign
    from .sim.loop import StmLoop
    from .sim.plan import SweepPlan


__getattr__, __dir__ = lazy_attributes(__name__, globals(), _LAZY)

__all__ = [
    "__version__",
    "StmidError",
    "InputError",
    "FormatError",
    "CampaignError",
    "GridError",
    "DivisionError",
    "FrequencyResponse",
    "variance_from_coherence",
    "read_frf",
    "write_frf",
    "Pair",
    "ResonantModel",
    "PIMap",
    "pi_map",
    "robust_pi_design",
    "RobustDesign",
    "Campaign",
    "Hold",
    "PIController",
    "load_campaign",
    "OutputError",
    "TipCrash",
    "StmLoop",
    "SweepPlan",
    "simulate_campaign",
    "fit_plant",
    "FitResult",
    "FitWarning",
]
