"""The sample printout of Fig. 3.3.1, as printed, and the book's comparisons with it.

The thesis ran its stability program on the design bearing of section 3.4
(P̄s = 5, L/D = 1, :math:`Λ_s` = 1, W̄ = 0.2, m̄ = 0.1, Q = 524.9, λ = 1.5, :math:`C_D` = 1) with
C̄p = 10 and two support stiffnesses, feeding in (Λ, ε₀) pairs read off its
load curve, and printed the frequency ratio γ at which Im Δ first changed
sign and ERROR = Re Δ there; the threshold lies where ERROR changes sign.

Reading the OCR: the rows are taken in the order printed; the
exponents are those printed ("-6.5947 -1" is −6.5947 × 10⁻¹); the last entry
"7.1954aJ" has lost its exponent and is read as +7.1954 × 10⁻³, the only reading
that continues the steady rise of the column.

Everything here is dimensionless (thesis groups).

Examples
--------
>>> from gbcore.thesis.printout import PRINTOUT, printed_threshold
>>> # Λ where the printed ERROR of block 1 changes sign
>>> len(PRINTOUT), round(printed_threshold(0), 3)
(2, 0.967)
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..theory import film as _film
from ..theory import stability as _st
from ..model.analysis import analyse
from ..model.film_models import deprecated_alias, renamed_keyword
from ..model.bearing import Groups
from .cases import design_groups


# --------------------------------------------------------------------------- the thesis' procedure

@_st.composes("point", _st.PlanePoint)
@dataclass(frozen=True)
class PrintoutRow:
    """One row of the thesis' procedure (section 3.3): γ where Im Δ first changes sign, and ERROR = Re Δ.

    ``point`` holds Λ and that γ (None where Im Δ does not change sign), read as ``compressibility`` and
    ``gamma``.

    Examples
    --------
    >>> PrintoutRow(_st.PlanePoint(0.9, None), 0.12, None).gamma is None       # Im Δ kept its sign
    True
    """

    point: _st.PlanePoint
    eccentricity: float
    error: float | None


def thesis_procedure(params: _film.FilmParameters, rotor: _st.SupportedRotor, compressibility, eccentricity,
                     gamma_start: float = 0.2, gamma_step: float = 0.01, gamma_max: float = 3.0) -> list[PrintoutRow]:
    """The thesis' own search (section 3.3), for the printout of Fig. 3.3.1.

    For each (Λ, ε₀) fed in: step γ upwards from ``gamma_start`` by
    ``gamma_step`` until Im Δ changes sign, refine that root of Im Δ
    (:func:`scipy.optimize.brentq`), and report ERROR = Re Δ there (negative:
    stable).  Δ is the determinant of 3.2.4 exactly as :func:`gbcore.theory.stability.determinant`.
    This can jump between branches of Im Δ = 0; :func:`gbcore.theory.stability.thresholds` does not.

    Examples
    --------
    The clean film of the design bearing on the first block's support, at the two Λ the printout's
    threshold falls between: ERROR changes sign from stable to unstable.

    >>> rows = thesis_procedure(design_groups().film_parameters(), printout_rotor(PRINTOUT[0]),
    ...                         [0.95, 1.0], [0.135, 0.135])
    >>> [(r.compressibility, round(r.gamma, 3), round(r.error, 4)) for r in rows]
    [(0.95, 0.463, -0.0696), (1.0, 0.44, 0.0201)]
    """
    from scipy.optimize import brentq

    rows = []
    for lam, eps in zip(np.atleast_1d(compressibility), np.atleast_1d(eccentricity)):
        lam, eps = float(lam), float(eps)

        def im(g):
            return _st.determinant(_film.film_impedance(params, lam, eps, g), lam, g, rotor).imag

        gs = np.arange(gamma_start, gamma_max + gamma_step / 2, gamma_step)
        vals = _st.determinant(_film.film_impedance(params, lam, eps, gs), lam, gs, rotor).imag
        hit = np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]
        if len(hit) == 0:
            rows.append(PrintoutRow(_st.PlanePoint(lam, None), eps, None))
            continue
        k = hit[0]
        g = brentq(im, gs[k], gs[k + 1], xtol=1e-13)
        err = _st.determinant(_film.film_impedance(params, lam, eps, g), lam, g, rotor).real
        rows.append(PrintoutRow(_st.PlanePoint(lam, float(g)), eps, float(err)))
    return rows


# --------------------------------------------------------------------------- the printout

@dataclass(frozen=True)
class PrintoutBlock:
    """One block of the printout: a support, the (Λ, ε₀) fed in, and the (γ, ERROR) printed.

    Examples
    --------
    The first block of :data:`PRINTOUT` (K̄p = 10, C̄p = 10):

    >>> b = PRINTOUT[0]
    >>> b.support_stiffness, len(b.compressibility), b.threshold_between
    (10.0, 9, (0.95, 1.0))
    >>> b.compressibility[-1], b.gamma[-1], b.error[-1]         # the last row: ERROR turned positive
    (1.0, 0.414, 0.075264)
    """

    support_stiffness: float
    support_damping: float
    compressibility: tuple
    eccentricity: tuple
    gamma: tuple
    error: tuple
    threshold_between: tuple   #: the two Λ the printout's "THRESHOLD" mark falls between


#: Fig. 3.3.1, as printed (thesis OCR lines ~3036-3112)
PRINTOUT = (
    PrintoutBlock(10.0, 10.0,
                  (0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00),
                  (0.136, 0.136, 0.136, 0.136, 0.135, 0.135, 0.135, 0.135, 0.135),
                  (0.692, 0.638, 0.593, 0.553, 0.518, 0.488, 0.461, 0.436, 0.414),
                  (-6.5947e-01, -5.8463e-01, -5.1388e-01, -4.2857e-01, -3.3576e-01, -2.5177e-01,
                   -1.5737e-01, -3.8804e-02, 7.5264e-02),
                  (0.95, 1.00)),
    PrintoutBlock(4.0, 10.0,
                  (0.90, 0.95, 1.00, 1.10, 1.20),
                  (0.135, 0.135, 0.135, 0.134, 0.134),
                  (0.422, 0.400, 0.380, 0.345, 0.317),
                  (-6.8901e-02, -5.7492e-02, -4.5514e-02, -1.8937e-02, 7.1954e-03),
                  (1.10, 1.20)),
)

def printout_groups(block: PrintoutBlock) -> Groups:
    """The design bearing's groups (as printed) on the support of one printout block.

    Examples
    --------
    >>> g = printout_groups(PRINTOUT[1])
    >>> g.supply_pressure, g.rotor_mass, g.support_stiffness, g.support_damping
    (5.0, 524.9, 4.0, 10.0)
    """
    return design_groups(support_stiffness=block.support_stiffness, support_damping=block.support_damping)


def printout_rotor(block: PrintoutBlock) -> _st.SupportedRotor:
    """The rotor and support of one printout block.

    Examples
    --------
    >>> printout_rotor(PRINTOUT[1])
    SupportedRotor(rotor_mass=524.9, mass_ratio=0.1, support_stiffness=4.0, support_damping=10.0)
    """
    return printout_groups(block).rotor()


@dataclass(frozen=True)
class PrintoutComparison:
    """A film model's rows for one printout block, with the printed ε₀ fed in as the thesis did.

    Examples
    --------
    :func:`compare` builds one; the clean film's γ runs a little above the printed column, and its ERROR
    changes sign between the same two Λ as the printout's:

    >>> c = compare(_film.REFERENCE, 0)
    >>> c.film_model.name, c.threshold_between, c.block.threshold_between
    ('reference', (0.95, 1.0), (0.95, 1.0))
    >>> np.round(c.gamma_gap[[0, -1]], 3)            # model γ minus printed γ at Λ = 0.6 and 1.0
    array([0.042, 0.026])
    """

    block: PrintoutBlock
    film_model: _film.FilmModel
    gamma: np.ndarray
    error: np.ndarray

    @property
    def variant(self) -> _film.FilmModel:
        """Deprecated: the old name of ``film_model``."""
        import warnings

        warnings.warn("PrintoutComparison.variant is deprecated: read PrintoutComparison.film_model",
                      DeprecationWarning, stacklevel=2)
        return self.film_model

    @property
    def gamma_gap(self) -> np.ndarray:
        """Model γ minus printed γ."""
        return self.gamma - np.array(self.block.gamma)

    @property
    def threshold_between(self) -> tuple | None:
        """The two fed-in Λ between which the model's ERROR changes sign (None if it does not)."""
        e = self.error
        for a, b, ea, eb in zip(self.block.compressibility[:-1], self.block.compressibility[1:], e[:-1], e[1:]):
            if ea < 0 <= eb:
                return (a, b)
        return None


@renamed_keyword("variant")
@lru_cache(maxsize=64)
def compare(film_model: _film.FilmModel = _film.REFERENCE, block_index: int = 0,
            gamma_start: float = 0.2) -> PrintoutComparison:
    """Run the thesis' procedure (:func:`thesis_procedure`) on a printout block.

    The printed ε₀ are fed in, as in the thesis; γ is stepped upwards from
    ``gamma_start`` (the thesis: "some value below the expected solution,
    say 0.4"; 0.2 lies below every printed γ).

    Examples
    --------
    The clean theory on the first block (K̄p = 10), with the printed ε₀ fed in:

    >>> c = compare()
    >>> np.round(c.gamma[:3], 3), c.threshold_between
    (array([0.734, 0.678, 0.629]), (0.95, 1.0))
    """
    block = PRINTOUT[block_index]
    rows = thesis_procedure(design_groups().film_parameters(film_model), printout_rotor(block), block.compressibility,
                                block.eccentricity, gamma_start=gamma_start)
    if any(r.gamma is None for r in rows):
        raise ValueError(f"thesis procedure found no sign change of Im Δ for the film model {film_model.name!r}")
    return PrintoutComparison(block, film_model, np.array([r.gamma for r in rows]),
                              np.array([r.error for r in rows]))


@renamed_keyword("variant")
def own_threshold(film_model: _film.FilmModel = _film.REFERENCE, block_index: int = 0):
    """The film model's own threshold for a printout block, with ε₀ from the load W̄ = 0.2 (not fed in).

    The first onset of :func:`gbcore.model.analysis.analyse` for 0.4 ≤ Λ ≤ 2.5
    (a :class:`gbcore.model.analysis.ThresholdSpeed`).

    Examples
    --------
    The clean theory's own onset for the K̄p = 10 block, near the printout's Λ = 0.967:

    >>> t = own_threshold()
    >>> round(float(t.compressibility), 4), t.mode, round(t.speed_rpm)
    (0.9795, 'rotor', 34985)
    """
    onset = analyse(printout_groups(PRINTOUT[block_index]), film_model=film_model, lambda_range=(0.4, 2.5),
                    synchronous=False).first_onset
    if onset is None:
        raise ValueError(f"no onset for printout block {block_index} with the film model {film_model.name!r}")
    return onset


@lru_cache(maxsize=4)
def fit_squeeze_factor(base: _film.FilmModel = _film.PRINTOUT_HYPOTHESIS) -> tuple[float, float]:
    """Hypothesis P3 of :mod:`gbcore.thesis.program`: the squeeze factor κ that best fits the 14 printed ERROR values.

    A one-parameter least-squares fit (:func:`scipy.optimize.minimize_scalar`,
    bounded to 2 ≤ κ ≤ 3) on top of ``base``, of the ERROR column relative to
    its largest printed magnitude per block.  **A fit, not an explanation:**
    the Reynolds equation gives κ = 2 and nothing in the thesis' theory gives
    another value.  Returns (κ, rms misfit).

    Examples
    --------
    >>> kappa, rms = fit_squeeze_factor()
    >>> round(kappa, 3), round(rms, 4)        # κ a little above the Reynolds equation's 2
    (2.194, 0.0204)
    """
    from scipy.optimize import minimize_scalar

    def misfit(kappa):
        v = dataclasses.replace(base, squeeze_factor=float(kappa), name=f"{base.name} + κ = {kappa:.4f}")
        r = []
        for i, block in enumerate(PRINTOUT):
            rows = thesis_procedure(design_groups().film_parameters(v), printout_rotor(block), block.compressibility,
                                        block.eccentricity, gamma_start=0.2)
            scale = max(abs(e) for e in block.error)
            r += [((row.error if row.error is not None else np.nan) - e) / scale
                  for row, e in zip(rows, block.error)]
        r = np.array(r)
        return float(np.mean(r**2)) if np.all(np.isfinite(r)) else 1e9

    res = minimize_scalar(misfit, bounds=(2.0, 3.0), method="bounded", options={"xatol": 1e-5})
    if not res.success:
        raise ValueError(f"fit_squeeze_factor did not converge: {res.message}")
    return float(res.x), float(np.sqrt(res.fun))


def fitted_film_model() -> _film.FilmModel:
    """The film model of the printout hypothesis (H1 + H2) with the fitted κ of :func:`fit_squeeze_factor` (H3).

    Examples
    --------
    >>> m = fitted_film_model()
    >>> m.name, m.choked_flow_without_sqrt_k, round(m.squeeze_factor, 3)
    ('printout fit (H1+H2, κ = 2.194)', True, 2.194)

    Its old name, ``fitted_variant``, still returns the same model, with a warning:

    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     fitted_variant() == m, str(w[0].message)
    (True, 'fitted_variant is deprecated: call fitted_film_model')
    """
    kappa, _ = fit_squeeze_factor()
    return dataclasses.replace(_film.PRINTOUT_HYPOTHESIS, squeeze_factor=kappa,
                               name=f"printout fit (H1+H2, κ = {kappa:.3f})")


#: deprecated: the old name of :func:`fitted_film_model`
fitted_variant = deprecated_alias(fitted_film_model, "fitted_variant")


def printed_threshold(block_index: int = 0, order: int = 1) -> float:
    """The Λ at which the printed ERROR column of one block changes sign, interpolated (the printout's threshold).

    The printout marks "THRESHOLD" between the two fed-in Λ where ERROR changes sign;
    interpolating the printed ERROR there (``order=1``: linearly between those two rows;
    ``order=2``: the quadratic through them and the row before) locates it inside that
    bracket.  The last ERROR of the K̄p = 4 block is a reconstructed OCR reading (+7.1954 × 10⁻³,
    see the module's introduction).

    Examples
    --------
    >>> round(printed_threshold(0), 4), round(printed_threshold(0, order=2), 4), round(printed_threshold(1), 4)
    (0.967, 0.9668, 1.1725)
    >>> printed_threshold(0, order=3)
    Traceback (most recent call last):
        ...
    ValueError: order must be 1 or 2; got 3
    """
    b = PRINTOUT[block_index]
    lam, err = np.array(b.compressibility), np.array(b.error)
    k = next(i for i in range(len(err) - 1) if err[i] < 0 <= err[i + 1])
    if order == 1:
        return float(lam[k] - err[k] * (lam[k + 1] - lam[k]) / (err[k + 1] - err[k]))
    if order != 2:
        raise ValueError(f"order must be 1 or 2; got {order!r}")
    c = np.polyfit(lam[k - 1:k + 2], err[k - 1:k + 2], 2)
    roots = np.roots(c)
    real = [float(r.real) for r in roots if abs(r.imag) < 1e-12 and lam[k] <= r.real <= lam[k + 1]]
    if len(real) != 1:
        raise ValueError(f"printed_threshold: no single quadratic root between Λ = {lam[k]:g} and {lam[k + 1]:g}")
    return real[0]
