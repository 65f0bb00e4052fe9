#!/usr/bin/env bash
# Instancing figures for docs/instancing.md ("Figures"): the Stanford bunny as a user's scene file
# places it, once and 10,000 times (`instance_of`, a JSON scene generated here), rendered through
# the CLI at 1024², 1 spp, with the load, build and render times the CLI reports and the process's
# peak memory (GNU time); then bench/instancing_study.cpp's 150 bunnies against the same scene
# flattened. Needs ../shared/assets (the bunny).
#
#   bench/instancing.sh BUILD_DIR      # SIZE=1024 by default
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$1"
size="${SIZE:-1024}"
bunny="$root/../shared/assets/meshes/stanford-bunny.obj"
[ -f "$bunny" ] || { echo "instancing: $bunny absent" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# COUNT bunnies on a square grid, each turned by the golden angle and scaled in [0.8, 1.2].
write_scene() {
  python3 - "$1" "$2" "$bunny" <<'EOF'
import json, math, sys
count, path, bunny = int(sys.argv[1]), sys.argv[2], sys.argv[3]
side = math.ceil(math.sqrt(count))
spacing = 0.2
objects = [{"shape": "plane", "size": side * spacing, "transform": {"translate": [0, 0.033, 0]}}]
for i in range(count):
    x = (i % side - 0.5 * (side - 1)) * spacing
    z = (i // side - 0.5 * (side - 1)) * spacing
    objects.append({"instance_of": bunny, "transform": {
        "translate": [x, 0, z],
        "rotate": {"axis": [0, 1, 0], "angle": math.degrees(2.39996 * i) % 360},
        "scale": 0.8 + 0.4 * ((i * 37) % 101) / 100}})
half = 0.5 * side * spacing
scene = {"camera": {"position": [0, 1.1 * half + 0.3, 1.6 * half + 0.3], "look_at": [0, 0, 0],
                    "fov_y": 50},
         "lights": [{"type": "point", "position": [0.3 * half, 2 * half, 0.8 * half],
                     "intensity": 0.8},
                    {"type": "point", "position": [-half, 0.6 * half, -0.2 * half],
                     "intensity": 0.3}],
         "objects": objects}
json.dump(scene, open(path, "w"))
EOF
}

field() { sed -n "s/.*$1 *\([0-9.]*\).*/\1/p" "$2" | head -1; }

echo "| bunnies | drawn triangles | load (s) | build (s) | render (s) | peak memory (MiB) |"
echo "|---|---|---|---|---|---|"
for count in 1 10000; do
  write_scene "$count" "$tmp/bunnies-$count.json"
  /usr/bin/time -f "peak %M" -o "$tmp/time" "$build/bin/kdtrace" render "$tmp/bunnies-$count.json" \
    --width "$size" --height "$size" --spp 1 -o "$tmp/out.png" 2>"$tmp/log" >/dev/null
  tr '\r' '\n' <"$tmp/log" >"$tmp/summary"
  printf "| %s | %s | %s | %s | %s | %.1f |\n" "$count" \
    "$(sed -n 's/^triangles: \([0-9]*\).*/\1/p' "$tmp/summary")" \
    "$(field 'loaded in' "$tmp/summary")" "$(field 'built in' "$tmp/summary")" \
    "$(sed -n 's/^render: .*, \([0-9.]*\) s on.*/\1/p' "$tmp/summary")" \
    "$(echo "$(field peak "$tmp/time") / 1024" | bc -l)"
done
echo
"$build/bin/instancing_study" "$bunny" 150 --flat 1 --width 512 --height 512 --repeats 3 \
  2>/dev/null
