"""The book's figure functions, compared as images with stored baselines (pytest-mpl): chapter 3's stability figures here,
the other modules' in the files of this folder named after them, which use the method and the tolerance set here.

Every function of :mod:`gbcore.views.plotting` that draws a figure of the book is called
here on small inputs made in the test (synthetic curves with the shape of the real
results, or a closed-form computation that takes milliseconds), so the whole folder runs
in a few seconds and needs no cached physics.  What is under test is the drawing: the
curves, their colours and line styles, the axis labels and ticks, the legends and the
markers of curve ends.  A change to any of them changes the image, and the comparison
fails until the baseline is regenerated on purpose::

    .venv/bin/python -m pytest tests/views/plotting --mpl-generate-path=tests/views/plotting/baseline

``make test`` runs these files with ``--mpl``; without that flag pytest-mpl only checks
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
from gbcore.views.plotting import film as pf  # noqa: E402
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
    comps = [NS(block=b, film_model=v, error=b.error * s) for v, s in ((clean, 0.85), (fit, 1.0)) for b in blocks]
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


@compare
def test_locus():
    lam = np.linspace(0.4, 10, 30)
    labels = ("hydrodynamic", "P̄s = 5")
    return pf.plot_locus({k: lam for k in labels}, {labels[0]: 0.9 / lam ** 0.5, labels[1]: 0.12 + 0 * lam},
                         {labels[0]: 70 / lam ** 0.3, labels[1]: 10 * lam / (1 + lam)}, 0.2,
                         colours=ps.pressure_colours((1.0, 5.0)))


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
