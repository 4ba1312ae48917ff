"""The top view of `emot evaluate`: where the targets are and which were reached, as SVG
made from numbers only (the report rebuilds it from evaluation.json, never embeds a file)."""

from __future__ import annotations

import html
from typing import Any

import numpy as np


def top_view(results: list[dict[str, Any]], trained: np.ndarray, start: np.ndarray,
             size: int = 420) -> str:
    """An SVG from above: the start (black), training targets (blue squares), evaluated
    targets (filled circles, green: success, red: not)."""
    pts = np.array([r["target"][:2] for r in results] + [list(p[:2]) for p in trained]
                   + [list(start[:2])])
    reach = float(np.max(np.abs(pts - start[:2]))) * 1.15 + 0.2
    half = size / 2

    def xy(p) -> tuple[float, float]:
        return (half + (p[0] - start[0]) / reach * half, half - (p[1] - start[1]) / reach * half)

    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size}" '
             f'viewBox="0 0 {size} {size}"><rect width="{size}" height="{size}" fill="#f6f7f9"/>']
    for p in trained:
        x, y = xy(p)
        parts.append(f'<rect x="{x - 6:.1f}" y="{y - 6:.1f}" width="12" height="12" '
                     'fill="none" stroke="#2b6cb0" stroke-width="2"><title>trained on</title>'
                     '</rect>')
    for r in results:
        x, y = xy(r["target"])
        colour = {True: "#2f855a", False: "#c53030", None: "#718096"}[r["success"]]
        label = ", ".join(f"{v:.2f}" for v in r["target"][:2])
        parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="5" fill="{colour}"><title>'
                     f'({html.escape(label)}): {"success" if r["success"] else "no"}</title>'
                     '</circle>')
    x, y = xy(start)
    parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="6" fill="#1a202c"><title>start'
                 '</title></circle>')
    parts.append(f'<text x="8" y="{size - 8}" font-size="12" fill="#444">top view; '
                 f'{2 * reach:.1f} m across</text></svg>')
    return "".join(parts)
