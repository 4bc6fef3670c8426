# The README's Python example (examples/python/cutter_graph.py) runs from a scratch folder and
# writes its cutter graph: a PNG, with the sweep's table printed before it; then the README's snippet.
set -euo pipefail
python="$1"
example="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
"$python" -c "import matplotlib, numpy" 2> /dev/null || { echo "python.example: skipped, no matplotlib or NumPy"; exit 77; }
"$python" "$example" graph.png > out.txt
cat out.txt
grep -Eq '^ +1 +10 ' out.txt || { echo "FAIL: no row for set 1 at 10 m/h" >&2; exit 1; }
grep -Eq '^ +2 +30 ' out.txt || { echo "FAIL: no row for set 2 at 30 m/h" >&2; exit 1; }
[ "$(head -c 8 graph.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || { echo "FAIL: graph.png is no PNG" >&2; exit 1; }
[ "$(stat -c %s graph.png)" -gt 20000 ] || { echo "FAIL: graph.png is nearly empty" >&2; exit 1; }

# The README's own snippet (its ```python block) runs as written, without a display.
if [ -n "${3:-}" ]; then
  sed -n '/^```python$/,/^```$/p' "$3" | sed '1d;$d' > readme.py
  [ -s readme.py ] || { echo "FAIL: no python block in $3" >&2; exit 1; }
  MPLBACKEND=Agg "$python" readme.py | tee readme.txt
  grep -Fxq "$(sed -n 's|.*NumPy columns: \(\[.*\]\)$|\1|p' "$3")" readme.txt || { echo "FAIL: the README snippet printed other WOB than its comment says" >&2; exit 1; }
fi
