#!/usr/bin/env bash
# Renders a short sequence on a real single-node Slurm cluster started here, on localhost, in a
# temporary folder, as a 4-task job array through tools/slurm/render-array.sbatch; then renders it
# in one process and checks that every frame exists and is bit-identical. Then deletes one frame,
# resubmits only its chunk (HASHIRE_CHUNKS=4 --array=2) and checks it comes back (with --resume, the
# chunk's other frames must be left as they are).
#
#   tests/slurm/slurm_cluster_test.sh HASHIRE SOURCE_DIR
#
# Needs root, munge and slurm-wlm (scripts/install-deps.sh); exits 77 (CTest: skipped) without
# them. Everything (munged on its own socket, slurmctld, slurmd, their state, logs and the frames)
# lives in the temporary folder, and an EXIT trap stops every daemon and process it started and
# removes the folder, whether the test passes or not. Ports: 16817 (slurmctld) and 16818 (slurmd),
# or HASHIRE_SLURM_PORT and HASHIRE_SLURM_PORT+1. Two runs never overlap (flock).
# HASHIRE_SLURM_KEEP=1 keeps the temporary folder for a post-mortem (the daemons are still stopped;
# the next run removes it).
set -euo pipefail

started=$(date +%s)
say() { echo "slurm_cluster_test: $*"; }
fail() { say "FAIL: $*" >&2; exit 1; }
skip() { say "SKIP: $*"; exit 77; }

[ $# -eq 2 ] || { echo "usage: $0 HASHIRE SOURCE_DIR" >&2; exit 2; }
hashire=$(realpath "$1")
src=$(realpath "$2")
sbatch_script=$src/tools/slurm/render-array.sbatch
[ -x "$hashire" ] || fail "no hashire executable at $1"
[ -f "$sbatch_script" ] || fail "no $sbatch_script"

export PATH=$PATH:/usr/sbin:/sbin
# Nothing from a surrounding Slurm job or the caller's defaults may steer this cluster's commands.
while read -r v; do unset "$v"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SQUEUE|SINFO|SCONTROL|SCANCEL)_|^HASHIRE_(CHUNKS|RENDER_OPTS|RESUME|SCRIPT|OUTPUT)$' || true)
unset HASHIRE
for tool in timeout munged munge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (apt-get install slurm-wlm munge, or scripts/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs the jobs, SlurmUser=root)"
help=$("$hashire" render --help) || fail "$hashire render --help failed"
[[ $help == *--chunk* ]] || fail "$hashire render has no --chunk option"
resume=0
if [[ $help == *--resume* ]]; then resume=1; fi

ctld_port=${HASHIRE_SLURM_PORT:-16817}
slurmd_port=$((ctld_port + 1))

tagged_pids() {  # [TAG]: processes a run started that are still alive (slurmstepd, job scripts, renders)
  local p t=${1:-$tag}
  for p in /proc/[0-9]*; do
    [ "${p#/proc/}" != "$$" ] || continue
    grep -qzxF -- "$t" "$p/environ" 2>/dev/null && echo "${p#/proc/}"
  done
  return 0
}

# The munge socket's path must fit in sockaddr_un (108 bytes): fall back to /tmp for a long TMPDIR.
parent=${TMPDIR:-/tmp}
[ ${#parent} -le 40 ] || parent=/tmp

# One run at a time on this machine (the ports are fixed), whichever build folder it comes from: a
# lock on slurmctld's executable, a file every run shares and none has to create or remove.
# Holding it, any folder of an earlier run is stale: that run was killed before its EXIT trap could
# run (SIGKILL, a CTest timeout) or was kept with HASHIRE_SLURM_KEEP=1. Stop what it left.
if command -v flock >/dev/null; then
  exec 9<"$(command -v slurmctld)"
  flock -w 300 9 || fail "another slurm_cluster_test held the lock for 300 s"
  for old in "$parent"/hashire-slurm.??????; do
    [ -d "$old" ] || continue
    left=$(tagged_pids "HASHIRE_SLURM_TEST_RUN=$old" | paste -sd' ')
    if [ -n "$left" ]; then
      say "stopping processes left by an earlier run in $old: $left"
      # shellcheck disable=SC2086
      kill -KILL $left 2>/dev/null || true
      sleep 0.5
    fi
    rm -rf "$old"
  done
fi
for port in "$ctld_port" "$slurmd_port"; do
  if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
    fail "port $port is already in use (another Slurm?); set HASHIRE_SLURM_PORT to a free pair"
  fi
done

tmp=$(mktemp -d "$parent/hashire-slurm.XXXXXX")
chmod 711 "$tmp"  # munged wants every folder above its socket searchable by all
tag="HASHIRE_SLURM_TEST_RUN=$tmp"  # in the environment of every process this run starts
declare -A pids=()
jobids=()

stop_pid() {  # NAME: SIGTERM, up to 10 s, then SIGKILL; reaps it
  local name=$1 pid=${pids[$1]:-}
  [ -n "$pid" ] || return 0
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then
      say "$name (pid $pid) ignored SIGTERM for 10 s, killing it"
      kill -KILL "$pid" 2>/dev/null || true
    fi
  fi
  wait "$pid" 2>/dev/null || true
  unset "pids[$name]"
}

cleanup() {
  local status=$?
  set +e
  trap - EXIT
  trap '' INT TERM HUP  # a second Ctrl-C must not cut the clean-up short
  if [ ${#jobids[@]} -gt 0 ] && kill -0 "${pids[slurmctld]:-none}" 2>/dev/null; then
    timeout 10 scancel "${jobids[@]}" 2>/dev/null
    local deadline=$((SECONDS + 10))
    while [ $SECONDS -lt $deadline ] && kill -0 "${pids[slurmctld]}" 2>/dev/null; do
      [ -z "$(timeout 5 squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  stop_pid slurmd
  stop_pid slurmctld
  stop_pid munged
  local left
  left=$(tagged_pids)
  if [ -n "$left" ]; then
    say "killing processes left behind: $(echo "$left" | tr '\n' ' ')"
    # shellcheck disable=SC2086
    kill -KILL $left 2>/dev/null
    sleep 0.5
    left=$(tagged_pids)
    [ -z "$left" ] || say "WARNING: still running after SIGKILL: $left"
  fi
  if [ "${HASHIRE_SLURM_KEEP:-0}" = 1 ]; then
    say "kept $tmp"
  else
    rm -rf "$tmp"
  fi
  if [ "$status" -eq 0 ]; then
    say "passed in $(($(date +%s) - started)) s"
  elif [ "$status" -ne 77 ]; then
    say "failed (exit $status) after $(($(date +%s) - started)) s" >&2
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

show_logs() {  # the ends of the daemons' and the tasks' logs, for a failure
  local f
  for f in "$tmp"/log/*; do
    [ -f "$f" ] || continue
    # A daemon's .out repeats its .log once the log file is open: show it only when there is none.
    case $f in *.out) [ ! -f "${f%.out}.log" ] || continue ;; esac
    echo "----- ${f#"$tmp"/} (last 15 lines)" >&2
    tail -n 15 "$f" >&2
  done
}
die() { show_logs; fail "$@"; }

start() {  # NAME COMMAND...: runs a daemon in the foreground, in the background, tagged
  local name=$1
  shift
  env "$tag" "$@" >"$tmp/log/$name.out" 2>&1 9<&- &  # without the lock: a stray daemon must not keep it
  pids[$name]=$!
}
alive() {  # NAME: fails the test if that daemon has exited
  kill -0 "${pids[$1]}" 2>/dev/null || die "$1 has exited (see its log above)"
}

mkdir -p "$tmp"/{munge,state,spool,log,work,cluster,single}
chmod 711 "$tmp/munge"
# slurmd runs each job's script from its spool folder, which a noexec mount would forbid.
printf '#!/bin/sh\nexit 0\n' >"$tmp/spool/probe"
chmod +x "$tmp/spool/probe"
"$tmp/spool/probe" 2>/dev/null || fail "$parent is mounted noexec: slurmd could not run job scripts there; set TMPDIR"
rm "$tmp/spool/probe"

# munge: a fresh key, our own socket, so that a munged already running on /run/munge is untouched.
key=$tmp/munge/munge.key
if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$key" --bits=1024 || fail "mungekey could not create $key"
else
  dd if=/dev/urandom of="$key" bs=128 count=1 status=none
fi
chmod 600 "$key"
socket=$tmp/munge/munge.socket
start munged munged --foreground --socket="$socket" --key-file="$key" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/log/munged.log"
for _ in $(seq 100); do [ -S "$socket" ] && break; alive munged; sleep 0.1; done
munge -n -S "$socket" | unmunge -S "$socket" >/dev/null || die "munge cannot encode and decode a credential"

node=$(uname -n)
node=${node%%.*}  # what slurmd and slurmctld take as this host's name (gethostname, short)
cpus=$(nproc)
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=hashiretest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
SlurmdParameters=config_overrides
SlurmctldTimeout=30
SlurmdTimeout=30
MessageTimeout=10
InactiveLimit=0
KillWait=5
MinJobAge=300
Waittime=0
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=render Nodes=$node Default=YES MaxTime=10 State=UP
EOF

start slurmctld slurmctld -D -f "$SLURM_CONF"
deadline=$((SECONDS + 30))
until [[ $(timeout 5 scontrol ping 2>/dev/null) == *"is UP"* ]]; do
  alive slurmctld
  [ $SECONDS -lt $deadline ] || die "slurmctld does not answer after 30 s"
  sleep 0.2
done
start slurmd slurmd -D -f "$SLURM_CONF" -N "$node"
deadline=$((SECONDS + 30))
until [ "$(timeout 5 sinfo -h -n "$node" -o %t 2>/dev/null)" = idle ]; do
  alive slurmctld
  alive slurmd
  [ $SECONDS -lt $deadline ] || die "node $node is '$(timeout 5 sinfo -h -n "$node" -o %t 2>&1)' after 30 s, not idle"
  sleep 0.2
done
say "cluster up after $(($(date +%s) - started)) s: node $node, $cpus CPUs"

# A 25-frame sequence (not a multiple of 4: the chunks are 6, 6, 6 and 7 frames).
script=$tmp/work/run.txt
printf 'fps = 24\nduration = 1\n0 走れ\n0.5 加速\n' >"$script"
frames=$("$hashire" plan "$script" | sed -n '1s/.*(\([0-9]*\) frames).*/\1/p')
[[ "$frames" =~ ^[0-9]+$ ]] || fail "cannot read the frame count from hashire plan"
options=(--width 64 --height 36 --spp 2 --png -q)

wait_for() {  # JOBID: until it has left the queue (2 minutes at most), then every task COMPLETED 0:0;
  local id=$1 out deadline=$((SECONDS + 120))  # sets $tasks to their number. Not in a $(…): a signal
  while :; do                                # must not wait for the job.
    alive slurmctld
    alive slurmd
    if out=$(timeout 15 squeue -h -j "$id" -o %i 2>/dev/null); then [ -z "$out" ] && break; fi
    if [ $SECONDS -ge $deadline ]; then
      die "job $id still queued or running after 2 minutes: $(timeout 15 squeue -h -j "$id" -o '%i %T %R' 2>&1 | paste -sd' ')"
    fi
    sleep 0.2
  done
  out=$(timeout 15 scontrol -o show job "$id") || die "scontrol show job $id failed"
  local bad
  bad=$(echo "$out" | grep -v 'JobState=COMPLETED .*ExitCode=0:0' | grep -o 'JobId=[0-9]* ArrayJobId=[0-9]* ArrayTaskId=[0-9]*\|JobState=[A-Z_]*\|ExitCode=[0-9:]*' | paste -sd' ' || true)
  [ -z "$bad" ] || die "job $id: not every task completed with exit code 0: $bad"
  tasks=$(echo "$out" | grep -c 'JobState=COMPLETED')
}

submit() {  # [VAR=VALUE...] -- SBATCH ARGS...: submits from work/, sets $job
  local vars=()
  while [ "$1" != -- ]; do vars+=("$1"); shift; done
  shift
  job=$(cd "$tmp/work" && env "$tag" HASHIRE="$hashire" "${vars[@]}" timeout 30 sbatch --parsable --cpus-per-task=1 \
          --output="$tmp/log/task-%A_%a.log" "$@") || die "sbatch $* failed"
  job=${job%%;*}
  jobids+=("$job")
}

t0=$(date +%s)
submit -- --array=0-3 "$sbatch_script" "$script" "$tmp/cluster/f.####.exr" "${options[@]}"
wait_for "$job"
[ "$tasks" -eq 4 ] || die "job $job: expected 4 completed array tasks, found $tasks"
say "array job $job: 4 tasks completed in $(($(date +%s) - t0)) s"

t0=$(date +%s)
"$hashire" render "$script" -o "$tmp/single/f.####.exr" "${options[@]}" || fail "the single-process render failed"
say "single-process render: $(($(date +%s) - t0)) s"

compare() {  # every frame of the single render exists in the cluster's and is bit-identical
  local n=0 f name
  for ((i = 0; i < frames; i++)); do
    for ext in exr png; do
      name=$(printf 'f.%04d.%s' "$i" "$ext")
      [ -f "$tmp/single/$name" ] || fail "the single-process render did not write $name"
      [ -f "$tmp/cluster/$name" ] || die "the cluster render did not write $name"
      cmp -s "$tmp/single/$name" "$tmp/cluster/$name" || fail "$name differs between the cluster and the single-process render"
      n=$((n + 1))
    done
  done
  for f in "$tmp"/cluster/f.*.exr "$tmp"/cluster/f.*.png; do
    [ -f "$tmp/single/${f##*/}" ] || fail "the cluster render wrote ${f##*/}, which the single one did not"
  done
  if [ -f "$tmp/single/f.settings.json" ]; then  # the resolved settings beside the sequence
    cmp -s "$tmp/single/f.settings.json" "$tmp/cluster/f.settings.json" ||
      fail "f.settings.json differs between the cluster and the single-process render (or is missing)"
  fi
  echo "$n"
}
n=$(compare)
say "$n files ($frames frames, EXR and PNG) bit-identical to the single-process render"

# Resubmit chunk 2 of 4 (frames 12-17) after deleting its first frame.
first=$((2 * frames / 4))
last=$((3 * frames / 4 - 1))
victim=$(printf 'f.%04d.exr' "$first")
declare -A inode=()
for ((i = first + 1; i <= last; i++)); do
  name=$(printf 'f.%04d.exr' "$i")
  inode[$name]=$(stat -c %i "$tmp/cluster/$name")
done
rm "$tmp/cluster/$victim"
submit HASHIRE_CHUNKS=4 -- --array=2 "$sbatch_script" "$script" "$tmp/cluster/f.####.exr" "${options[@]}"
wait_for "$job"
[ "$tasks" -eq 1 ] || die "job $job: expected 1 completed array task, found $tasks"
n=$(compare)
if [ "$resume" = 1 ]; then
  for name in "${!inode[@]}"; do
    [ "$(stat -c %i "$tmp/cluster/$name")" = "${inode[$name]}" ] || fail "--resume rewrote $name, which was complete"
  done
  say "chunk 2/4 resubmitted with --resume: $victim rendered again, frames $((first + 1))-$last left as they were"
else
  say "chunk 2/4 resubmitted: $victim rendered again (this hashire has no --resume)"
fi
