#include "ompl_ext/formation/FormationSimulator.h"

#include "ompl_ext/Trail.h"
#include "ompl_ext/spaces/PoseBounds.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_ext::formation
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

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

        /** The robots across trips: each trip's leader replays a trail, the others pursue their predecessors. */
        class Formation
        {
        public:
            Formation(const ob::SpaceInformationPtr &si, const FormationSimulator::Options &options,
                      const og::PathGeometric &initialTrail)
              : si_(si)
              , options_(options)
              , n_(options.robots)
              , unicycle_(options.kinematics == Kinematics::UNICYCLE)
              , leaderTrail_(initialTrail)
              , order_(n_)
              , candidate_(si->allocState())
            {
                for (unsigned int i = 0; i < n_; ++i)
                {
                    robots_.emplace_back(si_);
                    robots_.back().state = si_->allocState();
                    order_[i] = i;
                }
            }

            ~Formation()
            {
                si_->freeState(candidate_);
                for (Robot &r : robots_)
                    si_->freeState(r.state);
            }

            Formation(const Formation &) = delete;
            Formation &operator=(const Formation &) = delete;

            /** One trip from the leader trail's start to its end, recorded in \e summary; true if every robot
                arrived, and then the order reverses behind the robot that arrived last. */
            bool runTrip(unsigned int trip, FormationSimulator::Summary &summary)
            {
                FormationSimulator::TripSummary record;
                record.trip = trip;
                record.order = order_;
                record.minSeparation = std::numeric_limits<double>::infinity();
                const Trail trail(si_, leaderTrail_);
                placeAtStart(trip);
                const auto maxSteps = static_cast<std::size_t>(std::ceil(
                                          50.0 * (trail.length() + n_ * options_.separation) / options_.timeStep)) +
                                      1000;
                std::size_t step = 0;
                for (; step < maxSteps && !robots_[order_[n_ - 1]].arrived; ++step)
                {
                    for (unsigned int k = 0; k < n_; ++k)
                        moveRobot(k, trail, record);
                    departAndMeasure(record);
                    recordPoses(summary.seconds + (step + 1) * options_.timeStep, trip, summary);
                }
                summary.seconds += step * options_.timeStep;
                finishTrip(record, summary);
                if (!summary.allAtTarget)
                    return false;
                leaderTrail_ = robots_[order_[n_ - 1]].trail;
                leaderTrail_.reverse();
                std::reverse(order_.begin(), order_.end());
                return true;
            }

        private:
            /** Every robot at the trail's start with an empty trail, the leader departed; headings point along
                the trail on the first trip and turn around after that. */
            void placeAtStart(unsigned int trip)
            {
                const ob::State *start = leaderTrail_.getState(0);
                const double initialHeading = unicycle_ ?
                                                  std::atan2(values(leaderTrail_.getState(1))[1] - values(start)[1],
                                                             values(leaderTrail_.getState(1))[0] - values(start)[0]) :
                                                  0.0;
                for (unsigned int k = 0; k < n_; ++k)
                {
                    Robot &r = robots_[order_[k]];
                    si_->copyState(r.state, start);
                    r.trail.clear();
                    r.trail.append(r.state);
                    r.departed = k == 0;
                    r.arrived = false;
                    r.travelled = 0.0;
                    r.cursor = 0;
                    r.heading = trip == 1 ? initialHeading : wrap(r.heading + M_PI);
                }
            }

            /** One time step of the k-th robot in departure order. */
            void moveRobot(unsigned int k, const Trail &trail, FormationSimulator::TripSummary &record)
            {
                Robot &r = robots_[order_[k]];
                if (!r.departed || r.arrived)
                    return;
                const double moved = k == 0 ? replayTrail(r, trail) : pursue(r, robots_[order_[k - 1]], record);
                if (!unicycle_ && moved > 0.0 && si_->getStateSpace()->getType() == ob::STATE_SPACE_REAL_VECTOR)
                {
                    const double *q = values(r.state), *c = values(candidate_);
                    r.heading = std::atan2(c[1] - q[1], c[0] - q[0]);
                }
                si_->copyState(r.state, candidate_);
                r.travelled += moved;
                if (moved > 0.0 || r.arrived)
                    r.trail.append(r.state);
            }

            /** The leader's step: dt further along the trail into candidate_; returns the arc length moved. */
            double replayTrail(Robot &r, const Trail &trail)
            {
                const double s = std::min(trail.length(), r.travelled + options_.timeStep);
                trail.pointAt(s, candidate_);
                r.arrived = s >= trail.length();
                // The trail's vertices passed this step are part of the motion (a chord between the two samples
                // could cut the corner at a vertex).
                for (std::size_t v = 1; v < trail.vertexCount(); ++v)
                    if (trail.vertexArc(v) > r.travelled && trail.vertexArc(v) < s)
                        r.trail.append(trail.vertex(v));
                return s - r.travelled;
            }

            /** Where a follower heads: its predecessor if it sees it, else the farthest point of the predecessor's
                trail it sees (never behind the point it has reached). */
            const ob::State *aimFor(Robot &r, const Robot &p, FormationSimulator::TripSummary &record) const
            {
                const auto visible = [&](const ob::State *goal) {
                    return si_->distance(r.state, goal) <= options_.sensingRange && si_->checkMotion(r.state, goal);
                };
                if (visible(p.state))
                {
                    r.cursor = p.trail.getStateCount() - 1;
                    return p.state;
                }
                ++record.lostSight;
                std::size_t j = p.trail.getStateCount() - 1;
                while (j > r.cursor && !visible(p.trail.getState(j)))
                    --j;
                r.cursor = j;
                return p.trail.getState(j);
            }

            /** A unicycle turns toward the bearing of the local geodesic to \e aim (on R² the straight line; on
                terrain its first step, not the chart chord, which would lead to chart lines) by at most ω_max·dt;
                returns its speed: 1 while the aim is within 45° of the new heading, else 0 (turn in place: at unit
                speed a unicycle circles a point inside its turning circle forever). */
            double steer(Robot &r, const ob::State *aim, double distance)
            {
                const double dt = options_.timeStep;
                si_->getStateSpace()->interpolate(r.state, aim, std::min(1.0, dt / distance), candidate_);
                const double *q = values(r.state), *a = values(candidate_);
                const double error = wrap(std::atan2(a[1] - q[1], a[0] - q[0]) - r.heading);
                const double turn = std::clamp(error, -options_.maxTurnRate * dt, options_.maxTurnRate * dt);
                r.heading = wrap(r.heading + turn);
                return std::abs(error - turn) <= 0.25 * M_PI ? 1.0 : 0.0;
            }

            /** speed·dt (surface length) along the unicycle's heading into candidate_: one secant for non-flat
                metrics. */
            void driveAlongHeading(const Robot &r, double speed)
            {
                const double dt = options_.timeStep;
                si_->copyState(candidate_, r.state);
                double *c = values(candidate_);
                const double *q = values(r.state);
                c[0] = q[0] + speed * dt * std::cos(r.heading);
                c[1] = q[1] + speed * dt * std::sin(r.heading);
                const double length = si_->distance(r.state, candidate_);
                if (length > 0.0)
                {
                    const double scale = speed * dt / length;
                    c[0] = q[0] + scale * speed * dt * std::cos(r.heading);
                    c[1] = q[1] + scale * speed * dt * std::sin(r.heading);
                }
            }

            /** A follower's step toward its aim into candidate_ (staying put if blocked); returns the distance
                moved. */
            double pursue(Robot &r, const Robot &p, FormationSimulator::TripSummary &record)
            {
                const double dt = options_.timeStep;
                const ob::State *aim = aimFor(r, p, record);
                const double d = si_->distance(r.state, aim);
                const double speed = unicycle_ && d > 0.0 ? steer(r, aim, d) : 1.0;
                if (d <= speed * dt)
                    si_->copyState(candidate_, aim);  // reach the aim (joins the predecessor if it is it)
                else if (!unicycle_)
                    si_->getStateSpace()->interpolate(r.state, aim, dt / d, candidate_);
                else
                    driveAlongHeading(r, speed);
                if (!spaces::satisfiesPoseBounds(*si_->getStateSpace(), candidate_) ||
                    !si_->checkMotion(r.state, candidate_))
                    si_->copyState(candidate_, r.state);  // blocked: stay (a unicycle keeps its new heading)
                const double moved = si_->distance(r.state, candidate_);
                r.arrived = p.arrived &&
                            si_->distance(candidate_, leaderTrail_.getState(leaderTrail_.getStateCount() - 1)) <= 1e-12;
                return moved;
            }

            /** Followers depart once their predecessor is Δ ahead; the closest approach of robots not joined. */
            void departAndMeasure(FormationSimulator::TripSummary &record)
            {
                for (unsigned int k = 1; k < n_; ++k)
                {
                    Robot &r = robots_[order_[k]];
                    const Robot &p = robots_[order_[k - 1]];
                    if (!r.departed && (p.travelled >= options_.separation || p.arrived))
                        r.departed = true;
                    if (r.departed && !r.arrived && !p.arrived)
                    {
                        const double gap = si_->distance(r.state, p.state);
                        if (gap > 1e-9)  // joined robots travel together
                            record.minSeparation = std::min(record.minSeparation, gap);
                    }
                }
            }

            void recordPoses(double time, unsigned int trip, FormationSimulator::Summary &summary) const
            {
                const bool dimensional = si_->getStateSpace()->getType() == ob::STATE_SPACE_REAL_VECTOR;
                for (unsigned int i = 0; i < n_; ++i)
                {
                    const double *q = dimensional ? values(robots_[i].state) : nullptr;
                    summary.trajectory.push_back({time, i, trip, q ? q[0] : 0.0, q ? q[1] : 0.0, robots_[i].heading});
                }
            }

            /** The trip's trail lengths and the followers' new trails. */
            void finishTrip(FormationSimulator::TripSummary &record, FormationSimulator::Summary &summary) const
            {
                for (unsigned int k = 0; k < n_; ++k)
                {
                    const Robot &r = robots_[order_[k]];
                    record.trailLengths.push_back(r.trail.length());
                    if (k > 0)
                        summary.trails.push_back(r.trail);
                }
                summary.allAtTarget =
                    std::all_of(robots_.begin(), robots_.end(), [](const Robot &r) { return r.arrived; });
                summary.trips.push_back(record);
            }

            const ob::SpaceInformationPtr &si_;
            const FormationSimulator::Options &options_;
            const unsigned int n_;
            const bool unicycle_;
            og::PathGeometric leaderTrail_;
            std::vector<Robot> robots_;
            std::vector<unsigned int> order_;
            ob::State *candidate_;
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
        if (!si_->isValid(start) || !spaces::satisfiesPoseBounds(*si_->getStateSpace(), start))
            throw std::invalid_argument("FormationSimulator: the start is in collision or out of bounds");
        if (!si_->isValid(target) || !spaces::satisfiesPoseBounds(*si_->getStateSpace(), target))
            throw std::invalid_argument("FormationSimulator: the target is in collision or out of bounds");
        Summary summary;
        summary.trails.push_back(initialTrail);
        Formation formation(si_, options_, initialTrail);
        for (unsigned int trip = 1; trip <= options_.trips; ++trip)
            if (!formation.runTrip(trip, summary))
                break;
        return summary;
    }
}  // namespace ompl_ext::formation
