#!/bin/bash
# telar-cli sweep against a real Slurm scheduler: a private single-node cluster (munged,
# slurmctld, slurmd, all as root, all state under one mktemp folder, detached, stopped by
# their PIDs on exit whatever happens), a small sweep on it, one run killed and one task
# cancelled to check the failure report and the resume.
#
#   scripts/ci-slurm.sh                 the CI check (run as root after the build in build/)
#   scripts/ci-slurm.sh --run CMD...    start the cluster, run CMD with SLURM_CONF set, stop
#
# TELAR_CLI (default build/bin/telar-cli) names the binary. Debian 12: slurm-wlm and munge
# are installed with apt-get when missing. Only 127.0.0.1 is used; the ports are free ones.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
TELAR_CLI=${TELAR_CLI:-$ROOT/build/bin/telar-cli}
say() { echo "ci-slurm: $*" >&2; }
die() { say "FAILED: $*"; exit 1; }

[ "$(id -u)" = 0 ] || die "must run as root (slurmd and munged run as root here)"
[ -x "$TELAR_CLI" ] || die "no telar-cli at $TELAR_CLI (build first, or set TELAR_CLI)"

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    say "installing slurm-wlm and munge"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null
    apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

T=$(mktemp -d /tmp/telar-slurm.XXXXXX)
# munged refuses a socket folder that is not 0755 (and one writable by others).
chmod 0755 "$T"
mkdir -m 0755 "$T/munge" "$T/state" "$T/spool" "$T/work"

stop_cluster() {
    local code=$?
    for f in slurmd slurmctld munged; do
        [ -s "$T/$f.pid" ] || continue
        local pid
        pid=$(cat "$T/$f.pid")
        kill "$pid" 2>/dev/null || true
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$pid" 2>/dev/null || true
    done
    if [ "$code" != 0 ] && [ -z "${CI_SLURM_QUIET:-}" ]; then
        for f in slurmctld.log slurmd.log munged.log; do
            [ -f "$T/$f" ] && { say "--- tail of $f"; tail -n 15 "$T/$f" >&2; }
        done
    fi
    rm -rf "$T"
    exit "$code"
}
trap stop_cluster EXIT
trap 'exit 130' INT TERM

# A free loopback port: nothing answers a connect.
free_port() {
    local p
    for _ in $(seq 100); do
        p=$((20000 + RANDOM % 20000))
        if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
            echo "$p"
            return
        fi
    done
    die "no free port"
}

start_cluster() {
    local t0=$SECONDS
    dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
    chmod 0400 "$T/munge/munge.key"
    munged --force --socket="$T/munge/munge.socket" --key-file="$T/munge/munge.key" \
        --pid-file="$T/munged.pid" --log-file="$T/munged.log" --seed-file="$T/munge/seed"

    local ctld_port slurmd_port cpus
    ctld_port=$(free_port)
    slurmd_port=$(free_port)
    cpus=$(nproc)
    cat > "$T/slurm.conf" <<CONF
ClusterName=telarci
SlurmctldHost=$(hostname -s)(127.0.0.1)
MailProg=/bin/true
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc=$T/jobcomp.txt
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
EnforcePartLimits=ALL
ReturnToService=2
MinJobAge=600
NodeName=telarnode NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=telarnode Default=YES MaxTime=60 State=UP
CONF
    export SLURM_CONF=$T/slurm.conf
    slurmctld -f "$SLURM_CONF"
    slurmd -f "$SLURM_CONF" -N telarnode
    # Up when the node takes work.
    for _ in $(seq 100); do
        if timeout 2 sinfo -h -N -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
            say "cluster up in $((SECONDS - t0)) s ($cpus CPUs, state in $T)"
            return
        fi
        sleep 0.1
    done
    die "the node did not come up: $(timeout 2 sinfo -h -N -o '%T %E' 2>&1)"
}

start_cluster

if [ "${1:-}" = "--run" ]; then
    shift
    "$@"
    exit $?
fi

# --- the check ---------------------------------------------------------------------------
W=$T/work
cat > "$W/spec.json" <<'SPEC'
{"scene": "flag", "duration": 10,
 "vary": {"force.2.velocity": [[2,0,0],[4,0,0],[6,0,0],[8,0,0]], "scene.columns": [8, 12]}}
SPEC
out=$W/sweep

# 1. A sweep of 8 runs by 2 array tasks, each taking the next run left: the telar-cli of
#    the first task seen running is killed (SIGKILL: the task script records exit code 137
#    and the task goes on with the next run), then the other task is cancelled while it
#    does a run (that run leaves no status; its claim names the task). The surviving task
#    does every other run; the report names both.
say "sweep of 8 runs: killing one task's telar-cli, cancelling the other task"
"$TELAR_CLI" sweep "$W/spec.json" -o "$out" --executor slurm --time 5 --runs-per-task 4 \
    > "$W/first.out" 2> "$W/first.err" &
sweep_pid=$!
for _ in $(seq 200); do [ -s "$out/slurm/jobs" ] && break; sleep 0.05; done
[ -s "$out/slurm/jobs" ] || { kill "$sweep_pid"; die "no job id in $out/slurm/jobs"; }
job=$(head -n1 "$out/slurm/jobs")
killed=
for _ in $(seq 400); do
    read -r jid idx < <(squeue -h -r -j "$job" -t RUNNING -o '%A %K' | head -n1) || true
    if [ -n "${jid:-}" ]; then
        for p in $(scontrol listpids "$jid" telarnode 2>/dev/null | awk 'NR > 1 { print $1 }'); do
            cmd=$( (tr "\\0" " " < "/proc/$p/cmdline") 2>/dev/null) || continue
            dir=$(readlink "/proc/$p/cwd" 2>/dev/null) || continue # its run folder
            case "$cmd" in
            *"telar-cli run "*) kill -9 "$p" 2>/dev/null && killed=$idx && break 2 ;;
            esac
        done
    fi
    kill -0 "$sweep_pid" 2>/dev/null || break
    sleep 0.05
done
[ -n "$killed" ] || { kill "$sweep_pid"; die "found no running telar-cli to kill"; }
killed_folder=runs/${dir##*/runs/}
say "killed the telar-cli of task ${job}_$killed ($killed_folder)"
other=$((1 - killed))
# The other task, once it is doing a run whose status is not written yet.
cancelled=
for _ in $(seq 400); do
    for c in "$out/slurm/claims-$job"/*; do
        [ "$(cat "$c" 2>/dev/null)" = "${job}_$other" ] || continue
        n=${c##*/}
        f=$(printf 'runs/%03d' "$n")
        [ -e "$out/$f/status.json" ] && continue
        scancel "${job}_$other" && cancelled=$f && break 2
    done
    kill -0 "$sweep_pid" 2>/dev/null || break
    sleep 0.05
done
[ -n "$cancelled" ] || { kill "$sweep_pid"; die "task ${job}_$other did no run to cancel"; }
say "cancelled task ${job}_$other while it did $cancelled"
code=0
wait "$sweep_pid" || code=$?
cat "$W/first.err" >&2
[ "$code" = 5 ] || die "expected exit code 5 (runs failed), got $code"
grep -q "FAILED $killed_folder (.*): exit code 137" "$W/first.err" ||
    die "the report does not give $killed_folder with exit code 137"
grep -q "FAILED $cancelled (.*): no status.*Slurm task ${job}_$other ended CANCELLED" \
    "$W/first.err" || die "the report does not name the cancelled $cancelled and its task"
n_done=$(grep -c ',done,' "$out/results.csv" || true)
[ "$n_done" = 6 ] || die "expected 6 done runs in results.csv, found $n_done"
grep -q "^$((10#${cancelled#runs/})),.*,missing," "$out/results.csv" ||
    die "$cancelled is not listed as missing"
grep -q "^$((10#${killed_folder#runs/})),.*,failed,137," "$out/results.csv" ||
    die "$killed_folder is not listed as failed"

# 2. The resume runs only those two.
say "resume"
"$TELAR_CLI" sweep "$W/spec.json" -o "$out" --executor slurm --time 5 --runs-per-task 1 \
    > "$W/second.out" 2> "$W/second.err" || die "the resume failed: $(cat "$W/second.err")"
cat "$W/second.err" >&2
grep -q "6 already done, 2 to run on Slurm" "$W/second.err" || die "the resume did not run 2 runs"
grep -q "(2 tasks for 2 runs" "$W/second.err" || die "the resume did not submit two tasks"
n_done=$(grep -c ',done,' "$out/results.csv" || true)
[ "$n_done" = 8 ] || die "expected 8 done runs after the resume, found $n_done"

# 3. Stable order: rows by index whatever the order of completion.
[ "$(cut -d, -f1 "$out/results.csv" | tail -n +2 | tr '\n' ' ')" = "0 1 2 3 4 5 6 7 " ] ||
    die "results.csv rows are not in index order"

# 4. The fit on the cluster: the wind speed that lifts the flag's centroid to 2.3 m.
echo '{"scene": "flag", "duration": 4}' > "$W/fit.json"
"$TELAR_CLI" fit "$W/fit.json" -o "$W/fit" --executor slurm --key force.2.velocity \
    --format '{},0,0' --from 2 --to 10 --quantity cloths.0.centroid.1 --target 2.3 \
    --tolerance 0.01 --runs 4 --rounds 4 > "$W/fit.out" 2> "$W/fit.err" ||
    die "fit on Slurm failed: $(cat "$W/fit.err" "$W/fit.out")"
cat "$W/fit.out" >&2
grep -q "^fit: force.2.velocity = .* gives cloths.0.centroid.1 = " "$W/fit.out" ||
    die "fit printed no answer: $(cat "$W/fit.out")"

# 5. An impossible request is refused at once (EnforcePartLimits=ALL), not left pending.
code=0
timeout 20 "$TELAR_CLI" sweep "$W/spec.json" -o "$W/impossible" --executor slurm \
    --cpus-per-task 64 > /dev/null 2> "$W/impossible.err" || code=$?
[ "$code" = 2 ] || die "an impossible request should exit 2, got $code: $(cat "$W/impossible.err")"
grep -q "sbatch refused" "$W/impossible.err" || die "no sbatch refusal: $(cat "$W/impossible.err")"

# 6. Short runs share tasks by default (Slurm recycles a CPU about once a second): 8 runs on
#    2 CPUs are 2 tasks taking the runs in turn, every run with its own folder and status.
"$TELAR_CLI" sweep "$W/spec.json" -o "$W/grouped" --executor slurm --time 5 \
    > "$W/grouped.out" 2> "$W/grouped.err" || die "grouped sweep failed: $(cat "$W/grouped.err")"
grep -q "(2 tasks for 8 runs" "$W/grouped.err" ||
    die "8 runs on 2 CPUs were not given to 2 tasks: $(cat "$W/grouped.err")"
n_done=$(grep -c ',done,' "$W/grouped/results.csv" || true)
[ "$n_done" = 8 ] || die "expected 8 done runs in the grouped sweep, found $n_done"

say "all checks passed"
