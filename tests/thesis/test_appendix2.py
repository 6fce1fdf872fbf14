"""The open calibrations of Appendix II, and the gyroscopic sign the paper's results need."""
from __future__ import annotations

import numpy as np
import pytest

from gbcore.theory import ausman as a
from gbcore.thesis import appendix2 as a2
from tests.theory.ausman.test_system import F0


# --------------------------------------------------------------------------- calibration (open)

def test_calibrations_reproduce_their_targets():
    y = a2.calibrate_rigid_conical_parameter()
    assert y.fitted["rigid_onset"] == pytest.approx(0.6, abs=1e-8)
    # re-run the fit from scratch (no cache) and check it lands where the cached one did
    fresh = a2.calibrate_conical_fig4.__wrapped__()
    cached = a2.calibrate_conical_fig4()
    for k in ("tau", "nu", "Y_over_H2"):
        assert fresh.parameters[k] == pytest.approx(cached.parameters[k], rel=1e-6)
    assert fresh.n_data == 4 and fresh.n_parameters == 2
    got = np.array(list(fresh.fitted.values()))
    tgt = np.array(list(fresh.data.values()))
    assert np.all(np.abs(np.log(got / tgt)) < 0.05)    # each Fig. 4 number within 5 %


def test_gyroscopic_sign_physical_stabilises_reversed_destabilises():
    base = a.WhirlSystem("conical", F0, a2.calibrate_rigid_conical_parameter().parameters["Y_over_H2"])
    o0 = a.rigid_onset(base)
    o_phys = a.rigid_onset(base.with_(gyroscopic_ratio=0.2))
    o_rev = a.rigid_onset(base.with_(gyroscopic_ratio=0.2, gyroscopic_sign="reversed"))
    assert o_phys > o0 > o_rev
