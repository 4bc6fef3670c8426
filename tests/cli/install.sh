# `cmake --install` of this build into a scratch prefix, then a project of its own
# (tests/package/consumer) configured against that prefix alone with find_package(bitsim),
# built and run: it simulates a few steps through the library. The installed binary runs too.
source "$(dirname "$0")/lib.bash"

build_dir="$(cd "$(dirname "$BITSIM")/.." && pwd)"
prefix="$WORK/prefix"
cmake --install "$build_dir" --prefix "$prefix" > "$WORK/install.log"
for f in bin/bitsim include/bitsim/core/run/simulation.hpp include/bitsim/engines/engine_factory.hpp \
         lib/cmake/bitsim/bitsimConfig.cmake lib/cmake/bitsim/bitsimConfigVersion.cmake \
         share/bitsim/examples/helix.json; do
  [ -e "$prefix/$f" ] || fail "cmake --install left no $f"
done
ls "$prefix"/lib/libbitsim_core.a "$prefix"/lib/libbitsim_voxel.a "$prefix"/lib/libbitsim_brep.a \
   "$prefix"/lib/libbitsim_engines.a > /dev/null || fail "a library is not installed"
# No header of the prefix may include one that is not installed (or OpenVDB's or CGAL's).
for header in $(cd "$prefix/include/bitsim" && find . -name '*.hpp'); do
  for included in $(sed -n 's/^#include "\(.*\)"$/\1/p' "$prefix/include/bitsim/$header"); do
    [ -e "$prefix/include/bitsim/$included" ] || fail "installed $header includes $included, not installed"
  done
done
! grep -rlE '#include <(openvdb|CGAL)/' "$prefix/include/bitsim" || fail "an installed header includes OpenVDB or CGAL"

cmake -S "$SOURCE_DIR/tests/package/consumer" -B "$WORK/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > "$WORK/configure.log" 2>&1 || { cat "$WORK/configure.log" >&2; fail "the consumer does not configure"; }
cmake --build "$WORK/consumer" -j 2 > "$WORK/build.log" 2>&1 || { tail -30 "$WORK/build.log" >&2; fail "the consumer does not build"; }
grep -q "$SOURCE_DIR/core" "$WORK/consumer/CMakeFiles/consumer.dir/flags.make" && fail "the consumer compiles against the source tree"
line="$("$WORK/consumer/consumer")"
[[ "$line" =~ ^steps\ ([0-9]+)\ removed_mm3\ ([0-9.e+-]+)\ mean_wob_n\ ([0-9.e+-]+)$ ]] || fail "consumer printed '$line'"
# The same case through the command line: the library gives its numbers.
"$prefix/bin/bitsim" simulate --quiet --set bit.template=single-cutter --set voxel.size=0.5 \
  --set run.warmup_revolutions=0 --set run.revolutions=0.05 --out "$WORK/cli"
/usr/bin/python3 - "$WORK/cli/summary.json" "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}" "${BASH_REMATCH[3]}" <<'PY' || fail "consumer: $line"
import json, sys
summary = json.load(open(sys.argv[1]))
steps, removed, wob = int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
cli_removed, cli_wob = summary["removed_volume_mm3"], summary["loads"]["wob_N"]["mean"]
assert removed > 0, removed
assert abs(removed - cli_removed) <= 1e-9 * abs(cli_removed), (removed, cli_removed)
assert abs(wob - cli_wob) <= 1e-9 * abs(cli_wob), (wob, cli_wob)
PY

"$prefix/bin/bitsim" config "$prefix/share/bitsim/examples/helix.json" > /dev/null || fail "the installed bitsim does not run"
echo "install: consumer ran ($line)"

# The Python module, where the build has one: installed where Debian's Python looks under the
# prefix, it imports from there alone and gives the command line's numbers.
if grep -q '^BITSIM_PYTHON:BOOL=ON$' "$build_dir/CMakeCache.txt"; then
  python="$(sed -n 's/^BITSIM_PYTHON_INTERPRETER:INTERNAL=//p' "$build_dir/CMakeCache.txt")"
  site="$prefix/lib/python3/dist-packages"
  ls "$site"/bitsim.*.so > /dev/null || fail "cmake --install left no Python module in $site"
  (cd "$WORK" && PYTHONPATH="$site" "$python" - "$WORK/cli/summary.json" "$site" <<'PY') || fail "the installed Python module"
import json, sys
import bitsim
assert bitsim.__file__.startswith(sys.argv[2]), bitsim.__file__
result = bitsim.simulate(overrides=["bit.template=single-cutter", "voxel.size=0.5", "run.warmup_revolutions=0",
                                    "run.revolutions=0.05"])
cli = json.load(open(sys.argv[1]))
assert result.summary["removed_volume_mm3"] == cli["removed_volume_mm3"], (result.summary, cli)
assert result.summary["loads"] == cli["loads"]
print("install: the Python module ran from", bitsim.__file__)
PY
fi
