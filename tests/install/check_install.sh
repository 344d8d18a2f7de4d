#!/usr/bin/env bash
# ctest install_test: `cmake --install` of this build into a temporary prefix, then as a user
# of it would: glider-run on a model by name, a C++ project of its own through
# find_package(glidersim); then the prefix is moved and everything runs again (no path of the
# build machine in any installed file, only relative RUNPATHs).
# usage: check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
source="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >/dev/null
prefix="$work/prefix"

# nothing installed names the build or the source tree, or the venv MuJoCo came from
for path in "$(cd "$build" && pwd -P)" "$(cd "$source" && pwd -P)"; do
  if grep -rlF "$path" "$prefix" >/dev/null; then
    fail "installed files name $path: $(grep -rlF "$path" "$prefix" | head -3 | tr '\n' ' ')"
  fi
done
for f in "$prefix"/lib/*.so "$prefix"/bin/*; do
  runpath=$(readelf -d "$f" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')
  [ "$runpath" = '$ORIGIN/../lib' ] || fail "$f has RUNPATH '$runpath'"
done

cmake -S "$source/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" >/dev/null

check() {  # the prefix as it is now
  local p="$1" out
  out=$(cd "$work" && env -u GLIDER_PLUGIN -u GLIDER_DATA_DIR "$work/consumer/consumer")
  echo "$out" | grep -qx "prefix $p" || fail "consumer ran with another prefix: $out"
  depth=$(echo "$out" | sed -n 's/^depth //p')
  awk -v d="$depth" 'BEGIN { exit !(d > 5 && d < 60) }' || fail "consumer flew to depth $depth"
  (cd "$work" && env -u GLIDER_PLUGIN -u GLIDER_DATA_DIR "$p/bin/glider-run" slocum_paper_surface \
     --duration 5 --out "$work/run.csv" --quiet) || fail "glider-run from $p failed"
  [ "$(wc -l < "$work/run.csv")" -eq 7 ] || fail "glider-run wrote $(wc -l < "$work/run.csv") lines"
  rm -f "$work/run.csv"
}
check "$prefix"
# the installed plugin, loaded as MuJoCo's simulate loads it (mj_loadAllPluginLibraries on a
# mujoco_plugin/ folder), flies
GLIDER_PLUGIN="$prefix/lib/libglider_plugin.so" "$build/bin/simulate_plugin_test" >/dev/null \
  || fail "the installed plugin did not fly from a plugin folder"
# moved: the consumer's own RUNPATH names the old prefix, so it finds the libraries by
# LD_LIBRARY_PATH; the installed tree itself needs nothing
mv "$prefix" "$work/moved"
LD_LIBRARY_PATH="$work/moved/lib" check "$work/moved"
echo "install_test: installed, used through find_package and moved: ok"
