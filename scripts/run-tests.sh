#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh) and runs every test: ctest, then pytest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
if [ -d python/tests ]; then
  xvfb-run -a -s "-screen 0 1280x1024x24" .venv/bin/python -m pytest -q python/tests
fi
bash scripts/run-fuzz.sh  # the fuzz stage: each libFuzzer target briefly on its seed corpus (fuzz/README.md)
bash scripts/run-sanitizers.sh  # ASan + UBSan + LSan build in build-asan/: ctest and a runner/viewer smoke set
