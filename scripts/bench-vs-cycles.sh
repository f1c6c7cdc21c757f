#!/usr/bin/env bash
# hashire against Blender Cycles at equal quality (issue 15). Not in CI: it needs Blender and takes
# 15-30 min on the 2-core project machine (27 min at a load of 6), most of it in the Cycles
# reference; 4-7 min when --ref-dir keeps the references from an earlier run.
#
#   scripts/bench-vs-cycles.sh [SCENE.json] [--target-rel-mse X] [--width W --height H] [...]
#
# Renders SCENE (default scenes/bench/pose.json) with `hashire render-geometry` and with Cycles
# (scripts/cycles_scene.py builds the same scene in Blender: capsules meshed, same sun, sky,
# checker, camera, filter and bounces), each against its OWN converged reference, and finds for
# each the fewest samples per pixel whose image reaches the target relative MSE
#   relMSE = mean over pixels and R, G, B of (x - ref)² / (ref² + 0.01).
# The default target is what hashire reaches at 16 spp (the bench setting). It then times the two
# winning configurations as whole processes (start-up, scene build, render, EXR written),
# alternately, --repeat times each, and prints the best of each and the ratio Cycles / hashire
# (goal of issue 15: at least 8). Blender's own render time (its EXR metadata) is reported beside.
# It also compares the two references (mean absolute difference, a flat sunlit patch of ground)
# and writes side-by-side and difference PNGs and summary.json into --out.
#
# Options:
#   --target-rel-mse X     target relMSE (default: hashire's at --target-spp)
#   --target-spp N         hashire spp that defines the default target (16)
#   --width W --height H   image size (1280 x 720)
#   --bounces N            diffuse bounces after the first hit, hashire's meaning (1)
#   --threads N            threads for both renderers (2)
#   --ref-spp N            spp of both converged references (1024)
#   --max-spp N            give up searching above this (--ref-spp / 4)
#   --repeat N             timed runs of each final configuration, alternated (3)
#   --cycles-adaptive      search Cycles' adaptive-sampling threshold (samples capped at
#                          --max-spp, minimum Cycles' automatic one) instead of a fixed spp
#   --world-mis            let Cycles sample the sky as a light (its default; adds light paths
#                          hashire does not trace: see scripts/cycles_scene.py)
#   --hashire-args "..."   extra options for hashire's test renders (e.g. a future
#                          "--noise-threshold 0.01"; not for its reference, a plain converged
#                          render); the search still varies --spp
#   --cycles-args "..."    extra options for scripts/cycles_scene.py (e.g. "--chord-error-px 0.002")
#   --hashire BIN          hashire binary (build/tools/hashire)
#   --blender BIN          Blender binary (blender)
#   --ref-dir DIR          keep the references here and reuse them when the settings match
#   --out DIR              results (bench-vs-cycles-out)
#   --flat-window WxH+X+Y  the patch compared for radiance (20x20+280+140: sunlit ground, light
#                          square, in the bench frame at 1280x720)
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)

scene="$root/scenes/bench/pose.json"
target=""
target_spp=16
width=1280
height=720
bounces=1
threads=2
ref_spp=1024
max_spp=""
repeat=3
cycles_adaptive=0
world_mis=0
hashire_args=""
cycles_args=""
hashire="$root/build/tools/hashire"
blender="blender"
ref_dir=""
out="bench-vs-cycles-out"
flat_window="20x20+280+140"

die() { echo "bench-vs-cycles: $*" >&2; exit 1; }
need_value() { [[ $# -ge 2 ]] || die "$1 needs a value"; }

while [[ $# -gt 0 ]]; do
  case "$1" in
    --target-rel-mse) need_value "$@"; target=$2; shift 2 ;;
    --target-spp) need_value "$@"; target_spp=$2; shift 2 ;;
    --width) need_value "$@"; width=$2; shift 2 ;;
    --height) need_value "$@"; height=$2; shift 2 ;;
    --bounces) need_value "$@"; bounces=$2; shift 2 ;;
    --threads) need_value "$@"; threads=$2; shift 2 ;;
    --ref-spp) need_value "$@"; ref_spp=$2; shift 2 ;;
    --max-spp) need_value "$@"; max_spp=$2; shift 2 ;;
    --repeat) need_value "$@"; repeat=$2; shift 2 ;;
    --cycles-adaptive) cycles_adaptive=1; shift ;;
    --world-mis) world_mis=1; shift ;;
    --hashire-args) need_value "$@"; hashire_args=$2; shift 2 ;;
    --cycles-args) need_value "$@"; cycles_args=$2; shift 2 ;;
    --hashire) need_value "$@"; hashire=$2; shift 2 ;;
    --blender) need_value "$@"; blender=$2; shift 2 ;;
    --ref-dir) need_value "$@"; ref_dir=$2; shift 2 ;;
    --out) need_value "$@"; out=$2; shift 2 ;;
    --flat-window) need_value "$@"; flat_window=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option $1 (see --help)" ;;
    *) scene=$1; shift ;;
  esac
done
[[ -n "$max_spp" ]] || max_spp=$(( ref_spp / 4 ))
for n in "$target_spp" "$width" "$height" "$bounces" "$threads" "$ref_spp" "$max_spp" "$repeat"; do
  [[ "$n" =~ ^[0-9]+$ ]] || die "expected a whole number, got '$n'"
done
if [[ -n "$target" ]]; then
  [[ "$target" =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]] || die "--target-rel-mse: expected a positive number, got '$target'"
  target=$(awk -v x="$target" 'BEGIN { printf "%.6g", x }')  # also a valid JSON number
fi
[[ -f "$scene" ]] || die "no scene file $scene"
[[ -x "$hashire" ]] || die "no hashire binary at $hashire: build it (cmake --build build --target hashire) or pass --hashire"
command -v "$blender" >/dev/null || die "Blender not found: apt-get install -y blender (Debian 12 has 3.4.1), or pass --blender"
command -v oiiotool >/dev/null || die "oiiotool not found: apt-get install -y openimageio-tools"
blender_version=$("$blender" --version 2>/dev/null | head -1)
[[ "$blender_version" == Blender* ]] || die "$blender --version did not print a Blender version"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench-vs-cycles.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
[[ -n "$ref_dir" ]] || ref_dir="$tmp/refs"
mkdir -p "$ref_dir"
# Results go to a scratch directory first and replace --out only at the end: nothing half-written.
res="$tmp/out"
mkdir -p "$res"

now() { echo "$EPOCHREALTIME"; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }

# One hashire render: render_hashire SPP SEED OUT.exr [EXTRA_ARGS]; prints the process wall time.
# Its own render time (renderFrame's, as it prints it) is left in $tmp/hashire.log for
# hashire_render_time.
render_hashire() {
  local t0 t1
  t0=$(now)
  # shellcheck disable=SC2086  # the extra options are a list of words on purpose
  "$hashire" render-geometry "$scene" -o "$3" --float --width "$width" --height "$height" \
    --spp "$1" --bounces "$bounces" --threads "$threads" --seed "$2" ${4:-} >"$tmp/hashire.log" 2>&1 \
    || { cat "$tmp/hashire.log" >&2; die "hashire failed (spp $1)"; }
  t1=$(now)
  elapsed "$t0" "$t1"
}

hashire_render_time() { awk '/ spp: [0-9.]+ s,/ { sub(/.* spp: /, ""); print $1 + 0; found = 1 } END { if (!found) exit 1 }' "$tmp/hashire.log"; }

# One Cycles render: render_cycles SPP SEED OUT.exr [ADAPTIVE_THRESHOLD]; prints the process wall
# time (Blender start-up and the Python scene build included).
render_cycles() {
  local t0 t1 extra=()
  [[ "${4:-0}" != 0 ]] && extra+=(--adaptive-threshold "$4")
  [[ $world_mis == 1 ]] && extra+=(--world-mis)
  t0=$(now)
  # shellcheck disable=SC2086  # --cycles-args is a list of words on purpose
  "$blender" -b --factory-startup --python-exit-code 1 --python "$here/cycles_scene.py" -- "$scene" "$3" \
    --width "$width" --height "$height" --spp "$1" --bounces "$bounces" --threads "$threads" --seed "$2" \
    "${extra[@]}" $cycles_args >"$tmp/blender.log" 2>&1 || { tail -30 "$tmp/blender.log" >&2; die "Blender failed (spp $1)"; }
  t1=$(now)
  [[ -s "$3" ]] || { tail -30 "$tmp/blender.log" >&2; die "Blender wrote no image $3"; }
  elapsed "$t0" "$t1"
}

# Cycles' own render time for an EXR it wrote (metadata "cycles.ViewLayer.render_time", mm:ss.xx).
cycles_render_time() {
  oiiotool --info -v "$1" | awk -F'"' '/cycles\.[^ ]*render_time/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + p[i]; print s; exit }'
}

# relMSE of X.exr against REF.exr, over R, G, B. --printstats prints 6 decimals, so the quotient is
# scaled by 1e6 first and the mean divided back.
rel_mse() {
  oiiotool "$1" --ch R,G,B "$2" --ch R,G,B --sub --powc 2 "$2" --ch R,G,B --powc 2 --addc 0.01 --div --mulc 1000000 --printstats \
    | awk '/Stats Avg:/ { printf "%.6g", ($3 + $4 + $5) / 3e6; found = 1 } END { if (!found) exit 1 }'
}

# Mean of R, G, B over the whole of X.exr, or a window of it: mean_rgb X.exr [WxH+X+Y]
mean_rgb() {
  local cut=()
  [[ -n "${2:-}" ]] && cut=(--cut "$2")
  oiiotool "$1" --ch R,G,B "${cut[@]}" --printstats | awk '/Stats Avg:/ { printf "%s %s %s", $3, $4, $5 }'
}

below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }'; }

# The references, rendered once per settings (and per version of the renderer's side: the binary's
# or the script's contents), with another seed than the test renders so that their noise is
# independent of them.
key() { { cat "$scene"; echo "$width $height $bounces $ref_spp"; cat "$@"; } | sha1sum | cut -c1-12; }
href="$ref_dir/hashire-$(key "$hashire").exr"
cref="$ref_dir/cycles-$(key "$here/cycles_scene.py" <(echo "$blender_version $world_mis $cycles_args")).exr"
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
echo "scene $scene, ${width}x${height}, $bounces bounce(s), $threads threads; $blender_version; load average $load_start"
if [[ ! -s "$href" ]]; then
  echo "hashire reference, $ref_spp spp ..."
  t=$(render_hashire "$ref_spp" 1 "$tmp/href.exr"); mv "$tmp/href.exr" "$href"
  echo "  $t s"
fi
if [[ ! -s "$cref" ]]; then
  echo "Cycles reference, $ref_spp spp (the slow part) ..."
  t=$(render_cycles "$ref_spp" 1 "$tmp/cref.exr"); mv "$tmp/cref.exr" "$cref"
  echo "  $t s"
fi

# The search functions set globals rather than print: command substitution would run them in a
# subshell and lose the caches.
declare -A hmse cmse
log="$res/search.tsv"
printf 'renderer\tspp\tadaptive_threshold\trel_mse\tprocess_s\n' >"$log"
mse=""
hashire_at() {  # hashire_at SPP: sets mse (cached per spp)
  if [[ -z "${hmse[$1]:-}" ]]; then
    # "|| exit": these run inside if-conditions, where set -e does not apply.
    local t; t=$(render_hashire "$1" 0 "$tmp/h.exr" "$hashire_args") || exit 1
    hmse[$1]=$(rel_mse "$tmp/h.exr" "$href") || die "could not compute relMSE"
    printf 'hashire\t%s\t0\t%s\t%s\n' "$1" "${hmse[$1]}" "$t" >>"$log"
    echo "  hashire $1 spp: relMSE ${hmse[$1]} ($t s)"
  fi
  mse=${hmse[$1]}
}
cycles_at() {  # cycles_at SPP [THRESHOLD]: sets mse
  local k="$1/${2:-0}"
  if [[ -z "${cmse[$k]:-}" ]]; then
    local t; t=$(render_cycles "$1" 0 "$tmp/c.exr" "${2:-0}") || exit 1
    cmse[$k]=$(rel_mse "$tmp/c.exr" "$cref") || die "could not compute relMSE"
    printf 'cycles\t%s\t%s\t%s\t%s\n' "$1" "${2:-0}" "${cmse[$k]}" "$t" >>"$log"
    echo "  Cycles $([[ ${2:-0} == 0 ]] && echo "$1 spp" || echo "adaptive threshold $2 (max $1 spp)"): relMSE ${cmse[$k]} ($t s)"
  fi
  mse=${cmse[$k]}
}
passes() { "$@"; below "$mse" "$target"; }

# The fewest spp reaching the target: from 16, halve while it holds or double until it does, then
# bisect between the last failing and the first passing count. relMSE falls as 1/spp and, as a
# mean over a million pixels, fluctuates far less than a step here, so it is monotonic enough.
found=""
fewest_spp() {  # fewest_spp FUNCTION: sets found
  local f=$1 lo=0 hi=16 mid
  if passes "$f" "$hi"; then
    while (( hi > 1 )) && passes "$f" $(( hi / 2 )); do hi=$(( hi / 2 )); done
    lo=$(( hi / 2 ))
  else
    lo=$hi
    while :; do
      hi=$(( hi * 2 ))
      (( hi <= max_spp )) || die "$f: the target $target is not reached by $max_spp spp (raise --max-spp)"
      passes "$f" "$hi" && break
      lo=$hi
    done
  fi
  while (( hi - lo > 1 )); do
    mid=$(( (lo + hi) / 2 ))
    if passes "$f" "$mid"; then hi=$mid; else lo=$mid; fi
  done
  found=$hi
}

# Cycles' adaptive sampling: the largest threshold (fastest) reaching the target, samples capped at
# --max-spp; the threshold halves from 1 (its largest) until it passes, then 4 bisections in log
# space. If 1 passes, Cycles' automatic minimum of samples decides (it grows as the threshold
# falls; 32 spp at 0.5, measured), not the threshold.
largest_threshold() {  # sets found
  local lo="" hi=1 mid
  while ! passes cycles_at "$max_spp" "$hi"; do
    lo=$hi; hi=$(awk -v x="$hi" 'BEGIN { printf "%.5g", x / 2 }')
    below 0.0005 "$hi" || die "Cycles adaptive: the target $target is not reached at threshold 0.0005"
  done
  if [[ -n "$lo" ]]; then
    for _ in 1 2 3 4; do
      mid=$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.5g", sqrt(a * b) }')
      if passes cycles_at "$max_spp" "$mid"; then hi=$mid; else lo=$mid; fi
    done
  fi
  found=$hi
}

if [[ -z "$target" ]]; then
  echo "target: hashire's relMSE at $target_spp spp"
  hashire_at "$target_spp"
  target=$mse
fi
echo "target relMSE $target"
echo "searching hashire ..."
fewest_spp hashire_at
h_spp=$found
echo "searching Cycles ..."
c_thr=0
if [[ $cycles_adaptive == 1 ]]; then
  largest_threshold
  c_thr=$found; c_spp=$max_spp
else
  fewest_spp cycles_at
  c_spp=$found
fi
h_mse=${hmse[$h_spp]}
c_mse=${cmse[$c_spp/$c_thr]}

# The timed runs, alternated so that a slow spell of the shared machine hits both alike.
echo "timing: hashire $h_spp spp against Cycles $([[ $c_thr == 0 ]] && echo "$c_spp spp" || echo "adaptive $c_thr"), $repeat runs each, alternated ..."
h_times=(); c_times=(); h_own=(); c_own=()
for (( i = 0; i < repeat; ++i )); do
  h_times+=("$(render_hashire "$h_spp" 0 "$tmp/h.exr" "$hashire_args")")
  h_own+=("$(hashire_render_time)")
  c_times+=("$(render_cycles "$c_spp" 0 "$tmp/c.exr" "$c_thr")")
  c_own+=("$(cycles_render_time "$tmp/c.exr")")
  echo "  run $(( i + 1 )): hashire ${h_times[-1]} s (render ${h_own[-1]} s), Cycles ${c_times[-1]} s (render ${c_own[-1]} s)"
done
load_end=$(cut -d' ' -f1-3 /proc/loadavg)
best() { printf '%s\n' "$@" | sort -g | head -1; }
h_best=$(best "${h_times[@]}")
c_best=$(best "${c_times[@]}")
c_own_best=$(best "${c_own[@]}")
h_own_best=$(best "${h_own[@]}")
ratio=$(awk -v c="$c_best" -v h="$h_best" 'BEGIN { printf "%.2f", c / h }')

# Do the two pictures agree? Their converged references, side by side and differenced.
mad=$(oiiotool "$href" --ch R,G,B "$cref" --ch R,G,B --absdiff --printstats | awk '/Stats Avg:/ { printf "%.5f", ($3 + $4 + $5) / 3 }')
h_mean=$(mean_rgb "$href"); c_mean=$(mean_rgb "$cref")
h_flat=$(mean_rgb "$href" "$flat_window"); c_flat=$(mean_rgb "$cref" "$flat_window")
oiiotool "$href" --ch R,G,B "$cref" --ch R,G,B --mosaic 2x1 --colorconvert linear sRGB -d uint8 -o "$res/references-hashire-cycles.png"
oiiotool "$href" --ch R,G,B "$cref" --ch R,G,B --sub --abs --mulc 10 --colorconvert linear sRGB -d uint8 -o "$res/difference-x10.png"

ratios() { awk -v a="$1" -v b="$2" 'BEGIN { split(a, x, " "); split(b, y, " "); printf "%.4f %.4f %.4f", y[1] / x[1], y[2] / x[2], y[3] / x[3] }'; }
json_list() { local IFS=,; echo "[$*]"; }
json_rgb() { echo "[${1// /, }]"; }
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
cat >"$res/summary.json" <<EOF
{
  "scene": "$scene",
  "hashire_commit": "$commit",
  "blender": "$blender_version",
  "machine": "$(nproc) cores, $(uname -sr)",
  "load_average_start": "$load_start", "load_average_end": "$load_end",
  "width": $width, "height": $height, "bounces": $bounces, "threads": $threads,
  "reference_spp": $ref_spp,
  "target_rel_mse": $target,
  "hashire": {"spp": $h_spp, "rel_mse": $h_mse, "process_s": $h_best, "process_s_runs": $(json_list "${h_times[@]}"),
              "render_s_own": $h_own_best, "render_s_own_runs": $(json_list "${h_own[@]}"), "extra_args": "$hashire_args"},
  "cycles": {"spp": $c_spp, "adaptive_threshold": $c_thr, "world_mis": $([[ $world_mis == 1 ]] && echo true || echo false), "rel_mse": $c_mse, "process_s": $c_best,
             "process_s_runs": $(json_list "${c_times[@]}"), "render_s_own": $c_own_best, "render_s_own_runs": $(json_list "${c_own[@]}"),
             "extra_args": "$cycles_args"},
  "ratio_cycles_over_hashire": $ratio,
  "goal_ratio": 8,
  "references": {"mean_abs_diff_rgb": $mad, "mean_hashire": $(json_rgb "$h_mean"), "mean_cycles": $(json_rgb "$c_mean"),
                 "flat_window": "$flat_window", "flat_hashire": $(json_rgb "$h_flat"), "flat_cycles": $(json_rgb "$c_flat")}
}
EOF

echo
echo "references: mean |hashire - Cycles| = $mad (image means: hashire $h_mean, Cycles $c_mean)"
echo "flat patch $flat_window: hashire $h_flat, Cycles $c_flat (Cycles / hashire: $(ratios "$h_flat" "$c_flat"))"
printf '\n%-8s %22s %12s %12s %12s\n' renderer "spp needed" "rel MSE" "process s" "render s"
printf '%-8s %22s %12s %12s %12s\n' hashire "$h_spp" "$h_mse" "$h_best" "$h_own_best"
printf '%-8s %22s %12s %12s %12s\n' Cycles "$([[ $c_thr == 0 ]] && echo "$c_spp" || echo "adaptive $c_thr/max $c_spp")" "$c_mse" "$c_best" "$c_own_best"
echo
echo "Cycles / hashire, whole process: ${ratio}x (goal: at least 8x); render only (each one's own count): $(awk -v c="$c_own_best" -v h="$h_own_best" 'BEGIN { printf "%.2f", c / h }')x"
echo "load average at the start $load_start, at the end $load_end (2 cores)"

# Replace a previous result, but never a directory that is not one.
if [[ -e "$out" ]]; then
  [[ -f "$out/summary.json" ]] || die "$out exists and holds no summary.json: not replacing it (pass another --out)"
  rm -rf "$out"
fi
mkdir -p "$(dirname "$out")"
mv "$res" "$out"
echo "wrote $out/summary.json, $out/search.tsv, $out/references-hashire-cycles.png, $out/difference-x10.png"
