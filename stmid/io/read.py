"""``read_frf`` / ``write_frf``: any supported export in, stmid FRF CSV out.

Dispatch, by content and suffix (never by file name):

1. suffix ``.sNp`` (any case) or ``.ts``: Touchstone (:mod:`stmid.io.touchstone`);
2. first line ``# stmid-frf 1``: stmid's own CSV (:mod:`stmid.io.frfcsv`);
3. a tab header and a ``[DATA]`` line: a Nanonis frequency sweep
   (:mod:`stmid.io.nanonis`, :mod:`stmid.io.nanonis_frf`);
4. anything else: delimited text (:mod:`stmid.io.text`), column meanings from
   the header (:mod:`stmid.io.columns`) or from ``columns=``.

See docs/formats.md for the dialects read and the error each bad input gives.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from ..errors import FormatError, StmidError
from ..frd import FrequencyResponse
from .atomic import atomic_write_text
from .files import as_path
from .frfcsv import format_frfcsv, is_frfcsv, parse_frfcsv
from .limits import check_points
from .nanonis import is_nanonis, parse_nanonis
from .nanonis_frf import nanonis_response
from .phase import apply_phase_convention, check_phase_convention
from .table import table_to_response
from .text import parse_table, read_text
from .touchstone import parse_touchstone, touchstone_ports

__all__ = ["read_frf", "write_frf"]


def read_frf(
    path: str | os.PathLike[str],
    *,
    columns: Sequence[str] | str | None = None,
    channel: str | None = None,
    phase_sign: int = 1,
    phase_offset_deg: float = 0.0,
) -> FrequencyResponse:
    """Read a frequency-response export into a :class:`FrequencyResponse`.

    Parameters
    ----------
    path
        Analyzer export (delimited text with or without header, Touchstone
        ``.sNp``), a Nanonis lock-in/PLL frequency sweep ``.dat`` or an stmid FRF CSV.
    columns
        Meaning of each column, SPEC §7 names (``freq_hz``, ``freq_khz``,
        ``mag_db``, ``mag_lin``, ``phase_deg``, ``phase_rad``, ``re``, ``im``,
        ``coherence``, ``ignore``; also ``freq_mhz``, ``freq_rad_s``, ``variance``), one per
        column; a comma-separated string is accepted. Required for headerless
        files; overrides a header (``channel`` is then not used). Not for
        Touchstone or stmid CSV files.
    channel
        Case-insensitive substring of a column name choosing one trace when
        several have a complete response (e.g. ``"Channel B"``, ``"Math"``);
        for Touchstone the parameter, e.g. ``"S21"`` (default S11 for 1-port,
        S21 for 2-port files); for a Nanonis sweep the demodulator (``"LI Demod 2"``).
    phase_sign, phase_offset_deg
        The file's phase convention: the phase used is ``phase_sign * phase +
        phase_offset_deg`` (:mod:`stmid.io.phase`; e.g. ``phase_sign=-1`` for an
        Asylum AFM tune, whose phase rises through the resonance). A lightly
        damped peak whose phase still rises gives a ``PhaseConventionWarning``.

    Returns
    -------
    FrequencyResponse
        ``f_hz`` in Hz (strictly increasing), complex ``h``, ``variance`` and
        ``coherence`` when the file has them, ``name`` = file stem, ``meta``
        with ``source``, ``format`` and dialect details.

    Raises
    ------
    FormatError
        The file cannot be read as a frequency response; the message names
        the file, the 1-based line and what was expected.
    InputError
        Missing file or an invalid ``columns=`` hint.
    """
    fr = _read(as_path(path, "frequency-response"), columns, channel)
    fr = apply_phase_convention(fr, phase_sign=phase_sign, phase_offset_deg=phase_offset_deg)
    if fr.meta.get("format") != "stmid-frf":  # stmid's own files hold what stmid used
        check_phase_convention(fr)
    return fr


def _read(p: Path, columns: Sequence[str] | str | None, channel: str | None) -> FrequencyResponse:
    """The response as the file writes it (dispatch of the module docstring)."""
    text = read_text(p)
    name = p.stem
    ports = touchstone_ports(p)
    if ports is not None:
        if columns is not None:
            raise FormatError(
                "columns= does not apply to a Touchstone file", path=p, line=1,
                expected="channel= such as 'S21' to pick the parameter",
            )
        fr = parse_touchstone(text, path=p, n_ports=ports, channel=channel, name=name)
        check_points(len(fr), p)
        return fr
    if is_frfcsv(text):
        if columns is not None or channel is not None:
            raise FormatError(
                "columns=/channel= do not apply to an stmid FRF CSV", path=p, line=1,
                expected="no read hints for this file",
            )
        return parse_frfcsv(text, path=p)
    if is_nanonis(text):
        if columns is not None:
            raise FormatError(
                "columns= does not apply to a Nanonis .dat (its column names carry their units)",
                path=p, line=1, expected="channel= naming the demodulator, e.g. 'LI Demod 1'",
            )
        return nanonis_response(parse_nanonis(text, path=p), channel=channel, name=name)
    table = parse_table(text, path=p)
    sidecar = _sidecar(p) if table.header is None and columns is None else None
    return table_to_response(table, columns=columns, channel=channel, name=name, sidecar=sidecar)


def _sidecar(p: Path) -> tuple[str, str] | None:
    """``(name, text)`` of a ``<stem>.par`` beside ``p`` (SR785 / 4395A dumps), if readable."""
    par = p.with_suffix(".par")
    if par == p or not par.is_file():
        return None
    try:
        return par.name, read_text(par)
    except StmidError:
        return None


def write_frf(fr: FrequencyResponse, path: str | os.PathLike[str]) -> Path:
    """Write ``fr`` as stmid FRF CSV, atomically (whole or not at all).

    Returns
    -------
    Path
        The written file. :func:`read_frf` reads it back bit for bit.
    """
    target = Path(path)
    atomic_write_text(target, format_frfcsv(fr))
    return target
