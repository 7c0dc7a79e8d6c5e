#!/usr/bin/env bash
# Farm overhead, measured (docs/performance.md, "Farm overhead"): the demo's frames rendered by
# one `hdstylized render` process, and as `hdstylized submit --engine slurm` array tasks run one
# at a time (--max-running 1) on the single-node Slurm of slurm_fixture.sh, on the same machine
# in the same run, interleaved REPEAT times (the machine is shared: medians). Farm wall time:
# sbatch to the last task's end, Slurm's scheduling between tasks included; task wall: the sum
# of the tasks' own run times; CPU: user + system of every task's render (bash's `time` around
# each task's command is the only change made to the generated script). Each run starts with
# an empty Mesa shader cache; the third case is the farm without the shared cache.
#
# Usage: measure_overhead.sh HDSTYLIZED SOURCE_DIR [FRAMES [CHUNK [REPEAT [RES]]]]   (root)
#        defaults: 1-48, 8, 3, the stage's resolution
set -euo pipefail
{ # read whole before it runs
hds="$(realpath "$1")"
src="$(realpath "$2")"
frames="${3:-1-48}"
chunk="${4:-8}"
repeat="${5:-3}"
res=()
[ -n "${6:-}" ] && res=(--res "$6")
here="$(dirname "$(realpath "${BASH_SOURCE[0]}")")"
. "$here/slurm_fixture.sh"
stage="$src/stages/demo.usda"

work="$(mktemp -d "${TMPDIR:-/tmp}/hds-farm-measure.XXXXXX")"
trap 'slurm_stop; rm -rf "$work"' EXIT
trap 'exit 130' INT TERM
slurm_start "$work/slurm"

calc() { awk "BEGIN {print $*}"; }
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
TIMEFORMAT='%R %U %S'

# one DIR: one process; prints "wall cpu".
one() {
  local dir="$1" t wall user sys
  mkdir -p "$dir/cache"
  t="$( { time MESA_SHADER_CACHE_DIR="$dir/cache" "$hds" render "$stage" --frames "$frames" \
    "${res[@]}" -o "$dir/demo.####.png" 2>"$dir.log"; } 2>&1)"
  read -r wall user sys <<<"$t"
  echo "$wall $(calc "$user + $sys")"
}

# farm DIR [ENV]: the frames as array tasks, one at a time; prints "wall taskwall cpu tasks".
farm() {
  local dir="$1" env="${2:-}"
  mkdir -p "$dir"
  "$hds" submit "$stage" -o "$dir/demo.####.png" --frames "$frames" --chunk "$chunk" \
    --max-running 1 --engine slurm --dry-run "${res[@]}" 2>/dev/null
  local script="$dir/hdstylized-demo.sbatch"
  # A plain `VAR=value;` before `time` would set a shell variable that the renderer never sees.
  sed -i "s|^exec |${env:+export $env; }TIMEFORMAT='task-time %R %U %S'; time |" "$script"
  local start end id states
  start=$(date +%s.%N)
  id="$(sbatch --parsable "$script")"
  slurm_wait "$id" 1800
  end=$(date +%s.%N)
  states="$(slurm_states "$id" | awk '{print $2}' | sort -u | tr '\n' ' ')"
  [ "$states" = "COMPLETED " ] || slurm_fail "$dir: tasks ended $states"
  cmp -s <(cd "$dir" && sha256sum demo.*.png) <(cd "$work/one1" && sha256sum demo.*.png) ||
    slurm_fail "$dir: the farm's frames differ from the one-process frames"
  echo "$(calc "$end - $start") $(cat "$dir"/logs/*.log |
    awk '/^task-time/ {w += $2; c += $3 + $4} END {printf "%.2f %.2f", w, c}') $(ls "$dir"/logs/*.log | wc -l)"
}

rows=()
ow="" oc="" fw="" ftw="" fc="" nw="" ntw="" nc=""
for r in $(seq 1 "$repeat"); do
  l="$(cut -d' ' -f1 /proc/loadavg)"
  read -r a b <<<"$(one "$work/one$r")"
  ow+="$a "; oc+="$b "
  read -r c d e tasks <<<"$(farm "$work/farm$r")"
  fw+="$c "; ftw+="$d "; fc+="$e "
  read -r f g h _ <<<"$(farm "$work/nocache$r" "MESA_SHADER_CACHE_DISABLE=true")"
  nw+="$f "; ntw+="$g "; nc+="$h "
  rows+=("$(printf 'run %d (load %s): one %s s wall %s s CPU | farm %s s wall, tasks %s s, %s s CPU | no cache %s s wall, tasks %s s, %s s CPU' \
    "$r" "$l" "$a" "$b" "$c" "$d" "$e" "$f" "$g" "$h")")
done
printf '%s\n' "${rows[@]}"
m() { echo "$1" | median; }
printf 'frames %s, chunk %s: %s tasks one at a time, %s; %s CPUs; load average after: %s\n' \
  "$frames" "$chunk" "$tasks" "${res[*]:-stage resolution}" "$(nproc)" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf 'medians of %s: one process %s s wall, %s s CPU\n' "$repeat" "$(m "$ow")" "$(m "$oc")"
printf '  farm, shared cache: %s s wall (%.2fx), tasks %s s (%.2fx), %s s CPU (%.2fx)\n' \
  "$(m "$fw")" "$(calc "$(m "$fw") / $(m "$ow")")" "$(m "$ftw")" "$(calc "$(m "$ftw") / $(m "$ow")")" \
  "$(m "$fc")" "$(calc "$(m "$fc") / $(m "$oc")")"
printf '  farm, no cache:     %s s wall (%.2fx), tasks %s s (%.2fx), %s s CPU (%.2fx)\n' \
  "$(m "$nw")" "$(calc "$(m "$nw") / $(m "$ow")")" "$(m "$ntw")" "$(calc "$(m "$ntw") / $(m "$ow")")" \
  "$(m "$nc")" "$(calc "$(m "$nc") / $(m "$oc")")"
exit 0
}
