"""`emot gep express` and `emot regress`: the engine on its own."""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import time
from pathlib import Path

import numpy as np

from emot.errors import EmotError
from emot.gep import formula, grammar, reference
from emot.gep.algorithm import Engine, GepConfig
from emot.gep.encode import encode
from emot.gep.genome import GenomeSpec
from emot.gep.notation import infer_genes, parse_written, spec_for_written, to_written
from emot.gep.primitives import BY_CHAR, BY_NAME, lookup
from emot.gep.regression import RegressionProblem, run_regressions


def add_parsers(sub: argparse._SubParsersAction) -> None:
    gep = sub.add_parser("gep", help="work with GEP chromosomes")
    gep_sub = gep.add_subparsers(dest="gep_command", required=True, metavar="COMMAND")
    letters = ", ".join(f"{c} {p.name}" for c, p in BY_CHAR.items())
    ex = gep_sub.add_parser("express", help="decode a written chromosome",
                            epilog=f"functions: {letters}; terminals: lowercase letters")
    ex.add_argument("chromosome", help="one character per symbol, e.g. 'Q*+-abcd'")
    ex.add_argument("--head", type=int, help="head length (omit for one bare K-expression)")
    ex.add_argument("--genes", type=int, help="number of genes (default: from the length)")
    ex.add_argument("--link", help="linking function of the genes, e.g. + or *")
    ex.add_argument("--at", help="evaluate at values, e.g. a=1.5,b=2")
    ex.add_argument("--json", action="store_true", help="print JSON")
    ex.set_defaults(handler=express)
    en = gep_sub.add_parser("encode", help="write a formula as a K-expression (express's "
                            "inverse)", epilog=f"functions: {letters}; terminals: lowercase "
                            "letters; a division is div(x, y)")
    en.add_argument("formula", help="e.g. 'sqrt((a + b) * (c - d))'")
    en.add_argument("--head", type=int, help="head length: the whole gene, its tail filled "
                    "(default: the ORF alone, in the shortest head that holds it)")
    en.add_argument("--json", action="store_true", help="print JSON")
    en.set_defaults(handler=encode_command)
    _add_regress(sub)


def _parse_at(text: str | None) -> dict[str, float] | None:
    if text is None:
        return None
    values = {}
    for item in text.split(","):
        name, sep, value = item.partition("=")
        try:
            values[name.strip()] = float(value)
        except ValueError:
            sep = ""
        if not sep or not name.strip():
            raise EmotError(f"--at wants NAME=VALUE pairs separated by commas, not {item!r}")
    return values


def _inputs(spec: GenomeSpec, at: dict[str, float]) -> list[float]:
    missing = [t for t in spec.terminals if t not in at]
    if missing:
        raise EmotError(f"--at gives no value for {', '.join(missing)}")
    return [at[t] for t in spec.terminals]


def express(args: argparse.Namespace) -> int:
    text = args.chromosome
    at = _parse_at(args.at)
    if args.head is None:
        if args.genes not in (None, 1):
            raise EmotError("--genes needs --head; a bare K-expression is one gene")
        spec = spec_for_written([text], None)
        genes = parse_written(text, spec, bare=True)
    else:
        if args.head < 1:
            raise EmotError(f"--head must be at least 1, not {args.head}")
        probe = spec_for_written([text], args.head)
        n = args.genes or infer_genes(text, args.head, probe.max_arity)
        spec = spec_for_written([text], args.head, n)
        genes = parse_written(text, spec)
    report = _express_report(spec, genes, at, args.link)
    if args.json:
        print(json.dumps(report))
    else:
        _print_report(report)
    return 0


def encode_command(args: argparse.Namespace) -> int:
    """A formula as a written chromosome: its functions and one-letter terminals, level
    order (emot.gep.encode); with --head, the whole gene."""
    text = args.formula
    if args.head is not None and args.head < 1:
        raise EmotError(f"--head must be at least 1, not {args.head}")
    try:
        program = grammar.postfix(text)
    except SyntaxError as exc:
        raise EmotError(f"formula {text[:80]!r} is not valid: {exc.msg}") from None
    if any(ins[0] == "number" for ins in program):
        raise EmotError("a written chromosome has no numbers: write constants as terminals")
    terminals = sorted({ins[1] for ins in program if ins[0] == "name"})
    bad = [t for t in terminals if not ("a" <= t <= "z" and len(t) == 1)]
    if bad:
        raise EmotError(f"terminals of a written chromosome are single lowercase letters, "
                        f"not {bad[0][:20]!r}")
    used = {ins[1] for ins in program if ins[0] == "call"} | {"neg" for ins in program
                                                                 if ins[0] == "neg"}
    used |= {{"+": "add", "-": "sub", "*": "mul"}[ins[1]] for ins in program
             if ins[0] == "binary"}
    unknown = sorted(u for u in used if u not in BY_NAME or BY_NAME[u].char is None)
    if unknown:
        raise EmotError(f"{unknown[0][:20]}() has no one-letter symbol; written chromosomes "
                        f"use {', '.join(p.name for p in BY_CHAR.values())}")
    functions = tuple(sorted(used or {"add"}, key=lambda f: BY_NAME[f].opcode))
    longest = GenomeSpec(functions, tuple(terminals), head=max(1, len(program)))
    symbols = encode(longest, text)[0]
    orf = len(program)  # one symbol per node, in level order
    shortest = 1 + max((k for k in range(orf) if symbols[k] < longest.n_functions), default=0)
    spec = GenomeSpec(functions, tuple(terminals), head=args.head or shortest)
    symbols = encode(spec, text)[0]
    written = to_written(spec, symbols)
    out = {"orf": written[:orf], "head": spec.head, "tail": spec.tail,
           "gene": written if args.head else None, "expression":
           formula.gene_text(spec, symbols)}
    if args.json:
        print(json.dumps(out))
    else:
        print(f"ORF {out['orf']} (head {spec.head}, tail {spec.tail})")
        if args.head:
            print(f"gene {written}")
        print(f"  expression: {out['expression']}")
    return 0


def _express_report(spec: GenomeSpec, genes: np.ndarray, at: dict[str, float] | None,
                    link_name: str | None) -> dict:
    chars = [p.char for p in spec.primitives] + list(spec.terminals)
    out_genes, texts, exprs, values = [], [], [], []
    for gene in genes:
        orf = "".join(chars[s] for s in formula.orf_symbols(spec, gene))
        texts.append(formula.gene_text_precedence(spec, gene))
        exprs.append(formula.gene_sympy(spec, gene))
        entry = {"orf": orf, "expression": texts[-1][0],
                 "simplified": str(formula.simplify(exprs[-1]))}
        if at is not None:
            values.append(reference.evaluate_gene(spec, list(gene), _inputs(spec, at)))
            entry["value"] = values[-1]
        out_genes.append(entry)
    report: dict = {"genes": out_genes}
    if link_name is not None:
        prim = lookup(link_name)
        if prim.arity != 2:
            raise EmotError(f"--link must be a two-argument function, not {link_name!r}")
        linked: dict = {"expression": formula.link_text(texts, prim.name),
                        "simplified": str(formula.simplify(formula.link_sympy(exprs, prim.name)))}
        if at is not None:
            acc = values[0]
            for v in values[1:]:
                acc = prim.scalar(acc, v)
            linked["value"] = acc
        report["linked"] = linked
    return report


def _print_report(report: dict) -> None:
    for k, gene in enumerate(report["genes"]):
        print(f"gene {k}: ORF {gene['orf']}")
        print(f"  expression: {gene['expression']}")
        print(f"  simplified: {gene['simplified']}")
        if "value" in gene:
            print(f"  value:      {gene['value']!r}")
    if "linked" in report:
        print(f"linked: {report['linked']['expression']}")
        print(f"  simplified: {report['linked']['simplified']}")
        if "value" in report["linked"]:
            print(f"  value:      {report['linked']['value']!r}")


def _rate(text: str) -> float:
    value = float(text)
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"{text} is not a rate in [0, 1]")
    return value


def _int_list(text: str) -> tuple[int, ...]:
    try:
        values = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a list like 1,2,3") from None
    if min(values) < 1:
        raise argparse.ArgumentTypeError("transposition lengths must be positive")
    return values


def _range(text: str) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a range like -1,1") from None
    return lo, hi


def _add_regress(sub: argparse._SubParsersAction) -> None:
    rg = sub.add_parser("regress", help="symbolic regression on a CSV file (Ferreira's "
                        "fitness; defaults: her SR settings of 2001, Table 2)")
    rg.add_argument("data", type=Path, help="CSV with a header row")
    rg.add_argument("--target", required=True, help="the column to predict")
    rg.add_argument("--population", type=int, default=30)
    rg.add_argument("--generations", type=int, default=50)
    rg.add_argument("--head", type=int, default=6)
    rg.add_argument("--genes", type=int, default=3)
    rg.add_argument("--link", default="+")
    rg.add_argument("--functions", default="+,-,*,/")
    rg.add_argument("--mutation", type=_rate, default=0.051)
    rg.add_argument("--is-transposition", type=_rate, default=0.1)
    rg.add_argument("--ris-transposition", type=_rate, default=0.1)
    rg.add_argument("--transposition-lengths", type=_int_list, default=(1, 2, 3))
    rg.add_argument("--gene-transposition", type=_rate, default=0.1)
    rg.add_argument("--one-point", type=_rate, default=0.2)
    rg.add_argument("--two-point", type=_rate, default=0.5)
    rg.add_argument("--gene-recombination", type=_rate, default=0.1)
    rg.add_argument("--selection", choices=("roulette", "tournament"), default="roulette")
    rg.add_argument("--tournament-size", type=int, default=6)
    rg.add_argument("--fitness", choices=("absolute", "relative"), default="absolute")
    rg.add_argument("--selection-range", type=float, default=100.0)
    rg.add_argument("--precision", type=float, default=0.01)
    rg.add_argument("--constants", type=int, default=0,
                    help="random numerical constants per gene (GEP-RNC); 0: none")
    rg.add_argument("--constant-range", type=_range, default=(-6.0, 6.0))
    rg.add_argument("--integer-constants", action="store_true")
    rg.add_argument("--constant-mutation", type=_rate, default=0.01)
    rg.add_argument("--dc-mutation", type=_rate, default=None,
                    help="default: the mutation rate")
    rg.add_argument("--runs", type=int, default=1)
    rg.add_argument("--all-generations", action="store_true",
                    help="run every generation (default: a run stops at its first perfect "
                         "solution, as Ferreira counts successes)")
    rg.add_argument("--seed", type=int, default=0)
    rg.add_argument("--threads", type=int, default=None,
                    help="runs evolved at once (default: all cores); the results are the "
                         "same at any count")
    rg.add_argument("--json", action="store_true")
    rg.set_defaults(handler=regress)


def read_cases(path: Path, target: str) -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    """Terminal names, cases `[N, C]` and targets `[N]` from a CSV with a header."""
    with path.open(newline="", encoding="utf-8-sig") as fh:  # -sig: a BOM is not a name
        rows = list(csv.reader(fh))
    if len(rows) < 2:
        raise EmotError(f"{path}: needs a header row and at least one data row")
    header = [h.strip() for h in rows[0]]
    if target not in header:
        raise EmotError(f"{path}: no column {target!r}; columns are {', '.join(header)}")
    try:
        data = np.array([[float(v) for v in row] for row in rows[1:] if row], dtype=np.float64)
    except ValueError as exc:
        raise EmotError(f"{path}: a value is not a number ({exc})") from None
    if data.ndim != 2 or data.shape[1] != len(header):
        raise EmotError(f"{path}: every row must have {len(header)} values")
    if not np.isfinite(data).all():
        row = int(np.flatnonzero(~np.isfinite(data).all(axis=1))[0]) + 2
        raise EmotError(f"{path}, line {row}: a value is not finite (nan or inf)")
    k = header.index(target)
    names = tuple(h for i, h in enumerate(header) if i != k)
    if not names:
        raise EmotError(f"{path}: besides {target!r} there is no column to use as a terminal")
    return names, np.delete(data, k, axis=1), data[:, k]


def regress(args: argparse.Namespace) -> int:
    names, cases, target = read_cases(args.data, args.target)
    if args.runs < 1 or args.generations < 0:
        raise EmotError("--runs must be at least 1 and --generations at least 0")
    if args.threads is not None and args.threads < 1:
        raise EmotError(f"--threads must be at least 1, got {args.threads}")
    spec = GenomeSpec(tuple(f.strip() for f in args.functions.split(",")), names,
                      head=args.head, n_genes=args.genes, n_constants=args.constants,
                      constant_range=args.constant_range,
                      integer_constants=args.integer_constants)
    config = GepConfig(
        population_size=args.population, selection=args.selection,
        tournament_size=args.tournament_size, mutation=args.mutation,
        is_transposition=args.is_transposition, ris_transposition=args.ris_transposition,
        transposition_lengths=args.transposition_lengths,
        gene_transposition=args.gene_transposition, one_point=args.one_point,
        two_point=args.two_point, gene_recombination=args.gene_recombination,
        dc_mutation=args.mutation if args.dc_mutation is None else args.dc_mutation,
        constant_mutation=args.constant_mutation)
    problem = RegressionProblem(cases, target, args.selection_range, args.precision,
                                args.fitness == "relative", lookup(args.link).name)
    result = regression_runs(Engine(spec, config), problem, args.generations, args.runs,
                             args.seed, not args.all_generations, args.threads)
    if args.json:
        print(json.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key}: {value}")
    return 0


def regression_runs(engine: Engine, problem: RegressionProblem, generations: int, runs: int,
                    seed: int, stop_on_success: bool = True, threads: int | None = None
                    ) -> dict:
    """R independent runs (seeds spawned from `seed`) and their summary."""
    seeds = np.random.SeedSequence(seed).spawn(runs)
    start = time.perf_counter()
    results = run_regressions(seeds, engine, problem, generations, stop_on_success, threads)
    elapsed = time.perf_counter() - start
    wins = [r.success_generation for r in results if r.success_generation is not None]
    best = max(results, key=lambda r: r.best_fitness)
    spec = engine.spec
    texts = [formula.gene_text_precedence(spec, best.best.genes[0, g], best.best.dc[0, g],
                                         best.best.constants[0, g])
             for g in range(spec.n_genes)]
    return {
        "runs": runs,
        "successes": len(wins),
        "success_rate": len(wins) / runs,
        "median_success_generation": statistics.median(wins) if wins else None,
        "best_expression": formula.link_text(texts, problem.link),
        "best_fitness": best.best_fitness,
        "max_fitness": problem.max_fitness,
        "evaluations": sum(r.evaluations for r in results),
        "evaluations_per_second": sum(r.evaluations for r in results) / elapsed,
    }


__all__ = ["add_parsers", "encode_command", "express", "regress"]
