"""The book's figure functions, compared as images with stored baselines (pytest-mpl).

Every function of :mod:`gbcore.views.plotting` that draws a figure of the book is called
here on small inputs made in the test (synthetic curves with the shape of the real
results, or a closed-form computation that takes milliseconds), so the whole file runs
in a few seconds and needs no cached physics.  What is under test is the drawing: the
curves, their colours and line styles, the axis labels and ticks, the legends and the
markers of curve ends.  A change to any of them changes the image, and the comparison
fails until the baseline is regenerated on purpose::

    .venv/bin/python -m pytest tests/views/test_figures.py --mpl-generate-path=tests/views/baseline

``make test`` runs this file with ``--mpl``; without that flag pytest-mpl only checks
that each function returns a figure.  nbval keeps checking the book's numbers.

Tolerance
---------
:data:`TOLERANCE` is the largest root-mean-square difference of the two images, on
matplotlib's 0-255 scale, that still passes.  The baselines are drawn with the pinned
matplotlib (its own FreeType and its bundled DejaVu Sans) and the book's style
(:data:`gbcore.views.plotting.BOOK_STYLE`), so on the environment of ``environment.txt``
two drawings of a figure are identical (RMS 0.0, measured).  The tolerance of 1.0 leaves
room only for sub-pixel anti-aliasing differences between machines, and is an order of
magnitude below what a reader would notice.  Measured on the stability map at the 72 dpi
of the baselines: one word added to an axis label, RMS 8.8; "K̄p" written "Kp", 20.4; a
curve's end marker missing, 19.5; one curve shifted by 3 %, 10.6; one colour of the
legend changed, 11.6.  The last test of this file checks the label and the marker.
"""
from __future__ import annotations

from types import SimpleNamespace as NS

import numpy as np
import pytest

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from gbcore.theory.stability import BoundaryCurve  # noqa: E402
from gbcore.thesis.maps import SynchronousCurves  # noqa: E402
from gbcore.views.plotting import ausman as pa  # noqa: E402
from gbcore.views.plotting import beyond as pb  # noqa: E402
from gbcore.views.plotting import film as pf  # noqa: E402
from gbcore.views.plotting import orings as po  # noqa: E402
from gbcore.views.plotting import reynolds as prey  # noqa: E402
from gbcore.views.plotting import rig as pr  # noqa: E402
from gbcore.views.plotting import ross as pross  # noqa: E402
from gbcore.views.plotting import stability as ps  # noqa: E402

#: largest RMS difference (0-255 scale) between a figure and its baseline (see the module docstring)
TOLERANCE = 1.0
#: resolution of the baselines: enough to resolve every line and letter at the book's sizes, small files
BASELINE_DPI = 72

compare = pytest.mark.mpl_image_compare(baseline_dir="baseline", tolerance=TOLERANCE, style="default",
                                        savefig_kwargs={"dpi": BASELINE_DPI})


# --------------------------------------------------------------------------- synthetic inputs


def _curve(cp, label, kp, lam, gam, ends=("domain", "domain")):
    kp, lam, gam = (np.asarray(x, float) for x in (kp, lam, gam))
    mode = "rotor" if label == "lower" else "bearing"
    return BoundaryCurve(cp, "forward", kp, lam, gam, np.array(["onset"] * len(kp)), np.array([mode] * len(kp)), ends)


def _map():
    """A map with the features of Fig. 3.4.8: a flat lower boundary, a folded one, an upper one, a γ-window end."""
    k = np.geomspace(100.0, 0.1, 40)
    flat = _curve(0.0, "lower", k, 0.3 + 0.65 * k / (1 + k), 0.4 + 0.09 * k / (1 + k))
    kf = np.concatenate([np.geomspace(100.0, 2.0, 25), np.geomspace(2.0, 2.3, 8)])
    lf = np.concatenate([0.95 + 2.0 / np.geomspace(100.0, 2.0, 25) ** 1.5, np.linspace(1.8, 10.0, 8)])
    folded = _curve(10.0, "lower", kf, lf, np.linspace(0.49, 0.05, 33))
    upper = _curve(1.0, "upper", np.geomspace(7.5, 0.1, 30), np.linspace(10.0, 4.2, 30), np.linspace(0.35, 0.38, 30))
    soft = _curve(0.1, "lower", np.geomspace(100.0, 0.13, 30), np.linspace(0.95, 5.8, 30), np.linspace(0.49, 0.019, 30))
    return {0.0: [flat], 0.1: [soft], 1.0: [upper], 10.0: [folded]}


def _synchronous():
    k = np.geomspace(0.1, 100.0, 25)
    return SynchronousCurves(k, 0.1 + 0.3 * k / (1 + k), 1.6 + 0.1 * k)


# --------------------------------------------------------------------------- chapter 3b: stability


@compare
def test_stability_map():
    return ps.plot_stability_map(_map(), synchronous=_synchronous(), lambda_range=(0.1, 10.0))


@compare
def test_stability_map_gamma():
    fig = ps.plot_stability_map(_map(), quantity="gamma", lambda_range=(0.1, 10.0))
    fig.axes[0].set_ylim(0.0, 0.8)
    return fig


@compare
def test_mass_effect():
    m = _map()
    return ps.plot_mass_effect({0.05: m[1.0] + m[10.0], 0.1: m[0.0], 0.2: m[0.1]})


@compare
def test_printout():
    lam = np.round(np.arange(0.6, 1.001, 0.05), 2)
    blocks = [NS(support_stiffness=10.0, compressibility=lam, error=-0.66 + 0.75 * (lam - 0.6) ** 0.8),
              NS(support_stiffness=4.0, compressibility=lam, error=-0.07 + 0.07 * (lam - 0.6))]
    clean = NS(choked_flow_without_sqrt_k=False, concentric_coefficients=False, frozen_film=False, squeeze_factor=2.0)
    fit = NS(choked_flow_without_sqrt_k=True, concentric_coefficients=True, frozen_film=False, squeeze_factor=2.19)
    comps = [NS(block=b, variant=v, error=b.error * s) for v, s in ((clean, 0.85), (fit, 1.0)) for b in blocks]
    return ps.plot_printout(comps)


@compare
def test_lund_check():
    lam = np.linspace(0.25, 10.0, 30)
    par = np.where(lam < 0.6, np.nan, 2.0 + 0.01 * lam)
    return ps.plot_lund_check({"P̄s = 2, ε0 = 0.1": (lam, None, par), "P̄s = 2, ε0 = 0.5": (lam, None, 3.5 + 3 / lam)})


@compare
def test_synchronous():
    return ps.plot_synchronous({"hydrodynamic": _synchronous(), "P̄s = 5": SynchronousCurves(
        _synchronous().support_stiffness, 0.2 * _synchronous().lower, 2.0 * _synchronous().upper)},
        colours=ps.pressure_colours((1.0, 5.0)))


# --------------------------------------------------------------------------- chapter 3a: the film


def _coefficients(x):
    k = np.stack([np.stack([1 + 0.1 * x, 0.6 - 0.1 * x], -1), np.stack([-0.6 + 0.05 * x, 1 + 0.08 * x], -1)], -2)
    c = np.stack([np.stack([0.3 + 0.0 * x, -1.2 + 0.2 * x], -1), np.stack([1.2 - 0.2 * x, 0.25 + 0.0 * x], -1)], -2)
    return k, c


@compare
def test_load_curves():
    lam = np.linspace(0, 5, 26)
    return pf.plot_load_curves(lam, {"P̄s = 2, ε0 = 0.1": 0.3 + 0.02 * lam, "P̄s = 5, ε0 = 0.1": 0.5 + 0.01 * lam,
                                     "P̄s = 5, choked flow without √k": 0.45 + 0.01 * lam},
                               dashed=("P̄s = 5, choked flow without √k",))


@compare
def test_locus():
    lam = np.linspace(0.4, 10, 30)
    labels = ("hydrodynamic", "P̄s = 5")
    return pf.plot_locus({k: lam for k in labels}, {labels[0]: 0.9 / lam ** 0.5, labels[1]: 0.12 + 0 * lam},
                         {labels[0]: 70 / lam ** 0.3, labels[1]: 10 * lam / (1 + lam)}, 0.2,
                         colours=ps.pressure_colours((1.0, 5.0)))


@compare
def test_coefficients():
    x = np.linspace(0, 5, 21)
    k, c = _coefficients(x)
    return pf.plot_coefficients(x, k, c, "compressibility number Λ", "")


@compare
def test_frequency_dependence():
    g = np.linspace(0, 2, 21)
    return pf.plot_frequency_dependence(g, {"Λ = 5": _coefficients(g), "Λ = 10": _coefficients(2 * g)}, "")


@compare
def test_hydrostatic_stiffness():
    p = np.linspace(1, 12, 23)
    return pf.plot_hydrostatic_stiffness(p, {"clean theory": 0.25 * (p - 1) ** 0.8,
                                             "choked flow without √k": 0.22 * (p - 1) ** 0.8}, thesis_point=(5.0, 1.43))


# --------------------------------------------------------------------------- chapter 2: the full film


@compare
def test_reynolds_comparison():
    e = np.array([0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    table = [NS(label=f"case {k}", eccentricity=e, load_full=(k + 1) * e, load_linearized=(k + 1) * e * (1 + s * e ** 2),
                load_gap_percent=100 * s * e ** 2, attitude_full_deg=70 - 20 * k - 30 * e,
                attitude_linearized_deg=70 - 20 * k - 25 * e) for k, s in enumerate((-0.5, 0.3, 1.2))]
    return prey.comparison(table)


@compare
def test_pressure_field():
    th = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    z = np.linspace(0, 1, 12)
    p = 1 + 3 * (1 - z[None, :]) * (1 + 0.3 * np.cos(th[:, None] - 3))
    sol = NS(theta=th, zeta=z, pressure=p, bearing=NS(supply_pressure=5.0), compressibility=5.0, eccentricity=0.5)
    return prey.pressure_field(sol)


# --------------------------------------------------------------------------- chapter 3c: ROSS


@compare
def test_keyed_thresholds():
    m = _map()[10.0]
    pts = [NS(kind="onset", support_stiffness=k, compressibility=1.2, gamma=0.3) for k in (10.0, 30.0, 100.0)] + \
          [NS(kind="cessation", support_stiffness=k, compressibility=2.4, gamma=0.2) for k in (10.0, 30.0, 100.0)]
    return pross.plot_keyed_thresholds(m, {"keyed to speed (exact)": pts},
                                       [(2.0, NS(compressibility=3.1, gamma=0.11)), (30.0, NS(compressibility=1.0, gamma=0.48))])


# --------------------------------------------------------------------------- chapter 5: O-rings


@compare
def test_resonance_curves():
    f = np.linspace(40, 300, 120)

    def response(fn, zeta):
        r = f / fn
        amp = 1e-4 / np.sqrt((1 - r ** 2) ** 2 + (2 * zeta * r) ** 2)
        return NS(frequency_hz=f, amplitude_in=amp, phase_rad=np.arctan2(2 * zeta * r, 1 - r ** 2))

    return po.plot_resonance_curves([("nitrile 60, 10 lbf", response(80, 0.1)), ("silicon 75, 3 lbf", response(130, 0.2))])


@compare
def test_frequency_trend():
    pts = [NS(material="nitrile 60", source="worked example", frequency_hz=80.0, stiffness_lbf_in=12774.0,
              damping_lbf_s_in=6.83),
           NS(material="silicon 75", source="table", frequency_hz=128.0, stiffness_lbf_in=5400.0, damping_lbf_s_in=0.83),
           NS(material="viton 60", source="section 6.3", frequency_hz=250.0, stiffness_lbf_in=None, damping_lbf_s_in=11.6)]

    class Law:
        def __init__(self, v, n):
            self.v, self.exponent = v, n

        def __call__(self, f):
            return self.v * (np.asarray(f) / 80.0) ** self.exponent

    return po.plot_frequency_trend(pts, (Law(12774.0, 0.44), Law(6.83, -0.34)))


@compare
def test_reduction_study():
    rng = np.random.default_rng(0)
    studies = [(name, NS(damping_bandwidth=b + 0.03 * rng.standard_normal(40), damping_energy=1 + 0.02 * rng.standard_normal(40),
                         true_damping_lbf_s_in=1.0)) for name, b in (("viscous", 1.0), ("rubber, fitted", 1.37))]
    return po.plot_reduction_study(studies)


# --------------------------------------------------------------------------- chapters 4 and 6, the design page


def _thresholds(name, scale):
    p = np.arange(30.0, 81.0, 10.0)
    return [NS(gauge_psi=x, speed_rpm=scale * (20000 + 500 * x), synchronous_rpm={"lower": 7000 + 30 * x}) for x in p]


@compare
def test_film_stiffness():
    p = np.arange(30.0, 81.0, 10.0)
    return pr.plot_film_stiffness(p, {cd: cd * 600 * p for cd in (1.0, 0.8, 0.6)})


@compare
def test_threshold_speeds():
    curves = {"silicon 75": _thresholds("silicon 75", 1.3), "rigid (Araldite)": _thresholds("rigid", 0.8)}
    return pr.plot_threshold_speeds(curves, thesis_points=[(45.0, 40000.0, "thesis")],
                                    bounds=[(45.0, 42500.0, "measured: stable")],
                                    dashed={"viton 60, another model": _thresholds("viton", 1.1)})


@compare
def test_turbine_balance():
    n = np.linspace(1000, 190000, 50)
    return pr.plot_turbine_balance(n, {"η = 1": 1e-6 * n * (190000 - n), "η = 0.25": 0.25e-6 * n * (190000 - n)},
                                   1e-9 * n ** 2, marks=[(42500, "42,500 rpm")])


@compare
def test_design_sweep():
    x = np.array([0.5, 2.0, 10.0, 50.0, 200.0])
    results = [NS(thresholds=[NS(kind="onset", speed_rpm=s)], search_rpm=(1000.0, 100000.0), first_onset_rpm=s,
                  synchronous_rpm={"lower": 8400.0}) for s in (20700.0, 21900.0, 28500.0, 35100.0, 25500.0)]
    results.append(NS(thresholds=[], search_rpm=(1000.0, 100000.0), first_onset_rpm=None, synchronous_rpm={"lower": 8500.0}))
    return pr.plot_design_sweep(np.append(x, 500.0), results, "support damping per bearing, lbf s/in",
                                operating_rpm=30000.0, logx=True)


# --------------------------------------------------------------------------- Appendix II and chapter 7


@compare
def test_ausman_locus():
    return pa.plot_locus(load_parameters=(0.1, 0.4), h_values=np.geomspace(0.05, 50, 60))


@compare
def test_zone_boundaries():
    taus = np.geomspace(0.004, 0.2, 12)

    class Map:
        stiffness = taus
        h_range = (0.2, 16.0)
        stable_everywhere = np.array([[False] * 10 + [True] * 2])

        def boundaries(self, i):
            return 0.5 + 0 * taus, 6 - 10 * taus, 3.8 + 5 * taus, np.minimum(10.3 + 0 * taus, 15)

    return pa.plot_zone_boundaries([("ν′ = 0.03", Map(), 0)])


@compare
def test_error_map():
    e = np.array([0.05, 0.1, 0.2, 0.3])
    sweeps = [NS(label=f"bearing {k}", lambda_full=0.9 + e, eccentricity_full=e, eccentricity_linearized=e * 0.98,
                 lambda_linearized=(0.9 + e) * (1 + k * e ** 2 + e ** 2), gap_percent=100 * (k * e ** 2 + e ** 2))
              for k in (1, 2)]
    return pb.error_map(sweeps, [NS(eccentricity_full=0.2, percent=5.0), NS(eccentricity_full=0.15, percent=5.0)])


@compare
def test_growth_against_speed():
    lam = np.linspace(0.75, 1.25, 6)
    curve = NS(compressibility=lam, growth_per_period=0.1 * (lam - 0.975), grid=(48, 12))
    orbits = [NS(compressibility=0.82, growth_per_period=-0.029), NS(compressibility=1.14, growth_per_period=0.032)]
    return pb.growth_against_speed(curve, orbits, linearized_threshold=0.979, full_threshold=0.975)


# --------------------------------------------------------------------------- the tolerance catches what it must


def test_tolerance_catches_a_changed_label_and_a_missing_end_marker(tmp_path):
    """A one-word label change and a missing end marker each exceed :data:`TOLERANCE` (so they fail CI)."""
    import matplotlib.pyplot as plt
    from matplotlib.testing.compare import compare_images

    def draw(fig, name):
        path = tmp_path / name
        fig.savefig(path, dpi=BASELINE_DPI)
        plt.close(fig)
        return str(path)

    with plt.style.context("default"):
        ref = draw(ps.plot_stability_map(_map(), lambda_range=(0.1, 10.0)), "ref.png")
        relabelled = ps.plot_stability_map(_map(), lambda_range=(0.1, 10.0))
        relabelled.axes[0].set_xlabel("support stiffness Kp")
        changed = draw(relabelled, "label.png")
        m = _map()
        m[0.1] = [_curve(0.1, "lower", c.support_stiffness, c.compressibility, np.full(len(c.gamma), 0.3))
                  for c in m[0.1]]           # no γ-window end: the open circle disappears
        unmarked = draw(ps.plot_stability_map(m, lambda_range=(0.1, 10.0)), "marker.png")
    for other in (changed, unmarked):
        result = compare_images(ref, other, tol=TOLERANCE, in_decorator=True)
        assert result is not None and result["rms"] > TOLERANCE, result
