"""Chapter 3's thresholds recomputed in ROSS, the Rotordynamic Open Source Software.

ROSS (PyPI ``ross-rotordynamics``) has no gas-bearing model, but it carries
any linear bearing as a :class:`ross.BearingElement` with 2×2 stiffness and
damping matrices.  This module builds, in SI units, the ROSS model whose
translatory modes are *exactly* the system of eq. 3.2.4 for one dimensionless
case (Q, m̄, K̄p, C̄p, film at W̄), runs ROSS's own eigen-solver
(``Rotor.run_modal``) and finds where the log decrement of the forward rotor
mode crosses zero — an independent judge of :func:`gbcore.theory.stability.thresholds`.

The ROSS model (symmetric, two bearings; SI)
--------------------------------------------
* one :class:`ross.ShaftElement` (nodes 0 and 1) of length ``4 D``, massless
  (ρ = 0) and stiff (E = 1000 × steel); it only ties the two journals together;
* a :class:`ross.DiskElement` of mass :math:`m_r` at each node (:math:`m_r` from Q by
  :func:`gbcore.model.units.rotor_mass_from_parameter`), transverse inertia
  :math:`I_d` = :math:`m_r` (ℓ/2)² and polar inertia :math:`I_p` = :math:`I_d` (these only move the conical
  modes, which the selection below discards);
* at each node a :class:`ross.BearingElement` *linked* (``n_link``) to a sleeve
  node that carries a :class:`ross.PointMass` :math:`m_b` = m̄ :math:`m_r`: it carries the gas
  film's :math:`k_{ij}` = K̄ij :math:`p_a` L D/C and :math:`c_{ij}` = C̄ij :math:`p_a` L D/(C ω)
  (:func:`gbcore.model.units.film_stiffness_from_coefficient`,
  :func:`gbcore.model.units.film_damping_from_coefficient`) and acts on the
  journal-minus-sleeve displacement;
* from each sleeve node a :class:`ross.BearingElement` to ground with the
  support's :math:`k_p` and :math:`c_p` (:func:`gbcore.model.units.support_stiffness_from_parameter`,
  :func:`gbcore.model.units.support_damping_from_parameter`).

Axes: ROSS's x and y are the thesis' x (along the steady line of centres) and
y (90° ahead in the sense of rotation); ROSS rotates from x to y, so its
"Forward" label means the same as :func:`gbcore.theory.stability.mode_shape`'s
"forward" (checked for every mode).  ROSS writes M q̈ + (C + ΩG) q̇ + K q = 0
in seconds; dividing by ω (τ = ωt) and by :math:`p_a` L D/C per unit of clearance gives
term by term the time-domain form of 3.2.4 that
:func:`gbcore.theory.stability.state_matrix` writes, since
:math:`m_r` C ω²/(:math:`p_a` L D) = Λ²Q/72 and :math:`c_p` C ω/(:math:`p_a` L D) = Λ C̄p/12.

The symmetric translatory motion (both journals, and both sleeves, moving
alike) is an exact invariant subspace of this model: a rigid translation
strains no beam element, the massless shaft adds no inertia and the gyroscopic
terms act on rotations only.  On it each half of the rotor is one mass :math:`m_r` on
one bearing, i.e. eq. 3.2.4; the conical and shaft-bending modes live in the
complementary subspace.  A mode is therefore picked by its **eigenvector**:
translatory (journal 0 = journal 1), forward (journal orbit in the sense of
rotation), and of the two forward translatory modes the one whose sleeve
carries the smaller share of the kinetic energy (the "rotor" mode) or the
larger (the "bearing" mode) — never by nearness of frequency, because the
backward partner of the rotor mode lies very close and stays stable.

Frequency-keyed against speed-keyed coefficients
------------------------------------------------
A gas film's K̄, C̄ depend on the whirl frequency ratio γ = ν/ω as well as on
Λ.  :func:`whirl_mode` evaluates them at the mode's own γ (iterate: film at
γ, ``run_modal`` at the speed ω of Λ, γ ← :math:`ω_d`/ω); this is what 3.2.4 means,
and what the thresholds of chapter 3 are.  A ROSS user's default is to
tabulate the coefficients against shaft speed — for a gas film the
synchronous ones, γ = 1 — and let ``run_modal(speed)`` interpolate them
(:func:`speed_keyed_rotor`, :func:`speed_keyed_thresholds`).  That answers a
different question (the stability of a rotor whose bearing would respond to
every whirl as it does to a synchronous one) and moves the threshold.

ROSS is imported lazily (:func:`import_ross`): ``import gbcore`` never imports it.

Examples
--------
>>> from gbcore.verify.ross_bridge import log_decrement
>>> # a decaying mode's logarithmic decrement
>>> round(log_decrement(-1.0 + 100.0j), 4)
0.0628
"""
from __future__ import annotations

import contextlib
import importlib
import importlib.util
import math
import os
import sys
import tempfile
import types
import warnings
from dataclasses import dataclass

import numpy as np

from ..theory import film as _film
from ..theory import stability as _st
from ..model.bearing import Bearing
from ..thesis.cases import DESIGN_BEARING
from ..theory.checks import check_number, check_range

#: shaft length of the ROSS model in journal diameters (only the conical modes depend on it)
SHAFT_LENGTH_DIAMETERS = 4.0
#: Young's modulus of the ROSS model's massless tie shaft, Pa (1000 × steel; the translatory modes do not see it)
SHAFT_MODULUS_PA = 2.1e14
#: a ROSS mode is translatory when its two journals (and two sleeves) move alike to this relative precision
TRANSLATORY_TOLERANCE = 1e-6
#: the two forward translatory modes, told apart by the sleeve's share of the kinetic energy
MODES = ("rotor", "bearing")

_ROSS = None


# --------------------------------------------------------------------------- ROSS, imported lazily

@contextlib.contextmanager
def _silenced():
    """Send file descriptors 1 and 2 (and Python warnings) to a scratch file for the duration.

    ROSS's dependency ccp prints a REFPROP banner from C code on import, which
    :func:`contextlib.redirect_stdout` cannot catch.
    """
    saved = [os.dup(1), os.dup(2)]
    with tempfile.TemporaryFile() as sink:
        try:
            for fd in (1, 2):
                os.dup2(sink.fileno(), fd)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                with contextlib.redirect_stdout(None), contextlib.redirect_stderr(None):
                    yield
        finally:
            for fd, s in zip((1, 2), saved):
                os.dup2(s, fd)
                os.close(s)


#: modules that ROSS imports at its top but that gbcore's use of ROSS never needs, imported when first used:
#: ccp, with CoolProp, for the gas properties of its seals (~3 s), and nbformat, which plotly's renderers load
#: at import for notebook output, and which loads jsonschema's format checkers and their grammars (~1.6 s)
LAZY_DEPENDENCIES = ("ccp", "nbformat")

#: ROSS's numba-compiled functions that ``run_modal`` calls (the orbit of each mode shape), as (module, name).
#: ROSS declares them ``@njit`` without ``cache=True``, so numba compiled them afresh in every process that
#: asked for mode shapes (8-15 s); :func:`import_ross` turns on numba's disk cache for them (what
#: ``cache=True`` does), so the machine code is compiled once per installation.  ROSS's code is unchanged.
ROSS_NUMBA_FUNCTIONS = (("ross.results", "_init_orbit"),)


class _DeferredModule(types.ModuleType):
    """A stand-in for a module that imports the real one on its first attribute access and forwards to it.

    (:class:`importlib.util.LazyLoader` cannot do this on Python 3.11: the import statement itself reads the
    module's ``__spec__``, which makes it load.)  It holds the module's ``__spec__``, ``__file__`` and, for a
    package, ``__path__``, so that code that only looks at where modules are (hypothesis scans every module's
    ``__file__``; :func:`inspect.getmodule` too) does not import it.
    """

    def __getattr__(self, attr):
        real = sys.modules.get(self.__name__)
        if real is self or real is None:
            del sys.modules[self.__name__]
            real = importlib.import_module(self.__name__)
        return getattr(real, attr)


def _import_lazily(name: str) -> None:
    """Put a :class:`_DeferredModule` for ``name`` in :data:`sys.modules`: the module's code runs when it is
    first used.  Nothing is done if the module is already imported or is not installed."""
    if name in sys.modules:
        return
    spec = importlib.util.find_spec(name)
    if spec is None:
        return
    stand_in = _DeferredModule(name)
    stand_in.__spec__ = spec
    stand_in.__file__ = spec.origin
    if spec.submodule_search_locations is not None:
        stand_in.__path__ = list(spec.submodule_search_locations)
    sys.modules[name] = stand_in


def import_ross():
    """The :mod:`ross` module, imported once, with its REFPROP banner and warnings silenced.

    The dependencies of :data:`LAZY_DEPENDENCIES` are imported lazily (when ROSS first uses them), and the
    numba functions of :data:`ROSS_NUMBA_FUNCTIONS` are compiled once per installation, not once per process.

    Raises
    ------
    ImportError
        When ROSS (``ross-rotordynamics``, pinned in ``environment.txt``) is not installed or does not
        import; the message says which and how to install it.

    Examples
    --------
    The first call imports ROSS (several seconds); later calls return the same module at once:

    >>> ross = import_ross()
    >>> ross.__name__, import_ross() is ross
    ('ross', True)
    """
    global _ROSS
    if _ROSS is None:
        try:
            with _silenced():
                for name in LAZY_DEPENDENCIES:
                    _import_lazily(name)
                import ross  # noqa: F401  (heavy: plotly, pandas, numba)
        except Exception as exc:  # an ImportError, or a dependency that breaks on import
            raise ImportError(
                "ROSS (PyPI ross-rotordynamics 2.3.0) cannot be imported: "
                f"{type(exc).__name__}: {exc}. Install the pinned environment with `make env` "
                "(pip install -r environment.txt).") from exc
        for module, name in ROSS_NUMBA_FUNCTIONS:
            dispatcher = getattr(sys.modules.get(module), name, None)
            if hasattr(dispatcher, "enable_caching"):     # (a later ROSS may have moved or cached it)
                dispatcher.enable_caching()
        _ROSS = ross
    return _ROSS


def ross_available() -> bool:
    """Whether ROSS imports in this environment (never raises).

    Examples
    --------
    >>> ross_available()
    True
    """
    try:
        import_ross()
    except ImportError:
        return False
    return True


# --------------------------------------------------------------------------- the physical system

@dataclass(frozen=True)
class PhysicalSystem:
    """The SI data of the ROSS model of one dimensionless case of chapter 3 (one bearing's share).

    Attributes
    ----------
    bearing : gbcore.model.bearing.Bearing
        Geometry, gas viscosity and ambient pressure that fix the scales (SI).
    rotor : SupportedRotor
        The dimensionless case (Q, m̄, K̄p, C̄p) it maps.
    rotor_mass_kg : float
        :math:`m_r`, the rotor mass per bearing, kg.
    sleeve_mass_kg : float
        :math:`m_b` = m̄ :math:`m_r`, kg.
    support_stiffness_n_m, support_damping_n_s_m : float
        :math:`k_p` in N/m and :math:`c_p` in N s/m (both O-rings of one bearing).

    Examples
    --------
    The design case on the design bearing's scales: the speed of Λ = 1, the SI film matrices of unit
    K̄ and C̄ there, and the groups recovered from the SI data:

    >>> from gbcore.thesis.cases import design_groups
    >>> system = physical_system(design_groups().rotor())
    >>> round(system.rotor_mass_kg, 4), round(system.angular_speed(1.0), 1)
    (1.3414, 3740.5)
    >>> k, c = system.film_coefficients(np.eye(2), np.eye(2), 1.0)
    >>> f"{k[0, 0]:.4g} N/m", f"{c[0, 0]:.4g} N s/m"
    ('2.574e+06 N/m', '688.2 N s/m')
    >>> [round(g, 6) for g in system.groups()]
    [524.9, 0.1, 10.0, 10.0]
    """

    bearing: Bearing
    rotor: _st.SupportedRotor
    rotor_mass_kg: float
    sleeve_mass_kg: float
    support_stiffness_n_m: float
    support_damping_n_s_m: float

    def angular_speed(self, compressibility: float) -> float:
        """Journal speed ω in rad/s at Λ (the time scale of eq. 3.2.4)."""
        return self.bearing.angular_speed(compressibility)

    def compressibility_at_angular_speed(self, angular_speed: float) -> float:
        """Λ at a journal speed ω in rad/s."""
        return self.bearing.compressibility(float(angular_speed) * 60.0 / (2.0 * math.pi))

    def film_coefficients(self, stiffness, damping, compressibility: float):
        """SI film matrices (k in N/m, c in N s/m) from the dimensionless K̄, C̄ (..., 2, 2) at Λ.

        k = K̄ :math:`p_a` L D/C and c = C̄ :math:`p_a` L D/(C ω) = 6 μ R² L D C̄/(Λ C³): the same C̄ means less
        damping at a higher speed (eqs 2.3.29-2.3.36 normalisation).
        """
        b = self.bearing
        lam = check_number("compressibility Λ", compressibility, low=0.0, low_open=True)
        scale = b.gas.ambient_pressure * b.length * b.diameter / b.clearance
        k = np.asarray(stiffness, float) * scale
        c = np.asarray(damping, float) * scale / b.angular_speed(lam)
        return k, c

    def groups(self) -> tuple[float, float, float, float]:
        """(Q, m̄, K̄p, C̄p) recomputed from the SI data (a round trip through the model layer)."""
        b = self.bearing.with_(rotor_mass=self.rotor_mass_kg, sleeve_mass=self.sleeve_mass_kg)
        g = b.groups()
        return (g.rotor_mass, g.mass_ratio, b.support_stiffness_parameter(self.support_stiffness_n_m),
                b.support_damping_parameter(self.support_damping_n_s_m))


def physical_system(rotor: _st.SupportedRotor, bearing: Bearing = DESIGN_BEARING) -> PhysicalSystem:
    """Map a dimensionless case (Q, m̄, K̄p, C̄p) onto SI data with the scales of ``bearing``.

    The rotor mass follows from Q (not from the bearing's stated mass), so the
    groups map exactly: :math:`m_r` = Qμ²R⁴LD/(2 :math:`p_a` C⁵), :math:`m_b` = m̄ :math:`m_r`,
    :math:`k_p` = K̄p :math:`p_a` L D/C, :math:`c_p` = C̄p μ R² L D/(2 C³) (sections 3.4 and 4.1),
    through the inverse group methods of :class:`gbcore.model.bearing.Bearing`.

    Raises
    ------
    ValueError
        For a rigid support (K̄p = ∞: the ROSS model needs a finite spring) or a
        massless sleeve (m̄ = 0: ROSS's mass matrix would be singular).

    Examples
    --------
    >>> from gbcore.theory.stability import SupportedRotor
    >>> system = physical_system(SupportedRotor(524.9, 0.1, 10.0, 10.0))
    >>> round(system.sleeve_mass_kg, 4), f"{system.support_stiffness_n_m:.4g}", round(system.support_damping_n_s_m, 1)
    (0.1341, '2.574e+07', 573.5)
    >>> physical_system(SupportedRotor(524.9, 0.0, 10.0, 10.0))
    Traceback (most recent call last):
    ...
    ValueError: rotor.mass_ratio m̄ must be > 0 for the ROSS model (a sleeve point mass); got 0.0
    """
    if not isinstance(rotor, _st.SupportedRotor):
        raise ValueError(f"rotor must be a gbcore.theory.stability.SupportedRotor; got {rotor!r}")
    if rotor.rigid:
        raise ValueError("rotor.support_stiffness K̄p must be finite for the ROSS model; got inf "
                         "(valid range: 0 <= K̄p < inf)")
    if rotor.mass_ratio <= 0.0:
        raise ValueError(f"rotor.mass_ratio m̄ must be > 0 for the ROSS model (a sleeve point mass); "
                         f"got {rotor.mass_ratio!r}")
    b = bearing
    m_r = b.rotor_mass_from_parameter(rotor.rotor_mass)
    return PhysicalSystem(b, rotor, m_r, rotor.mass_ratio * m_r, b.support_stiffness_from_parameter(
        rotor.support_stiffness), b.support_damping_from_parameter(rotor.support_damping))


# --------------------------------------------------------------------------- the ROSS rotor

def _bearing_kwargs(k, c):
    names = {"xx": (0, 0), "xy": (0, 1), "yx": (1, 0), "yy": (1, 1)}
    out = {}
    for s, (i, j) in names.items():
        out["k" + s] = k[..., i, j].tolist() if np.ndim(k) == 3 else float(k[i, j])
        out["c" + s] = c[..., i, j].tolist() if np.ndim(c) == 3 else float(c[i, j])
    return out


def build_rotor(system: PhysicalSystem, stiffness, damping, frequency=None):
    """The ROSS :class:`ross.Rotor` of the module's introduction, with the given SI film matrices.

    Parameters
    ----------
    system : PhysicalSystem
    stiffness, damping : array (2, 2) or (n, 2, 2)
        Film k (N/m) and c (N s/m), index [row, col] with rows and columns
        (x, y).  Constant (2, 2), or tabulated (n, 2, 2) at the n speeds of
        ``frequency``.
    frequency : array (n,), optional
        The speeds ω (rad/s) of a table.  ROSS evaluates a tabulated bearing at
        the *shaft speed* of ``run_modal(speed)`` (its ``frequency`` defaults
        to the speed), through a smoothing cubic spline.

    Returns
    -------
    ross.Rotor

    Examples
    --------
    The design case with the film coefficients of Λ = 1, γ = 0.45: two journals, two sleeves and four
    bearing elements (two films, two supports):

    >>> from gbcore.theory.film import dynamic_coefficients
    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> film, system = groups.loaded_film(), physical_system(groups.rotor())
    >>> K, C = dynamic_coefficients(film.params, 1.0, film.eccentricity(1.0), 0.45)
    >>> rotor = build_rotor(system, *system.film_coefficients(K, C, 1.0))
    >>> rotor.ndof, len(rotor.disk_elements), len(rotor.point_mass_elements), len(rotor.bearing_elements)
    (18, 2, 2, 4)
    """
    rs = import_ross()
    k = np.asarray(stiffness, float)
    c = np.asarray(damping, float)
    tabulated = frequency is not None
    want = (len(frequency), 2, 2) if tabulated else (2, 2)
    if k.shape != want or c.shape != want:
        raise ValueError(f"stiffness and damping must have shape {want}; got {k.shape} and {c.shape}")
    if not (np.all(np.isfinite(k)) and np.all(np.isfinite(c))):
        raise ValueError("stiffness and damping must be finite")
    b = system.bearing
    d = b.diameter
    span = SHAFT_LENGTH_DIAMETERS * d
    with _silenced():
        tie = rs.Material(name="massless_tie", rho=0.0, E=SHAFT_MODULUS_PA, Poisson=0.3)
        shaft = rs.ShaftElement(span, idl=0.0, odl=d, material=tie, n=0, tag="tie_shaft")
        i_d = system.rotor_mass_kg * (span / 2.0) ** 2
        disks = [rs.DiskElement(n, m=system.rotor_mass_kg, Id=i_d, Ip=i_d, tag=f"rotor_half_{n}")
                 for n in (0, 1)]
        bearings, sleeves = [], []
        extra = {"frequency": np.asarray(frequency, float)} if tabulated else {}
        for journal, sleeve in ((0, 2), (1, 3)):
            bearings.append(rs.BearingElement(journal, n_link=sleeve, tag=f"gas_film_{journal}",
                                              **_bearing_kwargs(k, c), **extra))
            bearings.append(rs.BearingElement(sleeve, kxx=system.support_stiffness_n_m,
                                              cxx=system.support_damping_n_s_m, tag=f"support_{journal}"))
            sleeves.append(rs.PointMass(sleeve, m=system.sleeve_mass_kg, tag=f"sleeve_{journal}"))
        return rs.Rotor([shaft], disks, bearings, sleeves, tag="gbcore_translatory_model")


# --------------------------------------------------------------------------- modes from ROSS

@dataclass(frozen=True)
class RossMode:
    """One eigenpair of a ROSS ``run_modal`` result, classified by its eigenvector.

    Attributes
    ----------
    eigenvalue : complex
        s/ω, the ROSS eigenvalue (rad/s) divided by the journal speed: the
        eigenvalue of eq. 3.2.4 in τ = ωt (Python's 1j = the time unit j).
    gamma : float
        :math:`ω_d`/ω, the whirl frequency ratio γ.
    log_dec : float
        ROSS's logarithmic decrement (negative: growing, i.e. unstable).
    whirl : str
        "forward" or "backward": the journal orbit's sense (gbcore's convention).
    ross_whirl : str or None
        ROSS's own label of the same mode ("Forward", "Backward", "Mixed"), from its mode shape;
        None where only the eigenpairs were computed (:func:`eigenpairs`).
    branch : str
        "lower" (journal and sleeve in phase) or "upper" (anti-phase).
    mode : str
        "rotor" or "bearing": which mass carries most of the kinetic energy.
    sleeve_energy_share : float
    asymmetry : float
        :math:`|J_0 - J_1|`, the two journals' difference (and the sleeves'), relative to the mode's size:
        0 for a translatory mode, 2 for a conical one.

    Examples
    --------
    A slightly growing forward rotor mode (negative log decrement), and a conical mode:

    >>> m = RossMode(0.0003 + 0.439j, 0.439, -0.0039, "forward", None, "lower", "rotor", 0.002, 1e-12)
    >>> m.translatory, m.gamma
    (True, 0.439)
    >>> RossMode(-0.01 + 1.7j, 1.7, 0.037, "forward", None, "lower", "rotor", 0.01, 2.0).translatory
    False
    """

    eigenvalue: complex
    gamma: float
    log_dec: float
    whirl: str
    ross_whirl: str | None
    branch: str
    mode: str
    sleeve_energy_share: float
    asymmetry: float

    @property
    def translatory(self) -> bool:
        """Whether both journals (and sleeves) move alike: a mode of eq. 3.2.4."""
        return self.asymmetry < TRANSLATORY_TOLERANCE


def _dofs(rotor):
    journal = [(d.dof_global_index[f"x_{d.n}"], d.dof_global_index[f"y_{d.n}"])
               for d in sorted(rotor.disk_elements, key=lambda e: e.n)]
    sleeve = [(p.dof_global_index[f"x_{p.n}"], p.dof_global_index[f"y_{p.n}"])
              for p in sorted(rotor.point_mass_elements, key=lambda e: e.n)]
    return journal, sleeve


def run_modal(rotor, angular_speed: float):
    """ROSS's ``run_modal`` at ω (rad/s), every eigenpair (dense solver), output silenced.

    Examples
    --------
    The design case at Λ = 1 with the film at γ = 0.45; ROSS labels the whirl of each mode shape:

    >>> from gbcore.theory.film import dynamic_coefficients
    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> film, system = groups.loaded_film(), physical_system(groups.rotor())
    >>> K, C = dynamic_coefficients(film.params, 1.0, film.eccentricity(1.0), 0.45)
    >>> rotor, omega = build_rotor(system, *system.film_coefficients(K, C, 1.0)), system.angular_speed(1.0)
    >>> forward = select_mode(classify_modes(run_modal(rotor, omega), rotor, omega, 0.1))
    >>> round(forward.gamma, 3), forward.ross_whirl
    (0.439, 'Forward')
    """
    with _silenced():
        return rotor.run_modal(float(angular_speed), num_modes=2 * rotor.ndof, sparse=False)


def eigenpairs(rotor, angular_speed: float):
    """Eigenvalues (rad/s) and eigenvectors of ROSS's state matrix at ω: ``run_modal`` without the mode shapes.

    ``Rotor.A(speed)`` is the matrix ROSS's ``run_modal`` solves (dense: :func:`scipy.linalg.eig`, as
    ROSS's own solver); ``run_modal`` then builds a mode shape along the shaft for every eigenpair,
    which costs ten times the eigenvalue problem (and its first call in an installation compiles ROSS's
    numba routine, :data:`ROSS_NUMBA_FUNCTIONS`, for several seconds).  The threshold searches need only
    the eigenpairs; the tests hold the two paths together.

    Examples
    --------
    The design case at Λ = 1 with the film at γ = 0.45: 18 degrees of freedom give 36 eigenpairs:

    >>> from gbcore.theory.film import dynamic_coefficients
    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> film, system = groups.loaded_film(), physical_system(groups.rotor())
    >>> K, C = dynamic_coefficients(film.params, 1.0, film.eccentricity(1.0), 0.45)
    >>> rotor, omega = build_rotor(system, *system.film_coefficients(K, C, 1.0)), system.angular_speed(1.0)
    >>> w, v = eigenpairs(rotor, omega)
    >>> w.shape, v.shape
    ((36,), (36, 36))
    >>> forward = select_mode(classify_modes((w, v), rotor, omega, 0.1))
    >>> round(forward.gamma, 3), forward.ross_whirl
    (0.439, None)
    """
    from scipy import linalg

    with _silenced():
        return linalg.eig(rotor.A(speed=float(angular_speed)))


def log_decrement(eigenvalue: complex) -> float:
    """ROSS's logarithmic decrement of an eigenvalue s: 2πζ/√(1 − ζ²) with ζ = −Re s / abs(s).

    Examples
    --------
    Positive for a decaying mode, negative for a growing one:

    >>> round(log_decrement(-1.0 + 100.0j), 4), round(log_decrement(0.5 + 100.0j), 4)
    (0.0628, -0.0314)
    """
    zeta = -eigenvalue.real / abs(eigenvalue)
    return float(2.0 * math.pi * zeta / math.sqrt(1.0 - zeta**2))


#: the smallest whirl ratio :math:`ω_d`/ω of a mode counted as oscillating: the free rigid-body modes give a
#: defective double eigenvalue at zero, which round-off splits by about sqrt(machine epsilon) ≈ 1.5 × 10⁻⁸
#: (seen: 3 × 10⁻⁸ and 8 × 10⁻⁸), while the smallest whirl ratio of a physical mode here is above 10⁻³
OSCILLATING = 1e-6


def classify_modes(modal, rotor, angular_speed: float, mass_ratio: float) -> list[RossMode]:
    """Every oscillating mode (:math:`ω_d` > 0) of a ``run_modal`` result, classified by its eigenvector.

    ``modal`` may also be the (eigenvalues, eigenvectors) pair of :func:`eigenpairs`; the modes then
    carry ``ross_whirl=None`` (ROSS names the whirl only on its mode shapes).  The free rigid-body
    modes of ROSS's model (axial, torsional) have eigenvalues at zero, which round-off moves off
    the axis by up to ~10⁻⁷ ω; a mode oscillates only if :math:`ω_d` > :data:`OSCILLATING` × ω.

    Examples
    --------
    The design case at Λ = 1 with the film at γ = 0.45: the four translatory modes are the forward and
    backward rotor and bearing modes of eq. 3.2.4:

    >>> from gbcore.theory.film import dynamic_coefficients
    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> film, system = groups.loaded_film(), physical_system(groups.rotor())
    >>> K, C = dynamic_coefficients(film.params, 1.0, film.eccentricity(1.0), 0.45)
    >>> rotor, omega = build_rotor(system, *system.film_coefficients(K, C, 1.0)), system.angular_speed(1.0)
    >>> modes = classify_modes(eigenpairs(rotor, omega), rotor, omega, 0.1)
    >>> sorted((m.whirl, m.mode) for m in modes if m.translatory)
    [('backward', 'bearing'), ('backward', 'rotor'), ('forward', 'bearing'), ('forward', 'rotor')]
    """
    floor = OSCILLATING * float(angular_speed)
    if isinstance(modal, tuple):
        evalues, evectors = modal
        keep = [i for i in range(len(evalues)) if evalues[i].imag > floor]
        pairs = [(complex(evalues[i]), evectors[:, i], log_decrement(complex(evalues[i])), None) for i in keep]
    else:
        pairs = [(complex(modal.evalues[i]), modal.evectors[:, i], float(modal.log_dec[i]),
                  str(modal.shapes[i].whirl)) for i in range(len(modal.wd)) if complex(modal.evalues[i]).imag > floor]
    (j0, j1), (s0, s1) = _dofs(rotor)
    out = []
    for s, v, log_dec, ross_whirl in pairs:
        x2, y2 = v[j0[0]], v[j0[1]]
        x1, y1 = v[s0[0]], v[s0[1]]
        size = max(abs(x2), abs(y2), abs(x1), abs(y1), 1e-300)
        asym = max(abs(v[j0[0]] - v[j1[0]]), abs(v[j0[1]] - v[j1[1]]),
                   abs(v[s0[0]] - v[s1[0]]), abs(v[s0[1]] - v[s1[1]])) / size
        shape = _st.mode_shape(np.array([x1, y1, x2, y2]), mass_ratio)
        out.append(RossMode(s / angular_speed, s.imag / angular_speed, log_dec, shape.whirl, ross_whirl,
                            shape.branch, shape.mode, shape.sleeve_energy_share, float(asym)))
    return out


def _check_mode(mode: str) -> str:
    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}; got {mode!r}")
    return mode


def _pick(shares, mode: str) -> int:
    """Index of the rotor (smaller sleeve energy share) or bearing mode among a whirl sense's modes.

    A 4-dof system has two modes per whirl sense; when one of them is
    overdamped (no oscillating eigenvalue) the remaining one is accepted only if
    its share is on the requested side of one half.
    """
    order = sorted(range(len(shares)), key=lambda i: shares[i])
    if len(order) == 2:
        return order[0] if mode == "rotor" else order[1]
    if len(order) == 1 and (shares[0] < 0.5) == (mode == "rotor"):
        return order[0]
    raise ValueError(f"cannot pick the {mode} mode among {len(shares)} candidate modes "
                     f"with sleeve energy shares {[round(float(x), 4) for x in shares]}")


def select_mode(modes: list[RossMode], whirl: str = "forward", mode: str = "rotor") -> RossMode:
    """The translatory mode of the given whirl sense, rotor or bearing (by eigenvector, not by frequency).

    Among the translatory modes (:attr:`RossMode.translatory`) of the whirl
    sense (journal orbit), the "rotor" mode is the one whose sleeve carries the
    smaller share of the kinetic energy, the "bearing" mode the larger.

    Raises
    ------
    ValueError
        For an unknown whirl or mode, or when the modes found cannot be told apart.

    Examples
    --------
    Two forward translatory modes told apart by the sleeve's share of the kinetic energy:

    >>> modes = [RossMode(0.0003 + 0.44j, 0.44, -0.004, "forward", None, "lower", "rotor", 0.002, 0.0),
    ...          RossMode(-0.2 + 1.9j, 1.9, 0.66, "forward", None, "upper", "bearing", 0.93, 0.0),
    ...          RossMode(-0.02 + 0.45j, 0.45, 0.28, "backward", None, "lower", "rotor", 0.002, 0.0)]
    >>> select_mode(modes, "forward", "rotor").gamma, select_mode(modes, "forward", "bearing").gamma
    (0.44, 1.9)
    >>> select_mode(modes, "sideways")
    Traceback (most recent call last):
    ...
    ValueError: whirl must be one of ('forward', 'backward'); got 'sideways'
    """
    if whirl not in _st.WHIRL_SENSES:
        raise ValueError(f"whirl must be one of {_st.WHIRL_SENSES}; got {whirl!r}")
    _check_mode(mode)
    hits = [m for m in modes if m.translatory and m.whirl == whirl]
    try:
        return hits[_pick([m.sleeve_energy_share for m in hits], mode)]
    except ValueError as exc:
        raise ValueError(f"ROSS result: {exc} (translatory {whirl} modes at γ = "
                         f"{[round(m.gamma, 6) for m in hits]})") from None


def _check_film(film) -> _st.LoadedFilm:
    if not isinstance(film, _st.LoadedFilm):
        raise ValueError(f"film must be a gbcore.theory.stability.LoadedFilm; got {film!r}")
    return film


def ross_modes(film: _st.LoadedFilm, rotor: _st.SupportedRotor, compressibility: float, gamma: float,
               bearing: Bearing = DESIGN_BEARING) -> list[RossMode]:
    """ROSS's modes with the film coefficients frozen at (Λ, γ): the check against eq. 3.2.4.

    The translatory modes' eigenvalues must equal those of
    :func:`gbcore.theory.stability.state_matrix` with the same K̄, C̄.

    Examples
    --------
    The design case at Λ = 1 with the film frozen at γ = 0.45: the forward rotor mode grows slightly
    (Λ = 1 is above the threshold 0.979):

    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> modes = ross_modes(groups.loaded_film(), groups.rotor(), 1.0, 0.45)
    >>> sum(m.translatory for m in modes)
    4
    >>> forward = select_mode(modes, "forward", "rotor")
    >>> round(forward.gamma, 3), round(forward.log_dec, 4), forward.ross_whirl
    (0.439, -0.0035, 'Forward')
    """
    _check_film(film)
    lam = check_number("compressibility Λ", compressibility, low_open=True)
    gam = check_number("gamma γ", gamma)
    system = physical_system(rotor, bearing)
    omega = system.angular_speed(lam)
    K, C = _film.dynamic_coefficients(film.params, lam, film.eccentricity(lam), gam)
    k, c = system.film_coefficients(K, C, lam)
    r = build_rotor(system, k, c)
    return classify_modes(run_modal(r, omega), r, omega, rotor.mass_ratio)


# --------------------------------------------------------------------------- frequency-keyed: the mode at its own whirl frequency

def whirl_mode(film: _st.LoadedFilm, rotor: _st.SupportedRotor, compressibility: float,
               gamma_guess: float = 0.5, mode: str = "rotor", bearing: Bearing = DESIGN_BEARING,
               tol: float = 1e-12, max_iter: int = 50) -> RossMode:
    """The forward translatory mode at Λ with the film coefficients at the mode's own whirl frequency.

    Solves γ = f(γ), where f(γ) is the :math:`ω_d`/ω of the forward mode (``mode`` "rotor" or "bearing", picked
    by its eigenvector, :func:`select_mode`) of a ROSS rotor whose film has the K̄, C̄ of (Λ, γ)
    (:func:`gbcore.theory.film.dynamic_coefficients`), from its eigenpairs at the speed ω of Λ
    (:func:`eigenpairs`).  The first step is the plain one, γ₁ = f(γ₀); the next are secant steps on the
    residual f(γ) − γ (a plain step wherever the secant's slope is not that of a contraction).  It stops
    at the first γ whose residual is within ``tol``·γ in size and returns the mode found there (whose γ
    is f(γ)).  Each step costs one ROSS rotor (about 0.1 s).  The film responds weakly to the whirl
    frequency (f′ is 0.02 or less in size at the thresholds of chapter 3), so the returned γ is within
    about ``tol`` of the fixed point, and a start within 10⁻⁷ of it settles in two or three rotors.

    Raises
    ------
    ValueError
        When the iteration does not settle in ``max_iter`` steps (saying at which Λ) or no such mode exists.

    Examples
    --------
    The design case at Λ = 1, started near the fixed point: the returned mode's γ is the one its film
    was evaluated at:

    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> m = whirl_mode(groups.loaded_film(), groups.rotor(), 1.0, gamma_guess=0.44, tol=1e-6)
    >>> round(m.gamma, 4), round(m.log_dec, 4), m.whirl, m.mode
    (0.4389, -0.0039, 'forward', 'rotor')
    """
    _check_film(film)
    lam = check_number("compressibility Λ", compressibility, low_open=True)
    g0 = check_number("gamma_guess γ", gamma_guess, low_open=True)
    if not (isinstance(max_iter, int) and max_iter >= 1):
        raise ValueError(f"max_iter must be a whole number >= 1; got {max_iter!r}")
    system = physical_system(rotor, bearing)
    omega = system.angular_speed(lam)
    eps = float(film.eccentricity(lam))

    def mode_at(g: float) -> RossMode:
        if not (g > 0.0 and math.isfinite(g)):
            raise ValueError(f"whirl_mode: the frequency iteration left γ > 0 (γ = {g!r}) at Λ = {lam:g}")
        K, C = _film.dynamic_coefficients(film.params, lam, eps, g)
        k, c = system.film_coefficients(K, C, lam)
        r = build_rotor(system, k, c)
        return select_mode(classify_modes(eigenpairs(r, omega), r, omega, rotor.mass_ratio), "forward", mode)

    g, previous = g0, None
    for _ in range(max_iter):
        m = mode_at(g)
        residual = m.gamma - g
        if abs(residual) <= tol * g:
            return m
        slope = None if previous is None else (residual - previous[1]) / (g - previous[0])
        previous = (g, residual)
        # the secant step while its slope is that of a contraction (f′ - 1 in (-2, 0)), else the plain γ ← f(γ)
        g += -residual / slope if slope is not None and -2.0 < slope < 0.0 else residual
    raise ValueError(f"whirl_mode: the whirl frequency did not settle at Λ = {lam:g} from γ = {g0:g} "
                     f"in {max_iter} steps (last γ = {g:.12g}, |f(γ) − γ| = {abs(residual):.3g})")


@_st.composes("threshold", _st.Threshold)
@dataclass(frozen=True)
class RossThreshold:
    """A threshold found by ROSS: where the selected mode's log decrement crosses zero.

    Attributes
    ----------
    threshold : gbcore.theory.stability.Threshold
        The threshold's own record: Λ, γ = :math:`ω_d`/ω of the mode, kind ("onset": the log decrement falls
        through zero as Λ rises, or "cessation"), the mode's whirl, mode ("rotor" or "bearing", which forward
        mode, :func:`select_mode`), branch and sleeve energy share from its eigenvector, ε₀ there, and as
        residual the magnitude of ROSS's log decrement at the root (zero to the solver's precision).  Its
        fields read as attributes (``t.compressibility``, ``t.gamma``, ``t.kind``, ``t.mode``, ...).
    angular_speed : float
        Journal speed ω there, rad/s (of the bearing that set the scales).
    speed_rpm : float
        The same in rev/min.
    keyed : str
        "frequency" (film at the mode's own γ) or "speed" (film tabulated against
        shaft speed at γ = 1, ROSS's default use).
    log_dec : float
        ROSS's log decrement of the mode at the returned Λ (zero to the solver's precision).

    Examples
    --------
    >>> t = _st.Threshold(1.0, 0.45, "onset", "forward", "rotor", "lower", 0.1, 0.12, 0.0)
    >>> r = RossThreshold(t, 1000.0, 9549.3, "frequency", 0.0)
    >>> r.compressibility, r.kind, r.as_dict()["rpm"]
    (1.0, 'onset', 9549.3)
    """

    threshold: _st.Threshold
    angular_speed: float
    speed_rpm: float
    keyed: str
    log_dec: float

    @classmethod
    def of_mode(cls, film: _st.LoadedFilm, root: float, m: "RossMode", mode: str, kind: str, keyed: str,
                omega: float) -> "RossThreshold":
        """The threshold at Λ = ``root`` of the ROSS mode ``m`` there, selected as ``mode`` (journal speed
        ``omega``, rad/s)."""
        t = _st.Threshold(float(root), m.gamma, kind, m.whirl, mode, m.branch, m.sleeve_energy_share,
                          float(film.eccentricity(root)), abs(m.log_dec))
        return cls(t, omega, omega * 60.0 / (2.0 * math.pi), keyed, m.log_dec)

    def as_dict(self) -> dict:
        return {"lambda": self.compressibility, "gamma": self.gamma, "omega_rad_s": self.angular_speed,
                "rpm": self.speed_rpm, "kind": self.kind, "keyed": self.keyed, "mode": self.mode}


def _bracket(name, rng):
    lo, hi = check_range(name, rng)
    return lo, hi


def ross_threshold(film: _st.LoadedFilm, rotor: _st.SupportedRotor, lambda_bracket, gamma_guess: float = 0.5,
                   mode: str = "rotor", bearing: Bearing = DESIGN_BEARING,
                   xtol: float = 1e-10) -> RossThreshold:
    """The threshold in ROSS with frequency-keyed film coefficients (the right model), in a Λ bracket.

    At each Λ, :func:`whirl_mode` settles the forward ``mode`` at its own whirl
    frequency; :func:`scipy.optimize.brentq` then finds the Λ where its ROSS log
    decrement is zero (to ``xtol`` relative).  At each new Λ the iteration starts
    from the γ of the line through the two settled Λ nearest to it (a start, not an
    answer: :func:`whirl_mode` settles γ to 10⁻¹¹ from wherever it starts).  The
    kind follows from the signs at the ends of the bracket: positive (stable) below
    and negative above is an onset.

    Parameters
    ----------
    film, rotor
        The dimensionless case (chapter 3), mapped to SI by :func:`physical_system`.
    lambda_bracket : (low, high)
        Λ range in which the log decrement changes sign exactly once.
    gamma_guess : float
        Starting γ of the frequency iteration at the first Λ.

    Raises
    ------
    ValueError
        When the log decrement has the same sign at both ends of the bracket.

    Examples
    --------
    The design case: ROSS finds the onset that :func:`gbcore.theory.stability.thresholds` puts at
    Λ = 0.979:

    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> t = ross_threshold(groups.loaded_film(), groups.rotor(), (0.97, 0.99), gamma_guess=0.448, xtol=1e-3)
    >>> round(t.compressibility, 3), round(t.gamma, 3), t.kind, t.keyed
    (0.979, 0.448, 'onset', 'frequency')
    """
    from scipy.optimize import brentq

    lo, hi = _bracket("lambda_bracket", lambda_bracket)
    _check_mode(mode)
    first_guess = check_number("gamma_guess γ", gamma_guess, low_open=True)
    settled: dict[float, RossMode] = {}

    def guess(lam: float) -> float:
        """γ at Λ drawn through the two settled points nearest to it (the first guess at the first)."""
        near = sorted(settled, key=lambda x: abs(x - lam))[:2]
        if len(near) < 2:
            return settled[near[0]].gamma if near else first_guess
        (x0, x1), (g0, g1) = near, (settled[near[0]].gamma, settled[near[1]].gamma)
        g = g0 + (g1 - g0) * (lam - x0) / (x1 - x0)
        return g if g > 0.0 else g0

    def log_dec(lam: float) -> float:
        lam = float(lam)
        if lam not in settled:
            settled[lam] = whirl_mode(film, rotor, lam, guess(lam), mode, bearing, tol=1e-11)
        return settled[lam].log_dec

    f_lo = log_dec(lo)
    f_hi = log_dec(hi)
    if f_lo * f_hi > 0:
        raise ValueError(f"ross_threshold: the forward {mode} mode's log decrement does not change sign in "
                         f"lambda_bracket ({lo:g}, {hi:g}): {f_lo:.4g} and {f_hi:.4g}")
    root = float(brentq(log_dec, lo, hi, xtol=xtol * lo, rtol=4 * np.finfo(float).eps))
    log_dec(root)
    m = settled[root]
    omega = physical_system(rotor, bearing).angular_speed(root)
    return RossThreshold.of_mode(film, root, m, mode, "onset" if f_lo > 0 else "cessation", "frequency", omega)


# --------------------------------------------------------------------------- speed-keyed: the ROSS default

def synchronous_table(film: _st.LoadedFilm, lambda_grid):
    """The film's K̄, C̄ at γ = 1 (synchronous) along the speed line, shape (n, 2, 2) each.

    Examples
    --------
    >>> from gbcore.thesis.cases import design_groups
    >>> film = design_groups().loaded_film()
    >>> K, C = synchronous_table(film, [0.5, 1.0, 2.0, 4.0])
    >>> K.shape, C.shape
    ((4, 2, 2), (4, 2, 2))
    >>> synchronous_table(film, [1.0, 2.0])
    Traceback (most recent call last):
    ...
    ValueError: lambda_grid must be an increasing 1-D array of >= 4 positive Λ; got [1.0, 2.0]
    """
    _check_film(film)
    lam = np.asarray(lambda_grid, float)
    if lam.ndim != 1 or len(lam) < 4 or np.any(np.diff(lam) <= 0) or lam[0] <= 0:
        raise ValueError(f"lambda_grid must be an increasing 1-D array of >= 4 positive Λ; got {lambda_grid!r}")
    return _film.dynamic_coefficients(film.params, lam, film.eccentricity(lam), np.ones_like(lam))


def speed_keyed_rotor(film: _st.LoadedFilm, rotor: _st.SupportedRotor, lambda_grid,
                      bearing: Bearing = DESIGN_BEARING):
    """A ROSS rotor whose gas-film bearings are tabulated against shaft speed at γ = 1 (the ROSS default).

    The synchronous coefficients at the speeds ω(Λ) of ``lambda_grid`` go into
    :class:`ross.BearingElement` as arrays over ``frequency``; ``run_modal(ω)``
    then evaluates them at the shaft speed, whatever the whirl frequency.
    Returns (ross.Rotor, PhysicalSystem).

    Examples
    --------
    The design case, tabulated at six speeds:

    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> rotor, system = speed_keyed_rotor(groups.loaded_film(), groups.rotor(), np.geomspace(0.5, 4.0, 6))
    >>> film_bearing = rotor.bearing_elements[0]
    >>> film_bearing.tag, len(film_bearing.frequency), round(float(film_bearing.frequency[0] / system.angular_speed(0.5)), 6)
    ('gas_film_0', 6, 1.0)
    """
    lam = np.asarray(lambda_grid, float)
    K, C = synchronous_table(film, lam)
    system = physical_system(rotor, bearing)
    omega = np.array([system.angular_speed(x) for x in lam])
    k, c = zip(*(system.film_coefficients(K[i], C[i], lam[i]) for i in range(len(lam))))
    return build_rotor(system, np.array(k), np.array(c), frequency=omega), system


def speed_keyed_thresholds(film: _st.LoadedFilm, rotor: _st.SupportedRotor, lambda_grid, mode: str = "rotor",
                           bearing: Bearing = DESIGN_BEARING, tabulated: bool = True,
                           xtol: float = 1e-10) -> list[RossThreshold]:
    """Every zero of the log decrement with the film keyed to shaft speed (γ = 1), in ROSS.

    With ``tabulated`` (the ROSS default use) one ROSS rotor carries the
    synchronous coefficients as a table over the speeds of ``lambda_grid``
    (:func:`speed_keyed_rotor`) and ROSS's state matrix at ω (:func:`eigenpairs`) interpolates it — through
    ROSS's smoothing spline (``scipy.interpolate.UnivariateSpline`` with its
    default smoothing, which does not pass through the table exactly).  With
    ``tabulated=False`` a rotor with the exact synchronous coefficients at each
    speed is built instead, which isolates the keying from the interpolation.
    The forward ``mode`` is picked by eigenvector at every speed of
    the grid, and each sign change of its log decrement is refined by
    :func:`scipy.optimize.brentq`.  Returns the crossings in order of Λ.

    Examples
    --------
    The design case keyed to shaft speed: an onset well above the true one (Λ = 0.979) and a
    cessation that the frequency-keyed model does not have:

    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> found = speed_keyed_thresholds(groups.loaded_film(), groups.rotor(), np.geomspace(0.5, 4.0, 6))
    >>> [(round(t.compressibility, 2), t.kind, t.keyed) for t in found]
    [(1.4, 'onset', 'speed'), (1.98, 'cessation', 'speed')]
    """
    from scipy.optimize import brentq

    lam = np.asarray(lambda_grid, float)
    r = None
    if tabulated:
        r, system = speed_keyed_rotor(film, rotor, lam, bearing)
    else:
        synchronous_table(film, lam)          # validates the grid
        system = physical_system(rotor, bearing)
    _check_mode(mode)
    cache: dict[float, RossMode] = {}

    def mode_at(x: float) -> RossMode:
        x = float(x)
        if x not in cache:
            omega = system.angular_speed(x)
            rr = r
            if not tabulated:
                K, C = _film.dynamic_coefficients(film.params, x, film.eccentricity(x), 1.0)
                rr = build_rotor(system, *system.film_coefficients(K, C, x))
            cache[x] = select_mode(classify_modes(eigenpairs(rr, omega), rr, omega, rotor.mass_ratio),
                                   "forward", mode)
        return cache[x]

    ld = np.array([mode_at(x).log_dec for x in lam])
    out = []
    for i in np.nonzero(np.sign(ld[:-1]) != np.sign(ld[1:]))[0]:
        root = brentq(lambda x: mode_at(x).log_dec, lam[i], lam[i + 1], xtol=xtol * max(1.0, lam[i]),
                      rtol=4 * np.finfo(float).eps)
        omega = system.angular_speed(root)
        m = mode_at(root)
        out.append(RossThreshold.of_mode(film, root, m, mode, "onset" if ld[i] > 0 else "cessation", "speed", omega))
    return out


def fixed_gamma_thresholds(film: _st.LoadedFilm, rotor: _st.SupportedRotor, lambda_grid, gamma: float = 1.0,
                           mode: str = "rotor") -> list[tuple[float, float, str]]:
    """The speed-keyed model without ROSS: zeros of the growth rate with the film frozen at γ (default 1).

    Eigenvalues of :func:`gbcore.theory.stability.state_matrix` with K̄, C̄ evaluated
    at (Λ, ``gamma``) instead of at the mode's own frequency; the forward mode
    (``mode``, :func:`select_mode`'s rule) picked by eigenvector; each sign change of Re s on the grid
    refined by :func:`scipy.optimize.brentq`.  This is what ROSS's speed-keyed
    run computes, free of its table interpolation.

    Returns
    -------
    list of (Λ, γ of the mode, "onset" | "cessation")

    Examples
    --------
    The design case with its film frozen at γ = 1, without ROSS (ROSS's tabulated run,
    :func:`speed_keyed_thresholds`, differs from it by its spline through the table):

    >>> from gbcore.thesis.cases import design_groups
    >>> groups = design_groups()
    >>> found = fixed_gamma_thresholds(groups.loaded_film(), groups.rotor(), np.geomspace(0.5, 4.0, 6))
    >>> [(round(lam, 2), round(gam, 2), kind) for lam, gam, kind in found]
    [(1.39, 0.32, 'onset'), (2.0, 0.23, 'cessation')]
    """
    from scipy.optimize import brentq

    _check_film(film)
    _check_mode(mode)
    gam = check_number("gamma γ", gamma)
    lam = np.asarray(lambda_grid, float)

    def eigenvalue(x: float) -> complex:
        K, C = _film.dynamic_coefficients(film.params, x, film.eccentricity(x), gam)
        w, v = np.linalg.eig(_st.state_matrix(K, C, x, rotor))
        hits, shares = [], []
        for i in range(len(w)):
            sh = _st.mode_shape(v[:4, i], rotor.mass_ratio)
            if w[i].imag > 0 and sh.whirl == "forward":
                hits.append(w[i])
                shares.append(sh.sleeve_energy_share)
        try:
            return hits[_pick(shares, mode)]
        except ValueError as exc:
            raise ValueError(f"fixed_gamma_thresholds at Λ = {x:g}: {exc}") from None

    re = np.array([eigenvalue(x).real for x in lam])
    out = []
    for i in np.nonzero(np.sign(re[:-1]) != np.sign(re[1:]))[0]:
        root = brentq(lambda x: eigenvalue(x).real, lam[i], lam[i + 1], xtol=1e-13, rtol=4 * np.finfo(float).eps)
        out.append((float(root), float(eigenvalue(root).imag), "onset" if re[i] < 0 else "cessation"))
    return out


# --------------------------------------------------------------------------- why the keying matters

@_st.composes("point", _st.PlanePoint)
@dataclass(frozen=True)
class KeyingComparison:
    """What the forward mode's film looks like at its own whirl frequency and when keyed to γ = 1.

    The forward eigen-impedance :math:`z_f` of the film (:func:`gbcore.theory.stability.mode_impedances`)
    at the mode's γ is the film as the whirling journal meets it: Re :math:`z_f` its
    effective stiffness, Im :math:`z_f`/γ its effective damping (negative: it feeds the
    whirl).  With the coefficients keyed to shaft speed the mode meets
    K̄(1) + jγC̄(1) instead.  Dimensionless (thesis groups).

    Attributes
    ----------
    point : PlanePoint
        Λ and the mode's γ (read as ``compressibility`` and ``gamma``).
    stiffness_own, damping_own, stiffness_synchronous, damping_synchronous : ndarray (2, 2)
        K̄, C̄ at γ and at γ = 1.
    forward_impedance_own, forward_impedance_keyed : complex
        :math:`z_f` of K̄(γ) + jγC̄(γ) and of K̄(1) + jγC̄(1) (1j = time unit j).

    Examples
    --------
    The design film at Λ = 1, γ = 0.45: at its own frequency the film feeds the whirl, keyed to γ = 1 it damps it:

    >>> from gbcore.thesis.cases import design_groups
    >>> k = keying_comparison(design_groups().loaded_film(), 1.0, 0.45)
    >>> k.compressibility, k.gamma, round(k.effective_damping_own, 4), round(k.effective_damping_keyed, 4)
    (1.0, 0.45, -0.022, 0.012)
    """

    point: _st.PlanePoint
    stiffness_own: np.ndarray
    damping_own: np.ndarray
    stiffness_synchronous: np.ndarray
    damping_synchronous: np.ndarray
    forward_impedance_own: complex
    forward_impedance_keyed: complex

    @property
    def effective_damping_own(self) -> float:
        """Im :math:`z_f`/γ with the film at the mode's own frequency."""
        return self.forward_impedance_own.imag / self.gamma

    @property
    def effective_damping_keyed(self) -> float:
        """Im :math:`z_f`/γ with the film keyed to γ = 1."""
        return self.forward_impedance_keyed.imag / self.gamma


def keying_comparison(film: _st.LoadedFilm, compressibility: float, gamma: float) -> KeyingComparison:
    """The film a forward whirl at (Λ, γ) meets, evaluated at γ and keyed to γ = 1 (see :class:`KeyingComparison`).

    Examples
    --------
    The design film at Λ = 1 and the onset's γ = 0.45: the effective stiffness Re :math:`z_f` the whirl meets
    hardly depends on the keying, but the sign of its damping Im :math:`z_f` does:

    >>> from gbcore.thesis.cases import design_groups
    >>> k = keying_comparison(design_groups().loaded_film(), 1.0, 0.45)
    >>> round(k.forward_impedance_own.real, 2), round(k.forward_impedance_keyed.real, 2)
    (1.64, 1.69)
    >>> k.forward_impedance_own.imag < 0 < k.forward_impedance_keyed.imag
    True
    """
    _check_film(film)
    lam = check_number("compressibility Λ", compressibility, low_open=True)
    gam = check_number("gamma γ", gamma, low_open=True)
    eps = film.eccentricity(lam)
    K, C = _film.dynamic_coefficients(film.params, lam, eps, gam)
    K1, C1 = _film.dynamic_coefficients(film.params, lam, eps, 1.0)
    z_own = _st.mode_impedances(K + 1j * gam * C)[0]
    z_key = _st.mode_impedances(K1 + 1j * gam * C1)[0]
    return KeyingComparison(_st.PlanePoint(lam, gam), K, C, K1, C1, complex(z_own), complex(z_key))


# --------------------------------------------------------------------------- speed-keyed stability maps

@_st.composes("point", _st.PlanePoint)
@dataclass(frozen=True)
class MapPoint:
    """One threshold of a speed-keyed stability map at fixed C̄p (dimensionless): Λ and the mode's γ there
    (``point``, read as ``compressibility`` and ``gamma``), of a ``kind``.

    Examples
    --------
    >>> p = MapPoint(10.0, _st.PlanePoint(1.1, 0.48), "onset")
    >>> p.compressibility, p.gamma, p.kind
    (1.1, 0.48, 'onset')
    """

    support_stiffness: float   #: K̄p
    point: _st.PlanePoint      #: Λ at the threshold and the mode's γ there
    kind: str                  #: "onset" or "cessation"


def speed_keyed_map(film: _st.LoadedFilm, rotor_mass: float, mass_ratio: float, support_damping: float,
                    kp_grid, lambda_grid, solver: str = "ross", mode: str = "rotor",
                    bearing: Bearing = DESIGN_BEARING) -> list[MapPoint]:
    """The stability map at fixed C̄p that the film keyed to shaft speed (γ = 1) predicts.

    For each K̄p of ``kp_grid``, every threshold of the forward ``mode`` on the
    speed line ``lambda_grid``: by ROSS with the tabulated coefficients
    (``solver="ross"``, :func:`speed_keyed_thresholds`, the ROSS default use) or
    by gbcore's state matrix with the coefficients frozen at γ = 1
    (``solver="gbcore"``, :func:`fixed_gamma_thresholds`, no interpolation).

    Examples
    --------
    The design film (Q = 524.9, m̄ = 0.1, C̄p = 10) at two support stiffnesses, by gbcore's solver:
    the band between onset and cessation widens on the stiffer support:

    >>> from gbcore.thesis.cases import design_groups
    >>> points = speed_keyed_map(design_groups().loaded_film(), 524.9, 0.1, 10.0, [10.0, 20.0],
    ...                          np.geomspace(0.5, 4.0, 6), solver="gbcore")
    >>> [(p.support_stiffness, round(p.compressibility, 2), p.kind) for p in points]
    [(10.0, 1.39, 'onset'), (10.0, 2.0, 'cessation'), (20.0, 1.21, 'onset'), (20.0, 2.34, 'cessation')]
    """
    if solver not in ("ross", "gbcore"):
        raise ValueError(f"solver must be 'ross' or 'gbcore'; got {solver!r}")
    kps = np.asarray(kp_grid, float)
    if kps.ndim != 1 or len(kps) < 1 or np.any(kps <= 0) or not np.all(np.isfinite(kps)):
        raise ValueError(f"kp_grid must be a 1-D array of finite K̄p > 0; got {kp_grid!r}")
    out = []
    for kp in kps:
        rotor = _st.SupportedRotor(rotor_mass, mass_ratio, float(kp), support_damping)
        if solver == "ross":
            rows = [(t.compressibility, t.gamma, t.kind)
                    for t in speed_keyed_thresholds(film, rotor, lambda_grid, mode, bearing)]
        else:
            rows = fixed_gamma_thresholds(film, rotor, lambda_grid, 1.0, mode)
        out += [MapPoint(float(kp), _st.PlanePoint(lam, gam), kind) for lam, gam, kind in rows]
    return out
