"""The symbolic derivation of chapter 2 (gbcore.verify.derivation) and its agreement with gbcore's numerics."""
import pytest
import sympy as sp

from gbcore.verify import derivation as d
from gbcore.theory import gfunctions

I, J = d.I_SPACE, d.J_TIME


def test_unit_reduction_keeps_ij():
    assert d.reduce_units(I**2) == -1 and d.reduce_units(J**3) == -J
    assert d.reduce_units((I * J) ** 2) == 1          # (ij)² = i²j² = 1, so ij ≠ −1
    assert d.reduce_units(I * J) == I * J


def test_thin_film_limit_gives_reduced_momentum():
    m = d.thin_film_momentum()
    X, Y, Z, T = m["variables"]
    ub, vb, wb, pb, rb = m["functions"]
    assert sp.simplify(m["x_reduced"] - (sp.diff(pb, X) - sp.diff(ub, Y, 2))) == 0
    assert sp.simplify(m["y_reduced"] - sp.diff(pb, Y)) == 0
    # the dropped terms really are the small groups: every other term carries c or Re*
    c, Re = m["small"]
    dropped = sp.expand(m["x_scaled"] - m["x_reduced"])
    assert all(t.has(c) or t.has(Re) for t in dropped.args)


def test_velocity_profile_solves_2_1_2_with_no_slip():
    p = d.velocity_profiles()
    u, y, h = p["u"], d.y, p["h"]
    assert sp.simplify(d.mu * sp.diff(u, y, 2) - p["px"]) == 0
    assert sp.simplify(u.subs(y, 0) - d.U0) == 0 and sp.simplify(u.subs(y, h) - d.Uh) == 0
    assert sp.simplify(p["w"].subs(y, 0)) == 0 and sp.simplify(p["w"].subs(y, h)) == 0


@pytest.mark.parametrize("step", [d.integrated_continuity, d.dimensionless_reynolds,
                                  d.rotating_frame_reynolds, d.ph_form])
def test_each_reduction_step_closes(step):
    assert step()["difference"] == 0


def test_leibniz_and_flux_identity():
    assert d.integrated_continuity()["leibniz_check"] == 0
    assert d.ph_form()["flux_identity"] == 0


def test_a_wrong_squeeze_coefficient_would_be_caught():
    # the dimensionless step must fail against a written form with Λ in place of 2Λ
    r = d.dimensionless_reynolds()
    P = sp.Function("P")(d.Theta, d.zeta, d.tau)
    H = sp.Function("H")(d.Theta, d.tau)
    wrong = r["expected"] + d.Lam * sp.diff(P * H, d.tau)
    assert sp.simplify(r["equation"] - sp.expand(wrong)) != 0


def test_ode_coefficients_are_the_ones_gbcore_integrates():
    diffs = d.compare_with_gbcore()
    assert set(diffs) >= {"E (G_0)", "F (G_0)", "E (G_1)", "F (G_1)", "E (G_2)", "F (G_2)",
                          "a (orifice)", "a_1 (orifice)", "a (inherent)", "a_1 (inherent)"}
    assert all(v == 0 for v in diffs.values()), diffs


def test_comparison_detects_a_different_squeeze_factor_and_the_literal_G_error():
    s = d.perturbation()["symbols"]
    E_d, _ = d.perturbation()["coefficients"][1]
    E_3, _ = gfunctions.ode_coefficients(1, s["P0"], s["Lambda"], s["gamma"], i_unit=I, j_unit=J,
                                         squeeze_factor=3)
    assert sp.simplify(E_d - E_3) != 0
    # the thesis' literal "G'' − (1 + iΛ/P0) G = −P0" is not the derived equation unless P0 = 1
    P0 = s["P0_function"]
    G = sp.Function("G")(d.zeta)
    derived = d.perturbation()["g_equations"][0].subs(s["G_functions"][0], G).doit()
    literal = sp.diff(G, d.zeta, 2) - (1 + I * d.Lam / P0) * G + P0
    ratio_free = sp.simplify(sp.expand(derived - P0 * literal))
    assert ratio_free != 0
    assert sp.simplify(ratio_free.subs(P0, 1).doit()) == 0


def test_G2_is_i_times_G0_minus_G1():
    # if G0 and G1 solve (2.3.12) and (2.3.13), i(G0 − G1) solves (2.3.14)
    co = d.perturbation()["coefficients"]
    s = d.perturbation()["symbols"]
    P0 = s["P0"]
    A0, A1 = co[0][0] * P0, co[1][0] * P0            # (P0 G)'' = A G + F
    # i[(A0 G0 + F0) − (A1 G1 + F1)] − [A1 i(G0 − G1) + F2] must vanish
    G0, G1 = s["G0"], sp.Symbol("G_1")
    F2 = co[2][1]
    lhs = I * ((A0 * G0 + co[0][1]) - (A1 * G1 + co[1][1]))
    rhs = A1 * I * (G0 - G1) + F2
    assert d.reduce_units(sp.expand(lhs - rhs)) == 0


def test_zeroth_order_and_concentric_solution():
    pert = d.perturbation()
    P0 = pert["symbols"]["P0_function"]
    assert sp.simplify(pert["zeroth"] - sp.diff(P0**2, d.zeta, 2) / 2) == 0   # (2.3.4)
    c = d.concentric_solution()
    sy = c["symbols"]
    assert sp.simplify(c["P0_squared"] - (sy["P0c"]**2 - (sy["P0c"]**2 - 1) * d.zeta / d.delta)) == 0
    assert sp.simplify(c["balance"] * d.delta - (sy["P0c"]**2 - 1 - d.delta * sy["Lambda_s"] * sy["Pbar_s"]
                                                 * sy["M0"])) == 0


def test_feed_plane_constants():
    f = d.feed_plane_conditions()
    assert all(v == 0 for pair in f["checks"].values() for v in pair)
    # inherent: the source term S cancels; the difference orifice − inherent is exactly S
    a_o, a1_o = f["constants"]["orifice"]
    a_i, a1_i = f["constants"]["inherent"]
    assert sp.simplify(a_o - a_i - f["symbols"]["S"]) == 0 and sp.simplify(a1_o - a1_i) == 0


def test_steps_cover_the_chain():
    labels = {s.equation for s in d.derivation_steps()}
    for eq in ("2.1.2", "2.1.3", "2.1.6", "2.1.11", "2.3.1", "2.3.4", "2.3.5", "2.3.12", "2.3.13",
               "2.3.14", "2.3.37", "2.3.23", "2.3.24", "2.3.19"):
        assert eq in labels, eq
