"""The compiled film kernel (gbcore.theory.film_kernel) against the numpy reference (engine="numpy").

The two are meant to agree to the last bit; the contract held here is 1e-12
relative, with an absolute floor of 1e-13 of the largest entry for entries
that are nearly zero.  The sweep is deterministic (a seeded generator):
supply pressures 1 (hydrodynamic), 2, 5, 10; L/D 0.5-2; orifice and inherent
feed, choked and unchoked; Λ 0-20; γ with exact zeros; ε₀ 0-0.9; m = 10 and
100 (the latter takes numpy's split pairwise summation); every named model
variant plus κ ≠ 2.
"""
import dataclasses
import itertools

import numpy as np
import pytest

from gbcore.theory import film, film_kernel
from gbcore.theory.film import FILM_MODELS, FilmParameters, FilmModel
from gbcore.theory.stability import LoadedFilm

RTOL = 1e-12
FLOOR = 1e-13

ALL_VARIANTS = dict(FILM_MODELS)
ALL_VARIANTS["kappa-2.4"] = dataclasses.replace(film.REFERENCE, squeeze_factor=2.4, name="κ = 2.4")
ALL_VARIANTS["frozen+concentric+kappa"] = FilmModel(concentric_coefficients=True, frozen_film=True,
                                                       squeeze_factor=1.7, name="all switches")

PRESSURES = (1.0, 2.0, 5.0, 10.0)
FEEDS = ("orifice", "inherent")
FEEDING = (0.2, 2.5)          # small Λ_s: unchoked at every P̄_s; large: choked at P̄_s = 5, 10
INCREMENTS = (10, 100)
LD = (0.5, 1.0, 2.0)


def _films():
    for k, (ps, feed, lam_s, m, vk) in enumerate(itertools.product(PRESSURES, FEEDS, FEEDING, INCREMENTS,
                                                                   ALL_VARIANTS)):
        ld = LD[k % len(LD)]
        yield pytest.param(FilmParameters(ps, ld, lam_s, feed, 1.4, 0.8, 1.4, m, ALL_VARIANTS[vk]),
                           id=f"Ps{ps:g}-LD{ld:g}-{feed}-Ls{lam_s:g}-m{m}-{vk}")


FILMS = list(_films())


def _points(seed: int, n: int = 24):
    """Λ in [0, 20], γ in [0, 2] with exact zeros, ε₀ in [0, 0.9], edges included."""
    rng = np.random.default_rng(seed)
    lam = np.concatenate([[0.0, 0.0, 20.0, 1e-3, 3.0, 3.0], rng.uniform(0.0, 20.0, n - 6)])
    gam = np.concatenate([[0.0, 0.7, 0.0, 0.0, 0.0, 0.5], rng.uniform(0.0, 2.0, n - 6)])
    gam[rng.integers(6, n, 3)] = 0.0
    eps = np.concatenate([[0.0, 0.9, 0.5, 0.0, 0.3, 0.3], rng.uniform(0.0, 0.9, n - 6)])
    return lam, gam, eps


def assert_agree(kernel, reference, what=""):
    kernel, reference = np.asarray(kernel), np.asarray(reference)
    assert kernel.shape == reference.shape and kernel.dtype == reference.dtype, what
    both_nan = np.isnan(kernel) & np.isnan(reference)       # e.g. the attitude where there is no film force
    kernel, reference = np.where(both_nan, 0.0, kernel), np.where(both_nan, 0.0, reference)
    scale = np.max(np.abs(reference), initial=0.0)
    err = np.abs(kernel - reference)
    ok = err <= RTOL * np.abs(reference) + FLOOR * scale
    assert np.all(ok), f"{what}: worst {np.max(err / np.maximum(np.abs(reference), 1e-300)):.3g} relative"


def _eval_both(fn, *args):
    try:
        ref = fn(*args, engine="numpy")
    except ValueError as exc:
        with pytest.raises(ValueError) as info:
            fn(*args)
        assert str(info.value) == str(exc)
        return None, None
    return fn(*args), ref


# --------------------------------------------------------------------------- the sweep

def test_sweep_covers_choked_and_unchoked_feeds():
    fed = [p.values[0].feed_solution() for p in FILMS if p.values[0].supply_pressure > 1.0]
    assert any(f.choked for f in fed) and any(not f.choked for f in fed)
    assert {p.values[0].feed for p in FILMS} == set(FEEDS)


@pytest.mark.parametrize("params", FILMS)
def test_impedance_and_coefficients_agree_with_numpy(params):
    lam, gam, eps = _points(int(10 * params.supply_pressure) + len(params.feed) + params.increments)
    k, ref = _eval_both(film.dynamic_coefficients, params, lam, eps, gam)
    if k is None:
        pytest.skip("ill-conditioned here (both engines raise the same error)")
    assert_agree(k[0], ref[0], "K̄")
    assert_agree(k[1], ref[1], "C̄")
    z, zref = _eval_both(film.film_impedance, params, lam, eps, gam)
    assert_agree(z, zref, "Z̄")
    # a 2-D grid (what the threshold search asks for) and single points given as scalars
    L, G = np.meshgrid(lam[:7], gam[:5], indexing="ij")
    assert_agree(film.film_impedance(params, L, 0.2, G), film.film_impedance(params, L, 0.2, G, engine="numpy"))
    for i in (0, 1, 4, 9):
        args = (params, float(lam[i]), float(eps[i]), float(gam[i]))
        assert_agree(film.film_impedance(*args), film.film_impedance(*args, engine="numpy"), f"point {i}")


@pytest.mark.parametrize("feed", FEEDS)
def test_supply_just_above_ambient(feed):
    """P̄_s − 1 of 1e-9 and of one ulp: the restrictor stiffness is ~1e8 and ~1e15 (it goes as 1/(P̄_s − 1)), the march
    carries u'(0) as its unknown; both engines agree.  In the limit the feed plane is held at ambient, so the bearing
    is two hydrodynamic bearings of half its length: the film of L/D = 1 one ulp above ambient is, to round-off, the
    hydrodynamic film of L/D = 1/2 (on the same nodes), not that of its own length."""
    lam, gam, eps = _points(3, 8)
    z = {}
    for rise in (1e-9, np.spacing(1.0)):
        params = FilmParameters(1.0 + rise, 1.0, 0.5, feed, 1.4, 0.8, 1.4, 10, film.REFERENCE)
        z[rise] = film.film_impedance(params, lam, eps, gam)
        assert_agree(z[rise], film.film_impedance(params, lam, eps, gam, engine="numpy"), f"Z̄, P̄s − 1 = {rise:g}")
    first, last = z.values()
    half = film.film_impedance(FilmParameters(1.0, 0.5, 0.5, feed, 1.4, 0.8, 1.4, 5, film.REFERENCE), lam, eps, gam)
    own = film.film_impedance(FilmParameters(1.0, 1.0, 0.5, feed, 1.4, 0.8, 1.4, 10, film.REFERENCE), lam, eps, gam)
    scale = np.max(np.abs(half))
    assert np.max(np.abs(last - half)) <= 1e-12 * scale
    assert np.max(np.abs(first - half)) <= 1e-7 * scale
    assert np.max(np.abs(own - half)) > 0.1 * scale          # the limit is not the hydrodynamic bearing P̄s = 1


@pytest.mark.parametrize("params", FILMS[::4])
def test_steady_state_agrees_with_numpy(params):
    lam, _, eps = _points(7)
    s, ref = _eval_both(film.steady_state, params, lam, eps)
    if s is None:
        pytest.skip("ill-conditioned here")
    for f in dataclasses.fields(ref):
        assert_agree(getattr(s, f.name), getattr(ref, f.name), f.name)
    s0, ref0 = film.steady_state(params, 2.0, 0.4), film.steady_state(params, 2.0, 0.4, engine="numpy")
    for f in dataclasses.fields(ref0):
        assert_agree(getattr(s0, f.name), getattr(ref0, f.name), f.name)


@pytest.mark.parametrize("params", FILMS[::4])
@pytest.mark.parametrize("load", [0.0, 0.02, 0.2, 1.5])
def test_load_solve_agrees_with_brentq(params, load):
    lam = np.array([0.05, 0.3, 1.0, 2.5, 6.0, 13.0, 20.0])
    s, ref = _eval_both(film.eccentricity_for_load, params, lam, load)
    if s is None:
        return   # the film cannot carry it (or is ill-conditioned): same message from both engines
    for f in dataclasses.fields(ref):
        assert_agree(getattr(s, f.name), getattr(ref, f.name), f.name)
    assert np.all((s.eccentricity >= 0.0) & (s.eccentricity < 1.0))
    # the round trip W̄ → ε₀ → W̄ (loses digits as ε₀ → 1, where η = √(1 − ε₀²) is tiny)
    np.testing.assert_allclose(film.steady_state(params, lam, s.eccentricity).load, load, rtol=1e-7, atol=1e-15)


def test_load_solve_scalar_and_broadcast_shapes():
    p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
    for lam, w in [(2.0, 0.2), (np.array([1.0, 2.0]), 0.2), (2.0, np.array([0.1, 0.3])),
                   (np.array([[1.0], [2.0]]), np.array([0.1, 0.2, 0.4]))]:
        s, ref = film.eccentricity_for_load(p, lam, w), film.eccentricity_for_load(p, lam, w, engine="numpy")
        for f in dataclasses.fields(ref):
            assert np.shape(getattr(s, f.name)) == np.shape(getattr(ref, f.name))
            assert_agree(getattr(s, f.name), getattr(ref, f.name), f.name)


def test_hydrodynamic_film_cannot_carry_a_load_at_zero_speed():
    p = FilmParameters(1.0, 1.0, 0.0)
    for engine in film.ENGINES:
        with pytest.raises(ValueError, match=r"cannot carry load W̄ = 0.2 at Λ = 0 "):
            film.eccentricity_for_load(p, np.array([1.0, 0.0, 2.0]), 0.2, engine=engine)
    with pytest.raises(ValueError, match="cannot carry"):
        LoadedFilm(p, load=0.2).impedance(np.array([0.0, 1.0]), 0.5)


# --------------------------------------------------------------------------- γ = 0, errors, LoadedFilm

def test_zero_frequency_damping_is_the_exact_limit_in_the_kernel_too():
    p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
    _, c0 = film.dynamic_coefficients(p, 2.0, 0.3, 0.0)
    _, c1 = film.dynamic_coefficients(p, 2.0, 0.3, 1e-5)
    np.testing.assert_allclose(c0, c1, rtol=1e-6, atol=1e-9)
    assert_agree(c0, film.dynamic_coefficients(p, 2.0, 0.3, 0.0, engine="numpy")[1])


def test_ill_conditioning_raises_the_same_error():
    p = FilmParameters(2.0, 20.0, 1.0, increments=200)     # L/D = 20: e^{δ Re√E} is far beyond 1e10
    msgs = []
    for engine in film.ENGINES:
        with pytest.raises(ValueError, match="ill-conditioned") as info:
            film.film_impedance(p, np.array([1.0, 50.0]), 0.1, 0.5, engine=engine)
        msgs.append(str(info.value))
        with pytest.raises(ValueError, match="ill-conditioned") as info:
            film.eccentricity_for_load(p, 50.0, 0.2, engine=engine)
        msgs.append(str(info.value))
    assert msgs[0] == msgs[2] and msgs[1] == msgs[3]
    # G_1's backward channel grows faster than G_0: it alone can trip the check
    q = FilmParameters(2.0, 20.0, 1.0)
    film.eccentricity_for_load(q, 50.0, 0.2)
    with pytest.raises(ValueError, match="ill-conditioned"):
        film.film_impedance(q, 50.0, 0.1, 0.5)


@pytest.mark.parametrize("args", [(-1.0, 0.1, 0.5), (1.0, 1.0, 0.5), (1.0, 0.1, -0.5), (np.nan, 0.1, 0.5),
                                  (1.0, 0.1, np.inf), ("fast", 0.1, 0.5)])
def test_invalid_inputs_give_the_reference_messages(args):
    p = FilmParameters(5.0, 1.0, 1.0)
    with pytest.raises(ValueError) as ref:
        film.film_impedance(p, *args, engine="numpy")
    with pytest.raises(ValueError) as ker:
        film.film_impedance(p, *args)
    assert str(ker.value) == str(ref.value)
    with pytest.raises(ValueError, match="engine"):
        film.film_impedance(p, 1.0, 0.1, 0.5, engine="fortran")


@pytest.mark.parametrize("params", [FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
                                    FilmParameters(1.0, 1.0, 0.0),
                                    FilmParameters(2.0, 0.7, 0.5, "inherent", film_model=film.PRINTOUT_HYPOTHESIS)])
def test_loaded_film_takes_eps0_and_impedance_from_one_pass(params):
    lf = LoadedFilm(params, load=0.2)
    lam = np.linspace(0.5, 10.0, 9)
    gam = np.linspace(0.0, 1.5, 7)
    L, G = lam[:, None], gam[None, :]
    eps = film.eccentricity_for_load(params, lam, 0.2, engine="numpy").eccentricity
    assert_agree(lf.eccentricity(lam), eps, "ε₀")
    assert_agree(lf.eccentricity(lam), lf.eccentricity(lam, engine="numpy"), "ε₀")
    ref = film.film_impedance(params, np.broadcast_to(L, (9, 7)), np.broadcast_to(eps[:, None], (9, 7)),
                              np.broadcast_to(G, (9, 7)), engine="numpy")
    assert_agree(lf.impedance(L, G), ref, "Z̄ grid")
    # the Newton stencil and a single point, as the threshold search asks for them
    h = 1e-6
    Ls = np.array([2.0, 2.0 + h, 2.0 - h, 2.0, 2.0])
    Gs = np.array([0.4, 0.4, 0.4, 0.4 + h, 0.4 - h])
    assert_agree(lf.impedance(Ls, Gs), lf.impedance(Ls, Gs, engine="numpy"), "stencil")
    z = lf.impedance(2.0, 0.4)
    assert z.shape == (2, 2)
    assert_agree(z, lf.impedance(2.0, 0.4, engine="numpy"), "point")
    assert np.shape(lf.eccentricity(2.0)) == ()
    fixed = LoadedFilm(params, eps0=0.3)
    assert_agree(fixed.impedance(L, G), film.film_impedance(params, L, 0.3, G, engine="numpy"), "fixed ε₀")


def test_kernel_constants_and_result_types_are_frozen():
    p = FilmParameters(5.0, 1.0, 1.0)
    c = film_kernel.film_constants(p)
    assert c is film_kernel.film_constants(p)
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.packed = None
    with pytest.raises(ValueError):
        c.profiles[0, 0] = 2.0
    r = film_kernel.evaluate(p, np.array([1.0, 2.0]), 0.5, eps0=0.1)
    assert r.impedance.shape == (2, 2, 2) and r.status.tolist() == [0, 0]
    assert isinstance(film_kernel.NUMPY_FUSES_COMPLEX_MULTIPLY, bool)
