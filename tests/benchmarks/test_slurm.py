#!/usr/bin/python3
"""ctest: the planner benchmark sharded on a real, single-node Slurm (slurmctld + slurmd + munge from Debian, as
root). Starts the daemons with a private configuration, submits benchmarks/slurm/submit.sh (an array of 2 shards,
then the merge into one Planner Arena database), waits, and checks that the merged database holds the same runs as
an unsharded run. Exits 77 (skipped) with the reason if Slurm cannot start here.

Usage: test_slurm.py HARNESS ENVIRONMENT_FILE
"""
import os
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time

SKIP = 77
SLURM_SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "benchmarks", "slurm")


def skip(reason):
    print(f"SKIPPED: {reason}")
    sys.exit(SKIP)


def solution_lengths(db):
    con = sqlite3.connect(db)
    rows = con.execute("SELECT plannerConfigs.name, runs.solution_length FROM runs JOIN plannerConfigs "
                       "ON runs.plannerid = plannerConfigs.id").fetchall()
    return sorted((name, round(length, 9) if length is not None else None) for name, length in rows)


def wait_for(predicate, seconds):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if predicate():
            return True
        time.sleep(0.5)
    return False


def start_slurm(tmp, env):
    """munged (if none runs) and Slurm's daemons on this host; returns the processes to stop, or skips."""
    if os.geteuid() != 0:
        skip("not root: slurmd and munged must run as root here")
    for tool in ("slurmctld", "slurmd", "munged", "sbatch", "scontrol", "sinfo"):
        if shutil.which(tool) is None and not os.path.exists(f"/usr/sbin/{tool}"):
            skip(f"{tool} is not installed (Debian packages slurm-wlm and munge)")
    started = []
    if subprocess.run(["pgrep", "-x", "munged"], capture_output=True).returncode != 0:
        os.makedirs("/run/munge", exist_ok=True)
        shutil.chown("/run/munge", "munge", "munge")
        r = subprocess.run(["runuser", "-u", "munge", "--", "/usr/sbin/munged"], capture_output=True, text=True)
        if r.returncode != 0:
            skip(f"munged does not start: {r.stderr.strip()}")
        started.append("munged")
    host = socket.gethostname().split(".")[0]
    conf = os.path.join(tmp, "slurm.conf")
    for d in ("state", "spool"):
        os.makedirs(os.path.join(tmp, d))
    with open(conf, "w") as f:
        f.write(f"""ClusterName=ompl_ext_test
SlurmctldHost={host}
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/slurmctld.log
SlurmdLogFile={tmp}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName={host} CPUs={os.cpu_count()} State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
""")
    env["SLURM_CONF"] = conf
    for daemon in ("slurmctld", "slurmd"):
        r = subprocess.run([f"/usr/sbin/{daemon}", "-f", conf], capture_output=True, text=True, env=env)
        if r.returncode != 0:
            skip(f"{daemon} does not start: {r.stderr.strip()}")
        started.append(daemon)
    idle = lambda: subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True,
                                  env=env).stdout.strip() == "idle"
    if not wait_for(idle, 60):
        skip("the Slurm node did not become idle within 60 s (see " + tmp + "/slurmd.log)")
    return started


def job_state(job, env):
    out = subprocess.run(["scontrol", "show", "job", job], capture_output=True, text=True, env=env).stdout
    for word in out.split():
        if word.startswith("JobState="):
            return word.split("=", 1)[1]
    return "UNKNOWN"


def main():
    harness, environment = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    env = dict(os.environ)
    tmp = tempfile.mkdtemp(prefix="ompl_ext_slurm_")
    started = []
    try:
        started = start_slurm(tmp, env)
        # RRTConnect stops at its first solution, so its runs depend on the seed only, not on timing.
        args = [environment, "--planners", "rrtconnect", "rrtstar", "--runs", "3", "--time", "0.5", "--seed", "7"]
        sharded = os.path.join(tmp, "sharded")
        r = subprocess.run([os.path.join(SLURM_SCRIPTS, "submit.sh"), "2", sharded, harness, *args],
                           capture_output=True, text=True, env=env, cwd=tmp)
        if r.returncode != 0:
            print(f"submit.sh failed: {r.stdout}{r.stderr}")
            return 1
        merge = r.stdout.strip().splitlines()[-1].split(";")[0]
        if not wait_for(lambda: job_state(merge, env) in ("COMPLETED", "FAILED", "CANCELLED", "TIMEOUT",
                                                           "NODE_FAIL", "OUT_OF_MEMORY"), 300):
            print(f"merge job {merge} did not finish within 300 s: {job_state(merge, env)}")
            return 1
        if job_state(merge, env) != "COMPLETED":
            print(f"merge job {merge}: {job_state(merge, env)}")
            return 1
        full = os.path.join(tmp, "full")
        r = subprocess.run([harness, *args, "--out", full], capture_output=True, text=True)
        if r.returncode != 0:
            print(f"unsharded run failed: {r.stderr}")
            return 1
        name = os.path.splitext(os.path.basename(environment))[0]
        subprocess.run(["ompl_benchmark_statistics", os.path.join(full, name + ".log"), "-d",
                        os.path.join(full, "benchmark.db")], capture_output=True, check=True)
        got = [row for row in solution_lengths(os.path.join(sharded, "benchmark.db")) if "RRTConnect" in row[0]]
        want = [row for row in solution_lengths(os.path.join(full, "benchmark.db")) if "RRTConnect" in row[0]]
        runs = len(solution_lengths(os.path.join(sharded, "benchmark.db")))
        if got != want or runs != 6:
            print(f"the Slurm-sharded database differs from the unsharded run: RRTConnect {got} vs {want}, "
                  f"{runs} runs in all (expected 6)")
            return 1
        print(f"Slurm: 2 array tasks and the merge completed; {runs} runs, RRTConnect's equal to an unsharded run")
        return 0
    finally:
        if shutil.which("scancel"):  # absent where Slurm is not installed (the test is then skipped)
            subprocess.run(["scancel", "--user=root"], capture_output=True, env=env)
        for daemon in reversed(started):
            pid_file = os.path.join(tmp, daemon + ".pid")
            if os.path.exists(pid_file):  # ours (munged, if we started it, is the only one: pkill)
                with open(pid_file) as f:
                    subprocess.run(["kill", f.read().strip()], capture_output=True)
            else:
                subprocess.run(["pkill", "-x", daemon], capture_output=True)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
