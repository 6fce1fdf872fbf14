"""Whirl zones of the 1969 paper: the onset root, continuous tracking, Fig. 4's zones, bad input."""
from __future__ import annotations

import numpy as np
import pytest

from gbcore.theory import ausman as a
from gbcore.thesis import appendix2 as a2
from tests.theory.ausman.test_system import F0, _flex


def test_threshold_root_is_forward_half_speed_whirl():
    s = a.WhirlSystem("translatory", F0, a2.PAPER_CYLINDRICAL_PARAMETER)
    z = a.whirl_zones(s, (0.3, 4.0), energy=False)[0]
    assert 0.45 < z.whirl_onset < 0.5
    sig = 1j * z.whirl_onset
    Mx = a.polynomial_matrix(s, z.onset, sig)
    v = np.linalg.svd(Mx)[2][-1].conj()
    A1, B1 = v
    ex = -(1 + 2 * z.onset * sig) * A1 - z.onset * B1
    ey = -(1 + 2 * z.onset * sig) * B1 + z.onset * A1
    # x = Re(ε_x e^{iνt}), y = Re(ε_y e^{iνt}): forward (x → y, the sense of rotation) amplitude
    # |ε_x + iε_y|/2, backward |ε_x − iε_y|/2; a circular forward orbit has ε_y/ε_x = −i
    forward, backward = abs(ex + 1j * ey), abs(ex - 1j * ey)
    assert forward > 5 * backward
    assert abs(ey / ex + 1j) < 0.35     # elliptical (loaded bearing), close to −i


# --------------------------------------------------------------------------- zones and tracking (§11, §13.13)

def test_tracking_keeps_branches_continuous():
    s = a2.fig4_system()
    h = np.geomspace(0.3, 12, 200)
    tr = a.track_roots(s, h)
    jumps = np.abs(np.diff(tr, axis=0)).max(axis=0)
    scale = np.abs(tr).max(axis=0)
    assert np.all(jumps < 0.2 * scale)


def test_fig4_zones_overlap_and_modes():
    lower, upper = a.classify_zones(a.whirl_zones(a2.fig4_system()))
    assert upper is not None and lower.onset < upper.onset < lower.cessation < upper.cessation
    assert lower.sleeve_share_onset < 0.1 and upper.sleeve_share_onset > 0.9
    assert lower.branch != upper.branch


def test_zones_reject_bad_input():
    s = _flex()
    with pytest.raises(ValueError, match="h_range"):
        a.whirl_zones(s, (3.0, 1.0))
    with pytest.raises(ValueError, match="load_parameter"):
        a.WhirlSystem("translatory", 0.0, 0.454)
    with pytest.raises(ValueError, match="stiffness"):
        a.WhirlSystem("translatory", 0.2, 0.454, 0.1, stiffness=-1.0)
    with pytest.raises(ValueError, match="mode"):
        a.WhirlSystem("axial", 0.2, 0.454)
