"""Appendix II: Boffey's 1969 symposium paper, a rigid rotor in a flexibly supported self-acting bearing.

The thesis reprints, as Appendix II, the paper *"The stability of a rigid rotor in a flexibly
supported self-acting gas journal bearing"* (Southampton Gas Bearing Symposium, April 1969,
paper 12).  An infinitely long self-acting bearing is described by Ausman's linearized-ph
solution of the time-dependent Reynolds equation; the bearing sleeve (mass :math:`m_B`, transverse
inertia :math:`I_B`) sits on an isoelastic, viscously damped support; translatory and conical whirl
are treated separately, each leading to a 10th-order characteristic polynomial.

Everything here is **dimensionless**, in the paper's groups (nomenclature page of the paper;
the book's Appendix II chapter for the reconstruction):

=====================================  ====================================================
group (paper symbol)                   definition
=====================================  ====================================================
compressibility number H               H = 6 μ ω / :math:`p_a` (R/C)²
loading parameter F₀                   F₀ = :math:`m_R` g / (π D L :math:`p_a`)
cylindrical stability parameter Ω      Ω = :math:`m_R` ω² C / (π D L :math:`p_a`)     (OCR "Si", held as Ω/H²)
conical stability parameter Y          Y = :math:`I_R` ω² C / (π D L³ :math:`p_a`)    (held as Y/H²)
mass ratio m'                          :math:`m_B` / :math:`m_R`
inertia ratio I'                       :math:`I_B` / :math:`I_R`
stiffness ratio k'                     k C / (π D L :math:`p_a`)
damping ratio c'                       c / (12 π μ L (R/C)³)   (so c C ω/(π D L :math:`p_a`) = c' H)
angular stiffness ratio τ'             τ C / (π D L³ :math:`p_a`)
angular damping ratio ν'               ν / (12 π μ L³ (R/C)³)
gyroscopic ratio γ                     :math:`I_P` / :math:`I_R`
complex exponent σ                     σ = λ/ω (Im σ is the whirl ratio)
=====================================  ====================================================

Because H ∝ ω, "varying H (speed only)" holds Ω/H², Y/H², F₀ and all the support ratios
fixed; the support damping enters as c' H (ν' H).

Equation numbers in the docstrings are those of the paper (Appendix II).  The OCR keeps the
prose and fragments of the formulae only; the equations were re-derived and the tests check
every identity of the reconstruction.  Choices the OCR cannot settle are marked **[interp.]**;
the paper's base case and the open calibrations of the parameters the OCR lost are in
:mod:`gbcore.thesis.appendix2`.

Modules: :mod:`gbcore.theory.ausman.film` (Ausman's film), :mod:`gbcore.theory.ausman.system` (the whirl
system and its polynomial), ``roots`` (its roots), :mod:`gbcore.theory.ausman.zones` (zones and maps).

Examples
--------
>>> from gbcore.theory.ausman import journal_position
>>> j = journal_position(load_parameter=0.1, compressibility=1.0)
>>> round(float(j.eccentricity), 4), round(float(j.attitude), 4)
(0.2721, 0.7662)
"""
from .film import (FilmCoefficients, JournalPosition, film_force, film_force_quadrature, dynamic_impedance, film_partials,
                   load_from_eccentricity, perturbation_coefficients, small_eccentricity_impedance, journal_position)
from .roots import bairstow, roots
from .system import WhirlSystem, characteristic_polynomial, polynomial_matrix, state_matrix
from .zones import (DEFAULT_H_RANGE, StabilityMap, WhirlZone, classify_zones, rigid_onset, sleeve_energy_share,
                    stability_map, track_roots, whirl_zones)

__all__ = [
    "FilmCoefficients", "JournalPosition", "film_force", "film_force_quadrature", "dynamic_impedance", "film_partials",
    "load_from_eccentricity", "perturbation_coefficients", "small_eccentricity_impedance", "journal_position",
    "bairstow", "roots", "WhirlSystem", "characteristic_polynomial", "polynomial_matrix", "state_matrix",
    "DEFAULT_H_RANGE", "StabilityMap", "WhirlZone", "classify_zones", "rigid_onset", "sleeve_energy_share",
    "stability_map", "track_roots", "whirl_zones",
]
