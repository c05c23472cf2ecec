#!/usr/bin/env bash
# Renders a validation report in Debian's chromium, headless, and checks that the page loaded with
# every figure decoded: a screenshot (a PNG with real content) and the DOM after load, in which
# the report's own script records how many of its images decoded.
# Usage: check_report_in_browser.sh REPORT_DIR WORKDIR
# REPORT_DIR is a report written by `haff validate` with PNG figures (ctest passes the quick
# tier's, build/validation-quick). Exit 77 (ctest: skipped) only when chromium is not installed.
set -euo pipefail
report=$1 work=$2
chromium=${CHROMIUM:-/usr/bin/chromium}
if [[ ! -x "$chromium" ]]; then
  echo "SKIP: $chromium is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
if [[ ! -f "$report/report.html" ]]; then
  echo "no report $report/report.html: the quick tier (ctest validation.quick) did not write one" >&2
  exit 1
fi
rm -rf "$work"
mkdir -p "$work"
page="file://$(cd "$report" && pwd)/report.html"
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --disable-extensions --hide-scrollbars
       --user-data-dir="$work/profile" --virtual-time-budget=15000 --window-size=1280,2400)
timeout 180 "$chromium" "${flags[@]}" --screenshot="$work/screenshot.png" "$page" > "$work/chromium-screenshot.log" 2>&1 || {
  echo "chromium --screenshot failed:" >&2; cat "$work/chromium-screenshot.log" >&2; exit 1; }
timeout 180 "$chromium" "${flags[@]}" --dump-dom "$page" > "$work/dom.html" 2> "$work/chromium-dom.log" || {
  echo "chromium --dump-dom failed:" >&2; cat "$work/chromium-dom.log" >&2; exit 1; }
/usr/bin/python3 - "$work" "$report" <<'PY'
import pathlib, re, sys
work = pathlib.Path(sys.argv[1])
report = pathlib.Path(sys.argv[2])
dom = (work / "dom.html").read_text()
m_total = re.search(r'data-images-total="(\d+)"', dom)
m_decoded = re.search(r'data-images-decoded="(\d+)"', dom)
pngs = len(list((report / "figures").glob("*.png")))
if not (m_total and m_decoded):
    sys.exit("the page's load handler did not run: no data-images-* attributes in the DOM")
total, decoded = int(m_total.group(1)), int(m_decoded.group(1))
print(f"{decoded} of {total} images decoded; {pngs} figures drawn")
if total == 0 or decoded != total or total != pngs:
    sys.exit("not every figure of the report decoded in the browser")
if "haff validation report" not in dom:
    sys.exit("the report's heading is missing from the DOM")
shot = work / "screenshot.png"
data = shot.read_bytes()
if not data.startswith(b"\x89PNG\r\n\x1a\n"):
    sys.exit("the screenshot is not a PNG")
import matplotlib.image as mpimg
img = mpimg.imread(str(shot))
colours = len({tuple(p) for p in img.reshape(-1, img.shape[-1])[::97].tolist()})
print(f"screenshot {img.shape[1]}x{img.shape[0]}, {colours} distinct colours in a sample")
if colours < 20:
    sys.exit("the screenshot is (nearly) blank")
PY
