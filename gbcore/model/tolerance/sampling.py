"""The designs of a study: SALib's Saltelli scheme on a scrambled Sobol' sequence.

One set of samples serves both ends of the study.  SALib's
``SALib.sample.sobol.sample`` (``calc_second_order=False``) lays out N
groups of D + 2 designs (D the toleranced quantities): the base designs A and
B, and the D designs AB_i that are A with the i-th quantity taken from B.  The
rows A and B are 2N draws of the tolerances' joint distribution (the Monte
Carlo statistics are taken on them); all N(D + 2) rows give Saltelli's and
Jansen's estimators of the first-order and total Sobol indices
(``SALib.analyze.sobol.analyze``).  The seed scrambles the sequence: the
same seed gives the same designs, bit for bit.

>>> from gbcore.model.tolerance.spec import parse_tolerances
>>> tol = parse_tolerances({"clearance": {"distribution": "uniform", "relative_half_width": 0.1}})
>>> x = factors(tol, samples=8, seed=1)
>>> x.shape, bool(((x > 0.9) & (x < 1.1)).all())
((24, 1), True)

Examples
--------
>>> from gbcore.model.tolerance.spec import load_study_file
>>> from gbcore.model.tolerance.sampling import factors, problem
>>> nominal, tolerances = load_study_file("examples/rig-tolerances.toml")
>>> problem(tolerances)["num_vars"], factors(tolerances, samples=8, seed=0).shape
(5, (56, 5))
"""
from __future__ import annotations

import numpy as np

__all__ = ["problem", "factors", "group_size", "base_rows", "check_samples", "MAX_SAMPLES"]

#: the largest N (the designs are N(D + 2))
MAX_SAMPLES = 2**20


def check_samples(samples) -> int:
    """N, the number of Saltelli groups: a power of two (the balance of the Sobol' sequence) in [2, 2²⁰].

    Examples
    --------
    >>> check_samples(256)
    256
    >>> check_samples(100)
    Traceback (most recent call last):
    ...
    ValueError: samples must be a power of two in [2, 1048576] (the Sobol' sequence is balanced only then; the study has samples × (quantities + 2) designs); got 100
    """
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or not 2 <= samples <= MAX_SAMPLES \
            or samples & (samples - 1):
        raise ValueError(f"samples must be a power of two in [2, {MAX_SAMPLES}] (the Sobol' sequence is balanced "
                         f"only then; the study has samples × (quantities + 2) designs); got {samples!r}")
    return int(samples)


def check_seed(seed) -> int:
    """The seed: a whole number in [0, 2³²).

    Examples
    --------
    >>> import numpy as np
    >>> check_seed(np.int64(7))
    7
    >>> check_seed(-1)
    Traceback (most recent call last):
    ...
    ValueError: seed must be a whole number in [0, 2**32); got -1
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**32:
        raise ValueError(f"seed must be a whole number in [0, 2**32); got {seed!r}")
    return int(seed)


def problem(tolerances) -> dict:
    """The SALib problem of some tolerances (factors on the nominal values).

    Examples
    --------
    >>> from gbcore.model.tolerance.spec import Tolerance
    >>> tol = (Tolerance("clearance", "normal", 0.02, 3.0), Tolerance("support_damping", "uniform", 0.3))
    >>> p = problem(tol)
    >>> p["names"], p["dists"], p["bounds"][1]
    (['clearance', 'support_damping'], ['truncnorm', 'unif'], [0.7, 1.3])
    """
    dists, bounds = zip(*(t.salib() for t in tolerances))
    return {"num_vars": len(tolerances), "names": [t.key for t in tolerances], "bounds": list(bounds),
            "dists": list(dists)}


def group_size(tolerances) -> int:
    """Designs per Saltelli group: D + 2.

    Examples
    --------
    Two toleranced quantities: each group holds A, AB_1, AB_2 and B:

    >>> from gbcore.model.tolerance.spec import Tolerance
    >>> group_size((Tolerance("clearance", "normal", 0.02, 3.0), Tolerance("support_damping", "uniform", 0.3)))
    4
    """
    return len(tolerances) + 2


def factors(tolerances, samples: int, seed: int) -> np.ndarray:
    """The factors of every design, (N(D + 2), D), in SALib's order (group by group: A, AB_1 ... AB_D, B).

    Examples
    --------
    Four groups of two quantities; the first group shows AB_1 taking the clearance of B, and AB_2 its
    damping:

    >>> import numpy as np
    >>> from gbcore.model.tolerance.spec import Tolerance
    >>> tol = (Tolerance("clearance", "normal", 0.02, 3.0), Tolerance("support_damping", "uniform", 0.3))
    >>> x = factors(tol, samples=4, seed=1)
    >>> x.shape
    (16, 2)
    >>> np.round(x[:4], 3)
    array([[0.98 , 1.053],
           [1.005, 1.053],
           [0.98 , 0.845],
           [1.005, 0.845]])
    >>> bool((factors(tol, samples=4, seed=1) == x).all())      # the same seed, the same designs
    True
    """
    from SALib.sample import sobol

    return sobol.sample(problem(tolerances), check_samples(samples), calc_second_order=False, scramble=True,
                        seed=check_seed(seed))


def base_rows(n_designs: int, tolerances) -> np.ndarray:
    """Boolean mask of the rows A and B (the draws the Monte Carlo statistics are taken on).

    Examples
    --------
    Two groups of four designs (two toleranced quantities): the first and last row of each group:

    >>> from gbcore.model.tolerance.spec import Tolerance
    >>> tol = (Tolerance("clearance", "normal", 0.02, 3.0), Tolerance("support_damping", "uniform", 0.3))
    >>> base_rows(8, tol).astype(int)
    array([1, 0, 0, 1, 1, 0, 0, 1])
    """
    pos = np.arange(n_designs) % group_size(tolerances)
    return (pos == 0) | (pos == group_size(tolerances) - 1)
