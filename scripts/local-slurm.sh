#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, to try the workflow's `slurm` profile before a
# real cluster (docs/cohorts.md, "Running on a Slurm cluster").
#
#   scripts/local-slurm.sh up      install what is missing, write the configuration, start
#                                  munged, MariaDB, slurmdbd, slurmctld and slurmd; returns
#                                  once `sinfo` shows the node idle and `sacct` answers
#   scripts/local-slurm.sh down    stop exactly the daemons `up` started (by their pid files)
#   scripts/local-slurm.sh env     print the `export SLURM_CONF=...` line for this cluster
#   scripts/local-slurm.sh demo DIR   simulate a 4-subject cohort into DIR, run the workflow
#                                  through the `slurm` profile (one job per subject, then
#                                  the cohort job) and through the `local` profile, and exit
#                                  non-zero unless every job completed and the two agree
#
# All state (configuration, keys, the database, spool, logs, pid files) lives in one folder,
# $LOCAL_SLURM_DIR (default /tmp/spdeshape-local-slurm). Two links outside it, made only
# where nothing else is and removed by `down`, stand where Slurm 22.05 looks whatever its
# configuration says: /etc/slurm/slurm.conf (job steps) and /run/munge/munge.socket.2
# (connections to slurmdbd). Slurm's commands find the cluster through SLURM_CONF or that
# link: `eval "$(scripts/local-slurm.sh env)"`.
#
# Needs root, or a user with sudo (the daemons run as root, as `SlurmUser=root`), and the
# Debian 12 packages slurmctld, slurmd, slurmdbd, slurm-client, munge and mariadb-server
# (installed by `up` when missing). Where cgroups are not available it uses
# ProctrackType=proctrack/linuxproc and TaskPlugin=task/none; memory limits are enforced by
# the job accounting poller (JobAcctGatherParams=OverMemoryKill).
set -euo pipefail

STATE=${LOCAL_SLURM_DIR:-/tmp/spdeshape-local-slurm}
CLUSTER=spdeshape-local
CTLD_PORT=${LOCAL_SLURM_PORT:-6817}
D_PORT=$((CTLD_PORT + 1))
DBD_PORT=$((CTLD_PORT + 2))
DB_PORT=$((CTLD_PORT + 3))
HOST=$(hostname -s)

die() { echo "local-slurm: $*" >&2; exit 1; }
say() { echo "local-slurm: $*" >&2; }

if [ "$(id -u)" -eq 0 ]; then
  SUDO=
elif sudo -n true 2>/dev/null; then
  SUDO=sudo
else
  die "the daemons run as root: run this as root, or as a user with passwordless sudo (sudo -n true failed)"
fi

conf() { echo "$STATE/etc/slurm.conf"; }

write_config() {
  local cpus mem
  cpus=$(nproc)
  # Leave 1 GiB to the system; RealMemory is in MB.
  mem=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) - 1024 ))
  $SUDO mkdir -p "$STATE"/{etc,munge,mysql,run,log,ctld,spool}
  $SUDO chmod 700 "$STATE/munge"
  $SUDO tee "$(conf)" >/dev/null <<EOF
# Written by scripts/local-slurm.sh: a one-node cluster for trying spdeshape's workflow.
ClusterName=$CLUSTER
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmctldPort=$CTLD_PORT
SlurmdPort=$D_PORT
AuthType=auth/munge
AuthInfo=socket=$STATE/run/munge.socket
CredType=cred/munge
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$STATE/run/slurmctld.pid
SlurmdPidFile=$STATE/run/slurmd.pid
SlurmctldLogFile=$STATE/log/slurmctld.log
SlurmdLogFile=$STATE/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=1
JobAcctGatherParams=OverMemoryKill
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=127.0.0.1
AccountingStoragePort=$DBD_PORT
# Keep each job's comment (the Slurm plugin writes the rule and the subject id there) in sacct.
AccountingStoreFlags=job_comment
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  $SUDO tee "$STATE/etc/slurmdbd.conf" >/dev/null <<EOF
# Written by scripts/local-slurm.sh.
AuthType=auth/munge
AuthInfo=socket=$STATE/run/munge.socket
DbdHost=$HOST
DbdAddr=127.0.0.1
DbdPort=$DBD_PORT
SlurmUser=root
PidFile=$STATE/run/slurmdbd.pid
LogFile=$STATE/log/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$DB_PORT
StorageUser=slurm
StoragePass=local-slurm
StorageLoc=slurm_acct_db
EOF
  $SUDO chmod 600 "$STATE/etc/slurmdbd.conf"
  if [ -S /run/munge/munge.socket.2 ] && [ ! -L /run/munge/munge.socket.2 ] && $SUDO test -s /etc/munge/munge.key; then
    # The system's munged (started by its package, say) owns MUNGE's default socket, which
    # Slurm 22.05 uses for slurmdbd whatever AuthInfo says: share its key.
    $SUDO install -m 400 /etc/munge/munge.key "$STATE/munge/munge.key"
  fi
  $SUDO test -s "$STATE/munge/munge.key" || $SUDO sh -c "dd if=/dev/urandom bs=1 count=1024 of='$STATE/munge/munge.key' 2>/dev/null"
  $SUDO chmod 400 "$STATE/munge/munge.key"
}

install_missing() {
  local missing=
  for p in slurmctld slurmd slurmdbd slurm-client munge mariadb-server; do
    dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
  done
  if [ -n "$missing" ]; then
    command -v apt-get >/dev/null || die "missing packages:$missing; install them (Debian 12: apt-get install$missing)"
    say "installing$missing"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
  fi
}

alive() { $SUDO test -s "$1" && $SUDO kill -0 "$($SUDO cat "$1")" 2>/dev/null; }

# Waits up to $2 seconds for the command $1 to succeed.
wait_for() {
  local i
  for i in $(seq 1 "$(( $2 * 4 ))"); do
    if eval "$1" >/dev/null 2>&1; then return 0; fi
    sleep 0.25
  done
  return 1
}

db() { $SUDO mariadb --socket="$STATE/mysql/mysql.sock" -u root "$@"; }

up() {
  install_missing
  write_config
  export SLURM_CONF
  SLURM_CONF=$(conf)
  if ! alive "$STATE/run/munged.pid"; then
    $SUDO munged --force --key-file="$STATE/munge/munge.key" \
      --socket="$STATE/run/munge.socket" --pid-file="$STATE/run/munged.pid" \
      --log-file="$STATE/log/munged.log" --seed-file="$STATE/munge/munge.seed"
  fi
  wait_for "[ -S '$STATE/run/munge.socket' ]" 10 || die "munged did not start; see $STATE/log/munged.log"
  # Slurm 22.05's connections to slurmdbd (sacctmgr, sacct, slurmctld) use MUNGE's default
  # socket whatever AuthInfo says: the one file outside $STATE is a link to ours there,
  # made only when no other munged owns that path, and removed by `down`.
  if [ ! -e /run/munge/munge.socket.2 ] || [ -L /run/munge/munge.socket.2 ]; then
    $SUDO mkdir -p /run/munge
    $SUDO ln -sfn "$STATE/run/munge.socket" /run/munge/munge.socket.2
    $SUDO touch "$STATE/run/munge-link"
  else
    say "the system's MUNGE daemon owns /run/munge/munge.socket.2; this cluster shares its key (/etc/munge/munge.key)"
  fi
  if [ ! -d "$STATE/mysql/mysql" ]; then
    $SUDO sh -c "mariadb-install-db --datadir='$STATE/mysql/data' --user=root --auth-root-authentication-method=socket \
      >'$STATE/log/mariadb-install.log' 2>&1" || die "mariadb-install-db failed; see $STATE/log/mariadb-install.log"
    $SUDO mkdir -p "$STATE/mysql/mysql"
  fi
  if ! alive "$STATE/run/mariadb.pid"; then
    $SUDO sh -c "mariadbd --no-defaults --user=root --datadir='$STATE/mysql/data' \
      --socket='$STATE/mysql/mysql.sock' --pid-file='$STATE/run/mariadb.pid' \
      --bind-address=127.0.0.1 --port=$DB_PORT --log-error='$STATE/log/mariadb.log' \
      --innodb-buffer-pool-size=64M >/dev/null 2>&1 &"
  fi
  wait_for "db -e 'select 1'" 60 || die "MariaDB did not start; see $STATE/log/mariadb.log"
  db -e "CREATE DATABASE IF NOT EXISTS slurm_acct_db;
         CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY 'local-slurm';
         GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';"
  if ! alive "$STATE/run/slurmdbd.pid"; then
    # slurmdbd reads slurmdbd.conf beside the slurm.conf that SLURM_CONF names.
    $SUDO env SLURM_CONF="$SLURM_CONF" slurmdbd
  fi
  wait_for "sacctmgr -n show cluster" 60 || die "slurmdbd did not answer; see $STATE/log/slurmdbd.log"
  sacctmgr -n -P show cluster format=cluster | grep -qx "$CLUSTER" || $SUDO env SLURM_CONF="$SLURM_CONF" sacctmgr -i add cluster "$CLUSTER" >/dev/null
  # Job steps (srun inside a batch job, as Snakemake's jobs run) look for the configuration
  # at Slurm's default path, not SLURM_CONF: link /etc/slurm/slurm.conf to ours when no other
  # configuration is there; `down` removes the link.
  if [ ! -e /etc/slurm/slurm.conf ] || [ -L /etc/slurm/slurm.conf ]; then
    $SUDO mkdir -p /etc/slurm
    $SUDO ln -sfn "$SLURM_CONF" /etc/slurm/slurm.conf
    $SUDO touch "$STATE/run/conf-link"
  else
    say "/etc/slurm/slurm.conf belongs to another cluster: job steps will use it, not $SLURM_CONF"
  fi
  if ! alive "$STATE/run/slurmctld.pid"; then
    $SUDO env SLURM_CONF="$SLURM_CONF" slurmctld -f "$SLURM_CONF"
  fi
  if ! alive "$STATE/run/slurmd.pid"; then
    $SUDO env SLURM_CONF="$SLURM_CONF" slurmd -f "$SLURM_CONF"
  fi
  wait_for "sinfo -h -o %t | grep -qx idle" 60 \
    || die "the node did not become idle: $(sinfo -h -o '%t %E' 2>&1); see $STATE/log/slurmctld.log and slurmd.log"
  wait_for "sacct -n -X -S now-1hour" 30 || die "sacct does not answer; see $STATE/log/slurmdbd.log"
  say "up: $(sinfo -h -o '%P %D %t %c CPUs %m MB') (state in $STATE)"
  echo "export SLURM_CONF=$SLURM_CONF"
}

down() {
  local name pid
  for name in slurmd slurmctld slurmdbd mariadb munged; do
    if alive "$STATE/run/$name.pid"; then
      pid=$($SUDO cat "$STATE/run/$name.pid")
      $SUDO kill "$pid"
      wait_for "! $SUDO kill -0 $pid" 30 || $SUDO kill -9 "$pid" 2>/dev/null || true
      say "stopped $name ($pid)"
    fi
    $SUDO rm -f "$STATE/run/$name.pid"
  done
  if [ -e "$STATE/run/conf-link" ]; then
    $SUDO rm -f /etc/slurm/slurm.conf "$STATE/run/conf-link"
  fi
  if [ -e "$STATE/run/munge-link" ]; then
    $SUDO rm -f /run/munge/munge.socket.2 "$STATE/run/munge-link"
  fi
}

# Finds spdeshape and snakemake, starts the cluster, simulates 4 subjects into $1/sim and
# writes a workflow config $1/NAME.yaml per name given after it.
prepare() {
  local dir=$1
  shift
  root=$(cd "$(dirname "$0")/.." && pwd)
  # SPDESHAPE, else the newest build of this checkout, else the one on the PATH.
  exe=${SPDESHAPE:-$(ls -t "$root/target/release/spdeshape" "$root/target/debug/spdeshape" 2>/dev/null | head -1)}
  [ -n "$exe" ] || exe=$(command -v spdeshape || true)
  [ -n "$exe" ] && [ -x "$exe" ] || die "no spdeshape executable: build it (cargo build --release) or set SPDESHAPE"
  smk=${SNAKEMAKE:-}
  local c
  for c in "$root/target/pyenv/bin/snakemake" "$(command -v snakemake || true)"; do
    [ -n "$smk" ] && break
    [ -n "$c" ] && [ -x "$c" ] && smk=$c
  done
  [ -n "$smk" ] && [ -x "$smk" ] || die "no snakemake with the Slurm plugin: pip install snakemake snakemake-executor-plugin-slurm, or set SNAKEMAKE"
  py=$(dirname "$smk")/python
  [ -x "$py" ] || py=python3
  up >/dev/null
  export SLURM_CONF
  SLURM_CONF=$(conf)
  mkdir -p "$dir"
  DIR=$(cd "$dir" && pwd)
  [ -s "$DIR/sim/manifest.tsv" ] || "$exe" -q simulate cohort --pial "$root/tests/data/fsaverage5/pial_right.gii.gz" \
    --white "$root/tests/data/fsaverage5/white_right.gii.gz" --per-group 2 --effect 0.4 -o "$DIR/sim"
  local name
  for name in "$@"; do
    {
      echo "manifest: $DIR/sim/manifest.tsv"
      echo "output: $DIR/$name"
      echo "spdeshape: $exe"
      echo 'subject_options: "--max-volume 20 -k 12 --landmarks 20"'
      echo 'classify_options: "--features thickness --landmarks 0 --groups AD,CU --folds 2 --repeats 1"'
      echo "subject_threads: 1"
      echo "cohort_mem_mb: 2000"
      echo "cohort_runtime: 10"
    } >"$DIR/$name.yaml"
  done
}

# Sets `cmd` to the Snakemake call for config $1 through profile $2 (more snakemake options
# after them).
workflow_cmd() {
  local name=$1 profile=$2
  shift 2
  cmd=("$smk" -s "$root/workflow/Snakefile" --configfile "$DIR/$name.yaml"
    --profile "$root/workflow/profiles/$profile" --cores 2)
  # The first status check after 5 s, not 40: these jobs take seconds.
  [ "$profile" = slurm ] && cmd+=(--default-resources slurm_account=root slurm_partition=local
    --slurm-init-seconds-before-status-checks 5)
  cmd+=("$@")
}

# Runs the workflow of config $1 through profile $2 (more snakemake options after them).
workflow() {
  workflow_cmd "$@"
  (cd "$DIR" && exec "${cmd[@]}")
}

# Starts the workflow of config $1 in the background, its output into $DIR/$1.log, its pid
# in `smk_pid`; with job control on, so that it takes SIGINT as from a terminal.
workflow_bg() {
  workflow_cmd "$1" slurm
  set -m
  (cd "$DIR" && exec "${cmd[@]}") >>"$DIR/$1.log" 2>&1 &
  smk_pid=$!
  set +m
}

# The Slurm jobs since $1: "JOBID STATE COMMENT" lines.
jobs_since() { sacct -n -X -P -S "$1" -o jobid,state,comment | tr '|' ' '; }

demo() {
  [ -n "${1:-}" ] || die "usage: scripts/local-slurm.sh demo DIR"
  prepare "$1" slurm local
  local since profile
  since=$(date +%Y-%m-%dT%H:%M:%S)
  for profile in slurm local; do
    say "running the workflow through the $profile profile"
    workflow "$profile" "$profile" >"$DIR/$profile.log" 2>&1 || die "the $profile run failed; see $DIR/$profile.log"
  done
  local jobs done_jobs
  jobs=$(jobs_since "$since" | grep -c . || true)
  done_jobs=$(jobs_since "$since" | grep -c " COMPLETED " || true)
  sacct -X -S "$since" -o jobid,comment%40,state,elapsed
  [ "$jobs" -eq 5 ] && [ "$done_jobs" -eq 5 ] \
    || die "expected 5 completed Slurm jobs (4 subjects and the cohort), sacct lists $done_jobs completed of $jobs"
  cmp "$DIR/slurm/report.tsv" "$DIR/local/report.tsv" || die "the Slurm and local runs' report.tsv differ"
  local id f
  for id in $(cut -f1 "$DIR/sim/manifest.tsv" | tail -n +2); do
    for f in spectrum.tsv thickness.shape.gii siwks.npy landmarks.tsv; do
      cmp "$DIR/slurm/subjects/$id/$f" "$DIR/local/subjects/$id/$f" \
        || die "subject $id: $f differs between the Slurm and the local run"
    done
  done
  say "demo: 5 Slurm jobs completed, and the results equal the local profile's ($DIR)"
}

# The id in a job's comment (rule_subject_wildcards_ID): "JOBID STATE ID" lines of the
# subject jobs since $1.
subject_jobs_since() { jobs_since "$1" | sed -n 's/ rule_subject_wildcards_\(.*\)$/ \1/p'; }

# Waits up to $2 seconds for the file $1.
wait_file() { wait_for "[ -e '$1' ]" "$2"; }

# The three faults of a real cluster, each on the local one (docs/cohorts.md, "Running on a
# Slurm cluster"):
#   1. a subject job killed by scancel after its mesh stage is retried, and the rerun
#      resumes (its summary says the mesh stage did not run again);
#   2. a subject job over its memory limit fails, and Snakemake's error names the subject;
#   3. a workflow interrupted (SIGINT) and started again submits only the subjects that had
#      not completed, and the cohort job.
faults() {
  [ -n "${1:-}" ] || die "usage: scripts/local-slurm.sh faults DIR"
  prepare "$1" cancel memory interrupt
  rm -rf "$DIR/cancel" "$DIR/memory" "$DIR/interrupt" "$DIR"/{cancel,memory,interrupt}.log
  local since id job ids first n
  ids=$(cut -f1 "$DIR/sim/manifest.tsv" | tail -n +2)
  first=$(echo "$ids" | head -1)
  # 1. scancel. Heavier options after the mesh (more pairs) leave time to cancel the job
  # between its mesh stage and its end.
  sed -i 's/^subject_options: .*/subject_options: "--max-volume 20 -k 150 --landmarks 100"/' "$DIR/cancel.yaml"
  since=$(date +%Y-%m-%dT%H:%M:%S)
  say "fault 1: scancel of subject $first after its mesh stage"
  local smk_pid
  workflow_bg cancel
  wait_file "$DIR/cancel/subjects/$first/gm.json" 300 || die "subject $first did not mesh; see $DIR/cancel.log"
  # sacct has a job's comment once it ended; squeue has it while it runs.
  job=$(squeue -h -t RUNNING -o '%i %k' | awk -v c="rule_subject_wildcards_$first" '$2 == c {print $1}' | head -1)
  [ -n "$job" ] || die "no running job of subject $first in squeue"
  scancel "$job"
  wait "$smk_pid" || die "the workflow did not recover from the cancelled job $job; see $DIR/cancel.log"
  subject_jobs_since "$since" | awk -v id="$first" '$NF == id' | sort -n >"$DIR/cancel.jobs"
  grep -q "^$job CANCELLED" "$DIR/cancel.jobs" || die "job $job is not CANCELLED in sacct: $(cat "$DIR/cancel.jobs")"
  grep -q " COMPLETED $first\$" "$DIR/cancel.jobs" || die "subject $first was not run again to completion: $(cat "$DIR/cancel.jobs")"
  # The rerun's summary: the mesh stage, finished before the cancel, did not run again (the
  # stages after it ran again unless the cancel came after them too).
  local reran
  reran=$("$py" - "$DIR/cancel/subjects/$first/summary.json" <<'PY'
import json, sys
stages = json.load(open(sys.argv[1]))["stages"]
if next(s for s in stages if s["stage"] == "gm-mesh")["ran"]:
    sys.exit(1)
print(" ".join(s["stage"] for s in stages if s["ran"]) or "none")
PY
) || die "subject $first's rerun ran its mesh stage again instead of resuming it"
  say "fault 1: job $job CANCELLED, retried as $(awk '$2 == "COMPLETED" {print $1}' "$DIR/cancel.jobs"); the mesh stage resumed, the rerun ran: $reran"
  # 2. Over the memory limit: 40 MB, one attempt.
  since=$(date +%Y-%m-%dT%H:%M:%S)
  say "fault 2: subject $first with 40 MB"
  if workflow memory slurm --retries 0 --config subject_mem_mb=40 -- "$DIR/memory/subjects/$first/summary.json" >"$DIR/memory.log" 2>&1; then
    die "subject $first ran in 40 MB; see $DIR/memory.log"
  fi
  job=$(subject_jobs_since "$since" | awk -v id="$first" '$NF == id {print $1 " " $2}' | head -1)
  case "$job" in
    *" OUT_OF_MEMORY"|*" FAILED") ;;
    *) die "the job of subject $first over its memory limit is '$job' in sacct" ;;
  esac
  # Snakemake's error block names the subject's output and log, under subjects/ID/.
  sed -n '/Error in rule subject/,/external_jobid/p' "$DIR/memory.log" | grep -q "subjects/$first/summary.json" \
    || die "Snakemake's error does not name subject $first; see $DIR/memory.log"
  local why
  why=$(grep -hs "exceeded memory limit" "$DIR/.snakemake/slurm_logs/rule_subject/$first/${job%% *}.log" | head -1)
  [ -n "$why" ] || die "the Slurm log of job ${job%% *} (named in Snakemake's error) does not say it exceeded its memory"
  say "fault 2: job $job, reported by Snakemake as subject $first; its Slurm log: ${why#*error: }"
  # 3. Interrupted once the first subject completed, then started again.
  since=$(date +%Y-%m-%dT%H:%M:%S)
  say "fault 3: interrupt after the first subject, then restart"
  workflow_bg interrupt
  wait_for "subject_jobs_since $since | grep -q ' COMPLETED '" 300 || die "no subject completed; see $DIR/interrupt.log"
  kill -INT "$smk_pid"
  wait "$smk_pid" || true
  wait_for "! squeue -h | grep -q ." 60 || die "jobs still queued after the interrupt: $(squeue -h)"
  # Finished as `cohort run` counts it (a job cancelled as it ended may have finished).
  "$py" - "$DIR/interrupt" $ids >"$DIR/interrupt.done" <<'PY'
import json, os, sys
out = sys.argv[1]
for i in sys.argv[2:]:
    try:
        st = json.load(open(os.path.join(out, "status", i + ".json")))["status"]
    except OSError:
        continue
    if st == "done" and os.path.isfile(os.path.join(out, "subjects", i, "summary.json")):
        print(i)
PY
  n=$(grep -c . "$DIR/interrupt.done" || true)
  [ "$n" -ge 1 ] && [ "$n" -lt 4 ] || die "expected 1-3 subjects finished before the interrupt, found $n"
  since=$(date +%Y-%m-%dT%H:%M:%S)
  sleep 1
  workflow interrupt slurm >>"$DIR/interrupt.log" 2>&1 || die "the restarted workflow failed; see $DIR/interrupt.log"
  subject_jobs_since "$since" | awk '{print $NF}' | sort >"$DIR/interrupt.rerun"
  echo "$ids" | sort | comm -23 - <(sort "$DIR/interrupt.done") >"$DIR/interrupt.expected"
  cmp -s "$DIR/interrupt.rerun" "$DIR/interrupt.expected" \
    || die "the restart submitted subjects [$(tr '\n' ' ' <"$DIR/interrupt.rerun")], expected the unfinished [$(tr '\n' ' ' <"$DIR/interrupt.expected")]"
  [ "$(jobs_since "$since" | grep -c ' rule_cohort')" -eq 1 ] || die "the restart did not run the cohort job once"
  say "fault 3: $n subjects finished before the interrupt; the restart submitted only [$(tr '\n' ' ' <"$DIR/interrupt.rerun")] and the cohort job"
  say "faults: all three passed ($DIR)"
}

case "${1:-}" in
  up) up ;;
  down) down ;;
  env) echo "export SLURM_CONF=$(conf)" ;;
  demo) demo "${2:-}" ;;
  faults) faults "${2:-}" ;;
  *) die "usage: scripts/local-slurm.sh up|down|env|demo DIR|faults DIR" ;;
esac
