#!/usr/bin/env bash
# The paper's study on the emulated 100 Mbit/s cluster (Testing/Performance/netemu): SLIC, direct
# send and binary swap, each with and without active-pixel encoding, and IceT's strategies, for
# several node counts and image sizes. Writes one CSV per (nodes, size) under OUT and the figures
# (paper_figures.py). Root only (network namespaces). Progress is printed as it goes.
#
#   paper_study.sh BUILD OUT [--quick]
set -euo pipefail
build=$1 out=$2 quick=${3:-}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
netemu="$here/netemu"
if [ "$quick" = "--quick" ]; then
  nodes=(2 4 8) sizes=(256 512 1024) views=6 frames=3
else
  nodes=(2 4 8 16 32 64) sizes=(256 512 1024 2048) views=36 frames=5
fi
algorithms=slic,direct-send,binary-swap,icet-bswap,icet-radixk,icet-radixkr,icet-tree,icet-automatic
mkdir -p "$out"
"$netemu" down > /dev/null
trap '"$netemu" down > /dev/null' EXIT
"$netemu" up "${nodes[-1]}" 100mbit
runs=$(( ${#nodes[@]} * ${#sizes[@]} )) run=0
for n in "${nodes[@]}"; do
  for size in "${sizes[@]}"; do
    run=$((run + 1))
    echo "[paper] $run/$runs: $n nodes, ${size}x${size}, $views views"
    "$netemu" run "$n" -- "$build/bin/slic-bench" --algorithm "$algorithms" --rle both --size "${size}x${size}" \
      --views "$views" --frames "$frames" --format rgba8 --csv "$out/paper-n$n-s$size.csv" > "$out/paper-n$n-s$size.log"
    sed -n '/means over views/,$p' "$out/paper-n$n-s$size.log" | sed 's/^/[paper]   /'
  done
done
/usr/bin/python3 "$here/paper_figures.py" "$out"
