"""DC-gain families, robust regions and plant sets (SPEC §5), checked by brute force."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stmid.errors import InputError
from stmid.pimap import dc_gain_grid, ki_crit_vs_dc_gain, pi_map, resonance_variants, wc_grid
from stmid.reference import pyadkin
from test_pimap import Brute, truth_grid

GAMMA_5DB = 10 ** (5 / 20)


def _admissible_brute(brute: Brute, ki: float, wc: float) -> bool:
    """Stable, peak <= 5 dB and -3 dB bandwidth >= 200 Hz, by direct evaluation."""
    if brute.unstable(ki, wc):
        return False
    if np.max(np.abs(brute.g_img(ki, wc))) > GAMMA_5DB:
        return False
    sel = brute.f <= 200.0
    return bool(np.all(np.abs(brute.g_img(ki, wc, sel)) >= 1 / math.sqrt(2)))


def test_robust_region_over_dc_gain_range():
    """Robust region for 48-60 dB: inside it every C in the range (13 gains,
    brute force) is admissible; just above its upper edge the 60 dB plant is not."""
    wc = wc_grid(3e3, 3e5, 9)
    pm = pi_map(pyadkin(), wc_rad_s=wc, dc_gain_db=list(dc_gain_grid(48.0, 60.0, n=5)))
    up, lo = pm.upper(), pm.lower()
    # By 1/C scaling the extremes are the range's ends.
    np.testing.assert_allclose(up, pm.upper(4), rtol=1e-12)
    np.testing.assert_allclose(lo, pm.lower(0), rtol=1e-12)
    base = pyadkin()
    f = truth_grid(base)
    brutes = {g: Brute(base.with_dc_gain_db(g), f) for g in np.arange(48.0, 60.5, 1.0)}
    for k in (2, 4, 6):
        assert lo[k] < up[k]
        inside = math.sqrt(lo[k] * up[k])
        assert pm.admissible(inside, wc[k])
        assert all(_admissible_brute(b, inside, wc[k]) for b in brutes.values())
        above = 1.01 * up[k]
        assert not pm.admissible(above, wc[k])
        assert not _admissible_brute(brutes[60.0], above, wc[k])


def test_plant_set_resonances_plus_minus_10_percent():
    """Robust over resonance variants = min/max over the individual maps; spot
    check by brute force on each variant."""
    wc = wc_grid(3e3, 3e5, 5)
    variants = resonance_variants(pyadkin().with_dc_gain_db(53.1), spread=0.1, n=3)
    assert [v.pole_pairs[0].hz for v in variants] == pytest.approx([8250 * 0.9, 8250, 8250 * 1.1], rel=1e-12)
    pm = pi_map(variants, wc_rad_s=wc)
    singles = [pi_map(v, wc_rad_s=wc).maps[0] for v in variants]
    np.testing.assert_allclose(pm.upper(), np.min([s.upper for s in singles], axis=0), rtol=1e-12)
    np.testing.assert_allclose(pm.lower(), np.max([s.lower for s in singles], axis=0), rtol=1e-12)
    k = 2
    ki = 0.98 * pm.upper()[k]
    for v in variants:
        assert _admissible_brute(Brute(v, truth_grid(v)), ki, wc[k])
    worst = int(np.argmin([s.upper[k] for s in singles]))
    assert not _admissible_brute(Brute(variants[worst], truth_grid(variants[worst])), 1.02 * pm.upper()[k], wc[k])


def test_ki_crit_vs_dc_gain_fig_3_11():
    """Fig. 3.11 (wc = 10 krad/s, 10 dB): brute force at three DC gains."""
    gains = np.array([45.0, 52.0, 59.0])
    kc = ki_crit_vs_dc_gain(pyadkin(), dc_gain_db=gains, wc_rad_s=1e4, ringing_db=10.0)
    base = pyadkin()
    f = truth_grid(base)
    for g, ki in zip(gains, kc.ki_ringing):
        assert ki == pytest.approx(Brute(base.with_dc_gain_db(g), f).ring(1e4, 10 ** 0.5), rel=1e-3)
    assert np.all(kc.ki_ringing < kc.ki_stability)


def test_family_bad_input():
    with pytest.raises(InputError, match="inverted"):
        dc_gain_grid(60.0, 48.0)
    with pytest.raises(InputError, match="spread"):
        resonance_variants(pyadkin(), spread=1.5)
    # no spread, or one variant: copies of the model (three identical maps)
    with pytest.raises(InputError, match=r"need 0 < spread < 1 and n >= 2, got 0\.0, 3"):
        resonance_variants(pyadkin(), spread=0.0)
    with pytest.raises(InputError, match=r"got 0\.1, 1"):
        resonance_variants(pyadkin(), spread=0.1, n=1)
    with pytest.raises(InputError, match="no plant"):
        pi_map([])


def test_gains_and_plants_as_users_write_them():
    """One DC gain as a number (it was "not iterable"); an empty list (a map of
    no curves), a dict, None or frd_dc_gain for a model are refused by name."""
    wc = wc_grid(1e3, 1e5, 3)
    one = pi_map(pyadkin(), wc_rad_s=wc, dc_gain_db=53.1)
    assert [c.dc_gain_db for c in one.maps] == [pytest.approx(53.1, abs=1e-12)]
    assert one.maps[0].ki_stability.tolist() == pi_map(pyadkin(), wc_rad_s=wc, dc_gain_db=[53.1]).maps[0].ki_stability.tolist()
    for kwargs, needle in (({"dc_gain_db": []}, "dc_gain_db is empty"),
                           ({"frd_dc_gain": 5.0}, "frd_dc_gain applies to measured responses")):
        with pytest.raises(InputError, match=needle):
            pi_map(pyadkin(), wc_rad_s=wc, **kwargs)
    for plant, needle in ((pyadkin().to_dict(), "got a dict"), (None, "got NoneType"), ([pyadkin(), 3], "got int")):
        with pytest.raises(InputError, match=needle):
            pi_map(plant, wc_rad_s=wc)
