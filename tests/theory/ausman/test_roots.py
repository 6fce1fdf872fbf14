"""The roots of the paper's characteristic polynomial: three root finders agree; the rigid limit."""
from __future__ import annotations

import numpy as np
import pytest

from gbcore.theory import ausman as a
from gbcore.thesis import appendix2 as a2
from tests.theory.ausman.test_system import _flex


@pytest.mark.parametrize("H", [0.5, 2.0, 10.0])
@pytest.mark.parametrize("mode", ["translatory", "conical"])
def test_three_root_finders_agree(H, mode):
    s = _flex(k=5.0, c=1.0) if mode == "translatory" else a2.fig4_system(
        stiffness=0.03, damping=0.004, inertia_parameter=0.0858, gyroscopic_ratio=0.3)
    ref = np.sort_complex(a.roots(s, H, "state_space"))
    for m in ("companion", "bairstow"):
        r = a.roots(s, H, m)
        # pair each root with its nearest reference root
        d = max(np.min(np.abs(ref - x)) / max(abs(x), 1e-3) for x in r)
        assert d < 1e-9, m
    assert a.bairstow(np.poly([1, 2, 3, 4, 5])).real == pytest.approx(
        np.array([1, 2, 3, 4, 5])[np.argsort(np.argsort(a.bairstow(np.poly([1, 2, 3, 4, 5])).real))],
        rel=1e-10)


def test_bairstow_raises_when_it_cannot_converge():
    with pytest.raises(ValueError, match="bairstow did not converge"):
        a.bairstow([1.0, 0.0, 0.0, 0.0, 1.0], max_iter=1, max_restarts=2)


def test_infinite_stiffness_tends_to_rigid_roots():
    rigid = a.roots(_flex().with_(stiffness=None), 1.0)
    gaps = []
    for k in (1e2, 1e4, 1e6):
        r = a.roots(_flex(k=k), 1.0)
        r = r[np.argsort(np.abs(r))][:6]
        gaps.append(max(np.min(np.abs(r - x)) for x in rigid))
    assert gaps[2] < 1e-5 and gaps[1] < gaps[0] / 50 and gaps[2] < gaps[1] / 50
