#!/usr/bin/env bash
# Builds haff's documentation site as HTML with Sphinx and MyST (Debian's python3-sphinx and
# python3-myst-parser): the guides of docs/, README.md, the studies of paper/ and the quickstart
# notebook as a gallery, and the Python API from the built module's docstrings.
# Usage: scripts/docs.sh BUILD_DIR OUT_DIR [--strict]
#   --strict  warnings are errors (the test of tests/docs/ builds it so).
# The pages are staged in OUT_DIR/src with the repository's relative paths (their links between
# each other work as on disk) and the HTML is written to OUT_DIR/html.
set -euo pipefail
build=$(realpath "$1")
out=$(realpath -m "$2")
strict=()
[[ "${3:-}" == "--strict" ]] && strict=(-W --keep-going)
root=$(cd "$(dirname "$0")/.." && pwd)
python=/usr/bin/python3
[[ -f "$build/python/haff/__init__.py" ]] || { echo "docs: no Python module in $build/python (build it first)" >&2; exit 1; }

src="$out/src"
rm -rf "$src"
mkdir -p "$src/docs" "$src/paper" "$src/gallery"
cp "$root"/docs/site/conf.py "$root"/docs/site/index.md "$root"/docs/site/api.md "$src/"
cp "$root"/README.md "$src/"
cp "$root"/docs/*.md "$src/docs/"
cp "$root"/paper/README.md "$root"/paper/dt_study.md "$root"/paper/errata.md "$root"/paper/protocol.toml "$src/paper/"
mkdir -p "$src/paper/cluster"
cp "$root"/paper/cluster/haff_array.sbatch "$src/paper/cluster/"
cp -r "$root"/paper/figures "$src/paper/"
# The notebook as a page (its Markdown and code cells; it is executed by the python tests).
"$python" -m nbconvert --to markdown --log-level=ERROR --output-dir "$src/gallery" \
  "$root"/paper/notebooks/quickstart.ipynb

version=$(sed -n 's/^project(haff VERSION \([0-9.]*\).*/\1/p' "$root/CMakeLists.txt")
HAFF_VERSION="$version" HAFF_PYTHONPATH="$build/python" PYTHONDONTWRITEBYTECODE=1 \
  "$python" -m sphinx -b html -q "${strict[@]}" -d "$out/doctrees" "$src" "$out/html"
echo "docs: $out/html/index.html"
