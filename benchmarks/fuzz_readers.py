"""Mutation fuzzing of read_frf, load_campaign and the model reader, with a time budget.

Builds the fixed-seed corpus of ``tests/_fuzz.py`` (mutants of the real exports in
``tests/data/real/``, of an stmid FRF CSV, of the test campaigns and of the
reference models), runs every case in a worker process with a per-case time
limit (a case that does not finish is a hang: the worker is stopped and a new
one started) and prints, per reader, the counts:
tried / clean error / accepted, sane / defects, then the distinct defects.

Usage::

    python benchmarks/fuzz_readers.py [--seed 1] [--frf 2000] [--campaign 300] [--model 500]
                                      [--budget-s 600] [--case-timeout-s 10]
"""

from __future__ import annotations

import argparse
import collections
import multiprocessing as mp
import re
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

import _fuzz  # noqa: E402

_CASES: list[_fuzz.Case] = []


def _worker(conn) -> None:  # runs in a forked child that inherited _CASES
    import warnings

    warnings.simplefilter("ignore")
    with tempfile.TemporaryDirectory(prefix="stmid-fuzz-") as tmp:
        while True:
            i = conn.recv()
            if i is None:
                return
            folder = Path(tmp) / str(i)
            folder.mkdir()
            t0 = time.process_time()
            verdict = _CASES[i].run(folder)
            conn.send((verdict, time.process_time() - t0))


class _Pool:
    """One worker process, restarted after a hang."""

    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self._start()

    def _start(self) -> None:
        self.conn, child = self.ctx.Pipe()
        self.proc = self.ctx.Process(target=_worker, args=(child,), daemon=True)
        self.proc.start()

    def run(self, i: int, timeout_s: float) -> tuple[str, float]:
        self.conn.send(i)
        if self.conn.poll(timeout_s):
            try:
                return self.conn.recv()
            except EOFError:
                pass
        else:
            self.proc.kill()  # our own worker, by its handle
            self.proc.join()
            self._start()
            return f"defect: hang (> {timeout_s:g} s)", timeout_s
        self.proc.join()
        self._start()
        return "defect: worker died", 0.0

    def close(self) -> None:
        self.conn.send(None)
        self.proc.join(5)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--frf", type=int, default=2000, help="read_frf mutants")
    ap.add_argument("--campaign", type=int, default=300, help="campaign mutants")
    ap.add_argument("--model", type=int, default=500, help="model.json mutants")
    ap.add_argument("--budget-s", type=float, default=600.0, help="stop starting cases after this (s)")
    ap.add_argument("--case-timeout-s", type=float, default=10.0, help="a case running longer is a hang")
    ap.add_argument("--show", type=int, default=3, help="example labels per distinct defect")
    args = ap.parse_args()

    _CASES.extend(_fuzz.corpus(args.seed, args.frf, args.campaign, args.model))
    pool = _Pool(mp.get_context("fork"))
    counts: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    defects: dict[str, list[str]] = collections.defaultdict(list)
    cpu_s = 0.0
    t_start = time.monotonic()
    for i, case in enumerate(_CASES):
        if time.monotonic() - t_start > args.budget_s:
            print(f"budget of {args.budget_s:g} s reached after {i} of {len(_CASES)} cases")
            break
        verdict, cpu = pool.run(i, args.case_timeout_s)
        cpu_s += cpu
        c = counts[case.target]
        c["tried"] += 1
        if verdict in ("error", "sane"):
            c[verdict] += 1
        else:
            c["defect"] += 1
            kind = re.sub(r"\d+", "N", verdict.removeprefix("defect: "))[:90]  # group by kind, not position
            defects[f"{case.target}: {kind}"].append(case.label)
    pool.close()

    print(f"\nseed {args.seed}; worker CPU {cpu_s:.1f} s (hangs counted at their timeout)")
    print("| reader | tried | clean error | accepted, sane | defects |")
    print("|---|---|---|---|---|")
    for target in ("frf", "campaign", "model"):
        c = counts[target]
        print(f"| {target} | {c['tried']} | {c['error']} | {c['sane']} | {c['defect']} |")
    if defects:
        print("\ndefects:")
        for what, labels in sorted(defects.items(), key=lambda kv: -len(kv[1])):
            print(f"  {len(labels):4d}  {what}   e.g. {', '.join(labels[: args.show])}")


if __name__ == "__main__":
    main()
