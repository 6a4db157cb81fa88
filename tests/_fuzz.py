"""Mutation fuzzing of stmid's readers: seed files, mutators and the verdict on one case.

Shared by ``tests/test_fuzz_readers.py`` (a few hundred mutants, fixed seed) and
``benchmarks/fuzz_readers.py`` (thousands, with a time budget). Seeds are the
real third-party exports in ``tests/data/real/`` (MANIFEST.md there), an stmid
FRF CSV written from one of them, the test campaigns in ``tests/data/campaigns/``
and the reference scanner models (SPEC §3). Each mutant is classified as

* ``error``: an :class:`~stmid.errors.StmidError` with a message of at most
  :data:`MAX_MESSAGE` characters (the CLI's one clean line, exit 2);
* ``sane``: a result that passes the independent checks below;
* ``defect``: any other exception, an absurd result, or an overlong message.

The sanity checks do not reuse stmid's validation: they restate the contract
(SPEC §7, docs/formats.md) with plain numpy.
"""

from __future__ import annotations

import codecs
import json
import math
import random
import re
import shutil
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REAL = HERE / "data" / "real"
CAMPAIGNS = HERE / "data" / "campaigns"

#: Longest error message accepted as one clean line (a message quotes at most
#: ~200 characters of a file line, io/limits.py; paths add the rest).
MAX_MESSAGE = 600

#: Real exports and the read_frf keywords they need (tests/test_io_read.py).
REAL_FILES: dict[str, dict[str, object]] = {
    "bode100_lc_filter_gain.csv": {},
    "waveforms_ad2_converter_openloop.csv": {},
    "mokugo_fra_47R_100R_shunt.csv": {"channel": "Math"},
    "sr785_ligo40m_cm_servo_olg.dat": {"columns": ["freq_hz", "mag_db", "phase_deg"]},
    "keysight_n5242a_resonator_36mm.s2p": {},
    "speakerbench_L16RNX_0g_impedance.zma": {"columns": "freq_hz,mag_lin,phase_deg"},
}

# Physical ranges a model file may hold (io/modelfile.py), restated here independently.
_F_RANGE_HZ = (1e-6, 1e12)
_GAIN_RANGE = (1e-12, 1e12)
_DAMPING_RANGE = (-1.0, 10.0)
_MAX_PAIRS = 50

_NUM = re.compile(rb"[+-]?\d+(?:\.\d*)?(?:[eE][+-]?\d+)?")


@dataclass(frozen=True)
class Case:
    """One mutant: what is read, how it was made, and how to run it."""

    target: str  # "frf", "campaign" or "model"
    label: str  # seed and mutator, for reports
    run: Callable[[Path], str]  # writes the mutant under the folder, reads it, returns the verdict


# ----------------------------------------------------------------- byte mutators
def _lines(data: bytes) -> list[bytes]:
    return data.splitlines(keepends=True)


def _data_rows(lines: list[bytes]) -> list[int]:
    """Indices of lines that start with a digit or sign (rows of numbers)."""
    return [i for i, x in enumerate(lines) if re.match(rb"\s*[+\-.]?\d", x)]


def m_truncate(rng: random.Random, data: bytes) -> bytes:
    return data[: rng.randrange(0, max(1, len(data)))]


def m_flip(rng: random.Random, data: bytes) -> bytes:
    b = bytearray(data)
    for _ in range(rng.randint(1, 6)):
        if b:
            b[rng.randrange(len(b))] = rng.randrange(256)
    return bytes(b)


def m_bom(rng: random.Random, data: bytes) -> bytes:
    bom = rng.choice([codecs.BOM_UTF8, codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE, codecs.BOM_UTF8 * 2])
    return bom + data


def m_utf16_truncated(rng: random.Random, data: bytes) -> bytes:
    enc = rng.choice(["utf-16", "utf-16-le", "utf-16-be"])
    bom = {"utf-16": b"", "utf-16-le": codecs.BOM_UTF16_LE, "utf-16-be": codecs.BOM_UTF16_BE}[enc]
    raw = bom + data.decode("latin-1").encode(enc)
    cut = rng.randrange(2, max(3, len(raw)))
    return raw[: cut | 1]  # an odd length cannot be UTF-16


def m_line_ends(rng: random.Random, data: bytes) -> bytes:
    out = []
    for x in _lines(data):
        if x.endswith(b"\n") and rng.random() < 0.3:
            x = x.rstrip(b"\r\n") + rng.choice([b"\r\n", b"\r", b"\n\n", b"\r\r\n"])
        out.append(x)
    return b"".join(out)


def m_nonfinite(rng: random.Random, data: bytes) -> bytes:
    nums = list(_NUM.finditer(data))
    if not nums:
        return data
    m = rng.choice(nums[len(nums) // 4:] or nums)
    word = rng.choice([b"nan", b"inf", b"-inf", b"1e308", b"-1e308", b"1e-320", b"0", b"-0", b"1e999"])
    return data[: m.start()] + word + data[m.end():]


def m_swap_columns(rng: random.Random, data: bytes) -> bytes:
    lines = _lines(data)
    sep = b"," if data.count(b",") > data.count(b"\t") else (b"\t" if b"\t" in data else b" ")
    i, j = rng.sample(range(3), 2)
    out = []
    for x in lines:
        body = x.rstrip(b"\r\n")
        cells = body.split(sep)
        if len(cells) > max(i, j):
            cells[i], cells[j] = cells[j], cells[i]
        out.append(sep.join(cells) + x[len(body):])
    return b"".join(out)


def m_frequencies(rng: random.Random, data: bytes) -> bytes:
    """A duplicated row, a reversed block, a zero or a negative first cell."""
    lines = _lines(data)
    rows = _data_rows(lines)
    if len(rows) < 3:
        return data
    k = rng.choice(rows)
    what = rng.randrange(4)
    if what == 0:
        lines.insert(k, lines[k])
    elif what == 1:
        a, b = sorted(rng.sample(rows, 2))
        lines[a:b + 1] = lines[a:b + 1][::-1]
    else:
        m = re.match(rb"(\s*)([^\s,;]+)", lines[k])
        if m:
            word = b"0" if what == 2 else b"-" + m.group(2).lstrip(b"+-")
            lines[k] = lines[k][: m.start(2)] + word + lines[k][m.end(2):]
    return b"".join(lines)


def m_few_rows(rng: random.Random, data: bytes) -> bytes:
    lines, rows = _lines(data), _data_rows(_lines(data))
    if not rows:
        return data
    keep = rng.randint(0, 1)
    return b"".join(lines[: rows[0] + keep])


def m_blank_run(rng: random.Random, data: bytes) -> bytes:
    """A long run of blanks (or tabs) inside one line: the regex-backtracking probe."""
    lines = _lines(data)
    k = rng.randrange(len(lines)) if lines else 0
    run = rng.choice([b" ", b"\t", b" :"]) * rng.choice([4096, 32768])
    if not lines:
        return run
    x = lines[k]
    pos = rng.randrange(len(x) + 1)
    lines[k] = x[:pos] + run + x[pos:]
    return b"".join(lines)


def m_long_line(rng: random.Random, data: bytes) -> bytes:
    lines = _lines(data)
    k = rng.randrange(len(lines) + 1)
    filler = rng.choice([b"x", b"1", b"1,", b"(", b"a b "]) * rng.choice([300_000, 1_100_000])
    lines.insert(k, filler + b"\n")
    return b"".join(lines)


def m_first_cell_typo(rng: random.Random, data: bytes) -> bytes:
    lines, rows = _lines(data), _data_rows(_lines(data))
    if not rows:
        return data
    k = rows[0] if rng.random() < 0.7 else rng.choice(rows)
    x = lines[k]
    m = re.match(rb"\s*[+-]?[\d.]+(?:[eE][+-]?\d+)?", x)
    if m:
        typo = rng.choice([b"O1", b"\xef\xbb\xbf", b"l", b"x"])
        cut = max(m.end() - 1, 1)
        lines[k] = x[:cut] + typo + x[cut:]
    return b"".join(lines)


def m_drop_or_junk_line(rng: random.Random, data: bytes) -> bytes:
    lines = _lines(data)
    if not lines:
        return data
    k = rng.randrange(len(lines))
    if rng.random() < 0.5:
        del lines[k]
    else:
        lines.insert(k, rng.choice([b"garbage line\n", b",,,\n", b"1;2;3\n", b"\t\n", b"# c\n", b"1e5 2 3 4 5 6\n"]))
    return b"".join(lines)


def m_empty(rng: random.Random, data: bytes) -> bytes:
    return rng.choice([b"", b"\n", b"   \r\n", codecs.BOM_UTF8, codecs.BOM_UTF16_LE])


BYTE_MUTATORS: tuple[Callable[[random.Random, bytes], bytes], ...] = (
    m_truncate, m_flip, m_bom, m_utf16_truncated, m_line_ends, m_nonfinite, m_swap_columns,
    m_frequencies, m_few_rows, m_blank_run, m_long_line, m_first_cell_typo, m_drop_or_junk_line, m_empty,
)


def m_deep_json_header(rng: random.Random, data: bytes) -> bytes:
    """stmid FRF CSV only: a deeply nested or huge JSON ``# meta:`` line."""
    lines = _lines(data)
    depth = rng.choice([2000, 100_000])
    if rng.random() < 0.5:
        meta = b"[" * depth + b"]" * depth
    elif rng.random() < 0.5:
        meta = b'{"a":' * depth + b"1" + b"}" * depth
    else:
        meta = b'{"x": "' + b"y" * 2_000_000 + b'"}'
    for i, x in enumerate(lines):
        if x.startswith(b"# meta:"):
            lines[i] = b"# meta: " + meta + b"\n"
    return b"".join(lines)


def m_meta_values(rng: random.Random, data: bytes) -> bytes:
    """stmid FRF CSV only: a hostile value for a meta key stmid uses (``coherence_step``)."""
    value = rng.choice([b'"abc"', b"[0.001]", b"true", b"0", b"-1", b"2.5", b"NaN", b"1e-400", b"{}", b"null"])
    lines = _lines(data)
    for i, x in enumerate(lines):
        if x.startswith(b"# meta:"):
            lines[i] = b'# meta: {"coherence_step": ' + value + b"}\n"
    return b"".join(lines)


# ------------------------------------------------------------------- verdicts
def _classify(call: Callable[[], object], sane: Callable[[object], str | None]) -> str:
    from stmid.errors import StmidError

    try:
        result = call()
    except StmidError as exc:
        text = str(exc)
        if len(text) > MAX_MESSAGE or "\n" in text:
            return f"defect: overlong or multi-line message ({len(text)} chars)"
        return "error"
    except Exception as exc:  # noqa: BLE001 - every other exception is the defect we count
        return f"defect: {type(exc).__name__}: {str(exc)[:120]}"
    why = sane(result)
    return "sane" if why is None else f"defect: {why}"


def frf_insanity(fr: object) -> str | None:
    """Why a read FrequencyResponse is absurd, or None (contract of SPEC §7)."""
    f = np.asarray(fr.f_hz)
    h = np.asarray(fr.h)
    if f.ndim != 1 or f.size < 1 or h.shape != f.shape:
        return "bad shapes"
    if not (np.all(np.isfinite(f)) and np.all(f > 0)):
        return "non-finite or non-positive frequency"
    if f.size > 1 and not np.all(np.diff(f) > 0):
        return "frequencies not strictly increasing"
    if not np.all(np.isfinite(h)):
        return "non-finite response"
    for name, hi in (("variance", math.inf), ("coherence", 1.0)):
        v = getattr(fr, name)
        if v is not None:
            v = np.asarray(v)
            if v.shape != f.shape or not np.all(np.isfinite(v)) or np.any(v < 0) or np.any(v > hi):
                return f"bad {name}"
    return None


def model_insanity(m: object) -> str | None:
    """Why a read ResonantModel is outside the physical ranges, or None."""
    c = abs(m.dc_gain)
    if not (_GAIN_RANGE[0] <= c <= _GAIN_RANGE[1]):
        return f"DC gain {m.dc_gain!r} outside {_GAIN_RANGE}"
    if not (math.isfinite(m.delay_s) and 0 <= m.delay_s <= 1.0):
        return f"delay {m.delay_s!r}"
    pairs = list(m.pole_pairs) + list(m.zero_pairs)
    if len(m.pole_pairs) > _MAX_PAIRS or len(m.zero_pairs) > _MAX_PAIRS:
        return "too many pairs"
    freqs = [abs(v) for v in (*m.real_poles_hz, *m.real_zeros_hz)] + [p.hz for p in pairs]
    if any(not (_F_RANGE_HZ[0] <= v <= _F_RANGE_HZ[1]) for v in freqs):
        return "frequency outside the physical range"
    if any(not (_DAMPING_RANGE[0] <= p.damping <= _DAMPING_RANGE[1]) for p in pairs):
        return "damping outside the physical range"
    with np.errstate(all="ignore"):
        h = m.evaluate_s(2j * np.pi * np.logspace(0, 5, 64))
    if not np.all(np.isfinite(h)):
        return "non-finite response on 1 Hz-100 kHz"
    return None


def campaign_insanity(parts: object) -> str | None:
    plant, ctl = parts
    for fr in (plant.g, plant.g1, plant.g2, ctl.k1, ctl.k2):
        why = frf_insanity(fr)
        if why is not None:
            return f"{fr.name}: {why}"
    return None


# -------------------------------------------------------------------- corpora
def _frf_case(name: str, data: bytes, kwargs: dict[str, object], label: str, suffix: str) -> Case:
    def run(folder: Path) -> str:
        from stmid.io.read import read_frf

        p = folder / f"mutant{suffix}"
        p.write_bytes(data)
        return _classify(lambda: read_frf(p, **kwargs), frf_insanity)

    return Case("frf", f"{name}/{label}", run)


def _stmid_csv_seed() -> bytes:
    from stmid.io.frfcsv import format_frfcsv
    from stmid.io.read import read_frf

    fr = read_frf(REAL / "sr785_ligo40m_cm_servo_olg.dat", columns=["freq_hz", "mag_db", "phase_deg"])
    fr = fr.with_(variance=np.full(len(fr), 1e-4), coherence=np.full(len(fr), 0.99))
    return format_frfcsv(fr).encode("utf-8")


def frf_cases(rng: random.Random, n: int) -> Iterator[Case]:
    """``n`` mutants of the real exports and of an stmid FRF CSV."""
    seeds = [(name, (REAL / name).read_bytes(), kw, Path(name).suffix) for name, kw in REAL_FILES.items()]
    seeds.append(("stmid.csv", _stmid_csv_seed(), {}, ".csv"))
    for _ in range(n):
        name, data, kw, suffix = rng.choice(seeds)
        mutators = BYTE_MUTATORS + ((m_deep_json_header, m_meta_values) * 2 if name == "stmid.csv" else ())
        mut = rng.choice(mutators)
        yield _frf_case(name, mut(rng, data), kw, mut.__name__, suffix)


# Hostile TOML values: huge integers, tables as scalars and arrays, strings for numbers.
_TOML_VALUES = (
    "1" + "0" * 400, "-1" + "0" * 400, "1e308", "1e-300", "5e-324", "0", "-1", "0.0", "nan", "inf", "-inf",
    "true", '"50000"', "[1, 2]", "[]", "{}", '"r2y.csv"', "{a = 1}", "[[1]]", "9223372036854775807",
    "1.5", '""', '"../../../etc/passwd"', '["a", 2]',
)
_TOML_KEYS = (
    "fs_hz", "[files] r2y", "[files] u2w", "[zoh]", "[zoh] enabled", "[zoh] extra_delay_samples",
    "[controller]", "[controller] ki", "[controller] wc_rad_s", "[controller] integrator",
    "[experiment]", "[experiment] averages", "[experiment] noise", "[experiment] simulated_time_s",
    "[format]", "[format] columns", "[format] channel", "[files]",
)


def _toml_mutant(rng: random.Random, text: str) -> tuple[str, str]:
    """Set one key (or a whole table) of a campaign.toml to a hostile value."""
    key = rng.choice(_TOML_KEYS)
    value = rng.choice(_TOML_VALUES)
    lines = text.splitlines()
    if key.startswith("[") and " " not in key:
        name = key.strip("[]")
        # a table given as a scalar or array: drop the table, write "name = value" on top
        out, skip = [], False
        for x in lines:
            if x.strip().startswith("["):
                skip = x.strip() == key
            if not skip:
                out.append(x)
        return f"{name} = {value}\n" + "\n".join(out) + "\n", f"{key}={value[:12]}"
    table, _, k = key.rpartition(" ")
    out, current, done = [], "", False
    for x in lines:
        s = x.strip()
        if s.startswith("["):
            if current == table and not done:
                out.append(f"{k} = {value}")
                done = True
            current = s
        if current == table and re.match(rf"{re.escape(k)}\s*=", s):
            out.append(f"{k} = {value}")
            done = True
            continue
        out.append(x)
    if not done:
        if not table:
            out.insert(0, f"{k} = {value}")
        else:
            out += [table, f"{k} = {value}"] if table not in (x.strip() for x in lines) else [f"{k} = {value}"]
    return "\n".join(out) + "\n", f"{key}={value[:12]}"


def campaign_cases(rng: random.Random, n: int) -> Iterator[Case]:
    """``n`` mutants of the test campaigns: manifest values, one FRF file, identical files."""
    dirs = sorted(p for p in CAMPAIGNS.iterdir() if (p / "campaign.toml").is_file())
    for _ in range(n):
        src = rng.choice(dirs)
        kind = rng.random()
        if kind < 0.6:
            text, label = _toml_mutant(rng, (src / "campaign.toml").read_text(encoding="utf-8"))
            edit = ("toml", text, None)
        elif kind < 0.85:
            files = sorted(p.name for p in src.iterdir() if p.name != "campaign.toml")
            victim = rng.choice(files)
            mut = rng.choice(BYTE_MUTATORS)
            edit = ("file", victim, mut(rng, (src / victim).read_bytes()))
            label = f"{victim}/{mut.__name__}"
        else:
            files = sorted(p.name for p in src.iterdir() if p.name != "campaign.toml")
            edit = ("same", rng.choice(files), None)
            label = f"all four = {edit[1]}"
        yield _campaign_case(src, edit, f"{src.name}/{label}")


def _campaign_case(src: Path, edit: tuple, label: str) -> Case:
    def run(folder: Path) -> str:
        from stmid.io.campaign import load_campaign

        d = folder / "camp"
        shutil.copytree(src, d)
        what, a, b = edit
        if what == "toml":
            (d / "campaign.toml").write_text(a, encoding="utf-8")
        elif what == "file":
            (d / a).write_bytes(b)
        else:
            for p in d.iterdir():
                if p.name != "campaign.toml":
                    shutil.copyfile(d / a, p) if p.name != a else None

        def call() -> object:
            camp = load_campaign(d)
            return camp.plant(), camp.controller()

        return _classify(call, campaign_insanity)

    return Case("campaign", label, run)


_JSON_VALUES = (
    1e300, -1e300, 1e-300, 5e-324, 0.0, -0.0, True, False, None, "213", [], {}, [1.0, 2.0], 1e12, 1e13,
    float("nan"), float("inf"), 10**400, -5.0, 11.0, 2.0, 0.5, "x" * 50,
)


def _model_seeds() -> list[tuple[str, dict]]:
    from stmid.reference import SCANNERS, scanner

    return [(name, scanner(name).to_dict()) for name in sorted(SCANNERS)]


def _json_paths(d: object, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(d, dict):
        for k, v in d.items():
            out += _json_paths(v, (*prefix, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out += _json_paths(v, (*prefix, i))
    return out


def _set(d: object, path: tuple, value: object) -> object:
    if not path:
        return value
    d[path[0]] = _set(d[path[0]], path[1:], value)
    return d


def _model_mutant(rng: random.Random, seed: dict) -> tuple[bytes, str]:
    d = json.loads(json.dumps(seed))
    kind = rng.random()
    if kind < 0.6:
        path = rng.choice(_json_paths(d)[1:])
        value = rng.choice(_JSON_VALUES)
        d = _set(d, path, value)
        label = f"{'/'.join(map(str, path))}={str(value)[:12]}"
        return json.dumps(d).encode(), label
    if kind < 0.7:
        n = rng.choice([51, 200, 5000])
        d["pole_pairs"] = [{"hz": 100.0 + i, "damping": 0.01} for i in range(n)]
        return json.dumps(d).encode(), f"{n} pole pairs"
    if kind < 0.8:
        depth = rng.choice([500, 5000, 100_000])
        return (b'{"stmid_model": 1, "x": ' + b"[" * depth + b"]" * depth + b"}"), f"nested {depth}"
    mut = rng.choice(BYTE_MUTATORS)
    return mut(rng, json.dumps(d, indent=2).encode()), mut.__name__


def model_cases(rng: random.Random, n: int) -> Iterator[Case]:
    """``n`` mutants of the reference models' model.json."""
    seeds = _model_seeds()
    for _ in range(n):
        name, seed = rng.choice(seeds)
        data, label = _model_mutant(rng, seed)
        yield _model_case(data, f"{name}/{label}")


def _model_case(data: bytes, label: str) -> Case:
    def run(folder: Path) -> str:
        from stmid.io.modelfile import read_model

        p = folder / "model.json"
        p.write_bytes(data)
        return _classify(lambda: read_model(p), model_insanity)

    return Case("model", label, run)


def corpus(seed: int, n_frf: int, n_campaign: int, n_model: int) -> list[Case]:
    """The fixed-seed corpus: the same cases for the same arguments."""
    rng = random.Random(seed)
    return [*frf_cases(rng, n_frf), *campaign_cases(rng, n_campaign), *model_cases(rng, n_model)]
