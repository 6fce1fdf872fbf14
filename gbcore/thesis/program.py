"""The thesis' program, reconstructed: the named film models the ledger judges the thesis with.

The clean theory (:data:`gbcore.theory.film.REFERENCE`) is what the thesis says it
computed.  Several of its printed numbers say that its program computed something
slightly different.  Each difference the evidence supports is a named hypothesis
(:data:`HYPOTHESES`), and the hypotheses together make one model, **the thesis
program** (:data:`PROGRAM`), with no fitted continuous parameter:

* **P1, choked flow without √k** — the choked orifice flow M* = :math:`C_D (2/(k+1))^{(k+1)/(2(k−1))}`
  = 0.5787 :math:`C_D` instead of 0.6847 :math:`C_D` (:attr:`~gbcore.theory.film.FilmModel.choked_flow_without_sqrt_k`);
* **P2, coefficients at ε₀ → 0** — the dynamic coefficients 2.3.33-2.3.36 evaluated as if ε₀ → 0
  (:attr:`~gbcore.theory.film.FilmModel.concentric_coefficients`);
* **A1, the gyroscopic sign of Appendix II** — the 1969 paper's conical equations (5)-(6) with
  the :math:`I_P` ω terms of the opposite sign (``gyroscopic_sign="reversed"`` of :mod:`gbcore.theory.ausman`).

A third change, **P3, a squeeze factor κ** in place of the Reynolds equation's 2, has
no physical derivation; κ is *fitted* to the ERROR column of Fig. 3.3.1
(:func:`gbcore.thesis.printout.fit_squeeze_factor`).  P1 + P2 + P3 is the **printout fit**
(:func:`printout_fit`), a calibration, never evidence.

:func:`film_model_of` gives the film model of each of the ledger's model names.  Everything
here is dimensionless.

Examples
--------
>>> from gbcore.thesis.program import HYPOTHESES, film_model_of
>>> [h.key for h in HYPOTHESES][:4], film_model_of("reference").is_reference
(['P1', 'P2', 'A1', 'P3'], True)
"""
from __future__ import annotations

from dataclasses import dataclass

from ..model.film_models import deprecated_alias
from ..theory import film as _film

__all__ = ["PROGRAM", "HYPOTHESES", "Hypothesis", "MODEL_NAMES", "film_model_of", "printout_fit",
           "PAPER_GYROSCOPIC_SIGN"]

#: the reconstructed program: P1 and P2 together, κ = 2 (the Reynolds equation)
PROGRAM = _film.PRINTOUT_HYPOTHESIS
#: the sign of the gyroscopic terms the 1969 paper's Fig. 8 needs (A1)
PAPER_GYROSCOPIC_SIGN = "reversed"
#: the ledger's model names, in the order it shows them
MODEL_NAMES = ("reference", "thesis program", "printout fit")


@dataclass(frozen=True)
class Hypothesis:
    """One hypothesis about what the thesis' program computed.

    Attributes
    ----------
    key : str
        Short label (P1, P2, P3, A1).
    name : str
    statement : str
        What the program is supposed to have done, in one sentence.
    evidence : tuple of str
        The ledger rows the hypothesis was built on (its evidence, never its test).
    changes : str
        What it changes in the theory, and what it leaves alone.
    fitted : bool
        True for a fitted continuous parameter (a calibration, not part of the thesis program).
    switch : str
        The code that selects it.

    Examples
    --------
    The hypotheses of :data:`HYPOTHESES`; only P3 is a fitted parameter:

    >>> p1 = HYPOTHESES[0]
    >>> p1.key, p1.name, p1.fitted
    ('P1', 'choked flow without √k', False)
    >>> p1.switch
    'gbcore.theory.film.FilmModel(choked_flow_without_sqrt_k=True)'
    >>> [h.key for h in HYPOTHESES if h.fitted]
    ['P3']
    """

    key: str
    name: str
    statement: str
    evidence: tuple
    changes: str
    fitted: bool
    switch: str


HYPOTHESES = (
    Hypothesis(
        "P1", "choked flow without √k",
        "The program's choked (super-critical) orifice flow is C_D (2/(k+1))^((k+1)/(2(k−1))) = 0.5787 C_D, "
        "the isentropic value 0.6847 C_D without its factor √k.",
        ("film.hydrostatic_stiffness_ps5", "film.printout_eps0"),
        "Only a choked restrictor's flow (the design bearing at P̄s = 5 and 10; the rig's inherent restrictors "
        "from 30 psig): as if Λs were divided by √1.4. It softens the hydrostatic film by about 11 % at P̄s = 5; "
        "unchoked feeds (P̄s = 2) are unchanged.",
        False, "gbcore.theory.film.FilmModel(choked_flow_without_sqrt_k=True)"),
    Hypothesis(
        "P2", "film coefficients at ε₀ → 0",
        "The program evaluates the dynamic coefficients 2.3.33-2.3.36 without their ε₀ dependence, as if the "
        "journal were concentric (η = 1); the steady force keeps it.",
        ("stability.printout.gamma",),
        "The film the whirl meets becomes isotropic at every load; the steady locus is unchanged. With no "
        "support damping the threshold whirl ratio is then exactly γ = 1/2.",
        False, "gbcore.theory.film.FilmModel(concentric_coefficients=True)"),
    Hypothesis(
        "A1", "the gyroscopic sign of Appendix II",
        "The 1969 paper's conical equations carry the rotor's gyroscopic terms I_P ω with the sign opposite "
        "to the physical one (spin in the film's sense of rotation).",
        ("ausman.fig8.gyroscopic_destabilises",),
        "Only Fig. 8 of the paper, the one computation with gyroscopic terms.",
        False, "gbcore.theory.ausman.WhirlSystem(gyroscopic_sign='reversed')"),
    Hypothesis(
        "P3", "a squeeze factor κ, fitted",
        "The squeeze term of the G₁, G₂ equations is κγΛ with κ about 2.19 instead of the Reynolds equation's "
        "2γΛ: one parameter fitted to the 14 printed ERROR values of Fig. 3.3.1.",
        ("stability.printout.kappa_fit", "stability.printout.kp10.threshold", "stability.printout.kp4.threshold"),
        "Weakens the forward-whirl cross-coupling against the damping. No derivation gives it; other changes "
        "of the forward channel fit the printout almost as well.",
        True, "gbcore.thesis.printout.fitted_film_model()"),
)


def printout_fit() -> _film.FilmModel:
    """P1 + P2 + P3: the program with κ fitted to Fig. 3.3.1's ERROR column (:func:`gbcore.thesis.printout.fitted_film_model`).

    Examples
    --------
    >>> m = printout_fit()
    >>> round(m.squeeze_factor, 3), m.choked_flow_without_sqrt_k, m.concentric_coefficients
    (2.194, True, True)
    >>> m.name
    'printout fit (H1+H2, κ = 2.194)'
    """
    from .printout import fitted_film_model

    return fitted_film_model()


def film_model_of(model: str) -> _film.FilmModel:
    """The film model of a ledger model name: "reference", "thesis program" or "printout fit".

    Examples
    --------
    >>> film_model_of("thesis program") is PROGRAM
    True
    """
    if model == "reference":
        return _film.REFERENCE
    if model == "thesis program":
        return PROGRAM
    if model == "printout fit":
        return printout_fit()
    raise ValueError(f"model must be one of {MODEL_NAMES}; got {model!r}")


#: deprecated: the old name of :func:`film_model_of`
variant = deprecated_alias(film_model_of, "variant")
