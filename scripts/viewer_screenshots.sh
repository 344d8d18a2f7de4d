#!/usr/bin/env bash
# Regenerates the viewer screenshots in docs/ (README shows them): the paper's cycle in all four
# views and in each one alone, the top view zoomed out over the map, a dive in the water, a
# landing on the seabed, the automatic mode, and the emulated Falcon on the seabed. Needs a
# display; under a bare shell: xvfb-run -a bash scripts/viewer_screenshots.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
viewer=build/bin/glider-viewer
model=models/slocum_paper/slocum_paper.xml
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
common=(--schedule missions/paper_cycle.csv --frames 90 --steps-per-frame 400)
"$viewer" "$model" "${common[@]}" --screenshot "$tmp/viewer_all_views.png"
for v in iso top xz xy; do
  "$viewer" "$model" "${common[@]}" --view "$v" --screenshot "$tmp/viewer_$v.png"
done
# the top view zoomed out to the Gulf (60 wheel notches over the view)
echo "1 scroll 600 400 -60" > "$tmp/zoom.script"
"$viewer" "$model" --frames 3 --view top --script "$tmp/zoom.script" \
  --screenshot "$tmp/viewer_map.png"
# the ocean on screen: a dive in the water (the surface scene), a landing on the seabed
"$viewer" models/scenes/slocum_paper_surface.xml "${common[@]}" \
  --screenshot "$tmp/viewer_dive_water.png"
"$viewer" models/scenes/slocum_paper_seafloor_flat.xml --schedule missions/paper_cycle.csv \
  --depth0 20 --frames 60 --steps-per-frame 400 --screenshot "$tmp/viewer_seabed_landing.png"
# the automatic mode: a mission flown in a cross current, its route, believed track, fixes and
# estimated currents on the map (key 2: the top view alone; F: zoomed out to the whole route)
printf '2 key 2\n3 key F\n' > "$tmp/auto.script"
"$viewer" models/scenes/slocum_calibrated_surface.xml --mission missions/cross_current_legs.toml \
  --current 0.15,0,90 --dt 0.25 --frames 303 --steps-per-frame 300 --script "$tmp/auto.script" \
  --screenshot "$tmp/viewer_automatic_mode.png"
# palette PNGs keep docs/ small
.venv/bin/python - "$tmp" docs <<'PY'
import sys, pathlib
from PIL import Image
src, dst = map(pathlib.Path, sys.argv[1:])
for p in sorted(src.glob("viewer_*.png")):
    Image.open(p).convert("RGB").quantize(colors=128).save(dst / p.name, optimize=True)
    print("docs/" + p.name)
PY
