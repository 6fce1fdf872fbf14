"""The film models an analysis can use, by name: one name (``film_model``) and one home.

A film model is a :class:`gbcore.theory.film.FilmModel`: the clean theory
(``"reference"``) or one of the named reconstructions of the thesis' program.
Everything outside the ledger names it ``film_model`` (the bearing's field, the
analysis, the rig, the command line); :func:`unknown_film_model` builds the one
message for a name that is not one.

For example:

>>> sorted(FILM_MODELS)
['choked-without-sqrt-k', 'concentric', 'frozen-film', 'printout', 'reference']
>>> resolve_film_model("printout").name
'printout hypothesis (H1+H2)'
>>> resolve_film_model("lund")
Traceback (most recent call last):
...
ValueError: film_model must be one of the film models ['reference', 'choked-without-sqrt-k', 'concentric', 'frozen-film', 'printout']; got 'lund' (the ledger's judges, 'reference', 'thesis program', 'printout fit' and 'full film', are not film models)

Examples
--------
>>> from gbcore.model.film_models import FILM_MODELS, resolve_film_model
>>> list(FILM_MODELS)[:2], resolve_film_model("reference").is_reference
(['reference', 'choked-without-sqrt-k'], True)
"""
from __future__ import annotations

import functools
import warnings

from ..theory import film as _film

__all__ = ["FILM_MODELS", "LEDGER_JUDGES", "resolve_film_model", "unknown_film_model", "unknown_judge",
           "renamed_keyword", "deprecated_alias"]

#: the film models by name: the clean theory ("reference") and the named hypotheses
FILM_MODELS = _film.FILM_MODELS
#: the names of the ledger's judges (``gbcore.ledger.registry.JUDGES`` describes them): models that judge the
#: thesis' claims, which are not film models (a judge may use several film models, or the full film)
LEDGER_JUDGES = ("reference", "thesis program", "printout fit", "full film")
#: the judges as a phrase of the messages
_JUDGES_TEXT = ("the ledger's judges, " + ", ".join(repr(j) for j in LEDGER_JUDGES[:-1])
                + f" and {LEDGER_JUDGES[-1]!r}")


def unknown_film_model(value, name: str = "film_model") -> str:
    """The one message for a film model name that is not one: the parameter, its value and the valid names.

    Parameters
    ----------
    value
        What was given.
    name : str
        The parameter as the caller knows it (``"film_model"``, ``"--film-model"``, a file key).

    Examples
    --------
    >>> unknown_film_model("x", "--film-model")
    "--film-model must be one of the film models ['reference', 'choked-without-sqrt-k', 'concentric', 'frozen-film', 'printout']; got 'x' (the ledger's judges, 'reference', 'thesis program', 'printout fit' and 'full film', are not film models)"
    >>> unknown_film_model("thesis program").split("; ")[1]
    "got 'thesis program', a judge of the ledger (the ledger's judges, 'reference', 'thesis program', 'printout fit' and 'full film', are not film models)"
    """
    msg = f"{name} must be one of the film models {list(FILM_MODELS)}; got {value!r}"
    if value in LEDGER_JUDGES:
        msg += ", a judge of the ledger"
    return msg + f" ({_JUDGES_TEXT}, are not film models)"


def unknown_judge(value, name: str = "model") -> str:
    """The one message for a ledger judge that is not one: the parameter, its value, the judges and the film
    models (which are not judges).

    Examples
    --------
    >>> unknown_judge("printout", "--model")
    "--model must be one of the ledger's judges ['reference', 'thesis program', 'printout fit', 'full film']; got 'printout', a film model (the film models, 'reference', 'choked-without-sqrt-k', 'concentric', 'frozen-film' and 'printout', are chosen with --film-model, not judged)"
    """
    msg = f"{name} must be one of the ledger's judges {list(LEDGER_JUDGES)}; got {value!r}"
    if value in FILM_MODELS:
        msg += ", a film model"
    names = [repr(k) for k in FILM_MODELS]
    return msg + f" (the film models, {', '.join(names[:-1])} and {names[-1]}, are chosen with --film-model, not judged)"


def resolve_film_model(film_model, name: str = "film_model") -> _film.FilmModel:
    """The :class:`~gbcore.theory.film.FilmModel` named ``film_model`` (a key of :data:`FILM_MODELS`), or
    ``film_model`` itself when it is one; ValueError (:func:`unknown_film_model`) otherwise.

    Examples
    --------
    >>> resolve_film_model("reference").is_reference
    True
    """
    if isinstance(film_model, _film.FilmModel):
        return film_model
    if not isinstance(film_model, str) or film_model not in FILM_MODELS:
        raise ValueError(unknown_film_model(film_model, name))
    return FILM_MODELS[film_model]


def renamed_keyword(old: str, new: str = "film_model"):
    """Decorator: the keyword ``new`` of a function still taken under its old name ``old``, with a
    DeprecationWarning (giving both is an error).

    Examples
    --------
    >>> @renamed_keyword("variant")
    ... def f(x, film_model="reference"):
    ...     return film_model
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     f(1, variant="printout"), w[0].category.__name__
    ('printout', 'DeprecationWarning')
    """
    def decorate(func):
        @functools.wraps(func)
        def wrapper(*args, **kwargs):
            if old in kwargs:
                if new in kwargs:
                    raise ValueError(f"give the film model as {new} ({old} is its old name), not both")
                warnings.warn(f"{func.__name__}({old}=...) is deprecated: name the film model {new}=",
                              DeprecationWarning, stacklevel=2)
                kwargs[new] = kwargs.pop(old)
            return func(*args, **kwargs)

        return wrapper

    return decorate


def deprecated_alias(func, old: str):
    """The function ``func`` under its old name ``old``: the same call, with a DeprecationWarning naming the new one.

    Examples
    --------
    >>> def film_model_name(v):
    ...     return v
    >>> variant_name = deprecated_alias(film_model_name, "variant_name")
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     variant_name("printout"), str(w[0].message)
    ('printout', 'variant_name is deprecated: call film_model_name')
    """
    @functools.wraps(func)
    def alias(*args, **kwargs):
        warnings.warn(f"{old} is deprecated: call {func.__name__}", DeprecationWarning, stacklevel=2)
        return func(*args, **kwargs)

    alias.__name__ = alias.__qualname__ = old
    alias.__doc__ = f"Deprecated: the old name of :func:`{func.__module__}.{func.__name__}`."
    # (marked as PEP 702 marks a deprecated object: the API reference documents only the new name)
    alias.__deprecated__ = f"{old} is deprecated: call {func.__name__}"
    return alias
