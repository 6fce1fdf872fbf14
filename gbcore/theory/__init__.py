"""The dimensionless physics of the thesis (numpy and scipy only; nothing here knows a unit).

* :mod:`.checks` — every input check, with one message format;
* :mod:`.feeding` — orifice and inherent feeding, the concentric feed-plane state (eqs 2.3.16-2.3.25a);
* :mod:`.gfunctions` — the G functions of Lund's linearized ph film (eqs 2.3.12-2.3.14, 2.3.37-2.3.41);
* :mod:`.film` — the film's steady force and dynamic coefficients (eqs 2.3.27-2.3.36);
* :mod:`.stability` — the rotor–sleeve–support system of chapter 3 and its thresholds (eqs 3.2.1-3.2.4);
* :mod:`.reynolds` — the full, nonlinear steady Reynolds equation (eq. 2.1.11), resting on feeding only;
* :mod:`.ausman` — Appendix II: Ausman's film of a long self-acting bearing and its whirl zones.

Examples
--------
>>> from gbcore.theory.film import FilmParameters, steady_state
>>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0,
...                    feeding_parameter=1.0)
>>> s = steady_state(p, compressibility=1.0, eps0=0.1)     # Λ = 1, ε0 = 0.1
>>> round(float(s.load), 4), round(float(s.attitude_deg), 1)
(0.1634, 3.9)
"""
