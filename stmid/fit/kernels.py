"""The fit's compiled kernels: the vector fit and the structured refinement
(each a :class:`stmid.cached_kernel.CachedKernel`)."""

from __future__ import annotations

from ..cached_kernel import CachedKernel

__all__ = ["fit_kernels"]


def fit_kernels() -> tuple[CachedKernel, ...]:
    """The vector fit's and the structured refinement's kernels (their modules
    imported on first use)."""
    from . import sf_native, vf_native

    return vf_native.KERNEL, sf_native.KERNEL
