// ompl_ext_arm_compare: the optimisers on MotionBenchMaker's Panda problems (the sphere-model Panda, the bundled
// scenes). For each problem whose start and goal the sphere model finds valid (VAMP leaves the others out), one
// RRTConnect path under the motion check, then simplifyMax, rope shortcutting, LocalPursuit, simplifyMax +
// LocalPursuit and simplifyMax + smoothBSpline (VAMP's SHORTCUT+BSPLINE) on copies of it under the same check. Every
// output is re-checked by reference::ArmReference (urdfdom, its own kinematics, FCL) at dense samples, and by the
// certified check at half the margin.
#include "ompl_ext/LocalPursuit.h"
#include "ompl_ext/arm/ArmSetup.h"
#include "ompl_ext/arm/MotionBenchMakerProblem.h"

#include "ArmReference.h"
#include "ColdCaches.h"
#include "CountingMotionValidator.h"
#include "ShorteningMethods.h"
#include "RunSettings.h"

#include <CLI/CLI.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace oa = ompl_ext::arm;
namespace bm = ompl_ext::benchmarks;

namespace
{
    /** The comparison's methods, and simplifyMax + smoothBSpline, what VAMP's SHORTCUT+BSPLINE does. */
    const std::vector<std::pair<std::string, bm::ShorteningMethod>> &methods()
    {
        static const std::vector<std::pair<std::string, bm::ShorteningMethod>> all = [] {
            auto methods = bm::shorteningMethods();
            methods.emplace_back("simplifyMax+smoothBSpline",
                                 [](const ob::SpaceInformationPtr &si, og::PathGeometric &p) {
                                     og::PathSimplifier simplifier(si);
                                     simplifier.simplifyMax(p);
                                     simplifier.smoothBSpline(p);
                                 });
            return methods;
        }();
        return all;
    }

    std::vector<std::vector<double>> waypoints(const og::PathGeometric &path, unsigned int dimension)
    {
        std::vector<std::vector<double>> out;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double *v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            out.emplace_back(v, v + dimension);
        }
        return out;
    }

    /** \e path's states on another SpaceInformation of the same space. */
    og::PathGeometric copyTo(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
    {
        og::PathGeometric out(si);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            out.append(path.getState(i));
        return out;
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        return v[v.size() / 2];
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"The optimisers on MotionBenchMaker's Panda problems, every output re-checked independently"};
    app.option_defaults()->always_capture_default();
    std::string out = "results/arm_comparison.csv";
    std::string folder = "environments/motionbenchmaker/panda";
    std::vector<std::string> scenes{"bookshelf_small", "bookshelf_tall", "box", "table_pick", "table_under_pick"};
    std::vector<std::string> checks{"certified", "discrete"};
    unsigned int problems = 100, seed = 1;
    double margin = 0.002, planningTime = 5.0, denseSamples = 320.0;
    app.add_option("--out", out, "CSV to write");
    app.add_option("--folder", folder, "folder of the arm (panda_spherized.urdf, panda.srdf) and of the scenes");
    app.add_option("--scenes", scenes, "scene folders under --folder");
    app.add_option("--problems", problems, "the first N requests of each scene")->check(CLI::Range(1u, 100u));
    app.add_option("--checks", checks, "motion checks: certified (sound) and/or discrete (VAMP's resolution)")
        ->check(CLI::IsMember({"certified", "discrete"}));
    app.add_option("--margin", margin, "clearance margin [m], lowered to half the start's or goal's clearance")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--time", planningTime, "RRTConnect's time limit per raw path [s]")->check(CLI::PositiveNumber);
    app.add_option("--dense", denseSamples, "the re-check's samples per unit of joint-space distance")
        ->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "seed of OMPL's random numbers");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);
    if (std::find(checks.begin(), checks.end(), "discrete") != checks.end())
        std::cerr << "ompl_ext_arm_compare: warning: the discrete check (32 samples per unit of joint-space "
                     "distance, as VAMP's) is not sound: a motion it accepts may collide between its samples (every "
                     "output is re-checked independently)\n";

    const std::string urdf = folder + "/panda_spherized.urdf", srdf = folder + "/panda.srdf";
    const auto arm = oa::SphereArm::fromUrdf(urdf, srdf);
    std::vector<std::string> joints;
    for (const auto &joint : arm->joints())
        joints.push_back(joint.name);

    std::ofstream csv(out);
    if (!csv)
    {
        std::cerr << "ompl_ext_arm_compare: cannot write " << out << "\n";
        return 2;
    }
    csv << std::setprecision(10)
        << "scene,problem,check,margin,method,raw_length,length,seconds,motion_checks,own_check,"
           "reference_colliding_samples,certified_half_margin\n";
    std::map<std::tuple<std::string, std::string, std::string>, std::vector<double>> lengths, seconds, motionChecks;
    std::map<std::tuple<std::string, std::string, std::string>, int> colliding, halfMarginFailures;
    std::map<std::string, int> skipped;
    for (const std::string &scene : scenes)
        for (unsigned int index = 1; index <= problems; ++index)
        {
            char name[32];
            std::snprintf(name, sizeof(name), "/request%04u.yaml", index);
            const auto problem = oa::MotionBenchMakerProblem::load(folder + "/" + scene + name, *arm);
            // As VAMP, problems whose start or goal the spheres put in collision are left out.
            const std::optional<double> fitted =
                oa::armProblemMargin(arm, problem.scene, problem.start, problem.goal, margin);
            if (!fitted)
            {
                ++skipped[scene];
                continue;
            }
            const double delta = *fitted;
            const ompl_ext::reference::ArmReference reference(urdf, srdf, problem.sceneFile, joints);
            oa::ArmSetupOptions halfOptions;
            halfOptions.margin = 0.5 * delta;
            const auto half = oa::makeArmSpaceInformation(arm, problem.scene, halfOptions);
            for (const std::string &check : checks)
            {
                oa::ArmSetupOptions options;
                options.margin = delta;
                options.motionCheck =
                    check == "certified" ? oa::ArmMotionCheck::CERTIFIED : oa::ArmMotionCheck::DISCRETE;
                const auto si = oa::makeArmSpaceInformation(arm, problem.scene, options);
                // Counted so that LocalPursuit still sees the discrete check as one (it refines it and rechecks
                // its output at a finer resolution).
                std::function<unsigned long()> count;
                if (options.motionCheck == oa::ArmMotionCheck::DISCRETE)
                {
                    auto counter = std::make_shared<bm::CountingDiscreteMotionValidator>(si);
                    si->setMotionValidator(counter);
                    count = [counter] { return counter->count; };
                }
                else
                {
                    auto counter = std::make_shared<bm::CountingMotionValidator>(si, si->getMotionValidator());
                    si->setMotionValidator(counter);
                    count = [counter] { return counter->count; };
                }
                og::SimpleSetup ss(si);
                ob::ScopedState<> start(si), goal(si);
                for (unsigned int j = 0; j < arm->dimension(); ++j)
                {
                    start[j] = problem.start[j];
                    goal[j] = problem.goal[j];
                }
                ss.setStartAndGoalStates(start, goal);
                ss.setPlanner(std::make_shared<og::RRTConnect>(si));
                if (ss.solve(planningTime) != ob::PlannerStatus::EXACT_SOLUTION)
                {
                    std::cerr << scene << name << " (" << check << "): RRTConnect found no path\n";
                    continue;
                }
                const og::PathGeometric raw = ss.getSolutionPath();
                for (const auto &[method, optimize] : methods())
                {
                    og::PathGeometric path = raw;
                    bm::clearCaches(*si);
                    const unsigned long before = count();
                    const ompl::time::point begin = ompl::time::now();
                    optimize(si, path);
                    const double elapsed = ompl::time::seconds(ompl::time::now() - begin);
                    const unsigned long used = count() - before;
                    const bool own = path.check();
                    const unsigned int hits =
                        reference.collidingSamples(waypoints(path, arm->dimension()), denseSamples);
                    const bool halfMargin = copyTo(half, path).check();
                    csv << scene << ',' << index << ',' << check << ',' << delta << ',' << method << ',' << raw.length()
                        << ',' << path.length() << ',' << elapsed << ',' << used << ',' << own << ',' << hits << ','
                        << halfMargin << '\n';
                    const auto key = std::make_tuple(scene, check, method);
                    lengths[key].push_back(path.length());
                    seconds[key].push_back(elapsed);
                    motionChecks[key].push_back(static_cast<double>(used));
                    colliding[key] += hits > 0;
                    halfMarginFailures[key] += !halfMargin;
                }
            }
            std::cout << scene << name << " compared" << std::endl;
        }

    std::cout << "\nscene, check, method: median joint-space length and time (and relative to simplifyMax's), "
                 "median motion checks, outputs colliding under the re-check, outputs failing the certified check at "
                 "half the margin\n";
    for (const std::string &scene : scenes)
    {
        std::cout << scene << ": " << skipped[scene] << " problems left out (start or goal invalid)\n";
        for (const std::string &check : checks)
            for (const auto &[method, optimize] : methods())
            {
                const auto key = std::make_tuple(scene, check, method);
                const auto reference = std::make_tuple(scene, check, std::string("simplifyMax"));
                if (lengths[key].empty())
                    continue;
                std::cout << std::setw(17) << scene << ' ' << std::setw(9) << check << ' ' << std::setw(26) << method
                          << std::setprecision(4) << "  length " << median(lengths[key]) << " ("
                          << median(lengths[key]) / median(lengths[reference]) << ")  time "
                          << 1e3 * median(seconds[key]) << " ms (" << median(seconds[key]) / median(seconds[reference])
                          << ")  checks " << median(motionChecks[key]) << "  colliding " << colliding[key] << "/"
                          << lengths[key].size() << "  half-margin failures " << halfMarginFailures[key] << "\n";
            }
    }
    bm::RunSettings(app).set("rope_step_fraction", bm::kRopeStepFraction).writeBeside(out);
    return 0;
}
