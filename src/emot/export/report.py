"""`report.html`: one self-contained page per run that opens offline from `file://`.

It inlines everything (three.js, the model's shapes, the best motion sampled at 30 fps), so
the browser fetches nothing: a 3D player with play/pause and a time slider, the fitness
curves per generation (an SVG drawn here), each joint's formula (exact, simplified with
sympy, and as LaTeX), the run's parameters and the final measures.
"""

from __future__ import annotations

import html
import json
import tomllib
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

from emot.errors import EmotError
from emot.export import controller, logfile
from emot.export.files import replacing
from emot.export.geometry import shapes, sites
from emot.export.trajectory import Trajectory, scenario_count
from emot.gep import grammar

HERE = Path(__file__).resolve().parent
SIMPLIFY_BUDGET = 80  # sympy operations; bigger formulas are shown as they are
# characters of a gene's expression above which it is shown as text only: sympy's trees and
# KaTeX grow much faster than the text (head 3000: 34,000 characters took minutes)
TYPESET_BUDGET = 4000


def _player_data(traj: Trajectory, fps: float) -> dict[str, Any]:
    model = traj.model
    frames = traj.sample(fps)
    drawn = shapes(model) + sites(model)
    bodies = sorted({s.body for s in drawn if s.body != 0})
    return {
        "time": np.round(traj.time[frames] - traj.time[frames[0]], 4).tolist(),
        "shapes": [{"body": s.body, "kind": s.kind, "size": s.size, "pos": s.pos,
                    "quat": s.quat, "rgba": s.rgba, "name": s.name} for s in drawn],
        "bodies": [{"id": b, "name": model.body(b).name,
                    "pos": np.round(traj.xpos[frames, b], 4).tolist(),
                    "quat": np.round(traj.xquat[frames, b], 5).tolist()} for b in bodies],
    }


def player_data(run: Path, best: dict[str, Any], fps: float) -> dict[str, Any]:
    """The first scenario's motion and shapes, and with several scenarios each one's
    motion, its site positions and a label (what the scenario moved, its verdict)."""
    first = _player_data(Trajectory.load(run), fps)
    count = scenario_count(run)
    if count == 1:
        return first
    described = best["fitness"].get("scenarios") or [{} for _ in range(count)]
    first["scenarios"] = []
    for k in range(count):
        traj = Trajectory.load(run, k)
        data = _player_data(traj, fps)
        info = described[k] if k < len(described) else {}
        first["scenarios"].append({"label": _scenario_label(k, info), "bodies": data["bodies"],
                                   "time": data["time"],
                                   "sites": {sh.name: sh.pos for sh in sites(traj.model)}})
    return first


def _scenario_label(k: int, info: dict[str, Any]) -> str:
    moved = ", ".join(f"{name} at ({', '.join(f'{v:g}' for v in pos[:2])})"
                      for name, pos in info.get("site_pos", {}).items()) or "as in the model"
    if info.get("start_qpos"):  # a perturbed start (emot.run.starts)
        moved += f", start turned {info.get('start_yaw', 0):+.0f}°"
        moved += ", joints offset" if info.get("joint_offsets") else ""
    verdict = {True: " · success", False: " · not a success"}.get(info.get("success"), "")
    return f"scenario {k}: {moved}{verdict}"


def fitness_chart(log: list[dict[str, Any]], width: int = 480, height: int = 260) -> str:
    """Best and mean adjusted fitness (1 best, 0 worst, as the paper's figures) per
    generation, as an inline SVG."""
    if not log:
        return "<p>No generations logged.</p>"
    gens = [x["generation"] for x in log]
    series = {"best": [x["best_adjusted"] for x in log],
              "mean": [x["mean_adjusted"] for x in log]}
    left, right, top, bottom = 44, 12, 12, 34
    w, h = width - left - right, height - top - bottom
    g0, g1 = gens[0], max(gens[-1], gens[0] + 1)

    def xy(g: float, v: float) -> str:
        return f"{left + (g - g0) / (g1 - g0) * w:.1f},{top + (1 - v) * h:.1f}"

    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'role="img" aria-label="adjusted fitness per generation">']
    for v in (0, 0.25, 0.5, 0.75, 1.0):
        y = top + (1 - v) * h
        parts.append(f'<line x1="{left}" x2="{left + w}" y1="{y:.1f}" y2="{y:.1f}" '
                     f'stroke="#ddd"/><text x="{left - 6}" y="{y + 4:.1f}" font-size="11" '
                     f'text-anchor="end">{v:g}</text>')
    for name, colour in (("best", "#d9531e"), ("mean", "#2b6cb0")):
        points = " ".join(xy(g, v) for g, v in zip(gens, series[name], strict=True))
        parts.append(f'<polyline fill="none" stroke="{colour}" stroke-width="2" '
                     f'points="{points}"/>')
    parts.append(f'<text x="{left + w / 2}" y="{height - 6}" font-size="12" '
                 f'text-anchor="middle">generation ({g0}-{gens[-1]})</text>')
    parts.append(f'<text x="{left + 8}" y="{top + 14}" font-size="12" fill="#d9531e">best'
                 f'</text><text x="{left + 48}" y="{top + 14}" font-size="12" '
                 f'fill="#2b6cb0">mean</text></svg>')
    parts.append("<p>Adjusted fitness 1 / (1 + standardized): 1 is ideal. Standardized "
                 "fitness (lower is better) of the best: "
                 f"{logfile.number(log[0]['best']):.4g} at generation {gens[0]}, "
                 f"{logfile.number(log[-1]['best']):.4g} at "
                 f"{gens[-1]}.{passing_note(log)}</p>")
    return "".join(parts)


def passing_note(log: list[dict[str, Any]]) -> str:
    """When individuals first passed the task's success and how many pass at the end ("" for
    a log without the count: a task without success, or a run from before it was kept)."""
    counts = [x.get("successes") for x in log]
    if not counts or any(c is None for c in counts):
        return ""
    first = next((x["generation"] for x, c in zip(log, counts, strict=True) if c), None)
    if first is None:
        return " No individual passed the task's success in any generation."
    return (f" Individuals passing the task's success: first at generation {first}; "
            f"{counts[-1]} in the last generation.")


def kept_rows(best: dict[str, Any]) -> list[tuple[str, str]]:
    """How the run chose the controller shown (best.json's "kept"; none for a run from
    before it was recorded)."""
    kept = best.get("kept")
    if not isinstance(kept, dict) or "generation" not in kept:
        return []
    rows = [("kept", f"generation {kept['generation']}: {kept.get('rule', '')}")]
    last = kept.get("last_fittest")
    if isinstance(last, dict):
        rows.append(("the last generation's fittest",
                     f"fitness {logfile.number(last['standardized']):.5g} at generation "
                     f"{last['generation']}: fails the task's success"))
    return rows


def formulas(best: dict[str, Any]) -> list[dict[str, str]]:
    """Per gene: its actuator; the exact expression (what runs, protected functions as
    such); a shorter form when sympy finds one for the exact function (guards included) and
    it agrees with the exact one at sampled points, else ""; LaTeX of what is shown."""
    import sympy as sp

    from emot.gep.primitives import BY_NAME

    terminals = {name: sp.Symbol(name, real=True) for name in best["terminals"]}
    functions = {name: (lambda p: (lambda *a: p.sympy_exact(sp, *a)))(BY_NAME[name])
                 for name in best["functions"]}
    names = {symbol: _latex_name(name) for name, symbol in terminals.items()}
    out = []
    for gene in best["genes"]:
        text = gene["expression"]
        if len(text) > TYPESET_BUDGET:
            out.append({"actuator": gene["actuator"], "expression": text, "simplified": "",
                        "latex": f"(too long to typeset: {len(text):,} characters)"})
            continue
        closure = controller.parse_expression(text, set(functions), set(terminals))
        try:
            exact = _sympy_of(text, terminals, functions)
            simpler = _simpler(exact, text, closure, terminals)
            latex = sp.latex(exact if simpler is None else simpler, symbol_names=names)
        except RecursionError:  # sympy recurses over its trees: a very deep gene is text only
            simpler, latex = None, "(too deep to typeset)"
        out.append({"actuator": gene["actuator"], "expression": text,
                    "simplified": "" if simpler is None else str(simpler), "latex": latex})
    return out


def _simpler(exact: Any, text: str, closure: Any, terminals: dict[str, Any]) -> Any:
    """sympy's simplification of the exact function if it reads shorter than the exact
    text and agrees with the replayed closure at sampled points (a check on sympy, which
    is sound on the exact forms)."""
    import sympy as sp

    if sp.count_ops(exact) > SIMPLIFY_BUDGET:
        return None
    candidate = sp.simplify(exact)
    if len(str(candidate)) >= len(text):
        return None
    names = list(terminals)
    function = sp.lambdify([terminals[n] for n in names], candidate, "math")
    rng = np.random.default_rng(0)
    for point in [np.zeros(len(names)), *rng.normal(0.0, 2.0, (24, len(names)))]:
        env = dict(zip(names, (float(v) for v in point), strict=True))
        try:
            want, got = closure(env), float(function(*point))
        except (OverflowError, ZeroDivisionError, ValueError, TypeError):
            return None
        if not np.isclose(want, got, rtol=1e-9, atol=1e-12):
            return None
    return candidate


def _latex_name(name: str) -> str:
    """`mid_pos[1]` -> \\mathrm{mid\\_pos}_{1}: a terminal's name as LaTeX, readable."""
    base, _, index = name.partition("[")
    body = "\\mathrm{" + base.replace("_", "\\_") + "}"
    return body + ("_{" + index.rstrip("]") + "}" if index else "")


def _sympy_of(text: str, terminals: dict, functions: dict) -> Any:
    """The expression as sympy, through the controller grammar's one walker."""
    import sympy as sp

    ops = {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b}
    algebra = controller.Algebra(constant=sp.Float, terminal=terminals.__getitem__,
                                 negate=lambda a: -a,
                                 binary=lambda op, a, b: ops[op](a, b),
                                 call=lambda name, args: functions[name](*args))
    return grammar.walk(text, set(functions), set(terminals), algebra)


def _table(rows: list[tuple[str, str]]) -> str:
    body = "".join(f"<tr><th>{html.escape(k)}</th><td>{v}</td></tr>" for k, v in rows)
    return f"<table>{body}</table>"


def _flatten(data: dict[str, Any], prefix: str = "") -> list[tuple[str, str]]:
    rows = []
    for k, v in data.items():
        if isinstance(v, dict):
            rows += _flatten(v, f"{prefix}{k}.")
        else:
            rows.append((f"{prefix}{k}", html.escape(str(v))))
    return rows


def quality_badges(fit: dict[str, Any]) -> str:
    """The motion-quality verdicts as badges (pass / fail / not judged), each with its
    number and a line saying what it means; empty for a run written before emot.quality."""
    from emot.quality import MEANING, describe

    q = fit.get("quality")
    if not q:
        return ""
    items = []
    for name, value in q["values"].items():
        passed = q["passed"].get(name)
        kind = {True: "pass", False: "fail", None: "info"}[passed]
        mark = {True: "✓ ", False: "✗ ", None: ""}[passed]
        text = describe({name: value}, {})
        items.append(f'<li class="badge {kind}" data-measure="{html.escape(name)}">'
                     f"{mark}{html.escape(text)}<small>{html.escape(MEANING[name])}</small></li>")
    head = ("Motion quality: every judged measure passes" if q["all_passed"] else
            "Motion quality: fails " + ", ".join(k for k, v in q["passed"].items() if v is False))
    if fit.get("success") is not None:  # the task's own test (which may also judge quality)
        head += f" · the task's success test: {'passed' if fit['success'] else 'failed'}"
    return (f'<h2 id="quality">{html.escape(head)}</h2>'
            f'<ul class="badges">{"".join(items)}</ul>')


def render(run: Path, fps: float = 30.0) -> str:
    run = Path(run)
    best = controller.read(run / "best.json")
    log = logfile.read(run / "log.jsonl")
    config = _config(run / "config.toml")
    fit = best["fitness"]
    success = fit.get("success")
    verdict = ("" if success is None else
               f'<span class="{"ok" if success else "no"}">'
               f'{"success" if success else "not a success"}</span>')
    metrics = _table([("standardized fitness", f"{logfile.number(fit['standardized']):.5g}"),
                      ("adjusted fitness", f"{fit['adjusted']:.5g}"),
                      ("verdict", verdict or "no success test")]
                     + kept_rows(best)
                     + [(k, f"{v:.5g}") for k, v in fit["measures"].items()]
                     + [("generations", str(len(log))),
                        ("wall time", f"{sum(x['wall_s'] for x in log):.1f} s"),
                        ("simulated duration", f"{best['duration']:g} s at "
                                               f"{best['timestep']:g} s steps")])
    held = set(config.get("fixed") or {})  # written by hand (--fix), not evolved
    rows = "".join(_formula_row(f, f["actuator"] in held) for f in formulas(best))
    task = best.get("task") or Path(str(config.get("task", "run"))).stem
    page = (HERE / "report_template.html").read_text()
    replacements = {
        "@TITLE@": html.escape(f"{task} - {run.name}"),
        "@SUBTITLE@": html.escape(f"seed {config.get('seed')}, population "
                                  f"{config.get('gep', {}).get('population_size')}, "
                                  f"{len(log)} generations"),
        "@QUALITY@": quality_badges(fit),
        "@CHART@": fitness_chart(log),
        "@EVALUATION@": evaluation_view(run),
        "@METRICS@": metrics,
        "@FORMULAS@": f"<table>{rows}</table>{_definitions(best)}",
        "@PARAMETERS@": _table(_flatten(_as_run(config, best))),
        "@DATA@": json.dumps(player_data(run, best, fps), separators=(",", ":")).replace(
            "</", "<\\/"),
        "@THREE@": (HERE / "vendor" / "three.min.js").read_text(),
        "@SCENE@": (HERE / "scene.js").read_text(),
        "@KATEX_CSS@": (HERE / "vendor" / "katex.inline.css").read_text(),
        "@KATEX@": (HERE / "vendor" / "katex.min.js").read_text(),
    }
    for key, value in replacements.items():
        page = page.replace(key, value)
    return page


def evaluation_view(run: Path) -> str:
    """`emot evaluate`'s result, if the run has one: successes and the top view."""
    path = run / "evaluation.json"
    if not path.exists():
        return ""
    from emot.export.topview import top_view

    try:  # numbers only: the view is drawn again from them, no file is embedded
        ev = json.loads(path.read_text())
        ok, judged, held = int(ev["successes"]), int(ev["judged"]), int(ev["held_out"])
        results = [{"target": [float(v) for v in r["target"][:3]],
                    "success": None if r["success"] is None else bool(r["success"])}
                   for r in ev["targets"]]
        trained = np.array(ev["training_targets"], np.float64).reshape(-1, 3)
        start = np.array(ev["start"], np.float64).reshape(3)
        points = np.array([r["target"] for r in results], np.float64)
        if not (np.isfinite(trained).all() and np.isfinite(start).all()
                and np.isfinite(points).all()) or not results:
            raise ValueError
        svg = top_view(results, trained, start)
        failing = Counter(str(k) for r in ev["targets"]
                          if isinstance(r.get("quality_failed"), dict)
                          for k in r["quality_failed"])
        why = ", ".join(f"{k} {n}" for k, n in failing.most_common())
        why = why and (f"<p>Motion quality, how many of the {len(results)} fail each measure: "
                       f"{html.escape(why)}.</p>")
    except (OSError, ValueError, KeyError, TypeError, IndexError, AttributeError):
        raise EmotError(f"{path}: not an evaluation file (emot evaluate writes it)") from None
    return (f"<h2>Other targets (emot evaluate)</h2><p>{ok} of {judged} targets reached "
            f"with success ({held} of them the held-out set, never trained on). Green: "
            f"success, red: not, blue squares: trained on, black: the start.</p>{why}" + svg)


def _definitions(best: dict[str, Any]) -> str:
    """What each function in the formulas computes, exactly (from the controller file)."""
    items = "".join(f"<li><code>{html.escape(name)}</code>: {html.escape(f['definition'])}</li>"
                    for name, f in best["functions"].items())
    return f'<ul class="definitions">{items}</ul>'


def _formula_row(f: dict[str, str], held: bool = False) -> str:
    simpler = (f'<p class="same">the same function, shorter:</p><pre>'
               f'{html.escape(f["simplified"])}</pre>' if f["simplified"] else "")
    typeset = ("" if f["latex"].startswith("(") else
               f'<div class="tex" data-tex="{html.escape(f["latex"], quote=True)}"></div>')
    mark = '<p class="held">held as written (fixed), not evolved</p>' if held else ""
    return (f"<tr><th>{html.escape(f['actuator'])}</th><td>{mark}<pre class=\"exact\">"
            f"{html.escape(f['expression'])}</pre>{simpler}{typeset}<details><summary>LaTeX "
            f"source</summary><pre>{html.escape(f['latex'])}</pre></details></td></tr>")


def _as_run(config: dict[str, Any], best: dict[str, Any]) -> dict[str, Any]:
    """The settings as they ran: a 0 or empty that means "the task's" or "all cores" is
    replaced by what the controller file says was simulated."""
    ran = dict(config)
    for key in ("duration", "frame_every", "control_interval"):
        if not ran.get(key) and key in best:
            ran[key] = f"{best[key]:g} (the task's)"
    if not ran.get("character"):
        ran["character"] = f"the task's ({best.get('model', 'model.xml')} in the run folder)"
    if not ran.get("threads"):
        ran["threads"] = "all cores"
    ran["timestep"] = f"{best['timestep']:g} s"
    if not ran.get("start_from"):
        ran["start_from"] = "a random population"
        ran.pop("start_digest", None)
    return ran


def _config(path: Path) -> dict[str, Any]:
    """The run's resolved settings, shown as they are in its config.toml."""
    try:
        return tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise EmotError(f"{path}: not valid TOML: {exc}") from None


def write(run: Path, path: Path | None = None) -> Path:
    run = Path(run)
    path = Path(path or run / "report.html")
    page = render(run)
    with replacing(path) as tmp:
        tmp.write_text(page)
    return path
