"""Explorer of chapter 3, part 1: the gas-film coefficients against Λ and γ (dimensionless)."""
from __future__ import annotations

from .. import explore
from ..plotting import film as _plot
from . import Explorer, slider


def film_explorer(supply_pressure: float = 5.0, length_to_diameter: float = 1.0, feeding_parameter: float = 1.0,
                  eccentricity: float = 0.1, compressibility: float = 1.0) -> Explorer:
    """K̄ and C̄ of the design bearing's film against Λ (γ = 1) and γ, for chosen P̄s, L/D, Λs, ε0.

    Built on :func:`gbcore.views.explore.film_view` and
    :func:`gbcore.views.plotting.film.plot_film_explorer`; prints the eight
    coefficients, the load and attitude at (Λ, γ = 1) and the hydrostatic
    stiffness.  All inputs are the thesis' dimensionless groups.
    """
    controls = {
        "supply_pressure": slider("supply pressure P̄s", supply_pressure, 1.0, 10.0, 0.5, ".1f"),
        "length_to_diameter": slider("L/D", length_to_diameter, 0.5, 2.0, 0.25, ".2f"),
        "feeding_parameter": slider("feeding parameter Λs", feeding_parameter, 0.0, 5.0, 0.1, ".1f"),
        "eccentricity": slider("eccentricity ε0", eccentricity, 0.05, 0.8, 0.05, ".2f"),
        "compressibility": slider("Λ of the γ sweep", compressibility, 0.1, 10.0, 0.1, ".1f"),
    }
    return Explorer(controls, explore.film_view, _plot.plot_film_explorer,
                    "Gas-film coefficients (chapter 3): move a slider, the figure and the numbers follow")
