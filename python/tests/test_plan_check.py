"""plan() and check(): the tetrahedron's five regions (the paper's figure 11) with proofs the
checker verifies, the same result as `certify-grasp plan --json`, a tampered proof
rejected, and errors as CertifyGraspError."""

import json
import os
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest

import certify_grasp as cg
from test_cli_agreement import as_cli_json

REPO = Path(__file__).resolve().parents[2]
TETRAHEDRON = REPO / "corpus" / "objects" / "tetrahedron.off"


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    out = tmp_path_factory.mktemp("plan")
    return out, cg.plan(TETRAHEDRON, mu=Fraction(1, 4), m=4, out=out, threads=1)


def test_the_tetrahedron_has_the_papers_five_regions(planned):
    _, result = planned
    assert result["complete"] is True
    assert result["summary"]["regions"] == 5
    signs = sorted(tuple(r["signs"]) for r in result["regions"])
    # Figure 11: all internal cones, and each one-external-cone pattern.
    assert signs == sorted([(1, 1, 1, 1), (-1, 1, 1, 1), (1, -1, 1, 1), (1, 1, -1, 1), (1, 1, 1, -1)])
    best = result["regions"][0]
    assert best["rank"] == 1 and isinstance(best["u"], Fraction) and best["u"] > 0
    assert all(isinstance(x, Fraction) for x in best["grasp"])
    assert isinstance(result["manifest"]["mu"], Fraction) and result["manifest"]["mu"] == Fraction(1, 4)
    assert isinstance(result["manifest"]["object_sha256"], str)


def test_every_planned_proof_is_verified(planned):
    out, result = planned
    for region in result["regions"]:
        checked = cg.check(out / region["proof"])
        assert checked.verified, checked.reason
        assert checked.claims
        # The whole verified claim, as the command line prints it after VERIFIED: the
        # object, then the region, numbered as its file (region-0001.json is region 1).
        assert checked.lines[0].startswith("object: ")
        assert any(line.startswith(f"region {region['rank']}: ") for line in checked.lines)


def test_plan_returns_what_the_command_line_prints(planned, cli):
    _, result = planned
    text = subprocess.run(
        [cli, "plan", str(TETRAHEDRON), "--mu", "1/4", "--cone", "4", "--json", "--quiet", "--threads", "1"],
        capture_output=True, text=True, timeout=600, check=True,
    ).stdout
    expected = json.loads(text)
    got = as_cli_json(result)
    # Without --out the command line writes no proofs; the rest is the same.
    for region in got["regions"]:
        region.pop("proof", None)
        region.pop("claim", None)
    assert got == expected


def test_a_tampered_proof_is_rejected_with_the_reason(planned, tmp_path):
    out, result = planned
    proof = json.loads((out / result["regions"][0]["proof"]).read_text())
    # A larger mu keeps the claim true (the pyramids stay inside the wider cones); a
    # smaller one does not: mu = 1/100 is below the pyramids' half-angle.
    proof["mu"] = "1/100"
    tampered = tmp_path / "tampered.json"
    tampered.write_text(json.dumps(proof))
    checked = cg.check(tampered, object=TETRAHEDRON)
    assert not checked.verified
    assert "cone" in checked.reason, checked.reason


def test_errors_are_certify_grasp_errors_with_the_command_lines_messages(tmp_path):
    with pytest.raises(cg.CertifyGraspError, match="--mu must be positive"):
        cg.plan(TETRAHEDRON, mu=0, m=4)
    # An option the command line does not have is a keyword Python does not take.
    with pytest.raises(TypeError, match="unexpected keyword argument 'no_such_option'"):
        cg.plan(TETRAHEDRON, mu="1/4", m=4, no_such_option=1)
    with pytest.raises(cg.CertifyGraspError, match="missing.off"):
        cg.plan(tmp_path / "missing.off", mu="1/4", m=4)
    with pytest.raises(cg.CertifyGraspError, match="cannot read"):
        cg.check(tmp_path / "missing.proof.json")
    not_json = tmp_path / "not.json"
    not_json.write_text("{")
    assert not cg.check(not_json).verified
    with pytest.raises(cg.CertifyGraspError, match="expected a dict or the path"):
        cg.decide(42)
    with pytest.raises(cg.CertifyGraspError, match="missing field `grasps`"):
        cg.decide({"mu": "1"})
    with pytest.raises(cg.CertifyGraspError, match=r"grasps\[0\].contacts\[0\].point\[1\]: NaN"):
        cg.decide({"mu": 0.5, "grasps": [{"claim": "none", "contacts": [{"point": [0, float("nan"), 0], "normal": [1, 0, 0]}]}]})


def _nested(depth):
    claims = {"grasps": []}
    for _ in range(depth):
        claims = {"grasps": [claims]}
    return claims


def test_deep_or_cyclic_claims_are_errors_not_crashes():
    # Each of these overflowed the stack and killed the interpreter (SIGSEGV).
    with pytest.raises(cg.CertifyGraspError, match="nested more than 128 levels"):
        cg.decide(_nested(100_000))
    cyclic = {"mu": "1/2"}
    cyclic["grasps"] = [cyclic]
    with pytest.raises(cg.CertifyGraspError, match="nested more than 128 levels"):
        cg.decide(cyclic)
    looped = []
    looped.append(looped)
    with pytest.raises(cg.CertifyGraspError, match="nested more than 128 levels"):
        cg.decide({"grasps": looped})


def test_shallow_nesting_keeps_the_readers_own_message():
    with pytest.raises(cg.CertifyGraspError, match="unknown field `grasps`"):
        cg.decide(_nested(50))


@pytest.mark.parametrize("mu", [float("nan"), float("inf")])
def test_a_non_finite_float_mu_gets_the_command_lines_message(mu):
    with pytest.raises(cg.CertifyGraspError, match="--mu: '(nan|inf)' is not a number"):
        cg.plan(TETRAHEDRON, mu=mu, m=4)


def test_paths_may_be_bytes_or_path_like_but_not_none():
    proof = REPO / "proofs" / "tetrahedron-small-box.proof.json"
    assert cg.check(os.fsencode(proof)).verified
    assert cg.check(proof).verified
    with pytest.raises(cg.CertifyGraspError, match="proof_path: expected a path"):
        cg.check(None)
    with pytest.raises(cg.CertifyGraspError, match="proof_path: expected a path"):
        cg.check(3)


class _PathIsItself:
    def __fspath__(self):
        return self


def test_a_path_like_that_returns_itself_is_an_error_not_a_crash():
    with pytest.raises(cg.CertifyGraspError, match=r"_PathIsItself.__fspath__\(\) did not return a str"):
        cg.decide({"grasps": [{"object": _PathIsItself()}]})


def test_an_unknown_keyword_is_a_type_error_naming_it():
    with pytest.raises(TypeError, match="unexpected keyword argument 'bogus'"):
        cg.plan(TETRAHEDRON, mu=Fraction(1, 4), m=4, bogus=1)
    # m is the pyramid's sides: --cone again as a keyword is not an option either.
    with pytest.raises(TypeError, match="unexpected keyword argument 'cone'"):
        cg.plan(TETRAHEDRON, mu=Fraction(1, 4), m=4, cone=8)
    # A real option spelled the Python way still works.
    result = cg.plan(TETRAHEDRON, mu=Fraction(1, 4), m=4, top=1, pyramids="full", threads=1)
    assert result["summary"]["regions"] >= 1
