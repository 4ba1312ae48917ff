"""`emot gep express` and `emot regress` through the real console entry point."""

import json
import subprocess
import sys

import pytest

from emot.cli import main


def run(*args):
    proc = subprocess.run([sys.executable, "-m", "emot.cli", *args], capture_output=True,
                          text=True)
    return proc.returncode, proc.stdout, proc.stderr


def test_express_json_shape(capsys):
    assert main(["gep", "express", "-b*babbab*Qb+abbba-*Qabbaba", "--head", "4",
                 "--link", "+", "--at", "a=2,b=3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [g["orf"] for g in out["genes"]] == ["-b*ba", "*Qb+ab", "-*Qabb"]
    assert out["genes"][0]["expression"] == "b - b * a"
    assert out["genes"][0]["value"] == 3 - 3 * 2
    assert out["linked"]["value"] == pytest.approx(-3 + 3 * 5**0.5 + (6 - 3**0.5))
    assert set(out["linked"]) == {"expression", "simplified", "value"}


def test_express_bare(capsys):
    assert main(["gep", "express", "Q*+-abcd", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["genes"][0]["simplified"] == "sqrt(Abs((a + b)*(c - d)))"
    assert "linked" not in out and "value" not in out["genes"][0]


@pytest.mark.parametrize("args,message", [
    (["+Q-/b*aaQbaabaabbaaa", "--head", "10"], "gene length 21"),
    (["+Q-/b*aaQbaabaabbaaQb", "--head", "10"], "tail"),
    (["Q*+-a$cd"], "unknown symbol"),
    (["Q*+-ab"], "incomplete"),
    (["Q*+-abcd", "--at", "a=1"], "no value"),
])
def test_express_errors(args, message):
    code, out, err = run("gep", "express", *args)
    assert code == 2 and out == ""
    assert message in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("orf", ["Q*+-abcd", "-b*ba", "*Qb+ab", "-*Qabb", "+*Nabc", "a"])
def test_encode_writes_back_what_express_reads(capsys, orf):
    """Ferreira's K-expressions (2001, and the multigenic example above): express, then
    encode its expression, gives the ORF back, in the shortest head that holds it."""
    assert main(["gep", "express", orf, "--json"]) == 0
    text = json.loads(capsys.readouterr().out)["genes"][0]["expression"]
    assert main(["gep", "encode", text, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["orf"] == orf and out["expression"] == text


def test_encode_fills_a_whole_gene(capsys):
    assert main(["gep", "encode", "sqrt((a + b) * (c - d))", "--head", "6", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["gene"] == "Q*+-abcd" + "a" * 5 and (out["head"], out["tail"]) == (6, 7)


@pytest.mark.parametrize("args,message", [
    (["a + 2"], "no numbers"),
    (["min(a, b)"], "min() has no one-letter symbol"),
    (["ab + c"], "single lowercase letters, not 'ab'"),
    (["a / b"], "write a division as div(x, y)"),
    (["(a + b) * (c + d)", "--head", "2"], "does not fit a head of 2"),
])
def test_encode_errors(args, message):
    code, out, err = run("gep", "encode", *args)
    assert code == 2 and out == ""
    assert message in err and len(err.strip().splitlines()) == 1


def test_regress_json(sr_csv):
    code, out, err = run("regress", str(sr_csv), "--target", "y", "--runs", "3", "--json")
    assert code == 0, err
    result = json.loads(out)
    assert set(result) == {"runs", "successes", "success_rate", "median_success_generation",
                           "best_expression", "best_fitness", "max_fitness",
                           "evaluations", "evaluations_per_second"}
    assert result["runs"] == 3 and result["max_fitness"] == 1000.0
    code, out, err = run("regress", str(sr_csv), "--target", "y", "--runs", "3", "--json",
                         "--generations", "20", "--all-generations")
    assert json.loads(out)["evaluations"] == 3 * 21 * 30  # no run stopped at its success
    assert result["evaluations_per_second"] > 0


def test_regress_is_the_same_at_any_thread_count(sr_csv):
    outs = []
    for threads in ("1", "2"):
        code, out, err = run("regress", str(sr_csv), "--target", "y", "--runs", "6", "--json",
                             "--generations", "15", "--seed", "3", "--threads", threads)
        assert code == 0, err
        outs.append({k: v for k, v in json.loads(out).items()
                     if k != "evaluations_per_second"})
    assert outs[0] == outs[1]


def test_regress_with_constants(sr_csv):
    code, out, err = run("regress", str(sr_csv), "--target", "y", "--constants", "10",
                         "--constant-range", "0,3", "--integer-constants",
                         "--functions", "+,-,*", "--generations", "5", "--json")
    assert code == 0, err
    assert json.loads(out)["runs"] == 1


@pytest.mark.parametrize("args,message", [
    (["--target", "z"], "no column 'z'"),
    (["--target", "y", "--mutation", "2"], "not a rate"),
    (["--target", "y", "--functions", "+,pow"], "unknown function"),
    (["--target", "y", "--threads", "0"], "--threads must be at least 1"),
])
def test_regress_errors(sr_csv, args, message):
    code, _out, err = run("regress", str(sr_csv), *args)
    assert code == 2 and message in err


def test_regress_bad_csv(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("a,y\n1,x\n")
    code, _, err = run("regress", str(bad), "--target", "y")
    assert code == 2 and "not a number" in err
    code, _, err = run("regress", str(tmp_path / "missing.csv"), "--target", "y")
    assert code == 2 and "missing.csv" in err
