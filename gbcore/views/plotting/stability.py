"""Figures of chapter 3's stability analysis (Figs 3.3.1, 3.3.3, 3.4.6-3.4.16)."""
from __future__ import annotations


from . import new_axes

_CP_COLOURS = {0.0: "#1f77b4", 0.1: "#ff7f0e", 1.0: "#2ca02c", 10.0: "#d62728", 100.0: "#9467bd"}


def _colour(cp):
    return _CP_COLOURS.get(float(cp), None)


def plot_stability_map(curves_by_cp: dict, ax=None, synchronous=None, title: str = "",
                       quantity: str = "compressibility"):
    """Threshold Λ (or γ, with ``quantity="gamma"``) against K̄_p for several C̄_p (Figs 3.4.6-3.4.14).

    ``curves_by_cp`` maps C̄_p to a sequence of :class:`gbcore.theory.stability.BoundaryCurve`.
    Lower (rotor-mode) boundaries are solid, upper (bearing-mode) ones dashed; a
    cross marks a traced curve that ended in a gap, a filled X a place where the
    threshold search did not converge (``BoundaryMap.unresolved``).
    ``synchronous`` (a :class:`gbcore.thesis.maps.SynchronousCurves`) adds twice
    the rigid-body synchronous whirl speeds in grey (the thesis' correlation).
    """
    if ax is None:
        fig, ax = new_axes()
    else:
        fig = ax.figure
    for cp, curves in curves_by_cp.items():
        first = True
        for c in curves:
            y = c.compressibility if quantity == "compressibility" else c.gamma
            line = "-" if c.label == "lower" else "--"
            ax.plot(c.support_stiffness, y, line, color=_colour(cp), lw=1.6,
                    label=f"C̄p = {cp:g}" if first else None)
            first = False
            for end, idx in zip(c.ends, (0, -1)):
                if end == "gap":
                    ax.plot(c.support_stiffness[idx], y[idx], "x", color=_colour(cp), ms=8, mew=2)
        for u in getattr(curves, "unresolved", ()):
            y = u.compressibility if quantity == "compressibility" else u.gamma
            ax.plot(u.support_stiffness, y, "X", color=_colour(cp), ms=9, mec="k",
                    label="unresolved (search did not converge)")
    if synchronous is not None and quantity == "compressibility":
        ax.plot(synchronous.support_stiffness, 2 * synchronous.lower, ":", color="0.4", lw=1.4,
                label="2 × synchronous (lower, upper)")
        ax.plot(synchronous.support_stiffness, 2 * synchronous.upper, ":", color="0.4", lw=1.4)
    ax.set_xscale("log")
    ax.set_xlabel("support stiffness K̄p")
    ax.set_ylabel("threshold compressibility number Λ" if quantity == "compressibility"
                  else "threshold frequency ratio γ")
    if title:
        ax.set_title(title)
    ax.legend(fontsize=8, loc="best")
    return fig


def plot_printout(comparisons, ax=None):
    """ERROR = Re Δ against Λ: the printout's rows and each model's, both support stiffnesses (Fig. 3.3.1)."""
    if ax is None:
        fig, ax = new_axes()
    else:
        fig = ax.figure
    markers = {10.0: "o", 4.0: "s"}
    done = set()
    for comp in comparisons:
        b = comp.block
        if b.support_stiffness not in done:
            ax.plot(b.compressibility, b.error, markers[b.support_stiffness], color="k", mfc="none",
                    label=f"printout, K̄p = {b.support_stiffness:g}")
            done.add(b.support_stiffness)
        ax.plot(b.compressibility, comp.error, "-", lw=1.2,
                label=f"{comp.variant.name}, K̄p = {b.support_stiffness:g}")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("ERROR = Re Δ (negative: stable)")
    ax.legend(fontsize=7)
    return fig


def plot_lund_check(cases, ax=None):
    """Lund's threshold parameter M C ω²/((p_s − p_a)LD) against Λ (Fig. 3.3.3); NaN points are gaps."""
    if ax is None:
        fig, ax = new_axes()
    else:
        fig = ax.figure
    for label, (lam, _g, par) in cases.items():
        ax.plot(lam, par, "-", label=label)
    ax.set_yscale("log")
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("M C ω² / ((p_s − p_a) L D)")
    ax.legend(fontsize=8)
    return fig


def plot_synchronous(curves_by_label: dict, ax=None):
    """Rigid-body synchronous whirl speeds Λ against K̄_p (Figs 3.4.15-3.4.16)."""
    if ax is None:
        fig, ax = new_axes()
    else:
        fig = ax.figure
    for label, sc in curves_by_label.items():
        line, = ax.plot(sc.support_stiffness, sc.lower, "-", label=f"{label}: lower")
        ax.plot(sc.support_stiffness, sc.upper, "--", color=line.get_color(), label=f"{label}: upper")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("support stiffness K̄p")
    ax.set_ylabel("synchronous whirl speed Λ")
    ax.legend(fontsize=8)
    return fig


def plot_stability_explorer(view, ax=None):
    """The stability explorer's figure: the map at one C̄p, 2 × synchronous speeds and the operating point.

    ``view`` is a :class:`gbcore.views.explore.StabilityView`.  The operating point is a
    filled circle (green: stable, red: unstable), the first onset on its speed line
    a diamond on the vertical line of its support.
    """
    if ax is None:
        fig, ax = new_axes(width=7.0, height=4.8)
    fig = ax.figure
    plot_stability_map({view.support_damping: view.boundaries}, ax=ax, synchronous=view.synchronous,
                       title=(f"P̄s = {view.supply_pressure:g}, C̄p = {view.support_damping:g}, "
                              f"m̄ = {view.mass_ratio:g}, Q = {view.rotor_mass:g}"))
    ax.axvline(view.support_stiffness, color="0.6", lw=0.8, ls="-.")
    if view.onset is not None:
        ax.plot(view.support_stiffness, view.onset.compressibility, "D", color="k", ms=7,
                label=f"first onset at K̄p = {view.support_stiffness:.3g}")
    colour = "0.5" if view.stable is None else ("tab:green" if view.stable else "tab:red")
    ax.plot(view.support_stiffness, view.compressibility, "o", color=colour, ms=10, mec="k",
            label="operating point (" + ("unknown" if view.stable is None else
                                         "stable" if view.stable else "unstable") + ")")
    ax.set_xlim(0.1, 100.0)
    ax.set_ylim(0.0, view.lambda_window[1])
    ax.legend(fontsize=8, loc="best")
    return fig
