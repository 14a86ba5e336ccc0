#!/usr/bin/env bash
# Faults on the emulated 100 Mbit/s cluster (netemu, beside this script): SLIC, dense and encoded,
# and IceT's tree on the CT, with every frame checked against the reference (slic-bench
# --frame-csv), once on healthy links and once per fault:
#
#   loss       every node drops 1% of the packets it receives (netemu run --loss 1), against
#              --loss 0: the same one-frame packets, none dropped
#   straggler  one node's link at 10 Mbit/s (--slow-node K:10mbit)
#   flap       one node's link down for 2 s in the middle of 50 frames (--flap K:START:2), one
#              algorithm per run; START is put a third of the way into the frames of the same
#              algorithm's healthy run
#
#   fault_study.sh BUILD OUT [--nodes N] [--node K] [--views V] [--frames F] [--size S]
#
# Root only. The CT is pre-rendered first, outside the network, into OUT/image-cache (VTK cannot
# render inside the namespaces). fault_summary.py writes the tables to OUT/faults.md.
set -euo pipefail
build=$1 out=$2
shift 2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
netemu="$here/netemu"
nodes=8 node=5 views=5 frames=10 size=1024 flap_frames=50
while [ $# -gt 0 ]; do
  case "$1" in
    --nodes) nodes=$2; shift 2 ;;
    --node) node=$2; shift 2 ;;
    --views) views=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    *) echo "fault_study.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
# Absolute, for the ranks netemu starts inside its namespaces.
build="$(cd "$build" && pwd)" out="$(cd "$out" && pwd)"
cache="$out/image-cache"
scene=(--scene ct --data "$build/Data" --image-cache "$cache" --size "${size}x${size}" --format rgba8)

# Every rank's image of every view, outside the network: the loss and straggler runs' views, and
# the flap runs' one view.
prerender() {
  local v
  for v in "$views" 1; do
    echo "[faults] pre-rendering the CT on $nodes ranks at ${size}x${size}, $v view(s)"
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
      xvfb-run -a -s -noreset mpiexec -n "$nodes" --oversubscribe \
      "$build/bin/slic-bench" "${scene[@]}" --views "$v" --prerender | tail -1
  done
}

# One run: NAME, netemu's fault options, then slic-bench's. A run that hangs is stopped after 20
# minutes, and says so.
bench() { # name [fault options] -- bench options
  local name=$1 faults=()
  shift
  while [ "$1" != "--" ]; do faults+=("$1"); shift; done
  shift
  echo "[faults] $name: ${faults[*]:-healthy links} $*"
  timeout 1200 "$netemu" run "$nodes" "${faults[@]}" -- "$build/bin/slic-bench" "${scene[@]}" "$@" \
    --csv "$out/$name.csv" --frame-csv "$out/$name-frames.csv" > "$out/$name.log" 2>&1 ||
    echo "[faults] $name: exit status $? (see $out/$name.log)"
  grep -E '^\[netemu\] (run: [0-9]|loss|flap)' "$out/$name.log" | sed 's/^/[faults]   /'
}

# Seconds from the run's start to a third of the way through its frames.
flap_start() { # name
  local started
  started=$(sed -n 's/^\[netemu\] run: started at \([0-9.]*\).*/\1/p' "$out/$1.log")
  awk -F, -v s="$started" 'NR > 1 { first = first == "" || $4 < first ? $4 : first; last = $4 + $5 }
    END { printf "%.1f", first - s + (last - first) / 3 }' "$out/$1-frames.csv"
}

prerender
"$netemu" down > /dev/null
trap '"$netemu" down > /dev/null' EXIT
"$netemu" up "$nodes" 100mbit
mixed=(--algorithm slic,icet-tree --rle both --views "$views" --frames "$frames")
bench healthy -- "${mixed[@]}"
bench loss-healthy --loss 0 -- "${mixed[@]}"
bench loss --loss 1 -- "${mixed[@]}"
bench straggler --slow-node "$node:10mbit" -- "${mixed[@]}"
bench loss-healthy-again --loss 0 -- "${mixed[@]}"
bench healthy-again -- "${mixed[@]}"
for algorithm in slic slic+rle icet-tree; do
  options=(--algorithm "${algorithm%+rle}" --rle "$([ "$algorithm" = slic+rle ] && echo on || echo off)"
    --views 1 --frames "$flap_frames")
  bench "flap-healthy-$algorithm" -- "${options[@]}"
  bench "flap-$algorithm" --flap "$node:$(flap_start "flap-healthy-$algorithm"):2" -- "${options[@]}"
done
/usr/bin/python3 "$here/fault_summary.py" "$out" --nodes "$nodes" --node "$node" | tee "$out/faults.md"
