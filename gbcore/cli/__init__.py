"""Command line: ``python -m gbcore SUBCOMMAND ... [--json]``.

The subcommands are listed here, in code, in book order (:data:`SUBCOMMANDS`);
each lives in its own module of this package, which provides
``register(subparsers)``: it adds its parser (:func:`add_subcommand`) and sets
``func`` to a callable ``func(args) -> object``.  Only the module of the
subcommand asked for is imported, so that a command starts at once.  The
returned object is printed as JSON with ``--json`` and through the
subcommand's own ``format(result)`` otherwise.

Bad input is a :class:`ValueError` inside gbcore, whose message names the
parameter, its value and the valid range; here it becomes one line on stderr
(``gbcore SUB: error: --option: ...``) and exit status 2, never a traceback.
Each subcommand module lists in ``OPTIONS`` which option sets which parameter,
so that the line names the option.  The solvers run under numpy's error state
(an overflow or an invalid value is an error, never a silent NaN), and the
output is strict: a result that is not finite is an error, and the JSON holds
no ``NaN`` or ``Infinity``.

Examples
--------
>>> from gbcore.cli import SUBCOMMANDS, main
>>> list(SUBCOMMANDS)[:4]
['ledger', 'groups', 'film', 'threshold']
>>> # the design bearing's groups (section 3.4); exit status 0
>>> main(["groups"])
                load = 0.201361
                   Q = 525.375
          mass_ratio = 0.1
  length_to_diameter = 1
0
"""
from __future__ import annotations

#: every subcommand with its one-line description, in the order ``--help`` lists them
SUBCOMMANDS: dict[str, str] = {
    "ledger": "every number the thesis states, against the book's live value",
    "groups": "the thesis' dimensionless groups from a bearing's data (in, lbf, psi, reyn, rpm); defaults: "
              "design bearing, section 3.4",
    "film": "gas-film load, attitude angle and stiffness/damping matrices (dimensionless; defaults: design "
            "bearing, section 3.4)",
    "threshold": "every whirl threshold (Λ, γ, mode) of a flexibly supported rotor in a range of Λ "
                 "(dimensionless; chapter 3)",
    "map": "stability boundaries at fixed C̄p, traced through folds (dimensionless; writes a CSV with --out)",
    "reynolds": "steady load and attitude from the full nonlinear Reynolds equation (central line feed; "
                "dimensionless thesis groups), optionally against the linearized ph theory",
    "oring": "O-ring properties (sections 6.1, 6.3) or 'reduce' a resonance curve (section 5.1)",
    "ausman": "Appendix II (1969 paper): long self-acting bearing on a flexible damped support "
              "(dimensionless groups)",
    "rig": "the chapter-4 test rig: Table I, its groups, threshold speeds against supply pressure "
           "(Fig. 6.3.1), the turbine estimate (inch-lbf, rpm)",
    "design": "threshold speeds (rpm), whirl frequencies (Hz) and stability margin of a bearing described in "
              "a TOML file (inch-lbf or SI)",
    "orbit": "a whirl orbit integrated in time on the full, transient Reynolds film: growth per period, whirl "
             "ratio, amplitude or contact (dimensionless; beyond the thesis)",
    "sweep": "a bearing of a TOML file analysed at each value of one quantity: first onset (rpm), stability and "
             "margin per value (SI)",
    "validity": "where the thesis' linearized theory decides the answer: full-film against linearized first onsets "
                "over P̄s, W̄ and the supports of section 3.4, and the orbit cross-check (dimensionless; beyond the "
                "thesis)",
    "tolerance": "a design file's [tolerances]: unstable fraction, onset quantiles and Sobol indices (rpm; on Dask)",
}

# the helpers and the entry point live in their own modules; their names are the package's too
from .helpers import (CliError, _not_finite, _Parser, add_json_flag, add_subcommand,  # noqa: E402
                      check_output_path, check_size, name_option)
from .app import _chosen, _module, build_parser, main  # noqa: E402

__all__ = ["SUBCOMMANDS", "CliError", "add_json_flag", "add_subcommand", "check_output_path", "check_size",
           "name_option", "build_parser", "main"]
