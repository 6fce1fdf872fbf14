"""The ledger is the book's spine: its declared verdicts must hold live, for every model, in both directions."""
import json
import os

import pytest

from gbcore import ledger
from gbcore.ledger import compute, counts, registry
from gbcore.theory.cache import CACHE_ENV
from tests.helpers import cold_ledger
from tests.ledger.test_registry import CLAIMS
IDS = [c.id for c in CLAIMS]
VERDICTS = [(c.id, m) for c in CLAIMS for m in c.judges]


def entries() -> dict:
    """The whole ledger, computed cold once per test run (``tests.helpers.cold_ledger``), by id."""
    return {e.id: e for e in cold_ledger()}


def test_ids_unique_and_chapters_known():
    assert len(IDS) == len(set(IDS))
    assert all(c.chapter in ledger.CHAPTERS for c in CLAIMS)
    assert all(c.id.split(".")[0] in (c.chapter, "ross") for c in CLAIMS)
    assert len(IDS) >= 100


@pytest.mark.parametrize("cid,model", VERDICTS, ids=[f"{c}[{m}]" for c, m in VERDICTS])
def test_declared_verdict_holds(cid, model):
    # Each model's verdict is declared (agrees / differs / not checkable); the live value must bear it out,
    # so a change that moves a number across its tolerance fails here, in either direction.
    v = entries()[cid].verdicts[model]
    assert not v.note.startswith("computation failed"), v.note
    assert v.status == v.expect, (f"{cid} [{model}]: book {v.book!r} is '{v.status}', but the book declares "
                                  f"'{v.expect}'")


@pytest.mark.parametrize("cid", [c.id for c in CLAIMS if c.expect == "agrees" and not isinstance(c.thesis, str)])
def test_agreeing_numbers_within_tolerance_and_explained(cid):
    e = entries()[cid]
    assert ledger.compare(e.thesis, e.book, e.tolerance, e.tolerance_kind, registry._REGISTRY[cid].within)
    assert e.why


def test_every_kind_is_declared_and_known():
    # kind is a required argument of claim(): a row cannot become a prediction by default
    assert all(c.kind in ledger.KINDS for c in CLAIMS)
    with pytest.raises(TypeError, match="kind"):
        ledger.claim("design.x", chapter="design", source="s", thesis=1.0, tolerance=0.1)
    with pytest.raises(ValueError, match="kind"):
        ledger.claim("design.x", chapter="design", kind="guess", source="s", thesis=1.0, tolerance=0.1)


def test_ross_rows_agree_within_the_bridge_bound():
    # every ROSS case is a row, the three supply pressures are covered, and each agrees within the bound
    from gbcore.verify import ross_cases as cr

    rows = [e for e in entries().values() if e.id.startswith("ross.")]
    assert len(rows) == len(cr.CASES) >= 3
    assert {cr.CASES_BY_ID[e.id[5:]].supply_pressure for e in rows} == {2.0, 5.0, 10.0}
    for e in rows:
        assert e.status == "agrees" and e.book <= cr.AGREEMENT, e


def test_each_datum_scored_once():
    dup = ledger.duplicated_data(list(entries().values()))
    assert not dup, dup


def test_duplicate_detector_catches_a_datum_scored_twice():
    # the check above can fail: two predictions on one book number, or one declared datum twice
    e = entries()["rig.viton_threshold_45psig"]
    twin = registry.Entry(**{**e.__dict__, "id": "rig.twin", "datum": "rig.twin", "thesis": 42500.0})
    assert ledger.duplicated_data([e, twin])
    other = registry.Entry(**{**e.__dict__, "id": "rig.other", "datum": "rig.other", "book": 1.0})
    assert not ledger.duplicated_data([e, other])
    same_datum = registry.Entry(**{**other.__dict__, "datum": e.datum})
    assert ledger.duplicated_data([e, same_datum])
    # one book value against the thesis' computed number and against its measurement: two data, once each
    observed = registry.Entry(**{**e.__dict__, "id": "rig.observed", "datum": "rig.observed", "measured": True})
    assert not ledger.duplicated_data([e, observed])
    assert ledger.duplicated_data([e, observed, registry.Entry(**{**observed.__dict__, "id": "rig.observed2",
                                                                   "datum": "rig.observed2"})])


def test_every_difference_and_every_verdict_has_a_note():
    for e in entries().values():
        for m, v in e.verdicts.items():
            assert v.note.strip(), (e.id, m)


def test_every_thesis_claim_has_both_models_and_identities_only_the_reference():
    for c in CLAIMS:
        assert "reference" in c.judges
        if c.kind == "identity":
            assert set(c.judges) == {"reference"} and c.thesis is None, c.id
        else:
            assert "thesis program" in c.judges, c.id
            assert c.quote.strip() or c.kind == "input", c.id


def test_printout_fit_never_judges_what_it_was_fitted_to():
    fitted = ("stability.printout.kp10.threshold", "stability.printout.kp4.threshold", "stability.printout.gamma",
              "film.hydrostatic_stiffness_ps5", "film.printout_eps0")
    for cid in fitted:
        assert "printout fit" not in registry._REGISTRY[cid].judges, cid
    k = registry._REGISTRY["stability.printout.kappa_fit"]
    assert k.kind == "calibration" and k.judges["printout fit"].sample == "in"


def test_evidence_is_marked_in_sample():
    # the program's hypotheses were built on these rows: its verdicts there are shown, never counted as tests
    for cid in ("film.hydrostatic_stiffness_ps5", "film.printout_eps0", "stability.printout.gamma",
                "ausman.fig8.gyroscopic_destabilises"):
        assert registry._REGISTRY[cid].judges["thesis program"].sample == "in", cid
    for c in CLAIMS:
        if c.kind == "calibration" and c.id != "stability.printout.kappa_fit":   # κ is fitted only in the fit
            assert all(j.sample == "in" for j in c.judges.values()), c.id


def test_calibrations_show_what_they_fitted():
    cd = entries()["rig.cd_calibration"]
    assert cd.kind == "calibration" and cd.thesis == 0.6
    for m in ("reference", "thesis program"):
        # the calibration row holds the fitted C_D itself, and shows the fit beside it
        assert 0.3 < cd.verdicts[m].book == cd.verdicts[m].fitted["C_D"] < 1.2
        assert len(cd.verdicts[m].fitted["synchronous Hz after the fit"]) == 4
    assert entries()["stability.printout.kappa_fit"].verdicts["printout fit"].fitted["κ"] > 2.0
    assert ledger.entry("rig.cd_0p6_matches_film_stiffness").id == "rig.cd_calibration"


def test_reconstructed_ocr_values_are_flagged():
    k = entries()["stability.printout.kappa_fit"]
    assert k.ocr == "reconstructed" and "7.1954" in k.ocr_note
    assert entries()["stability.printout.kp4.threshold"].ocr == "reconstructed"
    assert abs(k.thesis[-1] - 7.1954e-03) < 1e-12
    # a lost exponent or a garbled symbol is never "as printed": the row says what the OCR shows and the reading
    for cid, shown in (("design.c_over_k", "0.9 x 10 sec"), ("ausman.base.mass_ratio", "Wi1 = 0.1"),
                       ("orings.c_over_k_within_required", "1.7 x 10 see"),
                       ("orings.worked_example.c_energy", "8.1 x 10 in"), ("rig.line_feed_factor", "= 1.46"),
                       ("rig.probe_accuracy_fraction", "loop in"), ("orings.viton_static_stiffness", "x 10 lbf/in"),
                       ("stability.printout.kp10.threshold", "THRESHOLD")):
        c = registry._REGISTRY[cid]
        assert c.ocr == "reconstructed" and shown in c.ocr_note, cid


def test_headline_counts_predictions_only_split_by_form():
    rows = list(entries().values())
    s = ledger.summary(rows)
    h = s["headline"]
    preds = [e for e in rows if e.kind == "prediction"]
    assert h["predictions"]["total"] == len(preds)
    for form in ledger.FORMS:
        assert h["predictions"][form] == sum(e.form == form for e in preds)
        assert sum(h[k][form] for k in counts.OUTCOMES) == h["predictions"][form]
    for k in counts.OUTCOMES:
        assert h[k]["total"] == h[k]["quantitative"] + h[k]["qualitative"] == len(s["headline_ids"][k])
        assert all(entries()[i].kind == "prediction" for i in s["headline_ids"][k])
    for kind in ledger.KINDS[1:]:
        assert s["kinds"][kind]["n"] == sum(e.kind == kind for e in rows)
        assert not set(s["kinds"][kind]["ids"]) & {i for ids in s["headline_ids"].values() for i in ids}
    for m, per in s["by_model"].items():
        assert sum(per["total"].values()) == h["predictions"]["total"], m
    # a qualitative row is a sentence; a quantitative one a number with a tolerance
    for e in preds:
        assert (e.form == "qualitative") == isinstance(e.thesis, str), e.id
        assert e.form == "qualitative" or e.tolerance is not None, e.id
    assert all(e.form is None for e in rows if e.kind != "prediction")


def test_summary_names_each_judge_and_what_it_fitted():
    s = ledger.summary(list(entries().values()))
    assert set(s["models"]) == set(ledger.JUDGES)
    assert s["models"]["thesis program"]["fitted"] == [] and s["models"]["reference"]["fitted"] == []
    assert s["models"]["printout fit"]["fitted"] and "κ" in s["models"]["printout fit"]["fitted"][0]
    for d in s["models"].values():
        assert d["description"]
    for chap, d in s["chapters"].items():
        assert d["verdict"] in ("reproduces", "partly reproduces", "does not reproduce", "cannot be checked",
                                "makes no prediction")


#: rows whose kind says what they test (a reviewer's reading of each against the thesis)
NAMED_KINDS = {
    "arithmetic": ("design.Q", "design.damping_fraction_kp1_cp10", "design.c_over_k", "orings.table.kp",
                   "orings.table.cp", "orings.worked_example.c_bandwidth", "orings.worked_example.c_energy",
                   "orings.worked_example.k", "orings.c_over_k_within_required", "rig.turbine_estimate",
                   "rig.max_speed_low_efficiency", "rig.feeding_parameter", "rig.Q", "rig.line_feed_factor"),
    "method": ("film.axial_steps_10_to_100", "reynolds.valid_to_0p4"),
    "simulation": ("orings.energy_always_below", "orings.energy_less_consistent"),
    "derived": ("stability.s343.gain",),
    "calibration": ("rig.cd_calibration", "stability.printout.kappa_fit"),
    "calibrated": ("rig.viton_threshold_45psig_calibrated", "rig.viton_threshold_55psig_calibrated"),
    "prediction": ("rig.viton_threshold_45psig", "rig.viton_threshold_55psig", "rig.silicon_gamma_45psig",
                   "rig.silicon_gamma_45psig_observed", "rig.viton_stable_42500_45psig",
                   "stability.s343.upper_boundary_lambda", "orings.viton_no_peak", "orings.viton_phase_90_at_250",
                   "rig.whirl_well_below_half_speed", "film.printout_eps0_kp4"),
}


@pytest.mark.parametrize("kind", sorted(NAMED_KINDS))
def test_named_rows_have_their_kind(kind):
    for cid in NAMED_KINDS[kind]:
        assert registry._REGISTRY[cid].kind == kind, cid


@pytest.mark.parametrize("cid", [c.id for c in CLAIMS if c.kind == "arithmetic"])
def test_arithmetic_is_the_same_under_every_judge(cid):
    # the thesis' own numbers from its own inputs: every judge computes them itself, and they must coincide
    c = registry._REGISTRY[cid]
    values = {m: c.compute(m) for m in c.judges}
    ref = values["reference"]
    for m, v in values.items():
        assert counts._fingerprint(v) == counts._fingerprint(ref), (cid, m, v, ref)
    assert all(j.same_as == "reference" for m, j in c.judges.items() if m != "reference"), cid


def test_a_simulation_is_never_agrees():
    sims = [e for e in entries().values() if e.kind == "simulation"]
    assert sims and all(v.status == "not checkable" for e in sims for v in e.verdicts.values())
    # even when the synthetic data bear the statement out, and the registry refuses to declare otherwise
    c = registry.Claim("orings.sim", "orings", "s", "a statement", "", None, "relative", "w", "simulation", "q",
                       {"reference": ledger.Judge("not checkable", "n")}, lambda model: ("it holds", True))
    assert ledger.evaluate(c).status == "not checkable"
    with pytest.raises(ValueError, match="simulation"):
        ledger.claim("orings.sim2", chapter="orings", kind="simulation", source="s", thesis="a statement",
                     expect="agrees")


def test_calibrated_rows_name_their_calibration_and_are_never_counted():
    rows = list(entries().values())
    ids = {i for ids in ledger.summary(rows)["headline_ids"].values() for i in ids}
    for e in rows:
        if e.kind == "calibrated":
            assert entries()[e.calibrated_by].kind == "calibration" and e.id not in ids, e.id
    with pytest.raises(ValueError, match="calibrated_by"):
        ledger.claim("rig.cal2", chapter="rig", kind="calibrated", source="s", thesis=1.0, tolerance=0.1)


def test_rig_predictions_are_made_at_the_thesis_inputs():
    # C_D = 0.6 and the groups section 6.1 prints, for every judge; the calibrated rig only in rows of its own
    from gbcore.thesis import program, rig
    from gbcore.thesis.cases import RIG_GROUPS

    assert RIG_GROUPS.discharge_coefficient == 0.6 and RIG_GROUPS.feeding_parameter == 0.82
    assert RIG_GROUPS.rotor_mass == 1920.0
    for p, lo, hi in ((45.0, 36000.0, 37500.0), (55.0, 41500.0, 43000.0)):
        e = entries()[f"rig.viton_threshold_{p:g}psig"]
        for m, v in e.verdicts.items():
            if m == "full film":        # its own search, at the same groups (test_the_full_film_judges_...)
                continue
            want = rig.threshold_at("viton 60", p, RIG_GROUPS, program.film_model_of(m)).speed_rpm
            assert v.book == pytest.approx(want, rel=1e-12), (e.id, m)
        assert lo < e.book < hi and e.status == "differs"
        cal = entries()[f"rig.viton_threshold_{p:g}psig_calibrated"]
        assert cal.book != e.book and cal.calibrated_by == "rig.cd_calibration"
    g = entries()["rig.silicon_gamma_45psig"]
    assert g.book == entries()["rig.silicon_gamma_45psig_observed"].book
    assert entries()["rig.silicon_gamma_45psig_observed"].measured


def test_measurements_are_judged_by_every_judge():
    for cid in ("rig.silicon_gamma_45psig_observed", "rig.viton_stable_42500_45psig", "rig.synchronous_65psig"):
        e = entries()[cid]
        assert e.measured and e.kind == "prediction"
        assert set(e.verdicts) >= set(ledger.JUDGES) - {"full film"}, cid


def test_json_is_strict_and_keeps_the_first_edition_keys():
    rows = [e.as_dict() for e in entries().values()]
    text = json.dumps(rows, allow_nan=False)
    for r in json.loads(text):
        assert {"id", "source", "thesis", "book", "unit", "tolerance", "status", "note", "kind", "quote",
                "verdicts"} <= set(r)
        assert r["status"] in ledger.STATUSES and r["kind"] in ledger.KINDS
        assert r["verdicts"]["reference"]["status"] == r["status"]
        for v in r["verdicts"].values():
            assert {"book", "status", "tolerance", "note"} <= set(v)


def test_cli_json_and_filters(capsys, monkeypatch):
    # in-process, with the ledger computed once by entries()
    from gbcore.cli import main
    monkeypatch.setattr(ledger, "ledger", lambda chapter=None: [e for e in entries().values()
                                                                 if chapter is None or e.chapter == chapter])
    assert main(["ledger", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == len(entries())
    assert {r["id"]: r for r in rows}["design.Q"]["thesis"] == 524.9
    assert main(["ledger", "--kind", "identity", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows and {r["kind"] for r in rows} == {"identity"}
    assert main(["ledger", "--model", "printout fit", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows and all(set(r["verdicts"]) == {"printout fit"} for r in rows)
    assert main(["ledger", "--summary", "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert set(s["by_model"]) == set(ledger.JUDGES) and "headline" in s
    assert s["by_model"]["reference"]["total"]["agrees"] == s["headline"]["clean theory"]["total"]
    assert s["models"]["thesis program"]["fitted"] == []


def test_second_process_only_when_this_one_has_other_claims(tmp_path, monkeypatch):
    """The ROSS and full-film claims go to a second process only beside other work, never with the cache off."""
    monkeypatch.setenv(CACHE_ENV, str(tmp_path))                      # an empty cache: nothing computed yet
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    monkeypatch.delenv(compute.WORKERS_ENV, raising=False)
    every = registry.declared()
    heavy = [c.id for c in every if c.id.startswith(compute.PARALLEL_PREFIXES) or compute.PARALLEL_JUDGE in c.judges]
    assert heavy and len(heavy) < len(every)
    assert compute.worker_claims(every) == heavy
    # of a claim the full film judges, the worker computes only that judge's value
    tasks = compute.worker_tasks(every)
    assert ("rig.viton_threshold_45psig", "full film") in tasks
    assert ("rig.viton_threshold_45psig", "reference") not in tasks
    # the ROSS chapter alone: every claim is the worker's kind, so this process computes them itself
    ross = registry.declared("ross")
    assert ross and all(c.id.startswith(compute.PARALLEL_PREFIXES) for c in ross)
    assert compute.worker_claims(ross) == []
    monkeypatch.setenv(compute.WORKERS_ENV, "0")
    assert compute.worker_claims(every) == []
    monkeypatch.delenv(compute.WORKERS_ENV)
    monkeypatch.setattr(os, "cpu_count", lambda: 1)
    assert compute.worker_claims(every) == []
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    monkeypatch.setenv(CACHE_ENV, "off")
    assert compute.worker_claims(every) == []


def test_the_full_film_judges_the_thresholds_it_can_compute():
    # a third judge with no fitted parameter, at the thesis' own inputs; the headline says how many keep their verdict
    from gbcore.thesis import full_film as ff
    from gbcore.thesis.cases import RIG_GROUPS
    from gbcore.thesis import rig

    rows = list(entries().values())
    judged = [e for e in rows if "full film" in e.verdicts]
    assert {e.id for e in judged} >= {"stability.printout.kp10.threshold", "stability.s343.rigid_limit",
                                      "rig.viton_threshold_45psig", "rig.silicon_gamma_45psig_observed"}
    assert all(e.kind == "prediction" for e in judged)
    e = entries()["rig.viton_threshold_45psig"]
    rpm, gamma, eps = ff.rig_first_onset("viton 60", 45.0)
    assert e.verdicts["full film"].book == pytest.approx(rpm, rel=1e-9)
    # the rig's threshold sits where the linearization is weak (ε₀ ≈ 0.3), below the clean theory's
    assert 0.25 < eps < 0.4 and rpm < e.book
    lin = rig.threshold_at("viton 60", 45.0, RIG_GROUPS)
    assert lin.speed_rpm == e.book
    s = ledger.summary(rows)
    assert s["models"]["full film"]["fitted"] == []
    ffv = s["full_film"]
    assert ffv["judged"] == len(judged) and ffv["same"] + len(ffv["changed"]) == ffv["judged"]
    assert ffv["changed"] == [e.id for e in judged if e.verdicts["full film"].status != e.status]


# ---- the cold ledger's two processes share the slow values: each is claimed once, the worker from the front
# of the list and this process, when its own values are done, from the back

def test_the_worker_computes_only_the_tasks_it_claims(tmp_path, monkeypatch):
    registry._load_claims()
    ids = [c.id for c in registry.declared("design")][:3]
    done = []
    monkeypatch.setattr(compute, "_book_value", lambda i, m: done.append((i, m)))
    assert compute.claim_task(str(tmp_path), 1)                      # the other process has taken the second
    compute._worker_main([str(tmp_path), *(f"{i}\treference" for i in ids)])
    assert done == [(ids[0], "reference"), (ids[2], "reference")]
    assert not any(compute.claim_task(str(tmp_path), n) for n in range(3))


class _IdleWorker:
    """A worker that has started and claims nothing until it is waited for."""

    returncode = None

    def poll(self):
        return self.returncode

    def wait(self):
        self.returncode = 0
        return 0

    def kill(self):
        self.returncode = -9


def test_this_process_takes_the_tasks_the_worker_has_not_claimed_from_the_back(monkeypatch):
    claims = registry.declared("design")
    tasks = [(c.id, "reference") for c in claims[:4]]
    seen = {}

    def start(claims_dir, _tasks):
        seen["dir"] = claims_dir
        return _IdleWorker()

    monkeypatch.setattr(compute, "worker_tasks", lambda _claims: tasks)
    monkeypatch.setattr(compute, "_start_worker", start)
    calls = []
    monkeypatch.setattr(compute, "_book_value", lambda i, m: calls.append((i, m)))
    rows = compute.ledger("design")
    assert [r.id for r in rows] == [c.id for c in claims]
    assert calls == tasks[::-1]                 # each once, from the back (the worker claimed none)
    assert not os.path.exists(seen["dir"])           # the claim files are cleaned up
