"""Reliability: the stress campaign, fuzzing, deadlines and throughput."""

def stress(out, rows, totals, settings):
    out.append("## Reliability at scale (`ompl_ext_stress`)\n")
    out.append(f"{totals['runs']} randomised optimisations: random worlds (boxes, circles, polygons, caps, balls), "
               "random valid input paths (raw RRTConnect paths and random valid polylines, some densely "
               "interpolated), random Options in their documented ranges, and random termination conditions (none "
               f"within {settings['safety_seconds']:g} s, short time limits, and ones that fire after a number of "
               "polls, mid-iteration). Every output is re-checked independently of the optimiser's validator: FCL "
               f"solids at {settings['fine_samples_per_step']:g} samples per resolution step (planar, Dubins, "
               "Reeds-Shepp, S², terrain), closed-form segment–ball distances (R^n, SE(3)). 'invalid' counts outputs "
               "that fail it under a sound check (exact, certified, or discrete at the automatic resolution for a "
               "margin δ > 0); 'fails own check' those that fail `path.check()` on their own SpaceInformation. "
               "'invalid, unsound check' counts, under OMPL's discrete check with δ = 0 (which guarantees only its "
               "samples: a taut path may graze an obstacle between them) and on Reeds-Shepp, the outputs of inputs "
               "the independent check accepts that it rejects; beside it 'simplifyMax, unsound check', the same "
               "count for OMPL's simplifyMax on the same inputs, the baseline where no sound check exists, which "
               "pursuit may not exceed. 'of them, input invalid' counts the invalid outputs under a sound check "
               "whose input already failed the independent check; 'rejected input' the valid inputs the optimiser "
               "refused. The campaign fails on any count from 'longer' to 'rejected input' above 0, or where "
               "pursuit's unsound count exceeds simplifyMax's. 'not run': a file written before the column was "
               "counted.\n")
    out.append("| space | runs | longer | invalid | fails own check | endpoint changed | crashed | exceptions | "
               "rejected input | invalid, unsound check | simplifyMax, unsound check | of them, input invalid | "
               "optimiser time [s] |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        out.append(f"| {r['space']} | {r['runs']} | {r['longer']} | {r['invalid']} | "
                   f"{r.get('fails_own_check', 'not run')} | {r['endpoint_changed']} | "
                   f"{r['crashed']} | {r['exceptions']} | {r['rejected_input']} | {r['invalid_unsound_check']} | "
                   f"{r.get('invalid_unsound_check_simplifymax', 'not run')} | {r['invalid_inputs']} | "
                   f"{float(r['seconds']):.2f} |")
    from compute import STRESS_COUNTS

    def total(key):
        return str(totals[key]) if key in totals else "not run"

    counts = [total(k) for k in STRESS_COUNTS]
    counts.insert(STRESS_COUNTS.index("invalid_unsound_check") + 1, total("invalid_unsound_check_simplifymax"))
    counts.insert(STRESS_COUNTS.index("invalid") + 1, total("fails_own_check"))
    out.append("| **all** | " + " | ".join(counts) + f" | {totals['seconds']:.2f} |")
    out.append("")


def fuzz(out, rows, settings):
    out.append("## Fuzzing (`scripts/fuzz.sh`)\n")
    limits = (f"a hang ({settings['hang_seconds']:g} s), memory above {settings['rss_limit_mb']:g} MB"
              if settings else "a hang, too much memory (the limits were not recorded with this run)")
    out.append("libFuzzer (clang 14, ASan + UBSan) on the readers of files users write, from corpora seeded with "
               f"`environments/`. A target fails on a crash, {limits}, or an error that does not name its file "
               "(environment files: file, line and key).\n")
    out.append("| target | seconds | executions | corpus | failed | commit |")
    out.append("|---|---:|---:|---:|---:|---|")
    for r in rows:
        out.append(f"| {r['target']} | {r['seconds']} | {r['executions']} | {r['corpus']} | "
                   f"{'yes' if r['failed'] == '1' else 'no'} | {r.get('commit') or 'not recorded'} |")
    out.append("")


def deadlines(out, table, settings):
    out.append("## Deadlines\n")
    out.append(f"Each optimiser entry point given {settings['runs']:g} time budgets per environment, drawn "
               f"log-uniformly from {settings['lowest_budget_ms']:g} to {settings['highest_budget_ms']:g} ms "
               "(ompl::base::timedPlannerTerminationCondition): LocalPursuit::optimize on one of "
               f"{settings['raw_paths']:g} raw RRTConnect paths in turn, LocalPursuitPlanner::solve from scratch, "
               "each with the caches of ompl_ext's spaces and validators emptied first. Overshoot = wall time minus "
               "budget. A motion check in progress is not interrupted (OMPL's MotionValidator cannot be), so a run "
               "can end up to one check past its budget: 'beyond its longest check' is the largest overshoot minus "
               "the longest single motion check of that run. 'usable': runs whose result is a valid path (the "
               "planner: a solution, or none found in time).\n")
    out.append("| environment | entry point | runs | p50 [ms] | p99 [ms] | max [ms] | beyond its longest check [ms] "
               "| usable |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|")
    for r in table:
        out.append(f"| {r['environment']} | {r['entry_point']} | {r['runs']} | {r['p50']:.3f} | {r['p99']:.3f} | "
                   f"{r['max']:.3f} | {r['beyond_check']:.3f} | {r['usable']}/{r['runs']} |")
    out.append("")


def throughput(out, table, settings):
    out.append("## Threads\n")
    out.append(f"{settings['optimizations']:g} optimisations per environment (LocalPursuit, default Options, on "
               f"{settings['raw_paths']:g} raw RRTConnect paths in turn) on 1 thread, then the same on 2 threads "
               "sharing one SpaceInformation and taking them from one counter, on a machine with "
               f"{settings['hardware_threads']:g} hardware threads. 'matching': outputs on 2 threads bit-identical "
               "to the single-thread output of their path.\n")
    out.append("| environment | per second, 1 thread | per second, 2 threads | ratio | matching |")
    out.append("|---|---:|---:|---:|---:|")
    for r in table:
        out.append(f"| {r['environment']} | {r['one']:.1f} | {r['two']:.1f} | {r['ratio']:.2f} | "
                   f"{r['matching']}/{r['optimizations']} |")
    out.append("")
