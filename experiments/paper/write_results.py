"""Write experiments/paper/RESULTS.md: RESULTS.template.md filled with the tables that
`paper.py report` prints from the cache, a per-seed table of Fig. 7, and the discussion
paragraphs of discussion.json (written by hand once the numbers are in).

Run: .venv/bin/python experiments/paper/write_results.py
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
TABLES = {"fig7": "Fig. 7", "heads": "Figs. 8-9", "population": "Fig. 10", "phase": "Phase",
          "madzia": "Madzia", "budget": "Search budget"}


def report_tables() -> dict[str, str]:
    out = subprocess.run([sys.executable, str(HERE / "paper.py"), "report"],
                         capture_output=True, text=True, check=True).stdout
    sections = {}
    for block in out.split("\n### ")[1:]:
        title, _, body = block.partition("\n\n")
        sections[title.strip()] = body.strip()
    return {k: next(v for t, v in sections.items() if t.startswith(p))
            for k, p in TABLES.items()}


def fig7_runs() -> str:
    rows = []
    for path in sorted((HERE / "results").glob("*.json")):
        s = json.loads(path.read_text())
        c = s["config"]
        if (c["task"], c["head"], c["gep"]["population_size"], c["generations"]) == \
                ("jumper", 10, 100, 50):
            m = s["final"]["measures"]
            rows.append((c["seed"], m["distance"], int(m["head_hits"]), s["final"]["success"],
                         s["final"]["adjusted"]))
    rows.sort()
    cells = [(f"**{d:.3f}**" if ok else f"{d:.3f}") + (f" ({h} head-hit frames)" if h else "")
             for _, d, h, ok, _ in rows]
    return "\n".join([
        "| seed | " + " | ".join(str(r[0]) for r in rows) + " |",
        "|---|" + "---|" * len(rows),
        "| final distance | " + " | ".join(cells) + " |",
        "| adjusted fitness | " + " | ".join(f"{r[4]:.3f}" for r in rows) + " |"])


def main() -> None:
    fill = {**report_tables(), "fig7_runs": fig7_runs(),
            **json.loads((HERE / "discussion.json").read_text())}
    text = (HERE / "RESULTS.template.md").read_text()
    for name, value in fill.items():
        text = text.replace("{" + name + "}", value)
    missing = re.findall(r"\{[a-z_0-9]+\}", text)
    if missing:
        sys.exit(f"RESULTS.template.md: nothing fills {', '.join(missing)}")
    (HERE / "RESULTS.md").write_text(text)


if __name__ == "__main__":
    main()
