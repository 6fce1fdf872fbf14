"""The statistics of a tolerance study: unstable fraction, onset quantiles and Sobol indices.

* **Unstable fraction** at the operating speed: the share of the Monte Carlo
  draws (rows A and B of the Saltelli groups, :mod:`.sampling`) that are
  unstable there, with Wilson's score interval (95 %).
* **Onset quantiles** p05, p50, p95 of the first onset speed, as order
  statistics of the same draws.  A design with no onset up to the top of its
  search (``searched_to_rpm``) is *censored*: its onset is only known to be at
  least that speed.  It enters the order as +∞; a quantile that falls among
  the censored designs is reported as ``None`` with ``at_least_rpm``, the
  lowest speed any of them was searched to.
* **Sobol indices** S1 (first order) and ST (total) of the first onset speed
  for each toleranced quantity, with SALib's bootstrap confidence intervals
  (95 %, seeded).  A censored onset enters as its ``searched_to_rpm`` (the
  indices are then those of the onset capped at the top of the search: the
  study says how many were); a Saltelli group with a failed design is left
  out of the indices whole (and counted).
* **Failures**: every design that could not be decided, counted, with its
  reason; none is dropped silently.

>>> round(wilson_interval(0, 100)[1], 4), [round(x, 4) for x in wilson_interval(50, 100)]
(0.037, [0.4038, 0.5962])

Examples
--------
>>> from gbcore.model.tolerance.result import wilson_interval
>>> # 5 unstable designs of 100
>>> [round(x, 3) for x in wilson_interval(5, 100)]
[0.022, 0.112]
"""
from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from .sampling import base_rows, group_size

__all__ = ["StudyResult", "wilson_interval", "sobol_indices", "summarise", "CONFIDENCE"]

#: the confidence level of every interval
CONFIDENCE = 0.95
#: SALib's bootstrap resamples for the confidence intervals of the Sobol indices
RESAMPLES = 200


def wilson_interval(k: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Wilson's score interval for a binomial fraction k/n.

    Examples
    --------
    No unstable design in 100 still leaves up to 3.7 % possible (95 %); no draws, no interval:

    >>> [round(x, 3) for x in wilson_interval(0, 100)]
    [0.0, 0.037]
    >>> [round(x, 3) for x in wilson_interval(5, 100, confidence=0.99)]
    [0.017, 0.139]
    >>> wilson_interval(0, 0)
    (nan, nan)
    """
    if n <= 0:
        return (math.nan, math.nan)
    from scipy.stats import norm

    z = float(norm.ppf(0.5 + confidence / 2.0))
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def sobol_indices(problem: dict, y: np.ndarray, seed: int) -> dict:
    """S1 and ST with their confidence half-widths for each quantity of a SALib problem, from outputs ``y`` in
    SALib's Saltelli order (second-order indices not computed): {name: {"S1", "S1_conf", "ST", "ST_conf"}}.

    Examples
    --------
    An output 3 x₁ + x₂ of two factors with the same spread: x₁ carries 9/10 of the variance:

    >>> from gbcore.model.tolerance.spec import Tolerance
    >>> from gbcore.model.tolerance.sampling import factors, problem
    >>> tol = (Tolerance("clearance", "uniform", 0.1), Tolerance("support_damping", "uniform", 0.1))
    >>> x = factors(tol, samples=64, seed=0)
    >>> s = sobol_indices(problem(tol), 3.0 * x[:, 0] + x[:, 1], seed=0)
    >>> {k: (round(v["S1"], 2), round(v["ST"], 2)) for k, v in s.items()}
    {'clearance': (0.9, 0.9), 'support_damping': (0.1, 0.1)}
    """
    from SALib.analyze import sobol

    res = sobol.analyze(problem, np.asarray(y, float), calc_second_order=False, num_resamples=RESAMPLES,
                        conf_level=CONFIDENCE, seed=seed)
    return {name: {"S1": float(res["S1"][i]), "S1_conf": float(res["S1_conf"][i]),
                   "ST": float(res["ST"][i]), "ST_conf": float(res["ST_conf"][i])}
            for i, name in enumerate(problem["names"])}


def _none(x):
    return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else x


@dataclass(frozen=True)
class StudyResult:
    """What :func:`gbcore.model.tolerance.study.tolerance_study` finds (speeds in rpm).

    Attributes
    ----------
    title : str
    operating_rpm : float
    samples, designs : int
        N (Saltelli groups) and the designs N(D + 2).
    seed : int
    tolerances : dict
        Each quantity's distribution.
    draws : int
        The Monte Carlo draws decided (rows A and B without the failed ones).
    unstable, unstable_fraction, unstable_ci : int, float, (float, float)
        Unstable draws at the operating speed, their share and its Wilson interval.
    onset_quantiles : dict
        {"p05"|"p50"|"p95": {"rpm": float or None, "at_least_rpm": float or None}}.
    censored : int
        Draws with no onset in their search (onset ≥ ``searched_to_rpm``).
    sobol : dict or None
        {quantity: {"S1", "S1_conf", "ST", "ST_conf"}} of the first onset speed; None (with
        ``sobol_note``) when they cannot be formed.
    sobol_groups : int
        The Saltelli groups the indices rest on.
    failed : int
        Designs that could not be decided; ``failures`` counts them by reason, ``failed_samples`` lists each
        (sample index, reason).
    paths : dict
        How the designs were decided: {"continued": n, "full": n, "failed": n}.
    nominal : dict
        The nominal design's first onset and verdict.
    frame : pandas.DataFrame
        Every design: sample index, factors and results (:func:`.study.design_frame`).

    Examples
    --------
    A study's result formed by :func:`summarise` from made-up designs (one toleranced clearance; the
    tightest clearances show no onset up to 100,000 rpm):

    >>> import numpy as np, pandas as pd
    >>> from gbcore.model.tolerance.spec import Tolerance
    >>> from gbcore.model.tolerance.sampling import factors, problem
    >>> tol = (Tolerance("clearance", "uniform", 0.1),)
    >>> x = factors(tol, samples=4, seed=0)
    >>> onset = np.where(x[:, 0] < 0.96, np.nan, 33000.0 / x[:, 0] ** 2)
    >>> frame = pd.DataFrame({"sample": np.arange(12), "f_clearance": x[:, 0], "onset_rpm": onset,
    ...                       "searched_to_rpm": 100000.0, "stable": list(~(onset < 30000.0)),
    ...                       "path": "continued", "error": ""})
    >>> r = summarise(frame, tol, problem(tol), 4, 0, "made-up rig", 30000.0, {})
    >>> r.designs, r.draws, len(r.draws_frame()), r.censored
    (12, 8, 8, 2)
    >>> r.as_dict()["onset_quantiles"]["p95"]          # among the censored draws
    {'rpm': None, 'at_least_rpm': 100000.0}
    """

    title: str
    operating_rpm: float
    samples: int
    designs: int
    seed: int
    tolerances: dict
    draws: int
    unstable: int
    unstable_fraction: float
    unstable_ci: tuple
    onset_quantiles: dict
    censored: int
    sobol: dict | None
    sobol_groups: int
    sobol_note: str
    failed: int
    failures: dict
    paths: dict
    failed_samples: tuple = ()
    nominal: dict = field(default_factory=dict)
    frame: object = field(default=None, repr=False, compare=False)

    def draws_frame(self):
        """The rows of ``frame`` the Monte Carlo statistics rest on: rows A and B, failed designs aside."""
        f = self.frame
        return f[base_rows(len(f), tuple(self.tolerances)) & (f["path"] != "failed").to_numpy()]

    def as_dict(self) -> dict:
        """JSON-ready (no NaN: a missing number is None); without the per-design ``frame``."""
        d = {k: getattr(self, k) for k in self.__dataclass_fields__ if k != "frame"}
        d["unstable_fraction"] = _none(self.unstable_fraction)
        d["unstable_ci"] = [_none(x) for x in self.unstable_ci]
        return d


def _quantiles(onset: np.ndarray, searched: np.ndarray) -> dict:
    out = {}
    key = np.where(np.isnan(onset), np.inf, onset)
    censored_from = float(searched[np.isnan(onset)].min()) if np.isnan(onset).any() else None
    for name, q in (("p05", 0.05), ("p50", 0.50), ("p95", 0.95)):
        if not key.size:
            out[name] = {"rpm": None, "at_least_rpm": None}
            continue
        v = float(np.quantile(key, q, method="inverted_cdf"))
        out[name] = {"rpm": v, "at_least_rpm": None} if math.isfinite(v) else {"rpm": None,
                                                                              "at_least_rpm": censored_from}
    return out


def summarise(frame, tolerances, problem: dict, samples: int, seed: int, title: str, operating_rpm: float,
              nominal: dict) -> StudyResult:
    """The statistics of a complete study from its designs' results (a DataFrame indexed by sample, in order).

    Examples
    --------
    Made-up designs of one toleranced clearance, four Saltelli groups of three (A, AB_1, B); the onset
    falls as the clearance opens:

    >>> import numpy as np, pandas as pd
    >>> from gbcore.model.tolerance.spec import Tolerance
    >>> from gbcore.model.tolerance.sampling import factors, problem
    >>> tol = (Tolerance("clearance", "uniform", 0.1),)
    >>> x = factors(tol, samples=4, seed=0)
    >>> onset = 33000.0 / x[:, 0] ** 2
    >>> frame = pd.DataFrame({"sample": np.arange(12), "f_clearance": x[:, 0], "onset_rpm": onset,
    ...                       "searched_to_rpm": 100000.0, "stable": list(onset > 30000.0),
    ...                       "path": "continued", "error": ""})
    >>> r = summarise(frame, tol, problem(tol), 4, 0, "made-up rig", 30000.0, {})
    >>> r.draws, r.unstable, [round(p, 3) for p in r.unstable_ci], round(r.onset_quantiles["p50"]["rpm"])
    (8, 2, [0.071, 0.591], 31917)

    A failed design is counted with its reason, and its Saltelli group is left out of the indices:

    >>> frame.loc[6, ["path", "error"]] = ["failed", "ValueError: the film cannot carry the load"]
    >>> r = summarise(frame, tol, problem(tol), 4, 0, "made-up rig", 30000.0, {})
    >>> r.failed, r.draws, r.sobol_groups, r.failed_samples
    (1, 7, 3, ((6, 'ValueError: the film cannot carry the load'),))
    """
    n = len(frame)
    ok = frame["path"].to_numpy() != "failed"
    base = base_rows(n, tolerances)
    draws = base & ok
    stable = frame["stable"].to_numpy()[draws].astype(bool)
    onset = frame["onset_rpm"].to_numpy(float)
    searched = frame["searched_to_rpm"].to_numpy(float)
    k = int((~stable).sum())
    m = int(draws.sum())
    groups_ok = ok.reshape(-1, group_size(tolerances)).all(axis=1)
    y = np.where(np.isnan(onset), searched, onset).reshape(-1, group_size(tolerances))[groups_ok].ravel()
    sobol, note = None, ""
    if groups_ok.sum() < 2:
        note = "fewer than two Saltelli groups without a failed design"
    elif np.ptp(y) == 0.0:
        note = "the first onset speed is the same in every design: it has no variance to apportion"
    else:
        sobol = sobol_indices(problem, y, seed)
        censored_all = int(np.isnan(onset)[np.repeat(groups_ok, group_size(tolerances))].sum())
        if censored_all:
            note = (f"{censored_all} {'design' if censored_all == 1 else 'designs'} had no onset in "
                    f"{'its' if censored_all == 1 else 'their'} search and "
                    f"{'enters' if censored_all == 1 else 'enter'} as the top of it "
                    "(the indices are those of the onset capped there)")
    left_out = len(groups_ok) - int(groups_ok.sum())
    if left_out:
        note = (note + "; " if note else "") + (f"{left_out} Saltelli {'group' if left_out == 1 else 'groups'} "
                                                "with a failed design left out")
    failures = Counter(frame["error"].to_numpy()[~ok].tolist())
    paths = Counter(frame["path"].tolist())
    return StudyResult(
        title=title, operating_rpm=float(operating_rpm), samples=int(samples), designs=n, seed=int(seed),
        tolerances={t.key: t.as_dict() for t in tolerances}, draws=m, unstable=k,
        unstable_fraction=k / m if m else math.nan, unstable_ci=wilson_interval(k, m),
        onset_quantiles=_quantiles(onset[draws], searched[draws]), censored=int(np.isnan(onset[draws]).sum()),
        sobol=sobol, sobol_groups=int(groups_ok.sum()), sobol_note=note, failed=int((~ok).sum()),
        failures=dict(sorted(failures.items())),
        failed_samples=tuple((int(i), str(e)) for i, e in zip(frame["sample"].to_numpy()[~ok],
                                                              frame["error"].to_numpy()[~ok])),
        paths={p: int(paths.get(p, 0)) for p in ("continued", "full",
                                                                                          "failed")},
        nominal=nominal, frame=frame)
