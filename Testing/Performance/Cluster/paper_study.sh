#!/usr/bin/env bash
# The paper's study on the emulated 100 Mbit/s cluster (netemu, beside this script): SLIC, direct
# send and binary swap, each with and without active-pixel encoding and with compression off and
# auto, SLIC also with trimmed span ends and clipped footprints, and IceT's strategies, for several
# node counts and image sizes. Writes one CSV per (nodes, size) under OUT, another of each rank's
# phases (Figure 13), another of every frame (its codec: auto's choices), and the figures
# (paper_figures.py). Root only (network namespaces). Progress is printed as it goes, a line per
# view. First, outside the network, it counts the spans of every (nodes, size) over 120 views for
# Figures 11 and 12 (slic-schedule-bench; spans-n*-s*.csv).
#
#   paper_study.sh BUILD OUT [--quick] [--nodes "N ..."] [--sizes "S ..."] [--views V] [--frames F]
#
# --quick is 2, 4 and 8 nodes at 256 to 1024, 6 views; the options after it narrow or change any
# part of the study (the goals' points: --nodes "2 16 32" --sizes "1024 2048").
#
# The scene is the CT volume when BUILD/Data/ct.vti exists, xvfb-run is installed and the disk
# holds the largest point's image cache; otherwise the boxes. VTK cannot render inside netemu's
# namespaces (no X there), so for the CT each point is pre-rendered first, outside the network,
# under xvfb-run with plain mpiexec at the same rank count (slic-bench --prerender), into an image
# cache that the timed run inside the network only loads; the cache is removed after its point.
set -euo pipefail
build=$1 out=$2
shift 2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
netemu="$here/netemu"
nodes=(2 4 8 16 32 64) sizes=(256 512 1024 2048) views=36 frames=5 spans_views=120
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) nodes=(2 4 8) sizes=(256 512 1024) views=6 frames=3; shift ;;
    --nodes) read -r -a nodes <<< "$2"; shift 2 ;;
    --sizes) read -r -a sizes <<< "$2"; shift 2 ;;
    --views) views=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    *) echo "paper_study.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
algorithms=slic,direct-send,binary-swap,icet-bswap,icet-radixk,icet-radixkr,icet-tree,icet-automatic
mkdir -p "$out"
# Absolute, for the ranks netemu starts inside its namespaces.
build="$(cd "$build" && pwd)" out="$(cd "$out" && pwd)"
data="$build/Data"
cache_root="$out/image-cache"
# mpiexec's flags before the program: SLIC_MPIEXEC_PREFLAGS (./slic passes the build's
# MPIEXEC_PREFLAGS), else --oversubscribe, which Open MPI needs for more ranks than cores.
read -r -a preflags <<< "${SLIC_MPIEXEC_PREFLAGS---oversubscribe}"

# The CT if it can be had, else the boxes; says which, and why.
choose_scene() {
  local largest=$(( ${nodes[-1]} * views * ${sizes[-1]} * ${sizes[-1]} * 4 )) free
  free=$(( $(df --output=avail -k "$out" | tail -1) * 1024 ))
  if [ ! -f "$data/ct.vti" ]; then
    scene=boxes why="no $data/ct.vti (./slic build extracts it)"
  elif ! command -v xvfb-run > /dev/null; then
    scene=boxes why="no xvfb-run to pre-render the CT with (apt-get install xvfb xauth)"
  elif [ "$free" -lt "$largest" ]; then
    scene=boxes why="the largest point's image cache needs $((largest >> 30)) GiB, $((free >> 30)) GiB free"
  else
    scene=ct why="pre-rendered per point under xvfb-run into $cache_root, loaded inside the network"
  fi
  echo "[paper] scene: $scene ($why)"
}

# Renders every rank's image of every view for one point, outside the network.
prerender() {
  local n=$1 size=$2
  echo "[paper]   pre-rendering the CT on $n ranks at ${size}x${size}, $views views"
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    xvfb-run -a -s -noreset mpiexec -n "$n" "${preflags[@]}" \
    "$build/bin/slic-bench" --scene ct --data "$data" --size "${size}x${size}" --views "$views" --format rgba8 \
    --image-cache "$cache_root/n$n-s$size" --prerender | sed 's/^/[paper]   /'
}

# One line as each view of a point is done (after the last algorithm's); the lines of every
# algorithm go to the point's log.
report_views() {
  local point=$1 last="${algorithms##*,}" line view done_views total started=$SECONDS elapsed
  while IFS= read -r line; do
    [[ "$line" == "[view "*"] $last "* ]] || continue
    view=${line#\[view } view=${view%%]*} done_views=${view%/*} total=${view#*/}
    elapsed=$((SECONDS - started))
    echo "[paper]   $point: view $view done, $elapsed s so far, about" \
      "$((elapsed * (total - done_views) / done_views)) s to go"
  done
}

# The paper's Figures 11 and 12 count spans over 120 views. A schedule needs only the blocks and
# the cameras, so slic-schedule-bench computes them in one process, outside the network, with no
# rendering.
count_spans() {
  local n size
  for n in "${nodes[@]}"; do
    for size in "${sizes[@]}"; do
      "$build/bin/slic-schedule-bench" --scene "$scene" --data "$data" --blocks "$n" --size "${size}x${size}" \
        --views "$spans_views" --csv "$out/spans-n$n-s$size.csv" > "$out/spans-n$n-s$size.log"
      echo "[paper]   spans of $n blocks at ${size}x${size}, $spans_views views:" \
        "$(grep 'spans in total' "$out/spans-n$n-s$size.log" | sed 's/^ *//')"
    done
  done
}

choose_scene
scene_options=(--scene "$scene")
echo "[paper] spans for Figures 11 and 12: ${#nodes[@]} node counts x ${#sizes[@]} sizes, $spans_views views"
count_spans
"$netemu" down > /dev/null
trap '"$netemu" down > /dev/null' EXIT
"$netemu" up "${nodes[-1]}" 100mbit
runs=$(( ${#nodes[@]} * ${#sizes[@]} )) run=0
for n in "${nodes[@]}"; do
  for size in "${sizes[@]}"; do
    run=$((run + 1))
    echo "[paper] $run/$runs: $n nodes, ${size}x${size}, $views views, $scene"
    if [ "$scene" = ct ]; then
      prerender "$n" "$size"
      scene_options=(--scene ct --data "$data" --image-cache "$cache_root/n$n-s$size")
    fi
    # --trim and --clip-drawn add SLIC's default of the compositers and views (slic+trim+clip) to
    # the paper's dense and encoded SLIC.
    "$netemu" run "$n" -- "$build/bin/slic-bench" "${scene_options[@]}" --algorithm "$algorithms" --rle both \
      --trim both --clip-drawn both --compression off,auto --size "${size}x${size}" --views "$views" \
      --frames "$frames" --format rgba8 --csv "$out/paper-n$n-s$size.csv" --rank-csv "$out/ranks-n$n-s$size.csv" \
      --frame-csv "$out/frames-n$n-s$size.csv" \
      | tee "$out/paper-n$n-s$size.log" | report_views "$n nodes, ${size}x${size}"
    sed -n '/means over views/,$p' "$out/paper-n$n-s$size.log" | sed 's/^/[paper]   /'
    rm -rf "$cache_root/n$n-s$size"
  done
done
echo "[paper] scene: $scene ($why)" > "$out/scene.txt"
/usr/bin/python3 "$here/paper_figures.py" "$out"
