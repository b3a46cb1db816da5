#ifndef OMPL_EXT_FORMATION_FORMATION_SIMULATOR_
#define OMPL_EXT_FORMATION_FORMATION_SIMULATOR_

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/ClassForward.h>

#include <limits>
#include <string>
#include <vector>

namespace ompl_ext::formation
{
    OMPL_CLASS_FORWARD(FormationSimulator);

    /** \brief How a robot moves. */
    enum class Kinematics
    {
        HOLONOMIC,  ///< moves dt along the local geodesic toward its target (any space: interpolate)
        UNICYCLE    ///< (x, y, θ), unit speed, turn rate at most maxTurnRate (2D real-vector spaces: R², terrain)
    };

    /** \brief N robots running local pursuit in continuous time, shuttling between start and target (paper §1-3).

        The first trip's leader replays the initial trail at unit speed; robot i departs when robot i-1 has travelled
        `separation`, and at every time step heads for robot i-1's current position: a holonomic robot moves dt along
        the local geodesic (si->interpolate); a unicycle turns toward the first step of that geodesic by at most
        maxTurnRate·dt and then moves dt along its new heading (semi-implicit Euler: heading first, then position), and
        turns in place instead when its aim is more than 45° off its new heading (at unit speed it would circle a point
        inside its turning circle forever). A robot that catches up within one step joins its predecessor. Sensing is
        local: a robot sees its predecessor only within sensingRange and with a free line of sight (si->checkMotion);
        otherwise it heads for the farthest point of the predecessor's recorded trail it can see (the obstacle rule of
        docs/algorithm.md). When all robots are at the target the order reverses: the
        robot that arrived last leads the next trip back along its own trail, and so on. Each trip therefore lays N - 1
        new trails. A step that would end in collision is not taken (a unicycle then only turns), so no robot ever
        enters an obstacle by the space information's own checks (an experiment re-checks Summary::trails
        independently).

        Deterministic: no randomness. Speeds are unit (metres along the space's distance per second). */
    class FormationSimulator
    {
    public:
        /** \brief The formation and its robots. */
        struct Options
        {
            unsigned int robots{3};                                        ///< N >= 1 (1: the leader alone)
            double separation{0.5};                                        ///< Δ > 0: departure spacing
            double timeStep{0.01};                                         ///< dt > 0
            Kinematics kinematics{Kinematics::HOLONOMIC};                  ///< holonomic points or unicycles
            double maxTurnRate{std::numeric_limits<double>::infinity()};   ///< ω_max > 0 [rad/s], unicycles
            double sensingRange{std::numeric_limits<double>::infinity()};  ///< > 0
            unsigned int trips{7};                                         ///< one-way traversals >= 1

            /** \brief True if every field is valid; else false and \e why names the field and the constraint. */
            bool isValid(std::string *why) const;
        };

        /** \brief A robot's pose at a time (θ is the heading for unicycles, else the direction of motion). */
        struct Sample
        {
            double time;         ///< simulated time [s]
            unsigned int robot;  ///< the robot's index (0 is the first leader)
            unsigned int trip;   ///< 1-based
            double x;            ///< position
            double y;            ///< position
            double theta;        ///< heading [rad]
        };

        /** \brief What happened during one trip. */
        struct TripSummary
        {
            unsigned int trip{0};              ///< 1-based
            std::vector<unsigned int> order;   ///< robots in departure order (order[0] leads)
            std::vector<double> trailLengths;  ///< length of each robot's trail this trip, in departure order
            double minSeparation{0.0};         ///< closest approach of two robots not joined, this trip
            unsigned int lostSight{0};         ///< time steps a robot followed the trail instead of the robot
        };

        /** \brief What a run did, trip by trip. */
        struct Summary
        {
            std::vector<TripSummary> trips;  ///< one per trip, in order
            /** \brief The initial trail, then every new trail in the order laid (trip 1's followers, trip 2's...). */
            std::vector<ompl::geometric::PathGeometric> trails;
            std::vector<Sample> trajectory;  ///< every robot at every time step
            bool allAtTarget{false};         ///< every robot ended the last trip at its target
            double seconds{0.0};             ///< simulated time
        };

        /** Throws std::invalid_argument (naming the field) if \e options is not valid, or if unicycles are asked
            for on a space that is not 2D real-vector. */
        FormationSimulator(ompl::base::SpaceInformationPtr si, const Options &options);

        /** \brief Simulate Options::trips trips from \e initialTrail (start → target). Throws
            std::invalid_argument if the trail has fewer than 2 states or its start or target is invalid. */
        Summary run(const ompl::geometric::PathGeometric &initialTrail) const;

        /** \brief The options it runs with. */
        const Options &options() const
        {
            return options_;
        }

    private:
        ompl::base::SpaceInformationPtr si_;
        Options options_;
    };
}  // namespace ompl_ext::formation

#endif
