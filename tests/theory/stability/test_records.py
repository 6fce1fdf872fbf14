"""One threshold record: no second class declares a threshold's fields (Λ and γ) — read from the source with ast."""
import ast
from pathlib import Path

import pytest

from gbcore.theory.stability import PlanePoint, Threshold, composes

PACKAGE = Path(__file__).resolve().parents[2] / "gbcore"
#: the classes that may declare both ``compressibility`` and ``gamma`` as fields (at most three)
ALLOWED = {
    "gbcore/theory/stability/thresholds.py::Threshold",          # the threshold record
    "gbcore/theory/stability/records.py::PlanePoint",            # a point of the (Λ, γ) plane that is no threshold
}


def declaring_classes(root: Path = PACKAGE) -> set[str]:
    """``path::Class`` of every class whose body declares both ``compressibility`` and ``gamma`` as scalars
    (``float``, ``float | None``: one point; a curve or a grid holds arrays of them, another concept)."""
    out = set()
    for path in sorted(root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.ClassDef):
                names = {s.target.id for s in node.body if isinstance(s, ast.AnnAssign)
                         and isinstance(s.target, ast.Name) and "float" in ast.unparse(s.annotation)}
                if {"compressibility", "gamma"} <= names:
                    out.add(f"{path.relative_to(root.parent).as_posix()}::{node.name}")
    return out


def test_at_most_three_classes_declare_the_threshold_fields():
    assert len(ALLOWED) <= 3
    assert declaring_classes() <= ALLOWED, sorted(declaring_classes() - ALLOWED)


def test_the_scan_sees_a_second_declaration(tmp_path):
    # the check itself can fail: a module with a class copying the fields is found
    (tmp_path / "copy.py").write_text("class Copy:\n    compressibility: float\n    gamma: float | None\n"
                                      "class Curve:\n    compressibility: np.ndarray\n    gamma: np.ndarray\n")
    assert declaring_classes(tmp_path) == {f"{tmp_path.name}/copy.py::Copy"}


def test_composed_records_read_the_fields_and_refuse_to_redeclare_them():
    from dataclasses import dataclass

    from gbcore.model.analysis import ThresholdSpeed

    t = Threshold(1.25, 0.4, "onset", "forward", "rotor", "lower", 0.1, 0.2, 1e-13)
    ts = ThresholdSpeed(t, 60000.0, 400.0)
    assert (ts.compressibility, ts.gamma, ts.kind, ts.eccentricity, ts.speed_rpm) == (1.25, 0.4, "onset", 0.2, 60000.0)
    with pytest.raises(TypeError, match="declares 'gamma'"):
        @composes("point", PlanePoint)
        @dataclass(frozen=True)
        class Copy:
            point: PlanePoint
            gamma: float
