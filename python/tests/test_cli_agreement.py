"""The Python functions agree with the command line on the whole corpus: decide() with
`certify-grasp oracle --json` (and `--regions`) on every claims file, read as a path and as
a dict; verdict() with the oracle's exact verdict of every claimed grasp; check() with
`certify-grasp check` on every proof."""

import json
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest

import certify_grasp as cg

REPO = Path(__file__).resolve().parents[2]
GRASP_CLAIMS = sorted((REPO / "corpus" / "claims").glob("*.json"))
REGION_CLAIMS = sorted((REPO / "corpus" / "claims" / "regions").glob("*.json"))


def as_cli_json(value):
    """A Python result with its Fractions written as the command line writes them."""
    if isinstance(value, Fraction):
        return str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"
    if isinstance(value, dict):
        return {k: as_cli_json(v) for k, v in value.items()}
    if isinstance(value, list):
        return [as_cli_json(v) for v in value]
    return value


def run_cli(cli, *args):
    out = subprocess.run([cli, *args], capture_output=True, text=True, timeout=600)
    assert out.returncode in (0, 1), out.stderr
    return json.loads(out.stdout)


def test_the_corpus_has_claims_files():
    assert len(GRASP_CLAIMS) >= 4 and len(REGION_CLAIMS) >= 3


@pytest.mark.parametrize("path", GRASP_CLAIMS, ids=lambda p: p.name)
def test_decide_agrees_with_the_oracle_on_grasp_claims(cli, path):
    expected = run_cli(cli, "oracle", str(path), "--json")
    assert as_cli_json(cg.decide(path)) == expected
    # The same claims as a dict (floats and strings as json.load gives them).
    claims = json.loads(path.read_text())
    assert as_cli_json(cg.decide(claims, base=path.parent)) == expected


@pytest.mark.parametrize("path", REGION_CLAIMS, ids=lambda p: p.name)
def test_decide_agrees_with_the_oracle_on_region_claims(cli, path):
    expected = run_cli(cli, "oracle", "--regions", str(path), "--json")
    got = cg.decide(str(path))
    assert as_cli_json(got) == expected
    assert all(isinstance(x, Fraction) for r in got["regions"] if r["counterexample"]
               for c in r["counterexample"]["contacts"] for x in c["point"])


def contact_lists(grasp):
    """(points, normals, directions) of a claimed grasp whose contacts are all of one form."""
    contacts = grasp["contacts"]
    points = [c["point"] for c in contacts]
    if all("normal" in c for c in contacts):
        return points, [c["normal"] for c in contacts], None
    if all("edges" in c for c in contacts):
        return points, None, [c["edges"] for c in contacts]
    return None


@pytest.mark.parametrize("path", GRASP_CLAIMS, ids=lambda p: p.name)
def test_verdict_agrees_with_the_oracle_grasp_by_grasp(cli, path):
    report = run_cli(cli, "oracle", str(path), "--json")
    claims = json.loads(path.read_text())
    compared = 0
    for grasp, judged in zip(claims["grasps"], report["grasps"]):
        lists = contact_lists(grasp)
        if lists is None:
            continue
        points, normals, directions = lists
        mu = grasp.get("mu", claims.get("mu"))
        m = grasp.get("cone", claims.get("cone", 4))
        v = cg.verdict(points, normals=normals, directions=directions, mu=mu, m=m)
        assert (v.verdict, v.cones) == (judged["exact"], judged["cones"]), grasp.get("name")
        compared += 1
    assert compared > 0


@pytest.mark.parametrize("path", sorted((REPO / "proofs").glob("*.proof.json")), ids=lambda p: p.name)
def test_check_agrees_with_the_checker_on_the_golden_proofs(cli, path):
    out = subprocess.run([cli, "check", str(path)], capture_output=True, text=True, timeout=600)
    result = cg.check(path)
    assert result.verified == (out.returncode == 0)
    printed = out.stdout.splitlines()
    assert printed[0] == ("VERIFIED" if result.verified else "REJECTED")
    # VERIFIED is followed by the whole claim, REJECTED by the file and the first failure.
    if result.verified:
        assert printed[1:] == result.lines
        assert all(claim in printed for claim in result.claims)
    else:
        assert result.reason in out.stdout
