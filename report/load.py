"""Step 1 of the report: the files the programs wrote, as plain records. Nothing here computes a statistic."""
import collections
import csv
import glob
import json
import os
import platform
import sqlite3
import subprocess

ENVIRONMENTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "environments")


def exists(results, name):
    return os.path.exists(os.path.join(results, name))


def rows(results, name):
    """The rows of results/NAME (a CSV with a header) as dicts of strings."""
    with open(os.path.join(results, name), newline="") as f:
        return list(csv.DictReader(f))


def settings(results, name):
    """What the program that wrote results/NAME ran with: NAME's stem + .settings.json (experiments/RunSettings.h),
    merged into one dict of its options (with the leading dashes dropped and '-' read as '_') and fixed settings.
    Raises FileNotFoundError if the program wrote none: the report does not guess settings."""
    stem = os.path.splitext(name)[0]
    with open(os.path.join(results, stem + ".settings.json")) as f:
        data = json.load(f)
    merged = {key.lstrip("-").replace("-", "_"): value for key, value in data["options"].items()}
    merged.update(data["fixed"])
    merged["program"] = data["program"]
    return merged


def machine():
    cpu = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def commit():
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def environment_value(name, keys=("optimum:",), folder=ENVIRONMENTS):
    """The first of \\keys ('optimum:', 'best_known:') that environments/NAME.yaml records on a plain line."""
    try:
        with open(os.path.join(folder, name + ".yaml")) as f:
            for line in f:
                for key in keys:
                    if line.startswith(key):
                        return float(line.split(":", 1)[1])
    except OSError:
        pass
    return None


def environment(name, folder=ENVIRONMENTS):
    """environments/NAME.yaml as a dict, or None if there is no such file."""
    import yaml
    try:
        with open(os.path.join(folder, name + ".yaml")) as f:
            return yaml.safe_load(f)
    except OSError:
        return None


def cost_curves(db):
    """{problem: {planner: [per-run list of (time, cost)]}} and {problem: time limit} from an
    ompl_benchmark_statistics database. Planners without a 'best cost' progress property (RRTConnect) get one point:
    their (simplified) solution at the time it was ready."""
    con = sqlite3.connect(db)
    cur = con.cursor()
    cols = {row[1] for row in cur.execute("PRAGMA table_info(runs)")}
    progress_cols = {row[1] for row in cur.execute("PRAGMA table_info(progress)")}
    curves = collections.defaultdict(lambda: collections.defaultdict(list))
    limits = {}
    for run_id, problem, planner, limit, solved, t, length, simp_t, simp_len in cur.execute(
            "SELECT runs.id, experiments.name, plannerConfigs.name, experiments.timelimit, runs.solved, runs.time, "
            "runs.solution_length, " + ("runs.simplification_time, runs.simplified_solution_length "
                                        if "simplified_solution_length" in cols else "NULL, NULL ") +
            "FROM runs JOIN experiments ON runs.experimentid = experiments.id "
            "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id").fetchall():
        planner = planner.replace("geometric_", "")
        limits[problem] = limit
        points = []
        if "best_cost" in progress_cols:
            points = [(pt, pc) for pt, pc in con.execute(
                "SELECT time, best_cost FROM progress WHERE runid = ? AND best_cost IS NOT NULL ORDER BY time",
                (run_id,)) if pc is not None and pc == pc and pc < 1e300]
        if not points and solved:
            if simp_len is not None and simp_t is not None:
                points = [((t or 0) + simp_t, simp_len)]
            elif length is not None:
                points = [(t or 0, length)]
        curves[problem][planner].append(points)
    return curves, limits


def experiment_settings(db):
    """The settings ompl_ext_benchmark stores with each experiment (jobs, progress_interval, motion_check,
    clearance), as {column: sorted distinct values}; empty for columns a database does not have."""
    con = sqlite3.connect(db)
    columns = {row[1] for row in con.execute("PRAGMA table_info(experiments)")}
    found = {}
    for column in ("jobs", "progress_interval", "motion_check", "clearance"):
        if column in columns:
            found[column] = sorted({row[0] for row in con.execute(f"SELECT {column} FROM experiments")}, key=str)
    return found


def planner_paths(folder):
    """{problem: {planner: [rows of numbers]}} from the .path files the harness writes (PROBLEM.PLANNER.RUN.path)."""
    paths = collections.defaultdict(lambda: collections.defaultdict(list))
    for file in glob.glob(os.path.join(folder, "*.path")):
        problem, planner, _ = os.path.basename(file)[:-5].rsplit(".", 2)
        with open(file) as f:
            states = [list(map(float, line.split())) for line in f if line.strip()]
        if states:
            paths[problem][planner].append(states)
    return paths


def json_file(results, name):
    with open(os.path.join(results, name)) as f:
        return json.load(f)
