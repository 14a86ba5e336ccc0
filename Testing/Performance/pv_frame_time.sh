#!/usr/bin/env bash
# The ParaView frame-time benchmark (pv_frame_time.py) over rank counts, one pvbatch job each.
#
#   Testing/Performance/pv_frame_time.sh shm OUT [RANKS...]      shared memory, mpiexec --oversubscribe
#   Testing/Performance/pv_frame_time.sh netemu OUT [RANKS...]   the emulated 100 Mbit/s cluster (root)
#
# RANKS defaults to 2 4 8. Environment: PLUGIN (SLIC.so), DATA (ct.vti), DIMS (512), SIZES
# (1024,2048), ROUNDS (2), FRAMES (2), WARMUP (1), TIMEOUT (seconds per job, 900). Every job
# appends to OUT/frames.csv and writes OUT/<mode>-np<N>.log; the load average goes beside each
# job's start. netemu needs an X server the node namespaces can reach: this starts Xvfb with
# -nolisten tcp, whose filesystem socket /tmp/.X11-unix/X<n> every namespace sees (the abstract
# socket is per network namespace), checks a connection from inside a node, and brings netemu up
# for the largest RANKS (and down again) unless it is already up.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mode=${1:?shm or netemu}
out=${2:?output directory}
shift 2
ranks=("$@")
[ ${#ranks[@]} -gt 0 ] || ranks=(2 4 8)
root=$(cd "$here/../.." && pwd)
plugin=${PLUGIN:-$root/build/lib/paraview-5.11/plugins/SLIC/SLIC.so}
data=${DATA:-$root/build/Data/ct.vti}
mkdir -p "$out"
out=$(cd "$out" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=(--symmetric --force-offscreen-rendering "$here/pv_frame_time.py" --plugin "$plugin" --data "$data"
  --dims "${DIMS:-512}" --sizes "${SIZES:-1024,2048}" --rounds "${ROUNDS:-2}" --frames "${FRAMES:-2}"
  --warmup "${WARMUP:-1}" --label "$mode" --csv "$out/frames.csv")
say() { printf '[pv_frame_time.sh] %s\n' "$*"; }

job() { # ranks command...
  local n=$1 status=0 began
  shift
  began=$(date +%s)
  say "$mode np$n: start, load $(cut -d' ' -f1-3 /proc/loadavg)"
  timeout "${TIMEOUT:-900}" "$@" > >(tee "$out/$mode-np$n.log" | grep --line-buffered -v 'WARN|\|Leaked for') 2>&1 ||
    status=$?
  say "$mode np$n: status $status after $(( $(date +%s) - began )) s, load $(cut -d' ' -f1-3 /proc/loadavg)"
  [ "$status" -ne 124 ] || say "$mode np$n: timed out after ${TIMEOUT:-900} s"
}

if [ "$mode" = shm ]; then
  for n in "${ranks[@]}"; do
    job "$n" xvfb-run -a -s -noreset mpiexec --oversubscribe -n "$n" pvbatch "${args[@]}"
  done
  exit 0
fi
[ "$mode" = netemu ] || { echo "mode must be shm or netemu" >&2; exit 2; }
netemu=$here/Cluster/netemu
display=90
while [ -e "/tmp/.X11-unix/X$display" ] || [ -e "/tmp/.X$display-lock" ]; do display=$((display + 1)); done
Xvfb ":$display" -nolisten tcp -noreset -screen 0 1280x1024x24 > "$out/xvfb.log" 2>&1 &
xvfb=$!
brought_up=no
cleanup() {
  [ "$brought_up" = no ] || "$netemu" down
  kill "$xvfb" 2> /dev/null || true
}
trap cleanup EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$display" ] && break; sleep 0.1; done
export DISPLAY=:$display
largest=$(printf '%s\n' "${ranks[@]}" | sort -n | tail -1)
if [ ! -e /run/slic-netemu ]; then
  "$netemu" up "$largest" 100mbit
  brought_up=yes
fi
if ip netns exec slic-n1 xdpyinfo -display ":$display" > "$out/xdpyinfo-n1.txt" 2>&1; then
  say "X: Xvfb :$display (-nolisten tcp) reached from inside slic-n1: $(grep -m1 'vendor string' "$out/xdpyinfo-n1.txt")"
else
  say "X: cannot connect to :$display from inside slic-n1 ($(head -1 "$out/xdpyinfo-n1.txt"))"
fi
for n in "${ranks[@]}"; do
  job "$n" "$netemu" run "$n" -- -x DISPLAY -x LD_LIBRARY_PATH pvbatch "${args[@]}"
done
