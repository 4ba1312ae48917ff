#!/usr/bin/env bash
# Refresh the vendored KaTeX from npm: bash scripts/vendor_katex.sh 0.16.11
# The report inlines katex.min.js and a stylesheet whose fonts are data: URIs (woff2 only),
# so formulas typeset offline from file:// without a single request.
set -euo pipefail
cd "$(dirname "$0")/.."
version=${1:-0.16.11}
tmp=$(mktemp -d)
(cd "$tmp" && npm pack "katex@$version" >/dev/null 2>&1 && tar xzf "katex-$version.tgz")
cp "$tmp/package/dist/katex.min.js" src/emot/export/vendor/katex.min.js
cp "$tmp/package/LICENSE" src/emot/export/vendor/katex.LICENSE
python3 - "$tmp/package/dist" src/emot/export/vendor/katex.inline.css <<'PY'
import base64, re, sys
from pathlib import Path
dist, out = Path(sys.argv[1]), Path(sys.argv[2])
css = (dist / "katex.min.css").read_text()
def font(match):
    urls = re.findall(r"url\((fonts/[^)]+\.woff2)\)", match.group(0))
    data = base64.b64encode((dist / urls[0]).read_bytes()).decode()
    return re.sub(r"src:[^;}]+", f"src:url(data:font/woff2;base64,{data}) format(\"woff2\")",
                  match.group(0))
out.write_text(re.sub(r"@font-face\{[^}]+\}", font, css))
PY
rm -rf "$tmp"
echo "vendored katex@$version"
