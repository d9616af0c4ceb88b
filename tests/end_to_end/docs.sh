# The README and docs/ stay true: every relative link (and #anchor) in README.md and docs/*.md
# resolves, and the README's Table 1 is the table rdh_report writes (table1.md) for the recorded
# 100k runs, which also give the committed report's Table 1 again.
set -uo pipefail
BUILD="$1" SRC="$2"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
failures=0
check() { local what="$1"; shift; if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; failures=$((failures + 1)); fi; }

# Links: [text](target) outside code blocks; a target is a path relative to the file, with an
# optional #anchor that must be one of that file's headings as GitHub writes them.
python3 - "$SRC" > "$WORK/links.out" <<'PY'
import os, re, sys
src = sys.argv[1]
files = [os.path.join(src, "README.md")] + sorted(
    os.path.join(src, "docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md"))
def anchors(path):
    out, code = set(), False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"): code = not code
        m = None if code else re.match(r"^#+ (.*)", line)
        if m:
            a = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
            out.add(a)
    return out
bad = checked = 0
for f in files:
    code = False
    for n, line in enumerate(open(f, encoding="utf-8"), 1):
        if line.startswith("```"): code = not code
        if code: continue
        for target in re.findall(r"\]\(([^)\s]+)\)", re.sub(r"`[^`]*`", "", line)):
            if re.match(r"^[a-z]+:", target): continue  # https:, mailto:
            path, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(f), path)) if path else f
            checked += 1
            rel = os.path.relpath(f, src)
            if not os.path.exists(dest):
                print(f"{rel}:{n}: {target}: no such file"); bad += 1
            elif anchor and (not dest.endswith(".md") or anchor not in anchors(dest)):
                print(f"{rel}:{n}: {target}: no heading #{anchor}"); bad += 1
print(f"checked {checked} links, {bad} broken")
PY
cat "$WORK/links.out"
check "every relative link in README.md and docs/ resolves ($(tail -1 "$WORK/links.out"))" \
  grep -q "^checked [1-9][0-9]* links, 0 broken$" "$WORK/links.out"

"$BUILD/nodes/rdh_report" "$SRC/bench/results/table1_100k/runs" --no-plots --out "$WORK/report" \
  > "$WORK/report.out" 2>&1
check "rdh_report reads the recorded 100k runs" test -s "$WORK/report/table1.md"
check "the README's Table 1 is the report's table1.md ($(wc -l < "$WORK/report/table1.md") lines)" \
  python3 -c 'import sys; sys.exit(open(sys.argv[2]).read() not in open(sys.argv[1]).read())' \
  "$SRC/README.md" "$WORK/report/table1.md"
# The committed report's Table 1 section (its first table) comes out the same from its runs.
first_table() { sed -n '/^| task |/,/^$/p' "$1" | sed '/^$/q'; }
check "the committed report's Table 1 is what its runs give" \
  test "$(first_table "$SRC/bench/results/table1_100k/report.md")" = "$(first_table "$WORK/report/report.md")"
exit $((failures > 0))
