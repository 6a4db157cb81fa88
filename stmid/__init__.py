"""stmid: frequency-domain closed-loop identification of STM Z-axis control loops.

Data flow: analyzer files -> :class:`FrequencyResponse` -> closed-loop division
(:class:`Campaign`) -> fit -> :class:`ResonantModel` -> PI maps -> plots/CLI.
See SPEC.md for the equations each function implements.
"""

from __future__ import annotations

__version__ = "0.1.0"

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
from .frd import FrequencyResponse, variance_from_coherence
from .io import read_frf, write_frf
from .io.campaign import load_campaign
from .loop import Campaign, Hold, PIController
from .model import Pair, ResonantModel
from .design import RobustDesign, robust_pi_design
from .fit import FitResult, FitWarning, fit_plant
from .pimap import PIMap, pi_map
from .sim import StmLoop, SweepPlan, simulate_campaign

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
