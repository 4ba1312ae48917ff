"""Genes held as written (`RunConfig.fixed`, `emot evolve --fix`): in every individual of
every generation, the delivered controller, an exact resume, and clear errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from emot.errors import EmotError
from emot.gep import formula
from emot.gep.algorithm import GepConfig
from emot.run import checkpoint, runner
from emot.run import config as cfg
from emot.run.sweep import key
from helpers import interrupted

HEAD = "-5 * k3"  # the Jumper's head held still
BEARING = "ifneg(target[0] + 0.25, 6, target[1] * 5)"
TINY = cfg.RunConfig(generations=4, duration=0.5, head=5, gep=GepConfig(population_size=10),
                     fixed={"k3": HEAD, "k0": BEARING})


def _texts(run: runner.Run, pop, gene: int) -> set[str]:
    spec = run.engine.spec
    return {formula.gene_text(spec, pop.genes[i, gene], pop.dc[i, gene], pop.constants[i, gene])
            for i in range(pop.size)}


def test_held_genes_are_in_every_individual_and_the_others_evolve(tmp_path: Path) -> None:
    result = runner.evolve(TINY, tmp_path / "run")
    run = runner.build(tmp_path / "run", TINY)
    last = checkpoint.read(tmp_path / "run" / "checkpoint").state.population
    assert _texts(run, last, 3) == {"-5.0 * k3"}
    assert _texts(run, last, 0) == {"ifneg(target[0] + 0.25, 6.0, target[1] * 5.0)"}
    assert len(_texts(run, last, 1)) > 1  # the knee's genes still vary
    genes = {g["actuator"]: g["expression"] for g in result.best["genes"]}
    assert genes["k3"] == "-5.0 * k3" and genes["k0"].startswith("ifneg(target[0] + 0.25")
    from emot.export import report

    page = report.render(tmp_path / "run")
    assert page.count("held as written (fixed), not evolved") == 2  # k0 and k3, not k1, k2
    # the same random stream as without holding: the first generation's other genes match
    free = runner.build(tmp_path / "free", cfg.replace(TINY, fixed={}))
    held = runner.build(tmp_path / "run", TINY)
    a = free.engine.init(np.random.default_rng(1)).population
    b = held.engine.init(np.random.default_rng(1)).population
    assert np.array_equal(a.genes[:, 1:3], b.genes[:, 1:3])


def test_a_run_with_held_genes_resumes_exactly(tmp_path: Path) -> None:
    straight = runner.evolve(TINY, tmp_path / "a")
    cut = interrupted(TINY, tmp_path / "b", after=2)
    resumed = runner.resume(cut)
    assert resumed.best == straight.best
    assert cfg.load_run(cut).fixed == TINY.fixed


def test_the_table_round_trips_and_old_runs_keep_their_key() -> None:
    text = cfg.dumps(TINY)
    assert '[fixed]\nk0 = "ifneg(target[0] + 0.25, 6, target[1] * 5)"\nk3 = "-5 * k3"' in text
    assert cfg.loads(text) == TINY
    assert key(cfg.replace(TINY, fixed=())) != key(TINY)
    # a run cached before `fixed` existed (generalize.py's four-target row, seed 1) is still
    # found under the key this code gives its config
    row = cfg.replace(cfg.RunConfig(), seed=1, targets=4)
    results = Path(__file__).resolve().parents[1] / "experiments" / "generalize" / "results"
    assert (results / f"{key(row)}.json").exists()


@pytest.mark.parametrize(("fixed", "message"), [
    ({"k9": "k1"}, r"fixed: 'k9' is not an actuator of this character \(k0, k1, k2, k3\)"),
    ({"k3": "k3 / 2"}, r"'/' is not in the grammar: write a division as div\(x, y\)"),
    ({"k3": "k3 + foo"}, r"reads 'foo', which is not a terminal \(base_pos\[0\], "),
    ({"k3": "sqrt(k3)"}, "fixed k3: .*calls sqrt\\(\\), which is not one of the functions"),
    ({"k3": "10 * k3"}, "fixed k3: .*10 lies outside the constant range -6..6"),
    ({"k3": "k1 * (k1 * (k1 * (k1 * (k1 * k1))))"},
     r"fixed k3: .*does not fit a head of 5: .* \(a head of 9 holds it\)"),
    ({"k3": 5}, "fixed must be a table of actuator"),
])
def test_what_cannot_be_held_is_one_clear_error(tmp_path: Path, fixed, message) -> None:
    with pytest.raises(EmotError, match=message):
        runner.evolve(cfg.replace(TINY, fixed=fixed), tmp_path / "run")
    assert not (tmp_path / "run").exists()


def test_the_command_line_holds_genes(tmp_path: Path) -> None:
    def emot(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "emot.cli", *args], capture_output=True,
                              text=True)

    base = ["evolve", "jumper", "--population", "6", "--generations", "1", "--duration",
            "0.3", "--quiet", "--no-video", "--no-glb", "--no-report"]
    proc = emot(*base, "--out", str(tmp_path / "run"), "--fix", f"k3={HEAD}")
    assert proc.returncode == 0, proc.stderr
    best = json.loads((tmp_path / "run" / "best.json").read_text())
    assert best["genes"][3]["expression"] == "-5.0 * k3"
    assert "k3 = -5.0 * k3  (held as written: fixed)" in proc.stdout
    proc = emot(*base, "--out", str(tmp_path / "bad"), "--fix", "k3")
    assert proc.returncode == 2 and "--fix wants ACTUATOR=FORMULA" in proc.stderr
    proc = emot("evolve", "jumper", "--out", str(tmp_path / "run"), "--resume", "--fix",
                f"k3={HEAD}")
    assert proc.returncode == 2 and "drop --fix" in proc.stderr


def test_fix_adds_to_a_config_files_table_and_resume_takes_no_settings(tmp_path: Path) -> None:
    import emot
    from emot.cli import build_parser
    from emot.commands.evolve_commands import resolve_config

    path = tmp_path / "c.toml"
    path.write_text(cfg.dumps(cfg.replace(TINY, fixed={"k1": "k1 * 2", "k3": "k3"})))
    args = build_parser().parse_args(["evolve", "--config", str(path), "--fix", f"k3={HEAD}"])
    assert dict(resolve_config(args).fixed) == {"k1": "k1 * 2", "k3": HEAD}
    with pytest.raises(EmotError, match="drop fixed, generations"):
        emot.evolve(out=tmp_path / "r", resume=True, fixed={"k3": "k2"}, generations=9)
