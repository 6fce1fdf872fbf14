"""Tests of gbcore.theory.ausman (Appendix II: the 1969 paper) against identities, limits and independent checks."""
from __future__ import annotations

import json

import numpy as np
import pytest

from gbcore.theory import ausman as a
from gbcore.thesis import appendix2 as a2
from tests.helpers import cli

F0 = a2.PAPER_LOAD_PARAMETER


# --------------------------------------------------------------------------- film force (notes §3, §13.1)

@pytest.mark.parametrize("ex,ey,A,B", [(0.3, 0.2, 0.1, -0.05), (-0.6, 0.5, -0.3, 0.2),
                                       (0.05, -0.01, 0.02, 0.03), (0.9, 0.1, -0.5, -0.4)])
def test_force_formulas_equal_direct_quadrature(ex, ey, A, B):
    paper = np.array(a.film_force(ex, ey, A, B))
    regular = np.array(a.film_force(ex, ey, A, B, form="regular"))
    quad = np.array(a.film_force_quadrature(ex, ey, A, B, n=4096))
    assert np.allclose(paper, quad, rtol=1e-11, atol=1e-12)
    assert np.allclose(regular, paper, rtol=1e-12, atol=1e-14)


def test_regular_form_at_zero_eccentricity_is_classical():
    # ψ = 1 + A cos θ + B sin θ with h = 1: W = −(A, B)/2
    wx, wy = a.film_force(0.0, 0.0, 0.3, -0.2, form="regular")
    assert wx == pytest.approx(-0.15) and wy == pytest.approx(0.1)


def test_film_force_rejects_eccentricity_one():
    with pytest.raises(ValueError, match="eccentricity"):
        a.film_force(0.8, 0.6, 0.0, 0.0)


# --------------------------------------------------------------------------- steady locus (notes §6, §13.2)

def test_closed_form_locus_solves_equations_25_26():
    H = np.array([0.3, 0.7, 1.0, 3.0, 10.0, 50.0])
    s = a.journal_position(F0, H)
    wx, wy = a.film_force(s.eps_x, s.eps_y, s.A0, s.B0)
    assert np.allclose(-wx, F0, rtol=1e-12) and np.allclose(wy, 0.0, atol=1e-13)
    E = np.sqrt(1 - s.eccentricity**2)
    assert np.allclose(np.tan(s.attitude), E / H, rtol=1e-12)
    # (21)-(22)
    assert np.allclose(s.eps_x, -s.A0 - H * s.B0) and np.allclose(s.eps_y, -s.B0 + H * s.A0)


def test_locus_limits():
    # small ε: F0 = ½ ε H/√(1+H²), tan φ = 1/H
    s = a.journal_position(1e-7, 2.0)
    assert s.eccentricity == pytest.approx(2e-7 * np.sqrt(5) / 2.0, rel=1e-6)
    assert np.tan(s.attitude) == pytest.approx(0.5, rel=1e-6)
    # H → ∞: φ → 0, ε/(E(1+E)) → F0
    s = a.journal_position(F0, 1e5)
    E = np.sqrt(1 - s.eccentricity**2)
    assert s.attitude < 1e-4 and s.eccentricity / (E * (1 + E)) == pytest.approx(F0, rel=1e-6)
    # H → 0: ε → 1
    assert a.journal_position(F0, 1e-4).eccentricity > 0.999


# --------------------------------------------------------------------------- linear film (§7, §13.3-4, §13.7)

@pytest.mark.parametrize("ex,ey,H", [(0.4, 0.35, 1.3), (0.7, -0.2, 0.4), (0.1, 0.6, 8.0)])
def test_closed_form_partials_equal_finite_differences(ex, ey, H):
    A0 = (-ex + H * ey) / (1 + H**2)
    B0 = -(H * ex + ey) / (1 + H**2)
    d = a.film_partials(ex, ey, H)
    h = 1e-6

    def W(*v):
        return np.array(a.film_force(*v))

    fd = {"ex": (W(ex + h, ey, A0, B0) - W(ex - h, ey, A0, B0)) / (2 * h),
          "ey": (W(ex, ey + h, A0, B0) - W(ex, ey - h, A0, B0)) / (2 * h),
          "A": (W(ex, ey, A0 + h, B0) - W(ex, ey, A0 - h, B0)) / (2 * h),
          "B": (W(ex, ey, A0, B0 + h) - W(ex, ey, A0, B0 - h)) / (2 * h)}
    for var, (dx, dy) in fd.items():
        assert d["x" + var] == pytest.approx(dx, rel=1e-7, abs=1e-9)
        assert d["y" + var] == pytest.approx(dy, rel=1e-7, abs=1e-9)
    # the symmetry that leaves seven G's (any point, quasi-static A0, B0)
    assert d["xey"] == pytest.approx(d["yex"], rel=1e-14)
    assert fd["ey"][0] == pytest.approx(fd["ex"][1], rel=1e-6)


def test_small_eccentricity_impedance_is_classical_first_order_theory():
    H, sig = 1.5, 0.3 + 0.45j
    z = a.small_eccentricity_impedance(H, sig)
    errs = []
    for f in (1e-3, 1e-6):
        Z = a.dynamic_impedance(f, H, sig)
        errs.append(abs(Z[0, 0] + 1j * Z[1, 0] - z))
        assert abs(Z[0, 0] - Z[1, 1]) < 10 * f and abs(Z[0, 1] + Z[1, 0]) < 10 * f
    assert errs[1] < 1e-10 and errs[1] < 1e-2 * errs[0]   # O(ε) convergence, round-off at ε → 0
    assert abs(a.small_eccentricity_impedance(H, 0.5j)) < 1e-15   # neutral at half speed


# --------------------------------------------------------------------------- polynomial and roots (§9, §13.5-8)

def _flex(k=5.0, c=1.0):
    return a.WhirlSystem("translatory", F0, a2.PAPER_CYLINDRICAL_PARAMETER, 0.1, stiffness=k, damping=c)


def test_polynomial_degree_leading_and_constant_terms():
    s = _flex(k=5.0, c=1.0)
    H = 1.7
    c = a.characteristic_polynomial(s, H)
    G = a.perturbation_coefficients(F0, H)
    Om = 0.454 * H**2
    assert len(c) == 11
    assert c[0] == pytest.approx((2 * Om * H) ** 2 * (0.1 * Om) ** 2, rel=1e-12)
    assert c[-1] == pytest.approx((G.G1 * G.G6 - G.G2 * G.G5) * 25.0, rel=1e-12)
    assert len(a.characteristic_polynomial(s.with_(stiffness=None), H)) == 7


def test_polynomial_equals_determinant_of_matrix():
    s = a2.fig4_system(stiffness=0.05, damping=0.01, inertia_parameter=0.09, gyroscopic_ratio=0.4)
    H, sig = 2.3, 0.17 + 0.61j
    assert np.polyval(a.characteristic_polynomial(s, H), sig) == pytest.approx(
        np.linalg.det(a.polynomial_matrix(s, H, sig)), rel=1e-11)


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


def test_conical_without_gyro_is_translatory_equivalent():
    c = a2.fig4_system(stiffness=0.04, damping=0.006, inertia_parameter=0.08)
    t = a.WhirlSystem("translatory", F0, 12 * 0.08, 0.1, stiffness=12 * 0.04, damping=12 * 0.006)
    assert np.allclose(np.sort_complex(a.roots(c, 1.9)), np.sort_complex(a.roots(t, 1.9)), rtol=1e-12)
    # and the gyroscopic term does change them
    g = c.with_(gyroscopic_ratio=0.5)
    assert not np.allclose(np.sort_complex(a.roots(g, 1.9)), np.sort_complex(a.roots(c, 1.9)))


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


def test_speed_scaling_damping_enters_as_cH():
    s = _flex(k=2.0, c=3.0)
    H = 2.5
    P = a.polynomial_matrix(s, H, 0.4j)
    S = 0.1 * 0.454 * H**2 * (0.4j) ** 2 + 3.0 * H * 0.4j + 2.0
    assert P[2, 2] == pytest.approx(S) and P[3, 3] == pytest.approx(S)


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


# --------------------------------------------------------------------------- CLI

def _cli(*args):
    return cli("ausman", *args)


def test_cli_steady_json():
    p = _cli("steady", "--load-param", "0.2", "--H", "1.0", "--json")
    assert p.returncode == 0, p.stderr
    o = json.loads(p.stdout)
    s = a.journal_position(0.2, 1.0)
    assert o["eps0"] == pytest.approx(s.eccentricity) and o["attitude_deg"] == pytest.approx(s.attitude_deg)


def test_cli_zones_json_translatory():
    p = _cli("zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454",
             "--mass-ratio", "0.1", "--stiffness", "0.3", "--damping", "0.03",
             "--h-range", "0.3", "12", "--json")
    assert p.returncode == 0, p.stderr
    z = json.loads(p.stdout)["zones"]
    ref = a.whirl_zones(a.WhirlSystem("translatory", 0.2, 0.454, 0.1, stiffness=0.3, damping=0.03),
                        (0.3, 12.0))
    assert len(z) == len(ref) >= 1
    assert z[0]["onset"] == pytest.approx(ref[0].onset, rel=1e-9)
    assert set(z[0]) >= {"onset", "cessation", "whirl_onset", "whirl_cessation"}


@pytest.mark.parametrize("args", [
    ["steady", "--load-param", "0", "--H", "1"],
    ["zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454",
     "--stiffness", "-1", "--damping", "0.1", "--h-range", "0.3", "5"],
    ["zones", "--mode", "conical", "--load-param", "0.2", "--rigid", "--h-range", "5", "5"],
])
def test_cli_bad_input_exit_2(args):
    p = _cli(*args)
    assert p.returncode == 2 and "error" in p.stderr and "Traceback" not in p.stderr


# --------------------------------------------------------------------------- ledger

def test_ledger_statuses_are_the_declared_ones():
    from gbcore import ledger
    entries = ledger.ledger("ausman")
    assert len(entries) >= 20
    for e in entries:
        assert e.status == e.expect, (e.id, e.book, e.note)
        if e.status == "differs":
            assert e.note
