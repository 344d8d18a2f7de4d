#!/usr/bin/env bash
# Builds MuJoCo's own C++ viewer, `simulate`, from the mujoco-core source distribution on PyPI
# against the project venv's MuJoCo wheel (its libmujoco and headers), so simulate runs the same
# engine as everything else here. Debian packages only: libglfw3-dev and liblodepng-dev.
#   bash scripts/build-simulate.sh    ->  build-simulate/simulate, build-simulate/mujoco_plugin/
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PY="${GLIDER_PYTHON:-$ROOT/.venv/bin/python}"
OUT="${SIMULATE_BUILD_DIR:-$ROOT/build-simulate}"
CACHE="${SIMULATE_CACHE_DIR:-$OUT/cache}"
PLUGIN="${GLIDER_PLUGIN:-$ROOT/build/lib/libglider_plugin.so}"

missing=()
for pkg in libglfw3-dev liblodepng-dev; do
  dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then apt-get install -y "${missing[@]}"; else sudo apt-get install -y "${missing[@]}"; fi
fi

# the wheel's version decides the source's: simulate must match the engine it links
VERSION="$("$PY" -c 'import mujoco; print(mujoco.__version__)')"
PKGDIR="$("$PY" -c 'import mujoco, os; print(os.path.dirname(mujoco.__file__))')"
LIB="$(ls "$PKGDIR"/libmujoco.so.* | head -1)"

mkdir -p "$CACHE" "$OUT/mujoco_plugin"
SDIST="$CACHE/mujoco_core-$VERSION.tar.gz"
# SIMULATE_SDIST: an already downloaded source distribution of that version
if [[ ! -f "$SDIST" && -n "${SIMULATE_SDIST:-}" ]]; then cp "$SIMULATE_SDIST" "$SDIST"; fi
if [[ ! -f "$SDIST" ]]; then
  "$PY" -m pip download --no-deps --no-binary :all: -d "$CACHE" \
    "mujoco-core==$VERSION" >/dev/null
fi
SRC="$CACHE/mujoco_core-$VERSION/mujoco/simulate"
[[ -d "$SRC" ]] || tar -xzf "$SDIST" -C "$CACHE" "mujoco_core-$VERSION/mujoco/simulate"

# the sources are few: compile them directly instead of through their CMake, which fetches
# GLFW, lodepng and MuJoCo itself from the internet
objs=()
for f in glfw_adapter glfw_dispatch platform_ui_adapter simulate main; do
  obj="$OUT/obj/$f.o"
  mkdir -p "$OUT/obj"
  if [[ ! -f "$obj" || "$SRC/$f.cc" -nt "$obj" ]]; then
    g++ -std=c++20 -O2 -c "$SRC/$f.cc" -o "$obj" -I"$SRC" -I"$PKGDIR/include" \
      $(pkg-config --cflags glfw3)
  fi
  objs+=("$obj")
done
g++ -o "$OUT/simulate" "${objs[@]}" "$LIB" -Wl,-rpath,"$(dirname "$LIB")" \
  $(pkg-config --libs glfw3) -llodepng -lpthread -ldl

# simulate loads every library in mujoco_plugin/ next to its executable
if [[ -f "$PLUGIN" ]]; then ln -sf "$PLUGIN" "$OUT/mujoco_plugin/libglider_plugin.so"; fi
echo "$OUT/simulate (MuJoCo $VERSION); plugin folder $OUT/mujoco_plugin"
