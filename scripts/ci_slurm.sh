#!/usr/bin/env bash
# Integration test of `spinesim study slurm` (issue 15): starts a one-node Slurm on this machine
# (scripts/slurm_localhost.sh, loopback only), runs the 4-case study test/app/study/four_cases.xml
# once locally on 2 processes and once through sbatch (a job array and the dependent gather job),
# and requires both results.csv to be identical but for the wall_s column (the only one that
# depends on the machine's load), every case "ok" and weight_N = m * 9.80665 m/s^2.
# Needs root (the Slurm daemons run as root here), as CI has. Run after scripts/test.sh (it uses
# build/spinesim, and builds it if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
scripts/install_deps.sh
[ -x build/spinesim ] || scripts/build.sh
work=$(mktemp -d /tmp/spinesim_ci_slurm.XXXXXX)
# Stop the daemons; keep the folder (logs, case folders) only when something failed.
cleanup() {
  local rc=$?
  scripts/slurm_localhost.sh stop "$work/slurm" || true
  if [ "$rc" -eq 0 ]; then rm -rf "$work"; else echo "ci_slurm: logs and case folders kept in $work" >&2; fi
}
trap cleanup EXIT
fail() { echo "ci_slurm: FAILED: $*" >&2; echo "ci_slurm: 0 passed, 1 failed"; exit 1; }

scripts/slurm_localhost.sh start "$work/slurm"
export SLURM_CONF=$work/slurm/slurm.conf
study=$root/test/app/study/four_cases.xml

t0=$(date +%s)
build/spinesim study run "$study" --out "$work/local" --jobs 2 || fail "the local run failed"
t1=$(date +%s)
submitted=$(build/spinesim study slurm "$study" --out "$work/slurm_run" --submit) || fail "study slurm --submit failed"
echo "$submitted"
gather_job=$(echo "$submitted" | sed -n 's/^submitted: case array and gather jobs \([0-9]*\) \([0-9]*\)$/\2/p')
[ -n "$gather_job" ] || fail "no gather job id in: $submitted"
for _ in $(seq 600); do
  if [ -z "$(squeue -h -j "$gather_job" 2>/dev/null)" ] && [ -s "$work/slurm_run/results.csv" ]; then break; fi
  sleep 0.5
done
t2=$(date +%s)
[ -s "$work/slurm_run/results.csv" ] || fail "no results.csv from the Slurm jobs after 300 s (see $work/slurm/slurmctld.log)"
echo "local run $((t1 - t0)) s, Slurm run $((t2 - t1)) s"

python3 - "$work/local/results.csv" "$work/slurm_run/results.csv" <<'PY' || fail "results.csv differ"
import csv, sys
def rows(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]
local, slurm = rows(sys.argv[1]), rows(sys.argv[2])
assert len(local) == 4, f"{len(local)} rows locally, expected 4"
assert local == slurm, f"local {local}\nslurm {slurm}"
for r in local:
    assert r["status"] == "ok", r
    weight = float(r["mass"]) * 9.80665
    assert abs(float(r["weight_N"]) - weight) < 1e-6 * weight, (r["weight_N"], weight)
print("results.csv: local and Slurm identical (but wall_s), 4 cases ok, weight_N = m g")
PY
echo "ci_slurm: 1 passed, 0 failed"
