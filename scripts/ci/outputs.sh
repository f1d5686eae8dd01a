#!/usr/bin/env bash
# CI step of issue 16: experiments/slurm/ritstar_array.sbatch on a real Slurm. Starts a one-node
# cluster on this machine from Debian's slurm-wlm and munge (munged, slurmctld and slurmd as
# root, on loopback only, with a one-file slurm.conf and a fresh munge key in a temporary
# directory), submits a campaign as an array of 3 tasks, waits, re-submits one task (which must
# resume: nothing left to run), merges with experiments/slurm/merge.sh, and checks that every
# non-timing column of the merged trials.csv equals an unsharded run's. The daemons are stopped
# and the directory removed on exit, whatever happens. Then the same results are reported by the
# program installed into a temporary prefix (cmake --install), which must use its own plot script.
#
#   bash scripts/ci/outputs.sh [RITSTAR_BINARY]      (default: build/ritstar; needs root)
set -euo pipefail
cd "$(dirname "$0")/../.."
root="$(pwd)"
bin="$(realpath "${1:-build/ritstar}")"
if [ "$(id -u)" -ne 0 ]; then
  echo "outputs.sh: error: starts munged, slurmctld and slurmd, so it needs root" >&2
  exit 2
fi
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" > /dev/null || { echo "outputs.sh: error: $tool missing (scripts/install-deps.sh installs slurm-wlm and munge)" >&2; exit 2; }
done
[ -x "$bin" ] || { echo "outputs.sh: error: $bin is not the ritstar program (build it first)" >&2; exit 2; }

work="$(mktemp -d /tmp/ritstar-slurm.XXXXXX)"
pids=()
stop() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
  if ((status != 0)); then
    echo "== Slurm test failed; the daemons' logs:" >&2
    tail -n 30 "$work"/*.log >&2 || true
  fi
  rm -rf "$work"
  exit "$status"
}
trap stop EXIT

# munge: a fresh key, and the socket in our directory (so a system munged, if any, is not used).
mkdir -p "$work/munge" "$work/state" "$work/spool"
chmod 755 "$work/munge"
mungekey --create --keyfile="$work/munge/munge.key"
socket="$work/munge/munge.socket"
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" --log-file="$work/munged.log" \
  2> "$work/munged.out" &
pids+=($!)

# Ports chosen from the process id, so two runs on one machine do not meet.
port=$((20000 + ($$ % 20000)))
host="$(hostname -s)"
cat > "$work/slurm.conf" <<CONF
ClusterName=ritstarci
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=${port}
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=${socket}
CredType=cred/munge
StateSaveLocation=${work}/state
SlurmdSpoolDir=${work}/spool
SlurmctldPidFile=${work}/slurmctld.pid
SlurmdPidFile=${work}/slurmd.pid
SlurmctldLogFile=${work}/slurmctld.log
SlurmdLogFile=${work}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=ci0 NodeAddr=127.0.0.1 NodeHostname=${host} CPUs=$(nproc) RealMemory=1024 State=UNKNOWN
PartitionName=ci Nodes=ci0 Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
slurmctld -D -i -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N ci0 -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  state="$(scontrol show node ci0 2> /dev/null | sed -n 's/.*State=\([A-Z+]*\).*/\1/p')"
  [[ "$state" == IDLE* ]] && break
  sleep 0.2
done
[[ "${state:-}" == IDLE* ]] || { echo "outputs.sh: error: the node did not come up (state '${state:-none}')" >&2; exit 1; }
echo "== a one-node Slurm cluster is up (node ci0 ${state})"

# The campaign: 2 environments x 2 planners x 3 trials, batch-limited (deterministic).
config="$work/campaign.yaml"
cat > "$config" <<YAML
name: slurm_ci
envs: [random_world_2d, diagonal_3d]
planners: [rit, bit]
protocol: {trials: 3, max_batches: 8}
YAML
out="$work/results"
submit() {
  sbatch --parsable --wait --chdir="$work" --cpus-per-task=1 --mem=64M --time=10 --output="$work/task-%A_%a.log" \
    "$@" "$root/experiments/slurm/ritstar_array.sbatch" "$config" "$out" 3
}
export RITSTAR_BIN="$bin"
submit --array=0-2 > /dev/null
for i in 1 2 3; do
  [ -f "$out/shard-$i/trials.csv" ] || { echo "outputs.sh: error: shard $i was not written" >&2; cat "$work"/task-*.log >&2; exit 1; }
done
# A re-submitted task runs the same slice and keeps its finished trials.
submit --array=2 > /dev/null
grep -q "resuming: 4 finished trials kept, 0 to run" "$work"/task-*_2.log ||
  { echo "outputs.sh: error: the re-submitted task did not resume its slice" >&2; cat "$work"/task-*_2.log >&2; exit 1; }
(cd "$work" && bash "$root/experiments/slurm/merge.sh" "$out")

"$bin" bench --config "$config" --threads 2 --no-progress --out "$work/unsharded" > /dev/null
python3 "$root/scripts/compare-results.py" "$work/unsharded" "$out/merged"
echo "== Slurm array of 3 tasks, re-submission and merge: every non-timing column equals the unsharded run's"

# The installed program draws its plots with the plot script installed beside it, not the
# source tree's (experiments/app/install_paths.hpp).
build_dir="$(dirname "$bin")"
cmake --install "$build_dir" --prefix "$work/prefix" > /dev/null
"$work/prefix/bin/ritstar" report "$out/merged" > "$work/report.log" 2>&1
grep -q "plots drawn by $work/prefix/share/ritstar/plots/plot_results.py" "$work/report.log" ||
  { echo "outputs.sh: error: the installed program did not use its installed plot script" >&2; cat "$work/report.log" >&2; exit 1; }
echo "== the installed program draws with PREFIX/share/ritstar/plots/plot_results.py"
