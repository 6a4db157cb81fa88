"""Column meanings: header words -> what a column holds, and ``columns=`` hints.

A header cell such as ``Channel 2 Phase (*)``, ``TR1: Gain (Real)``,
``Frequenz (kHz)``, ``S21(DB)`` or ``mag_db`` is split into

* a *unit* (a trailing ``(...)``/``[...]`` group, ``/unit``, ``in unit``,
  ``_unit`` or a last word, taken as a unit only when it is a known one),
* *quantity words* (frequency, magnitude/gain/Betrag, phase, real, imaginary,
  coherence, variance, in English and German), and
* the rest, the *trace name* (``Channel 2``, ``TR1``, ``S21``), which groups the
  columns of one measured trace and is what ``channel=`` matches.

A meaning-bearing unit decides (Bode 100 writes ``Gain (Degree)`` for a phase);
otherwise the quantity word does. Every dB-family unit (dB, dBm, dBV, dBr, dBu)
is read as ``20 log10`` of an amplitude ratio: analyzers label ratio traces dBm
(Moku's Math column), see docs/formats.md.

Only :data:`HINT_NAMES` are accepted in a ``columns=`` hint (SPEC §7 names plus
``freq_mhz``, ``freq_rad_s`` and ``variance``).

Known vendor headers (:data:`KNOWN_HEADERS`) that leave a unit out are read
with the unit the vendor writes: a RIGOL oscilloscope's Bode export
``Freq(Hz),Gain(dB),Phase`` holds degrees. That is a known dialect, not a guess;
any other phase column without a unit is refused.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from ..errors import InputError

__all__ = [
    "Meaning",
    "HINT_NAMES",
    "FREQ_SCALE",
    "Column",
    "classify",
    "KNOWN_HEADERS",
    "classify_header",
    "hint_for",
    "parse_hint",
    "is_unit_cell",
]

#: What one column can hold. ``freq_*`` carry their unit; ``variance`` is the
#: complex-value variance of stmid's convention (see stmid/frd.py).
Meaning = Literal[
    "freq_hz",
    "freq_khz",
    "freq_mhz",
    "freq_ghz",
    "freq_millihz",
    "freq_rad_s",
    "mag_db",
    "mag_lin",
    "phase_deg",
    "phase_rad",
    "phase",  # a phase column whose unit is missing or unknown: refused when used
    "re",
    "im",
    "coherence",
    "variance",
    "std",  # standard deviation of the complex value, sqrt(variance)
    "mag_db_std",
    "mag_lin_std",
    "phase_deg_std",
    "phase_rad_std",
    "ignore",
]

#: Names accepted in a ``columns=`` hint, one per file column (SPEC §7 + extras).
HINT_NAMES: tuple[str, ...] = (
    "freq_hz",
    "freq_khz",
    "freq_mhz",
    "freq_rad_s",
    "mag_db",
    "mag_lin",
    "phase_deg",
    "phase_rad",
    "re",
    "im",
    "coherence",
    "variance",
    "ignore",
)

#: Multiplier from a frequency column's unit to Hz.
FREQ_SCALE: dict[str, float] = {
    "freq_hz": 1.0,
    "freq_khz": 1e3,
    "freq_mhz": 1e6,
    "freq_ghz": 1e9,
    "freq_millihz": 1e-3,
    "freq_rad_s": 1.0 / (2.0 * math.pi),
}

# Quantity words (lower case, whole words) and the kind they announce.
_WORDS: dict[str, str] = {}
for _kind, _words in {
    "freq": "frequency frequencies freq frq frequenz frequenzen frequence fréquence f omega "
    "kreisfrequenz",
    "mag": (
        "magnitude mag gain amplitude ampl abs betrag amplitudengang verstärkung "
        "verstaerkung level pegel spl impedance impedanz modulus mod"
    ),
    "phase": "phase phasenwinkel phasengang winkel angle arg phi",
    "re": "real re realteil",
    "im": "imag imaginary im imaginärteil imaginaerteil imaginarteil",
    "coherence": "coherence coh kohärenz kohaerenz koharenz",
    "variance": "variance var varianz",
    "std": "std stdev stddev dev sigma deviation standardabweichung uncertainty unsicherheit",
    "part": "part teil standard",  # filler: "real part", "Imaginary Part", "standard deviation"
}.items():
    for _w in _words.split():
        _WORDS[_w] = _kind

# Units (lower case) and the kind they announce. Frequency units are matched
# case-sensitively first because mHz (milli) and MHz (mega) differ.
_FREQ_UNITS_EXACT = {
    "Hz": "freq_hz",
    "kHz": "freq_khz",
    "MHz": "freq_mhz",
    "GHz": "freq_ghz",
    "mHz": "freq_millihz",
}
_FREQ_UNITS_LOWER = {"hz": "freq_hz", "khz": "freq_khz", "mhz": "freq_mhz", "ghz": "freq_ghz"}
_UNITS: dict[str, str] = {}
for _kind, _units in {
    "db": "db dbm dbv dbr dbu db20 dbvrms dbmv dbuv",
    "lin": "lin linear mag magnitude abs ratio v/v a/a ohm ohms Ω ω w/w",
    "deg": "deg degree degrees ° * grad grd",
    "rad": "rad radian radians",
    "re": "real re",
    "im": "imag imaginary im",
    "neutral": "- 1 unitless",
}.items():
    for _u in _units.split():
        _UNITS[_u] = _kind

_TOKEN = re.compile(r"[^\W_]+", re.UNICODE)


@dataclass(frozen=True)
class Column:
    """Meaning of one file column.

    Attributes
    ----------
    index
        0-based column position in the data rows.
    header
        The header text as written (stripped), or the hint name.
    meaning
        What the column holds (:data:`Meaning`); ``"ignore"`` when not understood.
    trace
        Trace name that groups columns of one measurement (``""`` if none).
    """

    index: int
    header: str
    meaning: str
    trace: str


def _unit_kind(unit: str) -> str | None:
    u = unit.strip()
    if u in _FREQ_UNITS_EXACT:
        return _FREQ_UNITS_EXACT[u]
    low = u.lower().replace(" ", "")
    if low in _FREQ_UNITS_LOWER:
        return _FREQ_UNITS_LOWER[low]
    if low in ("rad/s", "rad/sec", "rad·s^-1", "rad*s^-1", "rads^-1", "rad/s."):
        return "freq_rad_s"
    if low.startswith("db"):  # "dB SPL", "dBFS", "dB re 1 V"
        return "db"
    return _UNITS.get(low)


_BRACKETS = "()[]{}"


def _trailing_group(text: str) -> tuple[str, str] | None:
    """``(rest, unit)`` when ``text`` ends in a bracket group without brackets
    inside (``Phase (deg)``, ``S21[dB]``); blanks before the group are not in
    ``rest``. Linear time: a scan from the end, no backtracking regex."""
    s = text.rstrip()
    if not s or s[-1] not in ")]}":
        return None
    j = max(s.rfind("(", 0, -1), s.rfind("[", 0, -1), s.rfind("{", 0, -1))
    if j < 0:
        return None
    unit = s[j + 1:-1]
    if any(c in _BRACKETS for c in unit):
        return None
    return s[:j].rstrip(), unit


def _rstrip_blanks(text: str, end: int) -> int:
    """Index where the run of blanks ending at ``end`` starts."""
    while end > 0 and text[end - 1].isspace():
        end -= 1
    return end


def _trailing_sep(text: str) -> tuple[str, str, str] | None:
    """``(rest, sep, unit)`` when ``text`` ends in a unit word after ``/``,
    `` in ``, ``_`` or blanks (``Freq / kHz``, ``mag_db``, ``Phase deg``).

    The unit is the last run of characters other than blanks, ``/`` and
    ``_``; of the separators ending right before it the one that starts
    earliest wins (ties in the order listed). Linear time.
    """
    s = text.rstrip()
    k = len(s)
    while k > 0 and not (s[k - 1].isspace() or s[k - 1] in "/_"):
        k -= 1
    if k == len(s) or k == 0:
        return None
    head = s[:k]
    starts: list[int] = []  # start of each separator form, -1 if it does not end the head
    b = _rstrip_blanks(head, k)
    starts.append(_rstrip_blanks(head, b - 1) if b > 0 and head[b - 1] == "/" else -1)
    if b < k and head[:b].endswith("in") and b - 2 > 0:
        a = _rstrip_blanks(head, b - 2)
        starts.append(a if a < b - 2 else -1)
    else:
        starts.append(-1)
    starts.append(k - 1 if head.endswith("_") else -1)
    starts.append(b if b < k else -1)
    found = [(p, i) for i, p in enumerate(starts) if p >= 0]
    if not found:
        return None
    p, _ = min(found)
    return s[:p], s[p:k], s[k:]
# After a bare blank or underscore only units that cannot be a trace label count
# ("Phase deg", "mag_db"; not the "A" of "Channel A").
_STRICT_KINDS = {
    "freq_hz", "freq_khz", "freq_mhz", "freq_ghz", "freq_millihz", "db", "deg", "rad", "re", "im"
}


def _split_unit(text: str) -> tuple[str, str | None]:
    """Split ``text`` into (rest, unit kind) when it ends in a known unit."""
    group = _trailing_group(text)
    if group:
        kind = _unit_kind(group[1])
        if kind is not None:
            return group[0], kind
    parts = _trailing_sep(text)
    if parts:
        rest, sep, unit = parts
        kind = _unit_kind(unit)
        strict = sep.strip() in ("", "_")
        if kind is not None and kind != "neutral" and (not strict or kind in _STRICT_KINDS):
            return rest, kind
    return text, None


_STD_WORD = re.compile(r"(?:std|stdev|stddev|std[\s_]dev|sigma)\Z", re.I)


def _std_base(text: str) -> str | None:
    """The name before a trailing ``std``/``stdev``/``std dev``/``sigma`` word and
    its separator (blanks, ``_`` or ``-``): ``G1_mag_db_std`` -> ``G1_mag_db``;
    None when there is none. Linear time."""
    m = _STD_WORD.search(text, max(0, len(text) - 8))
    if m is None:
        return None
    end = m.start()
    cut = end
    while cut > 0 and (text[cut - 1].isspace() or text[cut - 1] in "_-"):
        cut -= 1
    if cut == end:
        return None
    return text[:cut] if cut > 0 else (text[0] if end >= 2 else None)
_STD_OF = {
    "mag_db": "mag_db_std",
    "mag_lin": "mag_lin_std",
    "phase_deg": "phase_deg_std",
    "phase_rad": "phase_rad_std",
}


def _meaning(word_kinds: list[str], unit: str | None) -> str:
    """Combine quantity words and unit into a :data:`Meaning`."""
    kinds = {k for k in word_kinds if k != "part"}
    if "std" in kinds:
        # "Magnitude Std (dB)", "Phase Std Dev (deg)"; a bare "Std" is complex.
        rest = kinds - {"std"}
        if not rest and unit in (None, "neutral"):
            return "std"
        return _STD_OF.get(_plain_meaning(rest, unit), "ignore")
    return _plain_meaning(kinds, unit)


def _plain_meaning(kinds: set[str], unit: str | None) -> str:
    """Meaning of a column that is not a standard deviation."""
    if unit is not None and unit.startswith("freq_"):
        return unit if kinds <= {"freq"} else "ignore"
    if unit in ("db", "lin", "deg", "rad", "re", "im"):
        # A meaning-bearing unit decides; words may only confirm it or name the
        # measured quantity ("Gain (Degree)", "Impedance (Ohm)").
        allowed = {
            "db": {"mag"},
            "lin": {"mag", "re", "im"},
            "deg": {"mag", "phase"},
            "rad": {"mag", "phase"},
            "re": {"mag", "re"},
            "im": {"mag", "im"},
        }[unit]
        if not kinds <= allowed:
            return "ignore"
        if unit == "lin" and kinds & {"re", "im"}:
            return "re" if "re" in kinds else "im"
        return {
            "db": "mag_db",
            "lin": "mag_lin",
            "deg": "phase_deg",
            "rad": "phase_rad",
            "re": "re",
            "im": "im",
        }[unit]
    # No unit (or a neutral one): the quantity word decides, if exactly one.
    if len(kinds) != 1:
        return "ignore"
    kind = next(iter(kinds))
    return {
        "freq": "freq_hz",
        "mag": "mag_lin",
        "phase": "phase",
        "re": "re",
        "im": "im",
        "coherence": "coherence",
        "variance": "variance",
    }[kind]


def _quantity_tokens(tokens: list[str]) -> list[str]:
    """Tokens that are quantity words; a lone ``f`` counts only as the whole name."""
    return [t for t in tokens if t.lower() in _WORDS and (t.lower() != "f" or len(tokens) == 1)]


def _trace_name(rest: str, quantity: list[str]) -> str:
    """Header text with quantity words removed: the trace it belongs to."""
    out = rest
    for tok in quantity:
        out = re.sub(rf"(?<![^\W_]){re.escape(tok)}(?![^\W_])", " ", out, count=1)
    out = re.sub(r"[(\[{]\s*[)\]}]", " ", out)
    out = re.sub(r"\s+", " ", out).strip(" \t:-_,;/|.")
    # A leftover unit we do not know ("Magnitude (V)") is not a trace label.
    if re.fullmatch(r"[(\[{][^()\[\]{}]*[)\]}]", out):
        return ""
    return out


def classify(index: int, header: str) -> Column:
    """Classify one header cell.

    Parameters
    ----------
    index
        0-based column position.
    header
        Header cell text (quotes and surrounding blanks already removed).

    Returns
    -------
    Column
        Its meaning (``"ignore"`` if not understood) and trace name.
    """
    text = header.strip()
    hint = text.lower()
    if hint in HINT_NAMES or hint == "freq_ghz":
        return Column(index, text, hint, "")
    std_base = _std_base(text)
    if std_base is not None:
        # "G1_mag_db_std", "Phase (deg) Sigma": the deviation of the column before it.
        base = classify(index, std_base)
        if base.meaning in _STD_OF:
            return Column(index, text, _STD_OF[base.meaning], base.trace)
    rest, unit = _split_unit(text)
    quantity = _quantity_tokens(_TOKEN.findall(rest))
    kinds = [_WORDS[t.lower()] for t in quantity]
    if unit is None and not kinds:
        # A cell that is only a unit ("Hz", "dB", "deg") means what the unit says.
        kind = _unit_kind(text)
        if kind is not None and kind != "neutral":
            return Column(index, text, _meaning([], kind), "")
    meaning = _meaning(kinds, unit)
    if meaning == "freq_hz" and unit is None and _trailing_group(text):
        # "Frequency (cycles)": a unit we do not know is not silently Hz.
        meaning = "ignore"
    trace = _trace_name(rest, quantity) if meaning != "ignore" else text
    return Column(index, text, meaning, trace)


#: Vendor headers whose missing units are known: (dialect name, the header cells
#: lower-cased without blanks, the meaning of each column).
KNOWN_HEADERS: tuple[tuple[str, tuple[str, ...], tuple[str, ...]], ...] = (
    ("rigol-bode", ("freq(hz)", "gain(db)", "phase"), ("freq_hz", "mag_db", "phase_deg")),
)

# Asylum Research AFM tune exports: one triplet <trace>Freq_Towd (Hz),
# <trace>AmpV_Towd (V, linear), <trace>Phase_Towd (deg) per tune; the trace is
# the shared prefix of its columns.
_ASYLUM_TUNE = re.compile(r"^(?P<trace>.*?)[_ ]?(?P<q>Freq|AmpV|Amp|Phase)_Towd$", re.IGNORECASE)
_ASYLUM_MEANING = {"freq": "freq_hz", "ampv": "mag_lin", "amp": "mag_lin", "phase": "phase_deg"}


def _asylum_tune(header: Sequence[str]) -> list[Column] | None:
    """Columns of an Asylum tune export (None when the header is not one)."""
    cols, kinds = [], set()
    for j, h in enumerate(header):
        m = _ASYLUM_TUNE.match(h.strip())
        if m is None:
            cols.append(classify(j, h))
            continue
        meaning = _ASYLUM_MEANING[m["q"].lower()]
        kinds.add(meaning)
        cols.append(Column(j, h.strip(), meaning, m["trace"].strip(" _")))
    return cols if {"freq_hz", "phase_deg"} <= kinds else None


def classify_header(header: Sequence[str]) -> tuple[list[Column], str | None]:
    """Meanings of a whole header row, and the vendor dialect if it is a known one.

    A row matching :data:`KNOWN_HEADERS` gets that dialect's meanings; an
    Asylum AFM tune header (``<trace>Freq_Towd``, ``<trace>AmpV_Towd``,
    ``<trace>Phase_Towd`` triplets: Hz, linear V, deg) gives one trace per
    prefix, each with its own frequency column; any other row is classified
    cell by cell (:func:`classify`).
    """
    key = tuple(re.sub(r"\s+", "", c).lower() for c in header)
    for name, cells, meanings in KNOWN_HEADERS:
        if key == cells:
            return [Column(j, h.strip(), m, "") for j, (h, m) in enumerate(zip(header, meanings))], name
    tune = _asylum_tune(header)
    if tune is not None:
        return tune, "asylum-tune"
    return [classify(j, c) for j, c in enumerate(header)], None


def hint_for(columns: Sequence[Column], *, phase: str = "phase_deg") -> list[str]:
    """A ``columns=`` hint from classified columns: unit-less phases become ``phase``
    (default ``phase_deg``), ``*_std`` and unknown columns ``ignore``."""
    out = []
    for c in columns:
        m = phase if c.meaning == "phase" else c.meaning
        out.append(m if m in HINT_NAMES and m not in out else "ignore")
    return out


def is_unit_cell(cell: str) -> bool:
    """True when ``cell`` is empty or only a unit (a second header row of units)."""
    c = cell.strip().strip("()[]{}").strip()
    return c == "" or _unit_kind(c) is not None


def parse_hint(columns: Sequence[str] | str) -> list[str]:
    """Validate a ``columns=`` hint and return it as a list of names.

    Parameters
    ----------
    columns
        One :data:`HINT_NAMES` entry per file column, as a sequence or a
        comma/whitespace separated string; a sequence's items may hold
        several names too (``["freq_hz,mag_db", "phase_deg"]``, as a
        command line gives them).

    Raises
    ------
    InputError
        For an unknown name or a duplicated meaning.
    """
    items = [columns] if isinstance(columns, str) else list(columns)
    names = [part for item in items for part in (re.split(r"[,\s]+", item.strip()) if isinstance(item, str) else [item])]
    out: list[str] = []
    for name in names:
        if not isinstance(name, str) or name.strip().lower() not in HINT_NAMES:
            raise InputError(
                f"unknown column name {name!r} in columns= hint",
                expected="one of " + ", ".join(HINT_NAMES),
            )
        out.append(name.strip().lower())
    used = [n for n in out if n != "ignore"]
    if len(used) != len(set(used)):
        dup = next(n for n in used if used.count(n) > 1)
        raise InputError(
            f"columns= hint names {dup!r} twice", expected="each meaning at most once"
        )
    return out

