"""analyse in named pieces: searched_to_rpm, the meaning of first_onset_rpm None, the film_model name, the
numba compilation notice."""
import ast
import inspect
import os
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import pytest

import gbcore
from gbcore.model import analysis
from gbcore.model.bearing import Bearing, Support

RIG = "examples/rig.toml"


def test_analyse_is_short_and_made_of_the_named_pieces():
    src = textwrap.dedent(inspect.getsource(analysis.analyse))
    node = ast.parse(src).body[0]
    body = node.body[1:]                                   # without the docstring
    assert body[-1].end_lineno - body[0].lineno + 1 <= 30
    doc = ast.get_docstring(node, clean=False)
    examples = doc[doc.find("Examples\n"):].count("\n") if "Examples\n" in doc else 0
    assert node.end_lineno - examples <= 60                # with the docstring (but its Examples section)
    called = {n.func.id for n in ast.walk(node) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)}
    assert {"find_thresholds", "synchronous_speeds", "operating_verdict", "analysis_warnings"} <= called


def test_searched_to_rpm_and_no_onset_up_to_it():
    b = Bearing.from_toml(RIG)
    low = gbcore.analyse(b, speed_rpm=10000, max_speed_rpm=20000)     # the onset (35,399 rpm) lies above
    assert low.searched_to_rpm == pytest.approx(20000.0) and low.first_onset_rpm is None
    assert low.as_dict()["searched_to_rpm"] == pytest.approx(20000.0)
    assert "no threshold up to 20,000 rpm" in low.report() or "no onset up to 20,000 rpm" in low.report()
    high = gbcore.analyse(b, speed_rpm=30000)
    assert high.searched_to_rpm == pytest.approx(100000.0) and high.first_onset_rpm > 30000
    assert gbcore.analyse(b.groups(), lambda_range=(0.1, 2.0)).searched_to_rpm == pytest.approx(
        b.groups().speed_rpm_at(2.0))


def test_film_model_is_the_one_name_and_model_is_its_deprecated_alias():
    b = Bearing.from_toml(RIG)
    assert b.film_model == "reference" and gbcore.analyse(b, speed_rpm=30000).film_model == "reference"
    with pytest.warns(DeprecationWarning, match="film_model"):
        old = gbcore.analyse(b, speed_rpm=30000, model="printout")
    new = gbcore.analyse(b, speed_rpm=30000, film_model="printout")
    assert old.first_onset_rpm == new.first_onset_rpm and new.film_model == "printout hypothesis (H1+H2)"
    with pytest.raises(ValueError, match=r"film_model must be one of the film models \['reference'"):
        b.with_(film_model="lund")
    with pytest.raises(ValueError, match=r"film_model must be one of the film models"):
        gbcore.analyse(b, film_model="lund")
    assert gbcore.OperatingVerdict is analysis.OperatingVerdict and not hasattr(analysis, "Verdict")


def test_the_pieces_give_what_analyse_gives():
    b = Bearing.from_toml(RIG)
    a = gbcore.analyse(b, speed_rpm=30000)
    g = b.groups()
    lf, search, found = analysis.find_thresholds(g, g.film_parameters(), a.lambda_range, a.gamma_range)
    assert found == a.thresholds
    v = analysis.operating_verdict(g, lf, search, found, g.compressibility(30000.0), 30000.0)
    assert v == a.verdict
    assert analysis.synchronous_speeds(lf, g.rotor(), a.lambda_range) == a.synchronous_compressibility


def test_a_first_analyse_that_compiles_says_so_once(tmp_path):
    # an empty numba cache: the kernels must be compiled, and the notice comes once; a warm cache: no notice
    script = textwrap.dedent("""
        import warnings
        import gbcore
        from gbcore.model.analysis import CompilationNotice
        from gbcore.thesis.cases import design_groups
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter("always")
            for kp in (10.0, 5.0):
                gbcore.analyse(design_groups(support_stiffness=kp, support_damping=10.0), lambda_range=(0.4, 2.5))
        print(sum(issubclass(x.category, CompilationNotice) for x in w))
    """)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    runs = [subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env,
                           cwd=Path(__file__).resolve().parents[2]) for _ in range(2)]
    assert [r.stdout.strip() for r in runs] == ["1", "0"], [r.stderr[-500:] for r in runs]


def test_the_report_of_groups_without_a_speed_scale_speaks_in_lambda():
    from gbcore.thesis.cases import design_groups

    g = design_groups(support_stiffness=10.0, support_damping=10.0).with_(rpm_per_compressibility=None)
    text = gbcore.analyse(g, lambda_range=(0.4, 0.9), compressibility=0.5).report()
    assert "thresholds searched Λ = 0.4-0.9:" in text and "no threshold up to Λ = 0.9" in text
    assert "psig" not in text and "rpm" not in text

