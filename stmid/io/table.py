"""From a numeric table with header cells to one :class:`FrequencyResponse`.

Steps: give every column a meaning (header words or a ``columns=`` hint),
group them into traces, pick the trace that has a complete response
(magnitude and phase, or real and imaginary; real/imaginary preferred when a
trace has both), then check every used value with its 1-based file line before
:class:`FrequencyResponse` sees it.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import FormatError, InputError
from ..frd import FrequencyResponse
from ..units import DB_PER_NEPER, mag_from_db, rad_from_deg
from .columns import FREQ_SCALE, Column, classify_header, hint_for, parse_hint
from .suggest import headerless_advice

__all__ = [
    "Table",
    "Trace",
    "check_frequencies",
    "check_finite",
    "check_range",
    "complex_from_parts",
    "printed_step",
    "variance_from_std",
    "table_to_response",
]

_MAG = ("mag_db", "mag_lin")
_PHASE = ("phase_deg", "phase_rad", "phase")
_EXTRA = ("coherence", "variance")
_STD = ("std", "mag_db_std", "mag_lin_std", "phase_deg_std", "phase_rad_std")
_DIGITS = re.compile(r"[+-]?(\d*)(?:[.,](\d*))?(?:[eEdD]([+-]?\d+))?")


def printed_step(cell: str) -> float | None:
    """Place value of the last printed digit of a number cell (decimal point or
    comma, optional exponent): ``"0.9990"`` -> 1e-4, ``"1,00"`` -> 1e-2,
    ``"1.0e+00"`` -> 0.1, ``"1"`` -> 1; None if the cell is not such a number."""
    m = _DIGITS.fullmatch(cell.strip().replace("\u2212", "-"))
    if m is None or not (m.group(1) or m.group(2)):
        return None
    return 10.0 ** (int(m.group(3) or 0) - len(m.group(2) or ""))


@dataclass(frozen=True)
class Table:
    """Numbers of a text export and where they came from.

    Attributes
    ----------
    path
        Source file (for messages).
    values
        Data, shape (rows, columns); non-finite spellings are stored as nan/inf.
    lines
        1-based file line of each row, shape (rows,).
    header
        Header cells, one per column, or None for a headerless file.
    header_line
        1-based line of the header, or None.
    meta
        Dialect and preamble information.
    column_text
        ``column_text(j)``: the cells of column ``j`` as printed, one per row
        (None when the numbers did not come from text).
    """

    path: str
    values: NDArray[np.float64]
    lines: NDArray[np.int_]
    header: tuple[str, ...] | None
    header_line: int | None
    meta: Mapping[str, Any] = field(default_factory=dict)
    column_text: Callable[[int], Sequence[str]] | None = field(default=None, compare=False, repr=False)

    def printed_step(self, j: int) -> float | None:
        """Finest printed resolution of column ``j``: the smallest place value of
        a last printed digit over its cells (``0.9990`` -> 1e-4, ``9.99e-01``
        -> 1e-3, ``1`` -> 1), or None when unknown."""
        if self.column_text is None:
            return None
        steps = [st for st in map(printed_step, self.column_text(j)) if st is not None]
        return min(steps) if steps else None

    @property
    def n_columns(self) -> int:
        return int(self.values.shape[1])


@dataclass
class Trace:
    """Columns sharing one trace name (``""`` when the header names none)."""

    name: str
    columns: list[Column] = field(default_factory=list)

    def get(self, *meanings: str) -> list[Column]:
        return [c for c in self.columns if c.meaning in meanings]

    @property
    def label(self) -> str:
        return repr(self.name) if self.name else "(unnamed)"

    def complete(self) -> bool:
        """Has real and imaginary parts, or magnitude and phase."""
        return bool((self.get("re") and self.get("im")) or (self.get(*_MAG) and self.get(*_PHASE)))


def variance_from_std(
    h: NDArray[np.complex128], stds: Mapping[str, NDArray[np.float64]]
) -> NDArray[np.float64] | None:
    """Complex-value variance from standard-deviation columns, or None.

    Parameters
    ----------
    h
        The response, shape (N,).
    stds
        Any of ``std`` (of the complex value), ``mag_db_std`` (dB),
        ``mag_lin_std`` (linear), ``phase_deg_std`` / ``phase_rad_std``.

    Returns
    -------
    ndarray or None
        ``std**2``; otherwise, to first order, the radial part
        ``a = (|h| sigma_ln)**2`` (``sigma_ln = mag_db_std / (20/ln 10)`` or
        ``mag_lin_std / |h|``) and the tangential part ``b = (|h| sigma_phase)**2``
        give ``variance = a + b``. With only one of them the noise is taken as
        circular (stmid/frd.py), ``variance = 2 a`` or ``2 b``, so that
        ``FrequencyResponse.mag_db_std`` / ``phase_deg_std`` give the column back.
    """
    if "std" in stds:
        return stds["std"] ** 2
    mag = np.abs(h)
    radial = tangential = None
    if "mag_db_std" in stds:
        radial = (mag * stds["mag_db_std"] / DB_PER_NEPER) ** 2
    elif "mag_lin_std" in stds:
        radial = stds["mag_lin_std"] ** 2
    if "phase_deg_std" in stds:
        tangential = (mag * rad_from_deg(stds["phase_deg_std"])) ** 2
    elif "phase_rad_std" in stds:
        tangential = (mag * stds["phase_rad_std"]) ** 2
    if radial is not None and tangential is not None:
        return radial + tangential
    if radial is not None:
        return 2.0 * radial
    if tangential is not None:
        return 2.0 * tangential
    return None


def check_frequencies(f_hz: NDArray[np.float64], lines: NDArray[np.int_], path: str) -> None:
    """Refuse non-finite, zero/negative, duplicate or non-increasing frequencies.

    Raises
    ------
    FormatError
        At the first offending line (1-based), naming the frequency.
    """
    problems: list[tuple[int, str, str]] = []
    bad = np.flatnonzero(~np.isfinite(f_hz))
    if bad.size:
        problems.append((int(bad[0]), "frequency is not finite", "a finite frequency"))
    nonpos = np.flatnonzero(np.isfinite(f_hz) & (f_hz <= 0))
    if nonpos.size:
        k = int(nonpos[0])
        what = "zero" if f_hz[k] == 0 else "negative"
        problems.append((k, f"frequency is {what} ({f_hz[k]:g} Hz)", "frequencies > 0 Hz"))
    with np.errstate(invalid="ignore"):
        d = np.diff(f_hz)
    step = np.flatnonzero(d <= 0)
    if step.size:
        k = int(step[0]) + 1
        if f_hz[k] == f_hz[k - 1]:
            msg = f"duplicate frequency {f_hz[k]:.12g} Hz (also on line {lines[k - 1]})"
        else:
            msg = (
                f"frequency {f_hz[k]:.12g} Hz is below {f_hz[k - 1]:.12g} Hz "
                f"on line {lines[k - 1]}"
            )
        problems.append((k, msg, "strictly increasing frequencies"))
    if problems:
        k, msg, expected = min(problems)
        raise FormatError(msg, path=path, line=int(lines[k]), expected=expected)


def complex_from_parts(re: NDArray[np.float64], im: NDArray[np.float64]) -> NDArray[np.complex128]:
    """``re + j im`` bit for bit (``re + 1j * im`` would turn -0.0 into 0.0)."""
    h = np.empty(np.shape(re), dtype=complex)
    h.real = re
    h.imag = im
    return h


def check_finite(
    values: NDArray[np.float64], lines: NDArray[np.int_], path: str, what: str
) -> None:
    """Refuse NaN/inf in a column that is used, at its line (FormatError)."""
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        k = int(bad[0])
        raise FormatError(
            f"{what} is {float(values[k])!r}",
            path=path,
            line=int(lines[k]),
            expected="a finite number",
        )


def check_range(
    values: NDArray[np.float64],
    lines: NDArray[np.int_],
    path: str,
    what: str,
    lo: float,
    hi: float,
) -> None:
    """Refuse values outside ``[lo, hi]``, at the first offending line (FormatError)."""
    bad = np.flatnonzero((values < lo) | (values > hi))
    if bad.size:
        k = int(bad[0])
        rng = f"in [{lo:g}, {hi:g}]" if np.isfinite(hi) else f">= {lo:g}"
        raise FormatError(
            f"{what} value {values[k]:g} is out of range",
            path=path,
            line=int(lines[k]),
            expected=rng,
        )


def _columns(
    table: Table, hint: Sequence[str] | str | None, sidecar: tuple[str, str] | None = None
) -> tuple[list[Column], int | None, str | None]:
    """Column meanings from the hint or the header, the line to blame and a known vendor dialect."""
    first = int(table.lines[0])
    n = table.n_columns
    if hint is not None:
        try:
            names = parse_hint(hint)
        except InputError as err:
            raise InputError(err.message, path=table.path, expected=err.expected) from None
        if len(names) != n:
            raise FormatError(
                f"columns= hint names {len(names)} column(s) but the data rows have {n}",
                path=table.path,
                line=first,
                expected=f"{n} names in columns=",
            )
        return [Column(j, name, name, "") for j, name in enumerate(names)], first, None
    if table.header is None:
        raise FormatError(
            f"no header line names the {n} columns and the reader does not guess",
            path=table.path,
            line=first,
            expected=headerless_advice(n, table.meta, sidecar),
        )
    cols, dialect = classify_header(table.header)
    return cols, table.header_line, dialect


def _traces(cols: list[Column]) -> list[Trace]:
    traces: dict[str, Trace] = {}
    for c in cols:
        if c.meaning == "ignore" or c.meaning in FREQ_SCALE:
            continue
        traces.setdefault(c.trace.lower(), Trace(c.trace)).columns.append(c)
    return list(traces.values())


#: Most characters of trace labels an error lists (errors are one line).
_LIST_MAX_CHARS = 240


def _listing(traces: Sequence[Trace]) -> str:
    """Trace labels for a one-line message: each trace by its label (the name
    or column prefix ``channel=`` takes), not its columns; past
    :data:`_LIST_MAX_CHARS` the rest is counted."""
    labels = [t.label for t in traces]
    shown: list[str] = []
    for k, label in enumerate(labels):
        if sum(len(x) + 2 for x in shown) + len(label) > _LIST_MAX_CHARS:
            return ", ".join(shown) + f" and {len(labels) - k} more"
        shown.append(label)
    return ", ".join(shown)


def _trace_frequencies(freq: list[Column]) -> dict[str, Column] | None:
    """Frequency column of each trace when every one belongs to a distinct named trace."""
    names = [c.trace.lower() for c in freq]
    if all(names) and len(set(names)) == len(names):
        return dict(zip(names, freq))
    return None


def _pick(traces: list[Trace], channel: str | None, where: dict[str, Any]) -> Trace:
    """The one trace to read; errors list the candidates."""
    complete = [t for t in traces if t.complete()]
    if channel is not None:
        key = channel.strip().lower()
        hits = [t for t in traces if any(key in c.header.lower() for c in t.columns)]
        if len(hits) > 1:
            exact = [t for t in hits if t.name.lower() == key]
            hits = exact or [t for t in hits if t.complete()] or hits
        if not hits:
            names = _listing(traces) or "none"
            raise FormatError(
                f"no column matches channel={channel!r}",
                expected=f"a substring of a column name or a trace name; traces: {names}",
                **where,
            )
        if len(hits) > 1:
            raise FormatError(
                f"channel={channel!r} matches several traces: " + _listing(hits),
                expected="a channel= substring that picks one",
                **where,
            )
        chosen = hits[0]
        if not chosen.complete():
            raise _incomplete(chosen, where)
        return chosen
    if len(complete) == 1:
        return complete[0]
    if len(complete) > 1:
        raise FormatError(
            f"{len(complete)} traces qualify: " + _listing(complete),
            expected="channel= (CLI: --channel) naming one of them",
            **where,
        )
    responses = [t for t in traces if t.get(*_MAG, *_PHASE, "re", "im")]
    if not responses:
        raise FormatError(
            "no magnitude, phase, real or imaginary column in the header",
            expected="columns such as 'Magnitude (dB)' and 'Phase (deg)', or a columns= hint",
            **where,
        )
    # Split display traces (e.g. "Trace 1: Gain Magnitude (dB)", "Trace 2: Gain
    # Phase (°)"): when the whole file has exactly one magnitude column, one
    # phase column and no real/imaginary part, those two are the response.
    mags = [t for t in traces if t.get(*_MAG)]
    phases = [t for t in traces if t.get(*_PHASE)]
    if (
        len(mags) == 1
        and len(phases) == 1
        and len(mags[0].get(*_MAG)) == 1
        and len(phases[0].get(*_PHASE)) == 1
        and not any(t.get("re", "im") for t in traces)
    ):
        label = " + ".join(t.name for t in (mags[0], phases[0]) if t.name)
        return Trace(label, mags[0].columns + phases[0].columns)
    raise _incomplete(responses[0], where)


def _incomplete(t: Trace, where: dict[str, Any]) -> FormatError:
    mag, phase = t.get(*_MAG), t.get(*_PHASE)
    re_, im = t.get("re"), t.get("im")
    if mag and not phase:
        return FormatError(
            f"column {mag[0].header!r} has a magnitude but no phase column "
            "and there is no real/imaginary pair",
            expected="a phase column (deg or rad) or real and imaginary columns",
            **where,
        )
    if phase and not mag:
        return FormatError(
            f"column {phase[0].header!r} has a phase but no magnitude column",
            expected="a magnitude column (dB or linear) or real and imaginary columns",
            **where,
        )
    part = (re_ or im)[0].header if (re_ or im) else t.columns[0].header
    return FormatError(
        f"column {part!r} has no matching {'imaginary' if re_ else 'real'} part",
        expected="both real and imaginary columns, or magnitude and phase",
        **where,
    )


def _one(t: Trace, meanings: Sequence[str], where: dict[str, Any]) -> Column | None:
    got = t.get(*meanings)
    if len(got) > 1:
        raise FormatError(
            f"trace {t.label} has several {'/'.join(meanings)} columns: "
            + ", ".join(repr(c.header) for c in got),
            expected="one column per quantity; pass channel= or columns= to choose",
            **where,
        )
    return got[0] if got else None


def table_to_response(
    table: Table,
    *,
    columns: Sequence[str] | str | None,
    channel: str | None,
    name: str,
    sidecar: tuple[str, str] | None = None,
) -> FrequencyResponse:
    """Build the response from a parsed table.

    Parameters
    ----------
    table
        Parsed numbers and header.
    columns
        Optional hint (SPEC §7 names, one per column); overrides the header.
    channel
        Optional case-insensitive substring of a column name picking a trace.
    name
        Name of the returned response.
    sidecar
        ``(file name, text)`` of a parameter file beside a headerless export,
        used only to suggest the ``columns=`` hint (:mod:`stmid.io.suggest`).

    Returns
    -------
    FrequencyResponse
        ``h = re + j im`` or ``h = |h| exp(j phase)`` (wrapped or unwrapped phase
        give the same ``h``), with coherence/variance when a column holds them.
    """
    cols, blame, vendor = _columns(table, columns, sidecar)
    where: dict[str, Any] = {"path": table.path, "line": blame}
    freq, per_trace = _frequency_columns(cols, where)
    traces = _traces(cols)
    # With a columns= hint there is a single trace, so channel= has nothing to pick.
    trace = _pick(traces, channel if columns is None else None, where)
    read = _ColumnReader(table)
    f_col, f_hz = _frequency(table, freq, per_trace, trace, where)
    h, form, h_cols = _complex_response(cols, trace, where, read)
    variance, coherence, extra_cols, coherence_step = _extras(table, traces, trace, h, where, read)
    used = [f_col, *h_cols, *extra_cols]
    meta = dict(table.meta)
    if vendor is not None:
        meta["dialect"] = vendor
    meta.update(
        {
            "trace": trace.name,
            "form": form,
            "columns": tuple(c.header for c in used),
            "header_line": table.header_line,
            "first_data_line": int(table.lines[0]),
        }
    )
    if coherence_step is not None:
        meta["coherence_step"] = coherence_step
    return FrequencyResponse(f_hz, h, variance, coherence, name=name, meta=meta)


@dataclass(frozen=True)
class _ColumnReader:
    """A column of the table's numbers, checked finite (errors name the line)."""

    table: Table

    def __call__(self, c: Column) -> NDArray[np.float64]:
        x = self.table.values[:, c.index]
        check_finite(x, self.table.lines, self.table.path, f"{c.header!r} (column {c.index + 1})")
        return x


def _frequency_columns(cols: list[Column], where: dict[str, Any]) -> tuple[list[Column], dict[str, Column] | None]:
    """The frequency columns: one shared, or one per trace (``per_trace``, by
    lower-case trace name) in wide multi-trace files."""
    freq = [c for c in cols if c.meaning in FREQ_SCALE]
    if not freq:
        raise FormatError(
            "no frequency column among " + ", ".join(repr(c.header) for c in cols),
            expected="a column such as 'Frequency (Hz)', 'Freq [kHz]', 'Frequenz (MHz)' "
            "or a columns= hint with freq_hz",
            **where,
        )
    per_trace = _trace_frequencies(freq) if len(freq) > 1 else None
    if len(freq) > 1 and per_trace is None:
        raise FormatError(
            "several frequency columns: " + ", ".join(repr(c.header) for c in freq),
            expected="one frequency column; pass columns= to choose",
            **where,
        )
    return freq, per_trace


def _frequency(
    table: Table, freq: list[Column], per_trace: dict[str, Column] | None, trace: Any, where: dict[str, Any]
) -> tuple[Column, NDArray[np.float64]]:
    """The trace's frequency column and its values in Hz."""
    f_col = freq[0]
    if per_trace is not None:
        # Wide multi-trace files (Asylum tune): each trace has its own frequency column.
        if trace.name.lower() not in per_trace:
            raise FormatError(
                f"trace {trace.label} has no frequency column of its own",
                expected="one frequency column per trace, e.g. '<trace>Freq_Towd'",
                **where,
            )
        f_col = per_trace[trace.name.lower()]
    f_raw = table.values[:, f_col.index]
    check_finite(f_raw, table.lines, table.path, f"frequency in column {f_col.index + 1}")
    f_hz = f_raw * FREQ_SCALE[f_col.meaning]
    check_frequencies(f_hz, table.lines, table.path)
    return f_col, f_hz


def _complex_response(
    cols: list[Column], trace: Any, where: dict[str, Any], read: _ColumnReader
) -> tuple[NDArray[np.complex128], str, list[Column]]:
    """``h`` of the trace (re/im, or magnitude and phase), the form's name and
    the columns used."""
    lines, path = read.table.lines, read.table.path
    re_c, im_c = _one(trace, ["re"], where), _one(trace, ["im"], where)
    if re_c is not None and im_c is not None:
        return complex_from_parts(read(re_c), read(im_c)), "re/im", [re_c, im_c]
    mag_c, ph_c = _one(trace, _MAG, where), _one(trace, _PHASE, where)
    if mag_c is None or ph_c is None:  # pragma: no cover - _pick returns complete traces
        raise _incomplete(trace, where)
    if ph_c.meaning == "phase":
        fix = hint_for(cols)
        raise FormatError(
            f"phase column {ph_c.header!r} does not state its unit",
            expected="'(deg)', '(°)', '(*)' or '(rad)' in the header, or a hint naming the unit: "
            f"columns={fix!r} (CLI: --columns {' '.join(fix)}), or phase_rad",
            **where,
        )
    mag = read(mag_c)
    if mag_c.meaning == "mag_db":
        with np.errstate(over="ignore"):
            mag = mag_from_db(mag)
        check_finite(mag, lines, path, f"10**({mag_c.header!r}/20)")
    else:
        check_range(mag, lines, path, f"magnitude {mag_c.header!r} (column {mag_c.index + 1})", 0.0, np.inf)
    ph = read(ph_c)
    ph_rad = rad_from_deg(ph) if ph_c.meaning == "phase_deg" else ph
    return mag * np.exp(1j * ph_rad), f"{mag_c.meaning}/{ph_c.meaning}", [mag_c, ph_c]


def _extras(
    table: Table, traces: list[Any], trace: Any, h: NDArray[np.complex128], where: dict[str, Any], read: _ColumnReader
) -> tuple[NDArray[np.float64] | None, NDArray[np.float64] | None, list[Column], float | None]:
    """Variance and coherence of the trace, else of an unnamed shared trace
    (a variance from standard-deviation columns when none is given), the
    columns used and the coherence's printed step."""
    lines, path = table.lines, table.path
    shared = next((t for t in traces if t.name == "" and t is not trace), None)

    def find(meaning: str) -> Column | None:
        c = _one(trace, [meaning], where)
        return _one(shared, [meaning], where) if c is None and shared is not None else c

    extras: dict[str, NDArray[np.float64] | None] = {}
    used: list[Column] = []
    coherence_step: float | None = None
    for meaning in _EXTRA:
        c = find(meaning)
        if c is None:
            extras[meaning] = None
            continue
        x = read(c)
        hi = 1.0 if meaning == "coherence" else np.inf
        check_range(x, lines, path, f"{meaning} {c.header!r} (column {c.index + 1})", 0.0, hi)
        extras[meaning] = x
        used.append(c)
        if meaning == "coherence" and (step := table.printed_step(c.index)) is not None:
            coherence_step = step
    if extras["variance"] is None:
        stds: dict[str, NDArray[np.float64]] = {}
        for meaning in _STD:
            c = find(meaning)
            if c is not None:
                stds[meaning] = read(c)
                check_range(stds[meaning], lines, path, f"{meaning} {c.header!r} (column {c.index + 1})", 0.0, np.inf)
                used.append(c)
        extras["variance"] = variance_from_std(h, stds)
    return extras["variance"], extras["coherence"], used, coherence_step
