"""File input and output: analyzer readers, stmid FRF CSV, atomic writes.

Files are opened only in this package (STYLE: constructors never read files).
"""

from .read import read_frf, write_frf

__all__ = ["read_frf", "write_frf"]
