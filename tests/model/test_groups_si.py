"""The groups have one home (gbcore/model/groups_si.py, SI): no other module of gbcore computes them."""
import re
from pathlib import Path

import pytest

from gbcore.model import groups_si, units
from gbcore.model.bearing import Bearing

PACKAGE = Path(__file__).resolve().parents[2] / "gbcore"
HOME = PACKAGE / "model" / "groups_si.py"
#: the formulas of the groups as code writes them: Q's C⁵, the 6 μ of Λ and Λ_s, K̄_p's k C/(p_a L D) and
#: C̄_p's 2 c C³/(μ R² L D)
FORMULAS = {"Q (C⁵)": r"\*\*\s*5\b", "Λ, Λ_s (6 μ ...)": r"6(\.0)?\s*\*\s*(g\.|self\.gas\.)?(mu|viscosity)\b",
            "K̄p, W̄ (/ (p_a L D))": r"/\s*\((pa|ambient_pressure|g\.ambient_pressure)\s*\*\s*(L|length)\s*\*\s*(D|diameter)",
            "C̄p (2 c C³)": r"2(\.0)?\s*\*\s*\w+\s*\*\s*(C|clearance|self\.clearance)\s*\*\*\s*3"}
#: the symbolic derivation writes the groups as sympy equations to check them, not to compute them
EXEMPT = {PACKAGE / "verify" / "derivation.py"}


def homes(root: Path = PACKAGE, exempt=frozenset({HOME}) | EXEMPT) -> dict:
    """{formula: [modules that write it]} outside the home."""
    out = {}
    for path in sorted(root.rglob("*.py")):
        if path in exempt:
            continue
        text = path.read_text()
        for name, pattern in FORMULAS.items():
            if re.search(pattern, text):
                out.setdefault(name, []).append(str(path.relative_to(root)))
    return out


def test_no_second_module_defines_the_groups():
    assert homes() == {}


def test_the_scan_finds_a_second_home(tmp_path):
    (tmp_path / "twin.py").write_text("def q(m, pa, C, mu, R, L, D):\n    return 2.0 * m * pa * C**5 / (mu**2 * R**4 * L * D)\n")
    assert homes(tmp_path, frozenset()) == {"Q (C⁵)": ["twin.py"]}
    assert all(re.search(p, HOME.read_text()) for p in FORMULAS.values())   # the home itself writes each


def test_the_inch_layer_only_converts():
    # the rig in inch through units, and in SI through the Bearing: the same groups
    b = Bearing.from_inch(diameter=1.0, length=1.0, clearance=0.0013, rotor_mass=2.85, sleeve_mass=1.1)
    g = b.groups()
    assert units.rotor_mass_parameter(2.85, 1.0, 1.0, 0.0013) == pytest.approx(g.rotor_mass, rel=1e-14)
    assert units.load_parameter(2.85, 1.0, 1.0) == pytest.approx(g.load, rel=1e-14)
    assert units.compressibility_number(60000.0, 0.5, 0.0013) == pytest.approx(b.compressibility(60000.0), rel=1e-14)
    assert groups_si.rotor_mass_from_group(g.rotor_mass, b.length, b.diameter, b.clearance, b.gas.viscosity,
                                           b.gas.ambient_pressure) == pytest.approx(b.rotor_mass, rel=1e-14)
