"""Chapter 3 cross-checked with ROSS (issue 10): the SI model, its eigenvalues, the thresholds, the speed keying.

Skipped, with the reason, only when ROSS cannot be imported (``make test`` installs it from
environment.txt).  Timing of the ROSS runs: ``benchmarks/bench_ross.py``.
"""
import math
import subprocess
import sys

import numpy as np
import pytest

from gbcore.theory import film, stability as st
from gbcore.model import units
from gbcore.verify import ross_bridge as rb
from gbcore.thesis.cases import DESIGN_BEARING
from gbcore.verify import ross_cases as cr



@pytest.fixture(scope="module", autouse=True)
def _ross():
    """ROSS, imported when the first test of this file runs (not when the suite is collected: its import takes
    ~7 s, which every test process would pay)."""
    try:
        return rb.import_ross()
    except ImportError as exc:  # pragma: no cover - exercised only without ROSS
        pytest.skip(f"ROSS cannot be imported, so the cross-check cannot run: {exc}")


P = (units.NEWTON_PER_LBF / units.METRE_PER_INCH**2)        # Pa per psi
B = DESIGN_BEARING


def _rotor(kp=5.0, cp=1.0):
    return st.SupportedRotor(cr.ROTOR_MASS, cr.MASS_RATIO, kp, cp)


def test_ross_is_imported_lazily():
    code = ("import sys, gbcore, gbcore.verify.ross_bridge, gbcore.verify.ross_cases, gbcore.ledger.claims.ross\n"
            "from gbcore import ledger; ledger.declared()\n"
            "assert 'ross' not in sys.modules, 'importing gbcore imported ROSS'\n")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_ross_defers_what_gbcore_never_uses_and_loads_it_on_first_use():
    # in a fresh interpreter: after ROSS's import its unused dependencies are stand-ins; the first use of one
    # imports the real module, which then answers as if it had been imported directly
    # (where a stand-in's module is, which hypothesis reads of every module in sys.modules, loads nothing)
    code = ("import sys, inspect; from gbcore.verify import ross_bridge as rb; rb.import_ross()\n"
            "assert all(getattr(sys.modules[n], '__file__', None) for n in rb.LAZY_DEPENDENCIES)\n"
            "inspect.getmodule(None)\n"
            "print(sorted(n for n in rb.LAZY_DEPENDENCIES if type(sys.modules[n]).__name__ == '_DeferredModule'))\n"
            "import nbformat\n"
            "nb = nbformat.v4.new_notebook(); nbformat.validate(nb)\n"
            "print(type(nb).__name__, type(sys.modules['nbformat']).__name__)\n")
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout.split("\n")
    assert out[0] == str(sorted(rb.LAZY_DEPENDENCIES))
    assert out[1] == "NotebookNode module"


def test_ross_numba_functions_are_compiled_once_per_installation(_ross):
    # numba's disk cache is on for ROSS's mode-shape orbit: without it every process compiled it (8-15 s)
    for module, name in rb.ROSS_NUMBA_FUNCTIONS:
        assert getattr(sys.modules[module], name).stats.cache_path is not None, f"{module}.{name} is not cached"


def test_groups_map_exactly_onto_si_and_back():
    rotor = _rotor(3.0, 10.0)
    s = rb.physical_system(rotor, B)
    assert s.groups() == pytest.approx((cr.ROTOR_MASS, cr.MASS_RATIO, 3.0, 10.0), rel=1e-12)
    # the equations of motion in SI, term by term against 3.2.4 (independent of gbcore.model.units' algebra)
    lam = 2.7
    omega = s.angular_speed(lam)
    c_m = 0.001 * 0.0254                                   # the design bearing: C = 0.001 in, L = D = 1 in
    lx = 0.0254 * 0.0254
    pa = 14.7 * P
    assert s.rotor_mass_kg * c_m * omega**2 / (pa * lx) == pytest.approx(lam**2 * cr.ROTOR_MASS / 72, rel=1e-12)
    assert s.support_damping_n_s_m * c_m * omega / (pa * lx) == pytest.approx(lam * 10.0 / 12, rel=1e-12)
    assert s.support_stiffness_n_m * c_m / (pa * lx) == pytest.approx(3.0, rel=1e-12)
    K = np.array([[1.1, -0.3], [0.4, 0.9]])
    C = np.array([[0.2, 0.05], [-0.07, 0.3]])
    k, c = s.film_coefficients(K, C, lam)
    assert k * c_m / (pa * lx) == pytest.approx(K, rel=1e-12)
    assert c * c_m * omega / (pa * lx) == pytest.approx(C, rel=1e-12)
    assert s.compressibility_at_angular_speed(omega) == pytest.approx(lam, rel=1e-12)


@pytest.mark.parametrize("case_id, lam, gamma", [("ps2_kp3_cp1_rotor_onset", 0.9, 0.45),
                                                 ("ps5_kp2_cp10_rotor_onset", 2.0, 0.5),
                                                 ("ps10_kp5_cp1_rotor_onset", 4.0, 0.2)])
def test_ross_eigenvalues_are_those_of_eq_3_2_4(case_id, lam, gamma):
    # film frozen at (Λ, γ): ROSS's translatory modes must be exactly the 8x8 state matrix of 3.2.4
    c = cr.CASES_BY_ID[case_id]
    lf, rotor = c.film(), c.rotor()
    modes = rb.ross_modes(lf, rotor, lam, gamma)
    trans = [m for m in modes if m.translatory]
    assert len(trans) == 4
    K, C = film.dynamic_coefficients(lf.params, lam, lf.eccentricity(lam), gamma)
    w = np.linalg.eigvals(st.state_matrix(K, C, lam, rotor))
    ref = np.sort_complex(w[w.imag > 0])
    got = np.sort_complex(np.array([m.eigenvalue for m in trans]))
    assert np.max(np.abs(got - ref) / np.abs(ref)) < 1e-8
    # the other ROSS modes are conical/bending (antisymmetric or shaft-only), never mistaken for translatory
    assert all(m.asymmetry > 0.5 for m in modes if not m.translatory)
    # ROSS's own whirl label agrees with the orbit sense read from the eigenvector
    assert all(m.ross_whirl.lower() == m.whirl for m in trans)
    assert sorted(m.whirl for m in trans) == ["backward", "backward", "forward", "forward"]


@pytest.mark.parametrize("case_id, lam, gamma", [("ps2_kp3_cp1_rotor_onset", 0.9, 0.45),
                                                 ("ps10_kp5_cp1_rotor_onset", 4.0, 0.2)])
def test_eigenpairs_are_run_modal_without_the_shapes(case_id, lam, gamma):
    # the threshold searches' path (ROSS's state matrix, scipy's eig) finds run_modal's modes, log decrements
    # and classification exactly; only ROSS's whirl label (from its mode shapes) is left out
    c = cr.CASES_BY_ID[case_id]
    lf, rotor = c.film(), c.rotor()
    system = rb.physical_system(rotor)
    omega = system.angular_speed(lam)
    K, C = film.dynamic_coefficients(lf.params, lam, lf.eccentricity(lam), gamma)
    r = rb.build_rotor(system, *system.film_coefficients(K, C, lam))
    full = rb.classify_modes(rb.run_modal(r, omega), r, omega, rotor.mass_ratio)
    fast = rb.classify_modes(rb.eigenpairs(r, omega), r, omega, rotor.mass_ratio)
    key = lambda m: (round(m.gamma, 9), m.whirl, m.mode)  # noqa: E731
    full, fast = sorted(full, key=key), sorted(fast, key=key)
    assert len(fast) == len(full) > 4
    for a, b in zip(full, fast):
        assert abs(a.eigenvalue - b.eigenvalue) < 1e-12 * abs(a.eigenvalue)
        assert b.log_dec == pytest.approx(a.log_dec, rel=1e-9, abs=1e-12)
        assert (a.whirl, a.branch, a.mode) == (b.whirl, b.branch, b.mode)
        assert b.sleeve_energy_share == pytest.approx(a.sleeve_energy_share, abs=1e-9)
        assert a.ross_whirl is not None and b.ross_whirl is None


def test_forward_mode_is_picked_by_eigenvector_its_backward_partner_is_close_and_stable():
    c = cr.CASES_BY_ID["ps5_kp2_cp10_rotor_onset"]
    th = cr.ross_threshold(c.id)
    modes = rb.ross_modes(c.film(), c.rotor(), th.compressibility, th.gamma)
    fwd = rb.select_mode(modes, "forward", "rotor")
    back = rb.select_mode(modes, "backward", "rotor")
    assert fwd.gamma == pytest.approx(th.gamma, rel=1e-9)
    assert abs(fwd.log_dec) < 1e-7                      # neutral: it is the threshold
    assert abs(back.gamma - fwd.gamma) < 0.01 * fwd.gamma  # nearest in frequency ...
    assert back.log_dec > 0.05                           # ... but stable: picking by frequency would be wrong
    assert rb.select_mode(modes, "forward", "bearing").sleeve_energy_share > 0.5


@pytest.mark.parametrize("case", cr.CASES, ids=[c.id for c in cr.CASES])
def test_ross_threshold_agrees_with_gbcore(case):
    g = cr.gbcore_threshold(case.id)
    r = cr.ross_threshold(case.id)
    assert r.kind == g.kind == case.kind
    assert r.mode == g.mode == case.mode
    assert abs(r.compressibility - g.compressibility) <= cr.AGREEMENT * g.compressibility
    assert abs(r.gamma - g.gamma) <= cr.AGREEMENT * g.gamma
    assert r.speed_rpm == pytest.approx(B.speed_rpm_at(r.compressibility), rel=1e-12)
    assert abs(r.log_dec) < 1e-7


@pytest.mark.parametrize("start", [0.05, 0.3, 0.9])
def test_whirl_mode_is_the_fixed_point_from_any_start(start):
    # wherever the iteration starts, the mode it returns has the γ its own film was evaluated at, to tol
    c = cr.CASES_BY_ID["ps2_kp3_cp1_rotor_onset"]
    m = rb.whirl_mode(c.film(), c.rotor(), 0.6, start, tol=1e-11)
    again = rb.whirl_mode(c.film(), c.rotor(), 0.6, m.gamma, tol=1e-11)
    assert abs(again.gamma - m.gamma) <= 1e-11 * m.gamma
    assert again.log_dec == pytest.approx(m.log_dec, rel=1e-8, abs=1e-12)
    frozen = [x for x in rb.ross_modes(c.film(), c.rotor(), 0.6, m.gamma) if x.translatory
              and x.whirl == "forward" and x.mode == "rotor"]
    assert len(frozen) == 1 and abs(frozen[0].gamma - m.gamma) <= 1e-10 * m.gamma


def test_the_fold_case_crosses_twice_and_the_band_between_is_unstable():
    on = cr.ross_threshold("ps5_kp2_cp10_rotor_onset")
    off = cr.ross_threshold("ps5_kp2_cp10_rotor_cessation")
    assert on.compressibility < off.compressibility
    c = cr.CASES_BY_ID["ps5_kp2_cp10_rotor_onset"]
    for lam, sign in ((0.9 * on.compressibility, 1), (0.5 * (on.compressibility + off.compressibility), -1),
                      (1.05 * off.compressibility, 1)):
        assert sign * rb.whirl_mode(c.film(), c.rotor(), lam, on.gamma).log_dec > 0


def test_speed_keyed_in_ross_is_the_gamma_one_model_exactly():
    # ROSS with the exact synchronous coefficients at each speed equals gbcore's state matrix frozen at γ = 1
    c = cr.CASES_BY_ID["ps10_kp5_cp1_rotor_onset"]
    grid = np.geomspace(1.0, 4.0, 6)
    ross = rb.speed_keyed_thresholds(c.film(), c.rotor(), grid, tabulated=False)
    ref = rb.fixed_gamma_thresholds(c.film(), c.rotor(), grid)
    assert [t.kind for t in ross] == [k for _, _, k in ref] == ["onset", "cessation"]
    for t, (lam, gam, _) in zip(ross, ref):
        assert t.compressibility == pytest.approx(lam, rel=1e-8)
        assert t.gamma == pytest.approx(gam, rel=1e-8)


def test_speed_keyed_coefficients_move_the_threshold():
    # The honest gap: a table keyed to shaft speed (γ = 1) puts the onset 24.06 % higher, invents a
    # cessation at Λ = 3.13 and so misreads the stability of the whole speed line.
    c = cr.CASES_BY_ID["ps10_kp5_cp1_rotor_onset"]
    true = cr.gbcore_threshold(c.id)
    keyed = rb.fixed_gamma_thresholds(c.film(), c.rotor(), cr.SPEED_TABLE)
    assert [k for _, _, k in keyed] == ["onset", "cessation"]
    assert keyed[0][0] / true.compressibility == pytest.approx(1.2406, abs=2e-4)
    assert keyed[1][0] == pytest.approx(3.1311, abs=2e-4)
    assert not st.thresholds(c.film(), c.rotor(), (1.3, 9.5)), "the right model has no threshold above onset"
    # and ROSS's default use (the table through its smoothing spline) tells the same story, within the
    # spline's own error of a few per cent
    ross = rb.speed_keyed_thresholds(c.film(), c.rotor(), cr.SPEED_TABLE)
    assert [t.kind for t in ross] == ["onset", "cessation"]
    for t, (lam, _, _) in zip(ross, keyed):
        assert abs(t.compressibility / lam - 1) < 0.04


def test_ross_smoothing_spline_does_not_reproduce_its_table():
    # A finding about ROSS 2.3.0: tabulated coefficients go through UnivariateSpline with its default
    # smoothing s = n in absolute units, so a damping table of ~100 N s/m is missed by per cents.
    c = cr.CASES_BY_ID["ps10_kp5_cp1_rotor_onset"]
    r, system = rb.speed_keyed_rotor(c.film(), c.rotor(), cr.SPEED_TABLE)
    brg = next(e for e in r.bearing_elements if e.tag == "gas_film_0")
    K, C = rb.synchronous_table(c.film(), cr.SPEED_TABLE)
    i = 5
    lam = cr.SPEED_TABLE[i]
    k, cc = system.film_coefficients(K[i], C[i], lam)
    omega = system.angular_speed(lam)
    assert np.max(np.abs(brg.K(omega)[:2, :2] / k - 1)) < 1e-4
    assert np.max(np.abs(brg.C(omega)[:2, :2] / cc - 1)) > 0.01


def test_keying_comparison_explains_the_shift():
    # at the true threshold the forward film feeds the whirl (negative effective damping) at its own
    # frequency; keyed to γ = 1 the same film looks much less so (or damped)
    for case_id in ("ps5_kp2_cp10_rotor_onset", "ps10_kp5_cp1_rotor_onset"):
        t = cr.gbcore_threshold(case_id)
        k = rb.keying_comparison(cr.CASES_BY_ID[case_id].film(), t.compressibility, t.gamma)
        assert k.effective_damping_own < 0
        assert k.effective_damping_keyed > k.effective_damping_own
        Z = k.stiffness_own + 1j * t.gamma * k.damping_own
        assert k.forward_impedance_own == pytest.approx(st.mode_impedances(Z)[0], rel=1e-12)


def test_bad_input():
    with pytest.raises(ValueError, match="K̄p must be finite"):
        rb.physical_system(st.SupportedRotor(cr.ROTOR_MASS, 0.1, math.inf, 0.0))
    with pytest.raises(ValueError, match="mass_ratio"):
        rb.physical_system(st.SupportedRotor(cr.ROTOR_MASS, 0.0, 1.0, 1.0))
    with pytest.raises(ValueError, match="mode must be one of"):
        rb.select_mode([], "forward", "middle")
    with pytest.raises(ValueError, match="whirl must be one of"):
        rb.select_mode([], "sideways", "rotor")
    s = rb.physical_system(_rotor())
    with pytest.raises(ValueError, match="shape"):
        rb.build_rotor(s, np.eye(3), np.eye(2))
    with pytest.raises(ValueError, match="lambda_grid"):
        rb.synchronous_table(cr.design_film(5.0), [1.0, 0.5, 2.0, 3.0])
    with pytest.raises(ValueError, match="solver"):
        rb.speed_keyed_map(cr.design_film(5.0), cr.ROTOR_MASS, 0.1, 1.0, [1.0], cr.SPEED_TABLE, solver="matlab")
    c = cr.CASES_BY_ID["ps10_kp5_cp1_rotor_onset"]
    with pytest.raises(ValueError, match="does not change sign in lambda_bracket"):
        rb.ross_threshold(c.film(), c.rotor(), (0.3, 0.5))
    with pytest.raises(ValueError, match="lambda_bracket"):
        rb.ross_threshold(c.film(), c.rotor(), (2.0, 1.0))
    with pytest.raises(ValueError, match="max_iter must be a whole number >= 1; got 0"):
        rb.whirl_mode(c.film(), c.rotor(), 1.0, 0.4, max_iter=0)
    # an iteration that cannot settle in its steps says so (with where it got to), never returns a mode
    with pytest.raises(ValueError, match=r"did not settle at Λ = 1 from γ = 0\.05 in 2 steps"):
        rb.whirl_mode(c.film(), c.rotor(), 1.0, 0.05, max_iter=2)


def test_ledger_entries_fail_loudly_without_ross():
    # (that the ROSS rows agree, within cr.AGREEMENT, is checked on the whole ledger: tests/ledger/test_compute.py)
    # without ROSS an entry is a reported failure, never an agreement
    code = ("import sys; sys.modules['ross'] = None\n"
            "from gbcore import ledger\n"
            "e = ledger.entry('ross.ps10_kp5_cp1_rotor_onset')\n"
            "assert e.status == 'differs', e\n"
            "assert 'computation failed: ImportError' in e.note and 'ross-rotordynamics' in e.note, e.note\n")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_unit_helpers_for_the_bridge():
    b = B
    R, C, L, D = 0.5, 0.001, 1.0, 1.0                     # the design bearing in inches
    omega = units.angular_speed_from_compressibility(1.7, R, C)
    assert b.angular_speed(1.7) == pytest.approx(omega, rel=1e-13)
    assert units.compressibility_number(omega * 60 / (2 * math.pi), R, C) == \
        pytest.approx(1.7, rel=1e-13)
    m = units.rotor_mass_from_parameter(524.9, L, D, C)
    assert units.rotor_mass_parameter(m * units.GRAVITY_IN_S2, L, D, C) == \
        pytest.approx(524.9, rel=1e-13)
    # film damping: C̄ = c C ω/(p_a L D), and it acts like a support C̄p = 12 C̄/Λ (eq. 3.2.4)
    c = units.film_damping_from_coefficient(0.3, 2.0, L, D, C)
    w2 = units.angular_speed_from_compressibility(2.0, R, C)
    assert c * C * w2 / (14.7 * L * D) == pytest.approx(0.3, rel=1e-13)
    assert units.support_damping_parameter(c, L, D, C) == \
        pytest.approx(12 * 0.3 / 2.0, rel=1e-13)
    assert units.film_stiffness_from_coefficient(np.array([[1.0, -2.0]]), 1.0, 1.0, 0.001) == \
        pytest.approx(np.array([[14700.0, -29400.0]]), rel=1e-14)
    assert units.si_from_lbf_per_in(units.lbf_per_in_from_si(3.0e6)) == pytest.approx(3.0e6, rel=1e-14)
    assert units.si_from_lbf_s_per_in(units.lbf_s_per_in_from_si(250.0)) == pytest.approx(250.0, rel=1e-14)
    assert units.kg_from_lbf_s2_per_in(units.mass_lbf_s2_in_from_kg(1.3)) == pytest.approx(1.3, rel=1e-14)
    with pytest.raises(ValueError, match="compressibility"):
        units.film_damping_from_coefficient(0.3, 0.0, 1.0, 1.0, 0.001)
    with pytest.raises(ValueError, match="stiffness_coefficient"):
        units.film_stiffness_from_coefficient(float("nan"), 1.0, 1.0, 0.001)
    with pytest.raises(ValueError, match="damping_coefficient"):
        units.film_damping_from_coefficient(np.array([1.0, np.inf]), 1.0, 1.0, 1.0, 0.001)
    with pytest.raises(ValueError, match="rotor_mass_param"):
        units.rotor_mass_from_parameter(-1.0, 1.0, 1.0, 0.001)
