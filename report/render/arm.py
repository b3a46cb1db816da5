"""Manipulators: MotionBenchMaker's Panda."""

def arm_comparison(out, table, settings, checks=None, context=None):
    """\\checks, \\context: ompl_ext_arm_checks' per-scene times (compute.arm_checks) and Google Benchmark's context,
    or None."""
    out.append("## Manipulators: MotionBenchMaker's Panda\n")
    out.append(f"The first {int(settings['problems'])} requests of each MotionBenchMaker scene bundled in "
               f"{settings['folder']} ({', '.join(settings['scenes'])}), for the 59-sphere Panda of VAMP's "
               "panda_spherized.urdf; problems whose start or goal the spheres put in collision are left out, as VAMP "
               f"leaves them out. One RRTConnect path per problem (at most {settings['time']:g} s) under each motion "
               "check, then every method on copies of it under the same check: 'certified' is "
               "CertifiedMotionValidator with the arm's sweep bound (sound), 'discrete' OMPL's DiscreteMotionValidator "
               "at 32 samples per unit of joint-space distance, VAMP's resolution (not sound). The validity checker "
               f"has a margin of {settings['margin']:g} m, lowered to half the start's or goal's clearance where that "
               "is smaller. rope is this project's rope shortcutting after OMPL 1.7's description, at steps of "
               f"{settings['rope_step_fraction']:g} of the input's length; simplifyMax+smoothBSpline is what VAMP's "
               "SHORTCUT+BSPLINE does. Length is the path's joint-space (L2) length; ratios are medians of "
               "per-problem ratios to simplifyMax on the same path. Every output is re-checked by "
               "reference/ArmReference (urdfdom, its own kinematics, FCL spheres against FCL boxes and cylinders), "
               f"which shares no code with the checker, at {settings['dense']:g} samples per unit of joint-space "
               "distance ('colliding': outputs with a colliding sample), and by the certified check at half the "
               "margin ('certified at δ/2'). 'pass own check' is PathGeometric::check() under the check the method ran "
               "with; 'µs per check' is the method's time divided by its motion checks.\n")
    out.append("| scene | check | method | problems | median length | length / simplifyMax | shorter | "
               "median time [ms] | time / simplifyMax | motion checks | µs per check | colliding | "
               "pass own check | certified at δ/2 |")
    out.append("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in table:
        out.append(f"| {r['scene']} | {r['check']} | {r['method']} | {r['count']} | {r['length']:.3f} | "
                   f"{r['length_ratio']:.4f} | {r['shorter']}/{r['count']} | {1e3 * r['seconds']:.2f} | "
                   f"{r['time_ratio']:.2f} | {r['checks']:.0f} | {r['us_per_check']:.1f} | "
                   f"{r['colliding']}/{r['count']} | {r['own_check']}/{r['count']} | "
                   f"{r['half_margin']}/{r['count']} |")
    out.append("")
    out.append("For scale: VAMP's authors report a median of 57 µs for SHORTCUT+BSPLINE on the Panda (AMD Ryzen 9 "
               "7950X; median path cost from 7.76 to 4.90). Their check is discrete, in single precision, 8 "
               "configurations at a time with SIMD; the times above are double precision, one configuration at a "
               "time, and under 'certified' a proof that every motion is free of collision.\n")
    if checks:
        machine = f" on {context['num_cpus']} CPUs at {context['mhz_per_cpu']} MHz" if context else ""
        out.append(f"One state check (ompl_ext_arm_checks, Google Benchmark{machine}; states drawn uniformly in the "
                   "joint limits):\n")
        out.append("| scene | isValid [µs] | contactDistance [µs] | FCL re-check [µs] | valid states |")
        out.append("|---|---:|---:|---:|---:|")
        for scene, row in sorted(checks.items()):
            if "isValid" not in row:
                continue
            out.append(f"| {scene} | {row['isValid']:.2f} | {row['contactDistance']:.2f} | "
                       f"{row['fclReferenceCheck']:.2f} | {row['valid_fraction']:.2f} |")
        if "forwardKinematics" in checks.get("all", {}):
            out.append(f"\nForward kinematics of the 59 spheres alone: {checks['all']['forwardKinematics']:.2f} µs.")
        out.append("")
