#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh) and runs every test: ctest, then pytest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
bash scripts/build-simulate.sh >/dev/null  # MuJoCo's C++ simulate, for python/tests/test_simulate.py
ctest --test-dir build --output-on-failure -j"$(nproc)"
if [ -d python/tests ]; then
  xvfb-run -a -s "-screen 0 1280x1024x24" .venv/bin/python -m pytest -q python/tests
fi
# every other MuJoCo the README says is supported: the C++ suite in a venv and build of its own
for version in 3.12.0; do
  bash scripts/test-mujoco-version.sh "$version"
done
bash scripts/run-fuzz.sh  # the fuzz stage: each libFuzzer target briefly on its seed corpus (fuzz/README.md)
bash scripts/run-sanitizers.sh  # ASan + UBSan + LSan build in build-asan/: ctest and a runner/viewer smoke set
