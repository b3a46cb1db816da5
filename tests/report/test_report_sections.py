#!/usr/bin/python3
"""ctest: each section of report/make_report.py (load → compute → render) on the small fixtures in
tests/data/report, whose figures are chosen so that the expected numbers can be worked out by hand (see the
comments in each test). The settings files there differ from the programs' defaults on purpose: the rendered
prose must show the fixture's values, so a section that restates a setting instead of reading it fails.

Usage: test_report_sections.py SOURCE_DIR
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

SOURCE = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
sys.path.insert(0, os.path.join(SOURCE, "report"))
import make_report  # noqa: E402
import compute  # noqa: E402
import load  # noqa: E402
import render  # noqa: E402

FIXTURES = os.path.join(SOURCE, "tests", "data", "report")


def log_blocks(log):
    """{planner: (property names, run lines, progress run lines)}, read from an OMPL benchmark log's own format."""
    with open(log) as f:
        lines = f.read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.endswith(" planners") and line.split()[0].isdigit())
    out, i = {}, start + 1
    while i < len(lines):
        name = lines[i].replace("geometric_", "")
        i += int(lines[i + 1].split()[0]) + 2
        count = int(lines[i].split()[0])
        names = lines[i + 1:i + 1 + count]
        i += 1 + count
        runs = int(lines[i].split()[0])
        run_lines = lines[i + 1:i + 1 + runs]
        i += 1 + runs
        progress = []
        if lines[i] != ".":
            i += int(lines[i].split()[0]) + 1
            n = int(lines[i].split()[0])
            progress = lines[i + 1:i + 1 + n]
            i += 1 + n
        out[name] = (names, run_lines, progress)
        i += 1  # "."
    return out


class Section(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.results = os.path.join(self.tmp.name, "results")
        shutil.copytree(FIXTURES, self.results)

    def tearDown(self):
        self.tmp.cleanup()

    def rendered(self, section):
        out = []
        section(self.results, out)
        return "\n".join(out)


class Load(Section):
    def test_settings_merge_options_and_fixed_values(self):
        settings = load.settings(self.results, "paper_iterations.csv")
        self.assertEqual(settings["program"], "ompl_ext_paper")
        self.assertEqual(settings["step_fraction"], 0.02)  # "--step-fraction" read as step_fraction
        self.assertEqual(settings["paper_r2"], {"separation": 0.5, "shuttle": True})

    def test_missing_settings_raise_instead_of_guessing(self):
        os.remove(os.path.join(self.results, "stress.settings.json"))
        with self.assertRaises(FileNotFoundError):
            load.settings(self.results, "stress.csv")


class Paper(Section):
    def test_trips_to_tolerance_and_prose_from_settings(self):
        figures = compute.paper(load.rows(self.results, "paper_iterations.csv"))["paper_r2"]
        self.assertEqual(figures["within_1pct"], 6)  # ratio 1.009 at trip 6
        self.assertEqual(figures["within_01pct"], 8)  # ratio 1.0009 at trip 8
        self.assertAlmostEqual(figures["excess_after_7"], 0.004)
        text = self.rendered(make_report.paper_section)
        self.assertIn("step ε = Δ/50", text)
        self.assertIn("R² (§3), Δ = 0.5, optimum 2.000000", text)
        self.assertIn("Shuttling (even trips drive back): paper_r2", text)
        self.assertTrue(os.path.exists(os.path.join(self.results, "paper_r2.png")))


class OpenSpace(Section):
    def test_ratios_times_and_settings(self):
        rows = compute.open_space_comparison(load.rows(self.results, "optimizer_comparison.csv"))["rows"]
        lp = next(r for r in rows if r["method"] == "LocalPursuit")
        self.assertAlmostEqual(lp["median_ratio"], (1.01 + 1.02) / 2)
        self.assertAlmostEqual(lp["time_ratio"], 2.0)  # per-path ratios 3 and 1
        self.assertAlmostEqual(lp["input_check_share"], 0.375)  # shares 0.5 and 0.25
        self.assertEqual((lp["valid"], lp["count"]), (1, 2))
        text = self.rendered(make_report.open_space_section)
        self.assertIn("median wall time of 7 repetitions", text)
        self.assertIn("Δ = L₀/10 with ε = Δ/8", text)


class Spaces(Section):
    def test_ratios_to_simplify_max_counts_and_settings(self):
        rows = compute.spaces_comparison(load.rows(self.results, "spaces_comparison.csv"))["rows"]
        lp = next(r for r in rows if r["method"] == "LocalPursuit")
        self.assertAlmostEqual(lp["length_ratio"], (0.98 + 1.05) / 2)  # 9.8/10 and 12.6/12
        self.assertEqual(lp["shorter"], 1)
        self.assertAlmostEqual(lp["time_ratio"], 1.25)  # per-path ratios 2 and 0.5
        self.assertAlmostEqual(lp["checks_per_motion"], 16.0)  # 60/3 and 48/4
        self.assertEqual((lp["valid"], lp["valid_independent"], lp["count"]), (2, 1, 2))
        text = self.rendered(make_report.spaces_section)
        self.assertIn("kept 0.07 from ball obstacles", text)
        self.assertIn("at steps of 0.3", text)
        self.assertIn("median wall time of 7 repetitions", text)
        self.assertIn("| r3_balls | LocalPursuit | 1.0150 | 1/2 | 2/2 | 1/2 | 1500.0 | 1.25 | 16.0 |", text)


class Obstacles(Section):
    def test_reference_is_the_shortest_strictly_valid_output(self):
        figures = compute.obstacle_comparison(load.rows(self.results, "obstacle_comparison.csv"))
        self.assertEqual(figures["references"]["maze [certified]"], (9.0, "best known"))
        lp = next(r for r in figures["rows"] if r["method"] == "LocalPursuit")
        self.assertAlmostEqual(lp["median_ratio"], (1.0 + 8.5 / 9) / 2)
        self.assertAlmostEqual(lp["time_ratio"], 2.5)  # 4 and 1
        self.assertEqual(lp["to_simplifymax"], (0.002, 1))
        self.assertAlmostEqual(lp["checks_per_motion"], (20 + 15) / 2)  # 100 / 5 motions, 60 / 4
        self.assertEqual((lp["valid"], lp["valid_strict"], lp["valid_fine"]), (2, 1, 2))
        text = self.rendered(make_report.obstacle_section)
        self.assertIn("at 40 samples per resolution step", text)
        self.assertIn("at most 3 s in obstacle_comparison.csv per optimisation", text)
        self.assertIn("with 12 tangent segments per corner arc", text)
        self.assertIn("| boxes | 0.1 | 10.500000 | 1.05000 |", text)

    def test_optimal_class_counts_worlds_within_the_tolerance(self):
        # World 0: simplifyMax 10.5 / 10, LocalPursuit 10.005 / 10 (within 0.1%); world 1: 12 / 12 and 12.024 / 12
        # (0.2% above), LocalPursuit's fine check failing there. Time: 2 ms over 1 ms and 3 over 2.
        figures = compute.optimal_class(load.rows(self.results, "optimal_class.csv"))
        smax, lp, tight = figures["rows"]
        self.assertEqual((smax["method"], lp["method"]), ("simplifyMax", "LocalPursuit"))
        # LocalPursuit(tight): 10.0001 / 10 and 12.006 / 12, both within 0.1%; 4 ms over 1 and 6 over 2.
        self.assertEqual((tight["method"], tight["within"]), ("LocalPursuit(tight)", 2))
        self.assertAlmostEqual(tight["time_ratio"], 3.5)
        self.assertEqual((lp["worlds"], lp["within"], smax["within"]), (2, 1, 1))
        self.assertAlmostEqual(lp["median_ratio"], (1.0005 + 1.002) / 2)
        self.assertAlmostEqual(lp["max_ratio"], 1.002)
        self.assertAlmostEqual(lp["time_ratio"], 1.75)
        self.assertEqual((lp["valid"], lp["valid_fine"]), (2, 1))
        text = self.rendered(make_report.obstacle_section)
        self.assertIn("random ones with 9 boxes of sides 0.25 to 1.5", text)
        self.assertIn("inflated by a further 0.03", text)
        self.assertIn("moved up to 0.2 sideways", text)
        self.assertIn("at 40 samples per resolution step", text)
        self.assertIn("| LocalPursuit | 1/2 | 1.001250 | 1.002000 | 2/2 | 1/2 | 2.50 | 1.75 |", text)
        self.assertIn("LocalPursuit(tight) with relative_tolerance 1e-07", text)


class Planners(Section):
    def test_planner_table_from_a_fixed_log(self):
        """tests/data/small_benchmark.log (boxes_r2, RRTConnect and LocalPursuitPlanner, 3 runs of 0.2 s), turned
        into a database by ompl_benchmark_statistics: the table's cost at 0.1 s equals the median, worked out
        here from the log's own lines, of each run's best cost by then over boxes_r2's optimum."""
        log = os.path.join(SOURCE, "tests", "data", "small_benchmark.log")
        subprocess.run(["ompl_benchmark_statistics", log, "-d", os.path.join(self.results, "benchmark.db")],
                       check=True, capture_output=True)
        reference = load.environment_value("boxes_r2")
        costs = []
        for line in log_blocks(log)["LocalPursuitPlanner"][2]:
            samples = [s.split(",") for s in line.split(";") if s]
            costs.append(min(float(c) for c, _, t, _ in samples if float(t) <= 0.1))
        expected = sorted(costs)[1] / reference
        text = self.rendered(make_report.planner_section)
        self.assertIn(f"### boxes_r2 (reference {reference:.4f}, 3 runs, 0.2 s per run)", text)
        self.assertIn(f"| LocalPursuitPlanner | {expected:.4f} (3/3) |", text)

    def test_headline_compares_our_best_configuration_with_the_best_rival(self):
        # Runs as (time, cost) points. Our plain configuration reaches 1.05 at 1 s, the BIT*-seeded one 1.0 at 1 s
        # but solves only 2 of 3 runs by then; RRT* reaches 1.1 by 10 s; RRTConnect solves all at 0.5 s, and at
        # 10 s nothing is below 1.0.
        curves = {"w": {"LocalPursuitPlanner": [[(0.5, 1.2), (1.0, 1.05)]] * 3,
                        "LocalPursuitPlanner_BITstar": [[(0.9, 1.0)], [(0.9, 1.0)], [(2.0, 1.0)]],
                        "RRTConnect": [[(0.5, 1.3)]] * 3,
                        "RRTstar": [[(0.5, 1.5), (9.0, 1.1)]] * 3,
                        "AITstar": [[(0.5, 1.4), (9.0, 1.2)]] * 3}}
        head = compute.headline(curves, {"w": 10.0}, {"w": 1.0})
        row = head["rows"][0]
        self.assertEqual(row["ours_1s"], "LocalPursuitPlanner_BITstar")
        self.assertAlmostEqual(row["ratio"], 1.0 / 1.1)
        self.assertTrue(row["at_or_below"])
        self.assertTrue(row["lowest_at_last"])
        self.assertEqual(row["solved_1s"], (2, 3, 3, 3))
        self.assertEqual(row["cells"][1][1], "LocalPursuitPlanner_BITstar")  # ours best at 1 s
        self.assertEqual(row["cells"][2][3], "RRTstar")  # the best rival at 10 s
        self.assertEqual(compute.cost_at([(0.5, 2.0)], 0.4), math.inf)
        # A rival below ours at 10 s: not the lowest.
        curves["w"]["BITstar"] = [[(5.0, 0.99)]] * 3
        self.assertFalse(compute.headline(curves, {"w": 10.0}, {"w": 1.0})["rows"][0]["lowest_at_last"])


class SpatialPlanners(Section):
    def test_section_pictures_and_lengths_in_three_dimensions(self):
        """tests/data/report/logs_se3 (office_se3, RRTConnect and LocalPursuitPlanner, 2 runs of 0.5 s each, from
        ompl_ext_benchmark): the SE(3) section has its own heading, tables and plot names, and its path picture;
        shortest paths there are measured in x, y and z."""
        log = os.path.join(self.results, "logs_se3", "office_se3.log")
        subprocess.run(["ompl_benchmark_statistics", log, "-d", os.path.join(self.results, "se3_benchmark.db")],
                       check=True, capture_output=True)
        text = self.rendered(make_report.spatial_planner_section)
        self.assertIn("## Planners on SE(3) rigid bodies", text)
        self.assertIn("### office_se3 (reference", text)
        for png in ("se3_planners_cost_vs_time.png", "se3_planners_success_and_final.png",
                    "planners_paths_office_se3.png"):
            self.assertIn(f"({png})", text)
            self.assertTrue(os.path.exists(os.path.join(self.results, png)), png)
        # A 3-4-12 step is 13 long in space, 5 in the plane.
        step = {"w": {"p": [[[0, 0, 0, 0, 0, 0, 1], [3, 4, 12, 0, 0, 0, 1]]]}}
        self.assertAlmostEqual(compute.shortest_paths(step, dimensions=3)["w"]["p"][0], 13.0)
        self.assertAlmostEqual(compute.shortest_paths(step)["w"]["p"][0], 5.0)


class Scaling(Section):
    def test_table_and_settings(self):
        figures = compute.scaling(load.rows(self.results, "scaling.csv"))
        self.assertEqual(figures["sizes"], [10, 100])
        self.assertAlmostEqual(figures["methods"]["simplifyMax"][100][1], 1.1)
        text = self.rendered(make_report.scaling_section)
        self.assertIn("one repetition at n ≥ 100", text)
        self.assertIn("| LocalPursuit | 2.000 (1.0000) | – |", text)


class Terrain(Section):
    def test_trips_settings_and_distance_benchmark(self):
        trips = compute.terrain_trips(load.rows(self.results, "terrain_iterations.csv"))
        wandering = trips[("terrain_corrugated", "wandering")]
        self.assertEqual((wandering["to_1pct"], wandering["to_05pct"], wandering["last"]), (2, 2, 2))
        self.assertEqual(trips[("terrain_corrugated", "chart_line")]["to_1pct"], 1)
        text = self.rendered(make_report.terrain_section)
        self.assertIn("Δ = 1.5 m along the surface and ε = Δ/5, shuttling", text)
        self.assertIn("relative to the default (8 pieces per feature length)", text)
        self.assertIn("over 32 pairs", text)
        self.assertIn("| 4 | 1 | 0.25 | 1.0e-03 |", text)

    def test_headline_of_the_terrain_planners(self):
        """tests/data/report/logs_terrain (terrain_corrugated, RRTConnect, RRT* and LocalPursuitPlanner, 2 runs of
        1.2 s each, from ompl_ext_benchmark), turned into a database by ompl_benchmark_statistics: the terrain section
        has the planar section's headline, and LPP*'s entry at 1 s is the median, worked out here from the log's
        own lines, of each run's best cost by then over the environment's reference."""
        log = os.path.join(self.results, "logs_terrain", "terrain_corrugated.log")
        subprocess.run(["ompl_benchmark_statistics", log, "-d", os.path.join(self.results, "terrain_benchmark.db")],
                       check=True, capture_output=True)
        reference = load.environment_value("terrain_corrugated", ("optimum:", "best_known:"))
        costs = []
        for line in log_blocks(log)["LocalPursuitPlanner"][2]:
            # Progress properties, as the log lists them: abandoned seeds, best cost, iterations, seed cost, time.
            samples = [s.split(",") for s in line.split(";") if s]
            costs.append(min((float(f[1]) for f in samples if float(f[4]) <= 1.0), default=math.inf))
        self.assertEqual(len(costs), 2)
        text = self.rendered(make_report.terrain_section)
        self.assertIn("Headline: median cost / reference of the best LocalPursuitPlanner configuration", text)
        row = next(line for line in text.splitlines() if line.startswith("| terrain_corrugated |") and "(LPP)" in line)
        self.assertEqual(row.split(" | ")[3], f"{sum(costs) / 2 / reference:.4f} (LPP)")
        self.assertIn("(RRTstar)", row)

    def test_optimiser_table(self):
        rows = [{"problem": "t", "run": "0", "method": m, "final_length": length, "seconds": s}
                for m, length, s in (("simplifyMax", "11", "1"), ("LocalPursuit", "10.5", "3"))]
        table = compute.terrain_optimisers(rows, {"t": 10.0})
        self.assertEqual(table[0][:2], ("t", "LocalPursuit"))
        self.assertAlmostEqual(table[0][2], 1.05)
        self.assertAlmostEqual(table[0][4], 3.0)


class Formation(Section):
    def test_newest_trails_and_settings(self):
        figures = compute.formation_trips(load.rows(self.results, "formation_trails.csv"))
        self.assertEqual(figures["optimum"], 4.0)
        trip, unicycle, holonomic, path_level, separation = figures["rows"][1]
        self.assertEqual(trip, 2)
        self.assertAlmostEqual(unicycle, 4.2 / 4)  # the last trail of trip 2
        self.assertAlmostEqual(holonomic, 4.1 / 4)
        obstacles = compute.formation_obstacles(load.rows(self.results, "formation_obstacles.csv"))
        self.assertEqual(obstacles["holonomic"][1], 4)  # 3 + 1 steps out of sight
        self.assertAlmostEqual(obstacles["unicycle"][0][1], 1.2)
        text = self.rendered(make_report.formation_section)
        self.assertIn("dt = 0.02 s", text)
        self.assertIn("Unicycles turn at most 6 rad/s", text)
        self.assertIn("shuttle 2 times", text)
        self.assertIn("30 trips at most", text)
        self.assertIn("sensing range 2.5 m", text)
        self.assertIn("Trail / optimum (4.0000)", text)
        self.assertTrue(os.path.exists(os.path.join(self.results, "formation.html")))


class Stress(Section):
    def test_totals_and_settings(self):
        totals = compute.stress_totals(load.rows(self.results, "stress.csv"))
        counts = ("runs", "invalid", "fails_own_check", "invalid_unsound_check")
        self.assertEqual(tuple(totals[k] for k in counts), (20, 1, 1, 5))
        self.assertAlmostEqual(totals["seconds"], 1.75)
        text = self.rendered(make_report.stress_section)
        self.assertIn("| **all** | 20 | 0 | 1 | 1 | 0 | 0 | 0 | 0 | 5 | 3 | 1 | 1.75 |", text)
        self.assertIn("| se2 | 10 | 0 | 1 | 1 | 0 | 0 | 0 | 0 | 3 | 2 | 0 | 1.25 |", text)
        self.assertIn("at 6 samples per resolution step", text)
        self.assertIn("none within 0.75 s", text)


class UserChecker(Section):
    def test_cuts_ratios_and_given_paths(self):
        # The table counts the raw (rrtconnect) inputs only: simplifyMax cuts in run 1 (0.25 deep), whose input cuts
        # too, LocalPursuit in run 2 (0.125 deep, and fails check() there), whose input does not; OMPL's test path is
        # listed on its own.
        figures = compute.user_checker_comparison(load.rows(self.results, "user_checker_comparison.csv"))
        rows = {r["method"]: r for r in figures["rows"]}
        self.assertEqual((rows["simplifyMax"]["cuts"], rows["LocalPursuit"]["cuts"]), (1, 1))
        self.assertEqual((rows["simplifyMax"]["deepest"], rows["LocalPursuit"]["deepest"]), (0.25, 0.125))
        self.assertEqual(rows["LocalPursuit"]["check"], 1)
        self.assertEqual((rows["simplifyMax"]["inherited"], rows["LocalPursuit"]["inherited"]), (1, 0))
        self.assertEqual(len(figures["given"]), 2)
        text = self.rendered(make_report.user_checker_section)
        self.assertIn("| circles | LocalPursuit | 1/2 (0) | 0.12 |", text)
        self.assertIn("| circles | simplifyMax | 1/2 (1) | 0.25 |", text)
        self.assertIn("| ompl_test_path_1 | LocalPursuit | 70.0000 | 50.0000 | 1 | 1 |", text)
        self.assertIn("at most 7 s each, 70 s on chain20", text)
        self.assertIn("at 30 times the check's samples", text)
        self.assertIn("at steps of 0.02 of the input's length", text)


class Arm(Section):
    def test_ratios_recheck_counts_and_state_checks(self):
        # LocalPursuit against simplifyMax: lengths 3/4 and 5.5/5 (median of two ratios 0.925), times 2x and 0.5x
        # (median 1.25); on problem 2 the re-check finds 3 colliding samples and the half-margin check fails.
        table = {r["method"]: r for r in compute.arm_comparison(load.rows(self.results, "arm_comparison.csv"))}
        pursuit = table["LocalPursuit"]
        self.assertAlmostEqual(pursuit["length_ratio"], 0.925)
        self.assertAlmostEqual(pursuit["time_ratio"], 1.25)
        self.assertEqual((pursuit["shorter"], pursuit["colliding"], pursuit["half_margin"]), (1, 1, 1))
        self.assertAlmostEqual(pursuit["us_per_check"], 0.5 * (400 + 250))
        text = self.rendered(make_report.arm_section)
        self.assertIn("| box | certified | LocalPursuit | 2 | 4.250 | 0.9250 | 1/2 | 15.00 | 1.25 | 45 | 325.0 | "
                      "1/2 | 2/2 | 1/2 |", text)
        self.assertIn("| box | 1.50 | 2.50 | 10.00 | 0.75 |", text)
        self.assertIn("The first 2 requests", text)
        self.assertIn("at most 7 s", text)
        self.assertIn("a margin of 0.003 m", text)
        self.assertIn("at 99 samples per unit", text)
        self.assertIn("at steps of 0.02 of the input's length", text)


class Deadlines(Section):
    def test_percentiles_and_the_overshoot_beyond_the_longest_check(self):
        # LocalPursuit::optimize overshoots by 0.5, -1 and 0.1 ms with longest checks 0.25, 0.25 and 0.05 ms.
        table = {r["entry_point"]: r for r in compute.deadlines(load.rows(self.results, "deadlines.csv"))}
        pursuit = table["LocalPursuit::optimize"]
        self.assertEqual((pursuit["runs"], pursuit["usable"]), (3, 3))
        self.assertAlmostEqual(pursuit["p50"], 0.1)
        self.assertAlmostEqual(pursuit["max"], 0.5)
        self.assertAlmostEqual(pursuit["beyond_check"], 0.25)
        self.assertAlmostEqual(table["LocalPursuitPlanner::solve"]["beyond_check"], -0.1)
        text = self.rendered(make_report.deadlines_section)
        self.assertIn("| boxes_r2 | LocalPursuit::optimize | 3 | 0.100 | 0.492 | 0.500 | 0.250 | 3/3 |", text)
        self.assertIn("budgets per environment, drawn log-uniformly from 0.1 to 10 ms", text)


class Throughput(Section):
    def test_ratio_and_matching_outputs(self):
        table = compute.throughput(load.rows(self.results, "throughput.csv"))
        self.assertEqual(len(table), 1)
        self.assertAlmostEqual(table[0]["ratio"], 2.0)
        text = self.rendered(make_report.throughput_section)
        self.assertIn("| boxes_r2 | 200.0 | 400.0 | 2.00 | 99/100 |", text)
        self.assertIn("with 2 hardware threads", text)


class Fuzz(Section):
    def test_rows_and_unrecorded_limits(self):
        text = self.rendered(make_report.fuzz_section)
        self.assertIn("| FuzzB | 11 | 900 | 4 | yes | abc1234 |", text)
        self.assertIn("the limits were not recorded with this run", text)


class WholeReport(Section):
    def test_every_section_renders(self):
        subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "report", "make_report.py"), self.results,
                        "test"], check=True, capture_output=True)
        with open(os.path.join(self.results, "REPORT.md")) as f:
            report = f.read()
        for heading in ("## The paper's experiments", "## Optimiser comparison v1", "## Optimiser comparison among "
                        "obstacles", "## Optimiser comparison on spaces a user brings", "## Cost against input size",
                        "## Uneven terrain", "## The robot formation", "## Reliability at scale", "## Fuzzing",
                        "## On the user's own checker", "## Manipulators: MotionBenchMaker's Panda"):
            self.assertIn(heading, report)


if __name__ == "__main__":
    unittest.main(verbosity=2)
