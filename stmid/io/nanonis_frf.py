"""A frequency response from a Nanonis lock-in or PLL frequency sweep ``.dat``.

The sweep's first column is the swept frequency (``Frequency (Hz)``). A
*demodulator* is a group of forward, unfiltered columns that share a prefix
and end in a part name:

* ``<prefix> X`` and ``<prefix> Y`` (real and imaginary part), or
* ``<prefix> R`` / ``<prefix> Amplitude`` and ``<prefix> Phi`` /
  ``<prefix> Phase`` / ``<prefix> Theta`` (magnitude and phase in deg or rad);

``LI Demod 1 X (A)``, ``LI Demod 1 Y (A)`` and the older ``LIX 1 omega (A)``,
``LIY 1 omega (A)`` (prefix ``LI 1 omega``) are both understood; a PLL sweep's
``Amplitude (m)`` and ``Phase (deg)`` form the unnamed demodulator ``""``.

The response is the demodulated output divided by the modulation amplitude
the header states (``Lock-in>Amplitude``, in the unit of ``Lock-in>Modulated
signal``; for a PLL sweep ``Oscillation Control>Excitation (V)``), so that
``h`` is output per input. Both are taken in the same (peak) convention; a file
with neither is read undivided and says so in ``meta["divided_by"]``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import FormatError
from ..frd import FrequencyResponse
from ..units import rad_from_deg
from .nanonis import NanonisChannel, NanonisData
from .table import check_finite, check_frequencies, complex_from_parts

__all__ = ["Demodulator", "demodulators", "nanonis_response"]

_PART = re.compile(r"^(?P<prefix>.*?)\s*\b(?P<part>X|Y|R|Amplitude|Phi|Phase|Theta)$", re.IGNORECASE)
_OLD_LI = re.compile(r"^LI(?P<part>[XYR])\s+(?P<rest>.+)$")
_PARTS = {"x": "re", "y": "im", "r": "mag", "amplitude": "mag", "phi": "phase", "phase": "phase", "theta": "phase"}
_PHASE_UNITS = {"deg": "deg", "°": "deg", "rad": "rad"}


@dataclass
class Demodulator:
    """Columns of one demodulator: ``parts`` maps re/im/mag/phase to its channel."""

    name: str
    parts: dict[str, NanonisChannel] = field(default_factory=dict)

    @property
    def label(self) -> str:
        return repr(self.name) if self.name else "(unnamed)"

    def complete(self) -> bool:
        p = self.parts
        return ("re" in p and "im" in p) or (
            "mag" in p and "phase" in p and p["phase"].unit in _PHASE_UNITS
        )


def _split(quantity: str) -> tuple[str, str] | None:
    m = _OLD_LI.match(quantity)
    if m:
        return f"LI {m['rest']}", _PARTS[m["part"].lower()]
    m = _PART.match(quantity)
    if m and (len(m["part"]) > 1 or m["part"].isupper()):
        return m["prefix"].strip(), _PARTS[m["part"].lower()]
    return None


def demodulators(data: NanonisData) -> list[Demodulator]:
    """Demodulators of the forward (single or ``[AVG]``) columns, in file order."""
    sweeps = {c.sweep for c in data.channels[1:] if not c.backward and not c.filtered}
    want = None if None in sweeps else "avg"
    out: dict[str, Demodulator] = {}
    for c in data.channels[1:]:
        if c.backward or c.filtered or c.sweep != want:
            continue
        split = _split(c.quantity)
        if split is None:
            continue
        prefix, part = split
        d = out.setdefault(prefix.lower(), Demodulator(prefix))
        d.parts.setdefault(part, c)
    return list(out.values())


def _choose(demods: list[Demodulator], channel: str | None, where: dict[str, Any]) -> Demodulator:
    complete = [d for d in demods if d.complete()]
    listing = ", ".join(d.label for d in (complete or demods)) or "none"
    if channel is not None:
        key = channel.strip().lower()
        if key == "(unnamed)":  # as the listings name the demodulator of plain "Amplitude"/"Phase" columns
            key = ""
        exact = [d for d in complete if d.name.lower() == key]
        hits = exact or ([d for d in complete if key in d.name.lower()] if key else [])
        if len(hits) != 1:
            what = "no demodulator matches" if not hits else "several demodulators match"
            raise FormatError(f"{what} channel={channel!r}; demodulators: {listing}",
                              expected="channel= naming one of them", **where)
        return hits[0]
    if len(complete) == 1:
        return complete[0]
    if not complete:
        raise FormatError(
            "no demodulator with X and Y or amplitude and phase (deg/rad) columns",
            expected="columns such as 'LI Demod 1 X (A)' and 'LI Demod 1 Y (A)'", **where,
        )
    raise FormatError(f"{len(complete)} demodulators qualify: {listing}",
                      expected="channel= (CLI: --channel) naming one of them", **where)


def _input_amplitude(data: NanonisData) -> tuple[float | None, str]:
    amp = data.number("Lock-in>Amplitude")
    if amp is not None and amp > 0:
        sig = data.header.get("Lock-in>Modulated signal", "")
        return amp, f"Lock-in>Amplitude = {amp:g}" + (f" ({sig})" if sig else "")
    exc = data.number("Oscillation Control>Excitation (V)")
    if "pll" in data.experiment.lower() and exc is not None and exc > 0:
        return exc, f"Oscillation Control>Excitation (V) = {exc:g}"
    return None, "not divided: no modulation amplitude in the header"


def nanonis_response(data: NanonisData, *, channel: str | None = None, name: str) -> FrequencyResponse:
    """The response of one demodulator of a Nanonis frequency sweep (module docstring).

    Raises
    ------
    FormatError
        First column not a frequency in Hz, no complete demodulator, several
        without ``channel=``, ``channel=`` matching none or several, non-finite
        or non-increasing values (naming the file line).
    """
    where: dict[str, Any] = {"path": data.path, "line": data.columns_line}
    fc = data.channels[0]
    q = fc.quantity.lower()
    if fc.unit != "Hz" or "freq" not in q or "shift" in q:
        raise FormatError(
            f"first column {fc.name!r} is not a swept frequency in Hz (experiment {data.experiment!r})",
            expected="a lock-in or PLL frequency sweep whose first column is 'Frequency (Hz)'", **where,
        )
    d = _choose(demodulators(data), channel, where)
    lines, path = data.lines, data.path
    f_hz = data.column(fc)
    check_finite(f_hz, lines, path, f"frequency {fc.name!r}")
    check_frequencies(f_hz, lines, path)

    def col(c: NanonisChannel) -> np.ndarray:
        x = data.column(c)
        check_finite(x, lines, path, f"{c.name!r} (column {c.index + 1})")
        return x

    p = d.parts
    if "re" in p and "im" in p:
        h = complex_from_parts(col(p["re"]), col(p["im"]))
        used = (p["re"], p["im"])
    else:
        ph = col(p["phase"])
        ph_rad = rad_from_deg(ph) if _PHASE_UNITS[p["phase"].unit] == "deg" else ph
        h = col(p["mag"]) * np.exp(1j * ph_rad)
        used = (p["mag"], p["phase"])
    amp, how = _input_amplitude(data)
    if amp is not None:
        h = h / amp
    meta = dict(data.meta)
    meta.update({
        "experiment": data.experiment,
        "trace": d.name,
        "columns": (fc.name,) + tuple(c.name for c in used),
        "divided_by": how,
        "header_line": data.columns_line,
        "first_data_line": int(lines[0]),
    })
    return FrequencyResponse(f_hz, h, name=name, meta=meta)
