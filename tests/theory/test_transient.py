"""Orbits in time on the transient full film: the system, its Jacobian, growth against the eigenvalue, contact."""
import json
import math

import numpy as np
import pytest

from gbcore.theory import film
from gbcore.theory import reynolds as R
from gbcore.theory import reynolds_dynamic as rd
from gbcore.theory import stability as st
from gbcore.theory import transient as tr

G24 = R.ReynoldsGrid(24, 6)
DESIGN = film.FilmParameters(5.0, 1.0, 1.0, "orifice", 1.5, 1.0, increments=100)
ROTOR = st.SupportedRotor(524.9, 0.1, 10.0, 10.0)
RIG = film.FilmParameters(4.06, 1.0, 0.82, "inherent", 1.46, 0.6, increments=100)


@pytest.fixture(scope="module")
def design_film():
    return rd.FullFilm(DESIGN, load=0.2, grid=G24)


def test_fast_flow_is_the_solver_flow():
    b = R.ReynoldsBearing(1.0, 2.0, 1.0, "orifice", 0.7, 1.5)
    r = np.linspace(0.0, 1.0, 20001)
    m1, d1 = R.restrictor_flow(b)(r)
    m2, d2 = tr.restrictor_flow_fast(0.7)(r)
    assert np.abs(m1 - m2).max() < 1e-15
    assert np.abs(d1 - d2).max() < 1e-12 * np.abs(d1).max()


@pytest.mark.parametrize("params,rotor", [(DESIGN, ROTOR), (RIG, st.SupportedRotor(1920.0, 0.385, 2.8, 156.0)),
                                          (DESIGN, st.SupportedRotor(524.9, 0.1, math.inf, 0.0))])
def test_jacobian_matches_finite_differences(params, rotor):
    f = rd.FullFilm(params, load=0.2, grid=G24)
    s = tr.OrbitSystem(f, rotor, 0.9)
    rng = np.random.default_rng(2)
    y = np.concatenate([rng.normal(0, 0.02, s.n), rng.normal(0, 0.03, 8)])
    J = s.jacobian(0.0, y).toarray()
    h = 1e-6
    Jn = np.empty_like(J)
    for k in range(y.size):
        e = np.zeros_like(y)
        e[k] = h
        Jn[:, k] = (s.rhs(0.0, y + e) - s.rhs(0.0, y - e)) / (2 * h)
    assert np.abs(J - Jn).max() < 1e-6 * np.abs(Jn).max()


def test_equilibrium_is_steady(design_film):
    s = tr.OrbitSystem(design_film, ROTOR, 1.0)
    assert np.abs(s.rhs(0.0, s.equilibrium())).max() < 1e-9


def test_linearized_time_domain_eigenvalues_are_the_frequency_domain_roots(design_film):
    # the eigenvalues of the integrated system, linearized, are the roots of Δ(s) with the full film's Z̄(s)
    s = tr.OrbitSystem(design_film, ROTOR, 1.0)
    ev = np.linalg.eigvals(s.jacobian(0.0, s.equilibrium()).toarray())
    ev = ev[ev.imag > 1e-3]
    lead = ev[np.argsort(-ev.real)][:2]
    for s0 in lead:
        me = rd.mode_eigenvalue(s.lin, ROTOR, s0)
        assert abs(me.s - s0) < 1e-10
        assert me.residual < 1e-12


@pytest.mark.parametrize("lam,sign", [(0.82, -1), (1.14, +1)])
def test_orbit_growth_against_the_eigenvalue(design_film, lam, sign):
    # the run starts on the least stable mode; the integrator's error (rtol = 1e-5, time-step study of
    # benchmarks/bench_orbit.py: the growth moves by < 5e-4 relative from rtol 1e-5 to 1e-6) and the
    # nonlinearity of a 0.01-clearance whirl leave a gap well below 2e-3 relative
    o = tr.orbit(design_film, ROTOR, lam, periods=20, amplitude=0.01)
    assert o.valid and o.outcome == ("decays" if sign < 0 else "grows")
    assert np.sign(o.growth_per_period) == sign
    assert o.growth_per_period == pytest.approx(o.linear_growth_per_period, rel=2e-3)
    assert o.whirl_ratio == pytest.approx(o.linear.whirl_ratio, rel=1e-3)
    assert o.whirl == "forward"
    assert o.journal.shape == (o.time.size, 2) and o.sleeve.shape == (o.time.size, 2)
    assert np.all(np.isfinite(o.journal))
    d = o.as_dict(samples=True)
    json.dumps(d, allow_nan=False)


def test_orbit_locates_the_threshold(design_film):
    # near the threshold (Λ = 0.956 on this grid) the growth rates are small and the test is absolute: the
    # integration error at rtol = 1e-5 is about 1.6e-5 per period (4e-6 at 1e-6; the nonlinearity of a
    # 0.01-0.03 whirl is below 3e-6), so 5e-5 per period, i.e. the threshold to 3e-4 in Λ (dg/dΛ = 0.19)
    signs = []
    for lam in (0.94, 0.97):
        o = tr.orbit(design_film, ROTOR, lam, periods=15, amplitude=0.01)
        assert abs(o.growth_per_period - o.linear_growth_per_period) < 5e-5
        signs.append(np.sign(o.growth_per_period))
    assert signs == [-1, 1]


def test_contact_is_reported_not_a_crash(design_film):
    # far above the threshold a large whirl closes the film within two periods (contact taken at H = 0.1
    # here to keep the run short; the default is 0.02)
    o = tr.orbit(design_film, ROTOR, 2.0, periods=30, amplitude=0.6, contact_film=0.1, rtol=1e-4)
    assert o.outcome == "contact" and "contact" in o.message
    # fewer than four whirl periods before contact: a growth rate is given but the run is not "valid"
    assert not o.valid and math.isfinite(o.growth_per_period) and o.growth_per_period > 0
    assert o.min_film == pytest.approx(0.1, abs=1e-6)
    assert o.periods < 30
    assert np.all(np.isfinite(o.journal)) and math.isfinite(o.amplitude)
    json.dumps(o.as_dict(samples=True), allow_nan=False)


def test_rigid_support_keeps_the_sleeve_still():
    f = rd.FullFilm(DESIGN, load=0.2, grid=G24)
    o = tr.orbit(f, st.SupportedRotor(524.9, 0.1, math.inf, 0.0), 1.0, periods=6, amplitude=0.01, late=0.0)
    assert np.abs(o.sleeve).max() == 0.0
    assert o.valid and o.growth_per_period == pytest.approx(o.linear_growth_per_period, rel=5e-3)


@pytest.mark.parametrize("kw,match", [(dict(amplitude=1.0), "amplitude"), (dict(amplitude=0.0), "amplitude"),
                                      (dict(periods=0.0), "periods"), (dict(periods=-3.0), "periods"),
                                      (dict(amplitude=0.9, contact_film=0.2), "contact film"),
                                      (dict(rtol=0.5), "rtol"),
                                      (dict(start="kick"), "start")])
def test_bad_input(design_film, kw, match):
    args = dict(periods=5.0, amplitude=0.01)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        tr.orbit(design_film, ROTOR, 1.0, **args)


def test_grid_cap():
    f = rd.FullFilm(DESIGN, load=0.2, grid=R.ReynoldsGrid(24, 60))
    with pytest.raises(ValueError, match="n_zeta <= 48"):
        tr.orbit(f, ROTOR, 1.0, periods=5.0)


def test_massless_sleeve_is_refused(design_film):
    with pytest.raises(ValueError, match="mass_ratio"):
        tr.orbit(design_film, st.SupportedRotor(524.9, 0.0, 10.0, 10.0), 1.0, periods=5.0)


def test_a_run_of_four_periods_is_fitted_when_the_measured_whirl_is_a_little_slower():
    """Four whirl periods asked for hold four periods of the measured whirl even when it comes out slower by a
    part in a million (the count was rounded down to three and the orbit reported 'too few whirl periods')."""
    from gbcore.theory.transient import _fit

    period = 2.0 * np.pi / 0.5
    t = np.linspace(0.0, 4.0 * period, 4 * 32 + 1)
    q = np.exp(-0.01 * t / period)[:, None] * np.column_stack([np.cos(0.5 * t), np.sin(0.5 * t)] * 2)
    amps, growth, n = _fit(t, q, period * (1.0 + 2e-7), 0.0)
    assert n == 4 and len(amps) == 4
    assert growth == pytest.approx(-0.01, rel=1e-2)      # (per-period RMS of 32 samples)
    # a run that really is shorter than four periods is not counted as four
    assert _fit(t[: 3 * 32 + 17], q[: 3 * 32 + 17], period, 0.0)[2] == 3
