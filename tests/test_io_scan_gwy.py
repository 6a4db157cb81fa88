"""Gwyddion output of the scan images: read back with the gwyfile package (the format's reader)."""

from types import SimpleNamespace

import gwyfile
import numpy as np
import pytest

from stmid.io.scan import GWY_CHANNELS, write_scan_gwy


def _result():
    rng = np.random.default_rng(3)
    images = {k: rng.standard_normal((4, 7)) for k in GWY_CHANNELS}
    return SimpleNamespace(images=images, width_nm=12.5)


def test_channels_size_units_and_orientation(tmp_path):
    res = _result()
    path = tmp_path / "scan.gwy"
    write_scan_gwy(res, path, height_nm=5.0)
    fields = gwyfile.util.get_datafields(gwyfile.load(str(path)))
    assert len(fields) == len(GWY_CHANNELS)
    for key, (title, scale, unit) in GWY_CHANNELS.items():
        f = fields[title]
        # (lines, pixels) -> (yres, xres); row 0 is scan line 0
        assert (f["yres"], f["xres"]) == (4, 7)
        np.testing.assert_array_equal(f.data, res.images[key] * scale)
        assert f.xreal == pytest.approx(12.5e-9, rel=1e-15) and f.yreal == pytest.approx(5e-9, rel=1e-15)
        assert f["si_unit_z"]["unitstr"] == unit and f["si_unit_xy"]["unitstr"] == "m"

