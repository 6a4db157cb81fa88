"""Suite-wide settings: one BLAS thread (stmid.threads explains why: small
matrices on a shared machine), so the suite's CPU time measures stmid."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True, scope="session")
def _one_blas_thread():
    from stmid.threads import single_blas_thread

    with single_blas_thread():
        yield
