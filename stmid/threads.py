"""One BLAS thread for stmid's small linear algebra.

stmid's matrices are small (a plant fit's Jacobian is about 800 x 14). A
multi-threaded OpenBLAS spends far more time waking and spinning its threads
than computing on them: an 802 x 14 SVD took 11.5 ms of CPU with the default
threads and 0.13 ms with one, on this project's shared 2-core machine.
:func:`single_blas_thread` caps the BLAS pools for a block of work
(threadpoolctl, the standard tool for this); the fit and the CLI use it.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

__all__ = ["single_blas_thread"]


@contextlib.contextmanager
def single_blas_thread() -> Iterator[None]:
    """Limit the BLAS thread pools to one thread inside the block."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        yield
