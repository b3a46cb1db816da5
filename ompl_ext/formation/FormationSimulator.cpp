#include "ompl_ext/formation/FormationSimulator.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_ext::formation
{
    namespace
    {
        double *values(ob::State *s)
        {
            return s->as<ob::RealVectorStateSpace::StateType>()->values;
        }

        const double *values(const ob::State *s)
        {
            return s->as<ob::RealVectorStateSpace::StateType>()->values;
        }

        double wrap(double angle)
        {
            return std::remainder(angle, 2.0 * M_PI);
        }

        /** A robot during one trip. */
        struct Robot
        {
            ob::State *state{nullptr};
            double heading{0.0};
            og::PathGeometric trail;
            bool departed{false}, arrived{false};
            double travelled{0.0};  ///< arc length this trip
            std::size_t cursor{0};  ///< index into the predecessor's trail up to which it has been reached
            explicit Robot(const ob::SpaceInformationPtr &si) : trail(si)
            {
            }
        };
    }  // namespace

    bool FormationSimulator::Options::isValid(std::string *why) const
    {
        const auto fail = [&](const std::string &message) {
            if (why != nullptr)
                *why = message;
            return false;
        };
        if (robots < 1)
            return fail("robots must be >= 1, got " + std::to_string(robots));
        if (!(separation > 0.0) || !std::isfinite(separation))
            return fail("separation must be finite and > 0, got " + std::to_string(separation));
        if (!(timeStep > 0.0) || !std::isfinite(timeStep))
            return fail("timeStep must be finite and > 0, got " + std::to_string(timeStep));
        if (!(maxTurnRate > 0.0))
            return fail("maxTurnRate must be > 0, got " + std::to_string(maxTurnRate));
        if (!(sensingRange > 0.0))
            return fail("sensingRange must be > 0, got " + std::to_string(sensingRange));
        if (trips < 1)
            return fail("trips must be >= 1");
        return true;
    }

    FormationSimulator::FormationSimulator(ob::SpaceInformationPtr si, const Options &options)
      : si_(std::move(si)), options_(options)
    {
        std::string why;
        if (!si_)
            throw std::invalid_argument("FormationSimulator: the SpaceInformation is null");
        if (!options_.isValid(&why))
            throw std::invalid_argument("FormationSimulator: " + why);
        if (options_.kinematics == Kinematics::UNICYCLE &&
            (si_->getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR || si_->getStateDimension() != 2))
            throw std::invalid_argument(
                "FormationSimulator: unicycles need a 2D real-vector space (R², terrain), got '" +
                si_->getStateSpace()->getName() + "'");
        if (!si_->isSetup())
            si_->setup();
    }

    FormationSimulator::Summary FormationSimulator::run(const og::PathGeometric &initialTrail) const
    {
        if (initialTrail.getStateCount() < 2)
            throw std::invalid_argument("FormationSimulator: the initial trail needs at least 2 states");
        const ob::State *start = initialTrail.getState(0);
        const ob::State *target = initialTrail.getState(initialTrail.getStateCount() - 1);
        if (!si_->isValid(start) || !si_->satisfiesBounds(start))
            throw std::invalid_argument("FormationSimulator: the start is in collision or out of bounds");
        if (!si_->isValid(target) || !si_->satisfiesBounds(target))
            throw std::invalid_argument("FormationSimulator: the target is in collision or out of bounds");

        const double dt = options_.timeStep;
        const unsigned int n = options_.robots;
        Summary summary;
        summary.trails.push_back(initialTrail);
        std::vector<Robot> robots;
        for (unsigned int i = 0; i < n; ++i)
        {
            robots.emplace_back(si_);
            robots.back().state = si_->allocState();
        }
        std::vector<unsigned int> order(n);
        for (unsigned int i = 0; i < n; ++i)
            order[i] = i;
        og::PathGeometric leaderTrail = initialTrail;
        ob::State *candidate = si_->allocState();
        const bool unicycle = options_.kinematics == Kinematics::UNICYCLE;

        for (unsigned int trip = 1; trip <= options_.trips; ++trip)
        {
            TripSummary record;
            record.trip = trip;
            record.order = order;
            record.minSeparation = std::numeric_limits<double>::infinity();
            // Replay by arc length along the leader's trail.
            std::vector<double> cumulative(leaderTrail.getStateCount(), 0.0);
            for (std::size_t i = 1; i < cumulative.size(); ++i)
                cumulative[i] = cumulative[i - 1] + si_->distance(leaderTrail.getState(i - 1), leaderTrail.getState(i));
            const double leaderLength = cumulative.back();
            const ob::State *tripStart = leaderTrail.getState(0);
            const ob::State *tripTarget = leaderTrail.getState(leaderTrail.getStateCount() - 1);
            const double initialHeading = unicycle ?
                                              std::atan2(values(leaderTrail.getState(1))[1] - values(tripStart)[1],
                                                         values(leaderTrail.getState(1))[0] - values(tripStart)[0]) :
                                              0.0;
            for (unsigned int k = 0; k < n; ++k)
            {
                Robot &r = robots[order[k]];
                si_->copyState(r.state, tripStart);
                r.trail.clear();
                r.trail.append(r.state);
                r.departed = k == 0;
                r.arrived = false;
                r.travelled = 0.0;
                r.cursor = 0;
                r.heading = trip == 1 ? initialHeading : wrap(r.heading + M_PI);  // turn around at the end
            }
            const auto maxSteps =
                static_cast<std::size_t>(std::ceil(50.0 * (leaderLength + n * options_.separation) / dt)) + 1000;
            std::size_t step = 0;
            for (; step < maxSteps && !robots[order[n - 1]].arrived; ++step)
            {
                const double time = summary.seconds + (step + 1) * dt;
                for (unsigned int k = 0; k < n; ++k)
                {
                    Robot &r = robots[order[k]];
                    if (!r.departed || r.arrived)
                        continue;
                    double moved = 0.0;
                    if (k == 0)
                    {
                        const double s = std::min(leaderLength, r.travelled + dt);
                        const std::size_t i = std::min<std::size_t>(
                            static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), s) -
                                                     cumulative.begin()),
                            cumulative.size() - 1);
                        const double span = cumulative[i] - cumulative[i - 1];
                        if (s >= leaderLength)
                            si_->copyState(candidate, tripTarget);
                        else
                            si_->getStateSpace()->interpolate(leaderTrail.getState(i - 1), leaderTrail.getState(i),
                                                              span > 0.0 ? (s - cumulative[i - 1]) / span : 1.0,
                                                              candidate);
                        moved = s - r.travelled;
                        r.arrived = s >= leaderLength;
                        // The trail's vertices passed this step are part of the motion (a chord between the two
                        // samples could cut the corner at a vertex).
                        for (std::size_t v = 1; v < cumulative.size(); ++v)
                            if (cumulative[v] > r.travelled && cumulative[v] < s)
                                r.trail.append(leaderTrail.getState(v));
                    }
                    else
                    {
                        Robot &p = robots[order[k - 1]];
                        const auto visible = [&](const ob::State *goal) {
                            return si_->distance(r.state, goal) <= options_.sensingRange &&
                                   si_->checkMotion(r.state, goal);
                        };
                        const ob::State *aim = p.state;
                        if (visible(p.state))
                            r.cursor = p.trail.getStateCount() - 1;
                        else
                        {
                            ++record.lostSight;
                            std::size_t j = p.trail.getStateCount() - 1;
                            while (j > r.cursor && !visible(p.trail.getState(j)))
                                --j;
                            r.cursor = j;
                            aim = p.trail.getState(j);
                        }
                        const double d = si_->distance(r.state, aim);
                        double speed = 1.0;
                        if (unicycle && d > 0.0)
                        {
                            // The bearing of the local geodesic toward the aim (on R² the straight line; on
                            // terrain its first step, not the chart chord, which would lead to chart lines).
                            si_->getStateSpace()->interpolate(r.state, aim, std::min(1.0, dt / d), candidate);
                            const double *q = values(r.state), *a = values(candidate);
                            const double error = wrap(std::atan2(a[1] - q[1], a[0] - q[0]) - r.heading);
                            const double turn =
                                std::clamp(error, -options_.maxTurnRate * dt, options_.maxTurnRate * dt);
                            r.heading = wrap(r.heading + turn);
                            // Unit speed while the aim is within 45° of the heading, else turn in place: at unit
                            // speed a unicycle circles a point inside its turning circle forever.
                            speed = std::abs(error - turn) <= 0.25 * M_PI ? 1.0 : 0.0;
                        }
                        if (d <= speed * dt)
                            si_->copyState(candidate, aim);  // reach the aim (joins the predecessor if it is it)
                        else if (!unicycle)
                            si_->getStateSpace()->interpolate(r.state, aim, dt / d, candidate);
                        else
                        {
                            // Move speed·dt (surface length) along the heading: one secant for non-flat metrics.
                            si_->copyState(candidate, r.state);
                            double *c = values(candidate);
                            const double *q = values(r.state);
                            c[0] = q[0] + speed * dt * std::cos(r.heading);
                            c[1] = q[1] + speed * dt * std::sin(r.heading);
                            const double length = si_->distance(r.state, candidate);
                            if (length > 0.0)
                            {
                                const double scale = speed * dt / length;
                                c[0] = q[0] + scale * speed * dt * std::cos(r.heading);
                                c[1] = q[1] + scale * speed * dt * std::sin(r.heading);
                            }
                        }
                        if (!si_->satisfiesBounds(candidate) || !si_->checkMotion(r.state, candidate))
                            si_->copyState(candidate, r.state);  // blocked: stay (a unicycle keeps its new heading)
                        moved = si_->distance(r.state, candidate);
                        r.arrived = p.arrived && si_->distance(candidate, tripTarget) <= 1e-12;
                    }
                    if (!unicycle && moved > 0.0)
                    {
                        const double *q = values(r.state), *c = values(candidate);
                        if (si_->getStateSpace()->getType() == ob::STATE_SPACE_REAL_VECTOR)
                            r.heading = std::atan2(c[1] - q[1], c[0] - q[0]);
                    }
                    si_->copyState(r.state, candidate);
                    r.travelled += moved;
                    if (moved > 0.0 || r.arrived)
                        r.trail.append(r.state);
                }
                for (unsigned int k = 1; k < n; ++k)
                {
                    Robot &r = robots[order[k]];
                    const Robot &p = robots[order[k - 1]];
                    if (!r.departed && (p.travelled >= options_.separation || p.arrived))
                        r.departed = true;
                    if (r.departed && !r.arrived && !p.arrived)
                    {
                        const double gap = si_->distance(r.state, p.state);
                        if (gap > 1e-9)  // joined robots travel together
                            record.minSeparation = std::min(record.minSeparation, gap);
                    }
                }
                for (unsigned int i = 0; i < n; ++i)
                {
                    const bool dimensional = si_->getStateSpace()->getType() == ob::STATE_SPACE_REAL_VECTOR;
                    const double *q = dimensional ? values(robots[i].state) : nullptr;
                    summary.trajectory.push_back({time, i, trip, q ? q[0] : 0.0, q ? q[1] : 0.0, robots[i].heading});
                }
            }
            summary.seconds += step * dt;
            for (unsigned int k = 0; k < n; ++k)
            {
                const Robot &r = robots[order[k]];
                record.trailLengths.push_back(r.trail.length());
                if (k > 0)
                    summary.trails.push_back(r.trail);
                for (std::size_t i = 0; i < r.trail.getStateCount(); ++i)
                    if (!si_->isValid(r.trail.getState(i)) ||
                        (i > 0 && !si_->checkMotion(r.trail.getState(i - 1), r.trail.getState(i))))
                        ++summary.collisions;
            }
            summary.allAtTarget = std::all_of(robots.begin(), robots.end(), [](const Robot &r) { return r.arrived; });
            summary.trips.push_back(record);
            if (!summary.allAtTarget)
                break;
            // The robot that arrived last leads back along its own trail; the order reverses.
            leaderTrail = robots[order[n - 1]].trail;
            leaderTrail.reverse();
            std::reverse(order.begin(), order.end());
        }
        si_->freeState(candidate);
        for (Robot &r : robots)
            si_->freeState(r.state);
        return summary;
    }
}  // namespace ompl_ext::formation
