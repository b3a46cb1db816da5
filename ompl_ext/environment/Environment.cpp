#include "ompl_ext/environment/Environment.h"

#include "../detail/JoinNames.h"
#include "FileSupport.h"

#include "ompl_ext/collision/CertifiedMotionValidator.h"
#include "ompl_ext/collision/ExactPlanarMotionValidator.h"
#include "ompl_ext/collision/PlanarValidityChecker.h"
#include "ompl_ext/collision/SpatialValidityChecker.h"
#include "ompl_ext/spaces/CurveBoundsMotionValidator.h"
#include "ompl_ext/spaces/DubinsStateSpace.h"
#include "ompl_ext/spaces/SphereStateSpace.h"
#include "ompl_ext/spaces/TerrainStateSpace.h"
#include "ompl_ext/terrain/GridHeightMap.h"
#include "ompl_ext/spaces/PoseBounds.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ompl_ext::environment
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** Width of the thinnest obstacle (for the automatic resolution); +inf if unknown (meshes). */
        double thinnestFeature(const Environment &env)
        {
            double thinnest = std::numeric_limits<double>::infinity();
            for (const collision::PlanarObstacle &o : env.obstacles)
            {
                if (const auto *box = std::get_if<collision::Box>(&o))
                    thinnest = std::min({thinnest, box->size.x(), box->size.y()});
                else if (const auto *circle = std::get_if<collision::Circle>(&o))
                    thinnest = std::min(thinnest, 2.0 * circle->radius);
                else if (const auto *polygon = std::get_if<collision::Polygon>(&o))
                {
                    const auto &v = polygon->vertices;
                    for (std::size_t i = 0; i < v.size(); ++i)
                    {
                        const Eigen::Vector2d edge = (v[(i + 1) % v.size()] - v[i]).normalized();
                        double width = 0.0;
                        for (const Eigen::Vector2d &w : v)
                            width = std::max(width, std::abs(edge.x() * (w - v[i]).y() - edge.y() * (w - v[i]).x()));
                        thinnest = std::min(thinnest, width);
                    }
                }
            }
            for (const collision::SphericalCap &cap : env.caps)
                thinnest = std::min(thinnest, 2.0 * cap.angularRadius);
            for (const collision::SpatialObstacle &o : env.spatial.obstacles)
            {
                if (const auto *cuboid = std::get_if<collision::Cuboid>(&o))
                    thinnest = std::min(thinnest, cuboid->size.minCoeff());
                else if (const auto *sphere = std::get_if<collision::Sphere>(&o))
                    thinnest = std::min(thinnest, 2.0 * sphere->radius);
            }
            return thinnest;
        }

        /** The most any point of the robot moves between two consecutive samples of a discrete check, per unit of
            the longest-valid-segment fraction. OMPL samples compound spaces (SE(2)) per component: positions every
            fraction·extent(R²), angles every fraction·π. The Dubins and Reeds-Shepp spaces here sample their curves
            every fraction·maximumExtent of length, along which a point moves at most (1 + r/ρ) per unit. SE(3) is
            sampled per component too: positions every fraction·extent(R³), rotations every fraction·π/2 of SO(3)'s
            distance, which is half the rotation angle. */
        double sweepPerUnitFraction(const Environment &env, const ob::StateSpace &space)
        {
            if (env.spaceType == SpaceType::SE3)
            {
                const auto &se3 = static_cast<const ob::SE3StateSpace &>(space);
                return se3.getSubspace(0)->getMaximumExtent() + env.spatial.robot.boundingRadius() * M_PI;
            }
            const double r = env.robot.boundingRadius();
            if (env.spaceType == SpaceType::SE2)
            {
                const auto &se2 = static_cast<const ob::SE2StateSpace &>(space);
                return se2.getSubspace(0)->getMaximumExtent() + r * M_PI;
            }
            if (isCar(env.spaceType))
                return space.getMaximumExtent() * (1.0 + r / env.turningRadius);
            return space.getMaximumExtent();  // r2, terrain (chart steps are at most surface steps), s2 (angles)
        }

        int lineOf(const Environment &env, const std::string &key)
        {
            const auto it = env.lines.find(key);
            return it == env.lines.end() ? 0 : it->second;
        }

        void setState(const Environment &env, const std::vector<double> &values, ob::ScopedState<> &state)
        {
            const ob::StateSpacePtr &space = state.getSpace();
            if (env.spaceType == SpaceType::S2)
                state->as<spaces::SphereStateSpace::StateType>()->setLongitudeColatitude(values.at(0), values.at(1));
            else if (env.spaceType == SpaceType::SE3)
            {
                auto *se3 = state->as<ob::SE3StateSpace::StateType>();
                se3->setXYZ(values.at(0), values.at(1), values.at(2));
                const Eigen::Vector4d q = Eigen::Vector4d(values.at(3), values.at(4), values.at(5), values.at(6))
                                              .normalized();  // the readers check the norm is about 1
                se3->rotation().x = q[0];
                se3->rotation().y = q[1];
                se3->rotation().z = q[2];
                se3->rotation().w = q[3];
            }
            else if (env.spaceType == SpaceType::R2 || env.spaceType == SpaceType::TERRAIN)
            {
                state[0] = values.at(0);
                state[1] = values.at(1);
            }
            else
            {
                auto *se2 = state->as<ob::SE2StateSpace::StateType>();
                se2->setXY(values.at(0), values.at(1));  // out-of-bounds positions are reported, not clamped
                se2->setYaw(values.at(2));
                space->as<ob::SE2StateSpace>()->getSubspace(1)->enforceBounds(se2->as<ob::SO2StateSpace::StateType>(1));
            }
        }
    }  // namespace

    EnvironmentError::EnvironmentError(const std::string &file, int line, const std::string &key,
                                       const std::string &problem)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + key + ": " + problem)
      , file_(file)
      , line_(line)
      , key_(key)
    {
    }

    namespace
    {
        template <typename Enum>
        struct Names;
        template <>
        struct Names<SpaceType>
        {
            static constexpr std::pair<SpaceType, const char *> table[] = {{SpaceType::R2, "r2"},
                                                                           {SpaceType::S2, "s2"},
                                                                           {SpaceType::SE2, "se2"},
                                                                           {SpaceType::DUBINS, "dubins"},
                                                                           {SpaceType::REEDS_SHEPP, "reedsshepp"},
                                                                           {SpaceType::TERRAIN, "terrain"},
                                                                           {SpaceType::SE3, "se3"}};
        };
        template <>
        struct Names<SurfaceType>
        {
            static constexpr std::pair<SurfaceType, const char *> table[] = {{SurfaceType::CORRUGATED, "corrugated"},
                                                                             {SurfaceType::GAUSSIANS, "gaussians"},
                                                                             {SurfaceType::HEIGHTMAP, "heightmap"}};
        };
        template <>
        struct Names<MotionCheck>
        {
            static constexpr std::pair<MotionCheck, const char *> table[] = {{MotionCheck::DISCRETE, "discrete"},
                                                                             {MotionCheck::EXACT, "exact"},
                                                                             {MotionCheck::CERTIFIED, "certified"}};
        };

        template <typename Enum>
        const char *nameOf(Enum value)
        {
            for (const auto &[entry, name] : Names<Enum>::table)
                if (entry == value)
                    return name;
            return "?";
        }

        template <typename Enum>
        bool valueOf(const std::string &name, Enum *value)
        {
            for (const auto &[entry, entryName] : Names<Enum>::table)
                if (name == entryName)
                {
                    *value = entry;
                    return true;
                }
            return false;
        }
    }  // namespace

    const char *toString(SpaceType type)
    {
        return nameOf(type);
    }

    const char *toString(SurfaceType type)
    {
        return nameOf(type);
    }

    const char *toString(MotionCheck check)
    {
        return nameOf(check);
    }

    bool fromString(const std::string &name, SpaceType *value)
    {
        return valueOf(name, value);
    }

    bool fromString(const std::string &name, SurfaceType *value)
    {
        return valueOf(name, value);
    }

    bool fromString(const std::string &name, MotionCheck *value)
    {
        return valueOf(name, value);
    }

    template <typename Enum>
    std::string allNames()
    {
        std::vector<std::string> names;
        for (const auto &entry : Names<Enum>::table)
            names.emplace_back(entry.second);
        return ompl_ext::detail::joinNames(names);
    }
    template std::string allNames<SpaceType>();
    template std::string allNames<SurfaceType>();
    template std::string allNames<MotionCheck>();

    bool isCar(SpaceType type)
    {
        return type == SpaceType::DUBINS || type == SpaceType::REEDS_SHEPP;
    }

    std::size_t poseDimension(SpaceType type)
    {
        if (type == SpaceType::SE3)
            return 7;
        return type == SpaceType::R2 || type == SpaceType::S2 || type == SpaceType::TERRAIN ? 2 : 3;
    }

    terrain::HeightFieldPtr TerrainSurface::make(const Eigen::Vector2d &low, const Eigen::Vector2d &high) const
    {
        switch (type)
        {
            case SurfaceType::CORRUGATED:
                return std::make_shared<terrain::CorrugatedSurface>(amplitude, frequency, low, high);
            case SurfaceType::GAUSSIANS:
                return std::make_shared<terrain::GaussianSurface>(hills, low, high);
            case SurfaceType::HEIGHTMAP:
                return terrain::GridHeightMap::load(file, metresPerPixel, heightScale, low);
        }
        throw std::invalid_argument("unknown surface type");
    }

    MotionCheck strictestMotionCheck(const Environment &env)
    {
        if (env.spaceType == SpaceType::REEDS_SHEPP || env.spaceType == SpaceType::TERRAIN)
            return MotionCheck::DISCRETE;
        if (env.spaceType == SpaceType::SE3)
            return MotionCheck::CERTIFIED;
        const bool round = env.robot.type == collision::PlanarRobot::Type::POINT ||
                           env.robot.type == collision::PlanarRobot::Type::DISC;
        const bool primitives = std::none_of(env.obstacles.begin(), env.obstacles.end(), [](const auto &o) {
            return std::holds_alternative<collision::TriangleMesh>(o);
        });
        if ((env.spaceType == SpaceType::R2 || env.spaceType == SpaceType::SE2) && round && primitives)
            return MotionCheck::EXACT;
        return MotionCheck::CERTIFIED;
    }

    bool motionCheckIsSound(const Environment &env)
    {
        return env.motionCheck != MotionCheck::DISCRETE || (env.clearance > 0.0 && env.resolution <= 0.0);
    }

    const std::vector<std::string> &motionCheckChoices()
    {
        static const std::vector<std::string> choices{"file", "discrete", "exact", "certified", "strict", "omplapp"};
        return choices;
    }

    void chooseMotionCheck(Environment &env, const std::string &choice, double clearance)
    {
        const auto &choices = motionCheckChoices();
        if (std::find(choices.begin(), choices.end(), choice) == choices.end())
            throw std::invalid_argument("unknown motion check '" + choice + "' (" +
                                        ompl_ext::detail::joinNames(choices) + ")");
        if (choice == "strict")
            env.motionCheck = strictestMotionCheck(env);
        else if (choice == "omplapp")
        {
            env.motionCheck = MotionCheck::DISCRETE;
            env.resolution = kOmplAppResolution;
            env.setClearance(0.0);
        }
        else if (choice != "file")
            fromString(choice, &env.motionCheck);
        if (clearance >= 0.0)
            env.setClearance(clearance);
    }

    double omplAppDefaultMargin(const Environment &env)
    {
        Environment probe = env;
        probe.clearance = 0.0;
        probe.motionCheck = MotionCheck::DISCRETE;
        const og::SimpleSetupPtr setup = probe.makeSimpleSetup();  // throws if start or goal is in collision
        const auto checker =
            std::dynamic_pointer_cast<collision::MarginValidityChecker>(setup->getStateValidityChecker());
        const ob::ProblemDefinitionPtr &problem = setup->getProblemDefinition();
        const double contact = std::min(checker->contactDistance(problem->getStartState(0)),
                                        checker->contactDistance(problem->getGoal()->as<ob::GoalState>()->getState()));
        const double narrowest =
            env.spaceType == SpaceType::SE3 ? env.spatial.robot.narrowestExtent() : env.robot.narrowestExtent();
        return std::min(kOmplAppMarginFraction * narrowest, 0.5 * contact);
    }

    bool fitMarginToInitialPath(Environment &env)
    {
        if (!env.defaultMargin || env.initialPath.empty())
            return false;
        const double margin = env.clearance;
        for (unsigned int halvings = 0;; ++halvings)
        {
            try
            {
                env.loadInitialPath(env.makeSimpleSetup()->getSpaceInformation());
                return env.clearance != margin;
            }
            catch (const EnvironmentError &)
            {
                if (env.clearance == 0.0)
                    throw;
                env.clearance = halvings < kMaxMarginHalvings ? 0.5 * env.clearance : 0.0;
            }
        }
    }

    std::string unsoundCheckWarning(const Environment &env)
    {
        if (motionCheckIsSound(env))
            return {};
        std::ostringstream out;
        out << "warning: the motion check (" << toString(env.motionCheck);
        if (env.resolution > 0.0)
            out << " at resolution " << env.resolution;
        out << ", clearance " << env.clearance
            << ") is not sound: a motion it accepts may touch an obstacle between the states it checks";
        return out.str();
    }

    collision::PlanarWorldPtr makeWorld(const Environment &environment)
    {
        auto world = std::make_shared<collision::PlanarWorld>();
        for (const collision::PlanarObstacle &o : environment.obstacles)
            world->add(o);
        return world;
    }

    collision::SpatialWorldPtr makeSpatialWorld(const Environment &environment)
    {
        auto world = std::make_shared<collision::SpatialWorld>();
        for (const collision::SpatialObstacle &o : environment.spatial.obstacles)
            world->add(o);
        return world;
    }

    void Environment::setClearance(double margin)
    {
        if (margin != clearance)
        {
            optimum.reset();
            bestKnown.reset();
        }
        clearance = margin;
        defaultMargin = false;
    }

    double Environment::referenceLength() const
    {
        if (optimum)
            return *optimum;
        if (bestKnown)
            return *bestKnown;
        return std::numeric_limits<double>::quiet_NaN();
    }

    namespace
    {
        /** The automatic resolution: at most this fraction of the space's extent... */
        constexpr double kMaxResolutionFraction = 0.01;
        /** ...and at most this fraction of the thinnest feature (obstacle or robot) per segment. */
        constexpr double kThinnestFeatureFraction = 0.25;

        ob::StateSpacePtr makeStateSpace(const Environment &env)
        {
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, env.low.x());
            bounds.setLow(1, env.low.y());
            bounds.setHigh(0, env.high.x());
            bounds.setHigh(1, env.high.y());
            switch (env.spaceType)
            {
                case SpaceType::S2:
                    return std::make_shared<spaces::SphereStateSpace>();
                case SpaceType::SE3:
                {
                    ob::RealVectorBounds box(3);
                    for (int i = 0; i < 3; ++i)
                    {
                        box.setLow(i, env.spatial.low[i]);
                        box.setHigh(i, env.spatial.high[i]);
                    }
                    auto se3 = std::make_shared<ob::SE3StateSpace>();
                    se3->setBounds(box);
                    return se3;
                }
                case SpaceType::R2:
                {
                    auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
                    r2->setBounds(bounds);
                    return r2;
                }
                case SpaceType::TERRAIN:
                    try
                    {
                        return std::make_shared<spaces::TerrainStateSpace>(env.surface.make(env.low, env.high));
                    }
                    catch (const std::exception &e)
                    {
                        throw EnvironmentError(env.file, lineOf(env, "space"), "space.surface", e.what());
                    }
                case SpaceType::SE2:
                case SpaceType::DUBINS:
                case SpaceType::REEDS_SHEPP:
                {
                    std::shared_ptr<ob::SE2StateSpace> se2;
                    if (env.spaceType == SpaceType::SE2)
                        se2 = std::make_shared<ob::SE2StateSpace>();
                    else if (env.spaceType == SpaceType::DUBINS)
                        se2 = std::make_shared<spaces::DubinsStateSpace>(env.turningRadius);
                    else
                        se2 = std::make_shared<spaces::ReedsSheppStateSpace>(env.turningRadius);
                    se2->setBounds(bounds);
                    return se2;
                }
            }
            throw EnvironmentError(env.file, lineOf(env, "space"), "space.type", "unknown space type");
        }

        void setValidityChecker(const Environment &env, const ob::SpaceInformationPtr &si)
        {
            if (!(std::isfinite(env.clearance) && env.clearance >= 0.0))
                throw EnvironmentError(env.file, lineOf(env, "clearance"), "clearance",
                                       "must be finite and >= 0, got " + std::to_string(env.clearance));
            if (env.spaceType == SpaceType::S2)
            {
                collision::SphereCapValidityChecker::Options options;
                options.bodyRadius = env.bodyRadius;
                options.margin = env.clearance;
                si->setStateValidityChecker(
                    std::make_shared<collision::SphereCapValidityChecker>(si, env.caps, std::move(options)));
            }
            else if (env.spaceType == SpaceType::SE3)
                si->setStateValidityChecker(std::make_shared<collision::SpatialValidityChecker>(
                    si, makeSpatialWorld(env), env.spatial.robot, env.clearance));
            else
                si->setStateValidityChecker(
                    std::make_shared<collision::PlanarValidityChecker>(si, makeWorld(env), env.robot, env.clearance));
        }

        /** The file's resolution, else the automatic one: a fraction of the thinnest feature and, with a margin,
            samples at most δ apart in sweep (which makes the discrete check sound at δ). */
        double segmentFraction(const Environment &env, const ob::StateSpace &space)
        {
            if (env.resolution > 0.0)
            {
                if (const auto problem = detail::resolutionProblem(env.resolution))
                    throw EnvironmentError(env.file, lineOf(env, "resolution"), "resolution", *problem);
                return env.resolution;
            }
            const double extent = space.getMaximumExtent();
            if (!std::isfinite(extent))
                throw EnvironmentError(env.file, lineOf(env, "space"), "space.bounds",
                                       "the space's extent is not finite (" + detail::formatNumber(extent) + ")");
            const double thinnest = thinnestFeature(env);
            const double featureFraction = kThinnestFeatureFraction * thinnest / extent;
            if (std::isfinite(thinnest) && !(featureFraction >= kMinResolution))
                throw EnvironmentError(env.file, lineOf(env, "obstacles"), "obstacles",
                                       "the thinnest obstacle (" + detail::formatNumber(thinnest) +
                                           " wide) needs an automatic resolution below " +
                                           detail::formatNumber(kMinResolution) + " of the space's extent");
            double fraction = std::min(kMaxResolutionFraction, featureFraction);
            if (env.clearance > 0.0 && !(env.obstacles.empty() && env.caps.empty() && env.spatial.obstacles.empty()))
            {
                const double marginFraction = env.clearance / sweepPerUnitFraction(env, space);
                // Only the discrete check needs it for soundness; the others keep the finest allowed.
                if (env.motionCheck != MotionCheck::DISCRETE && !(marginFraction >= kMinResolution))
                    return std::max(kMinResolution, std::min(fraction, marginFraction));
                if (!(marginFraction >= kMinResolution))
                    throw EnvironmentError(env.file, lineOf(env, "clearance"), "clearance",
                                           "a margin of " + detail::formatNumber(env.clearance) +
                                               " needs an automatic resolution below " +
                                               detail::formatNumber(kMinResolution) +
                                               " of the space's extent: raise it, or set a resolution");
                fraction = std::min(fraction, marginFraction);
            }
            return fraction;
        }

        collision::CertifiedMotionValidator::SweepBound certifiedSweepBound(const Environment &env,
                                                                            const ob::SpaceInformationPtr &si)
        {
            using collision::CertifiedMotionValidator;
            if (env.spaceType == SpaceType::S2)
                return CertifiedMotionValidator::sphereSweepBound(si);
            if (env.spaceType == SpaceType::SE3)
                return CertifiedMotionValidator::spatialSweepBound(si, env.spatial.robot.boundingRadius());
            return CertifiedMotionValidator::planarSweepBound(si, env.robot.boundingRadius());
        }

        void setMotionValidator(const Environment &env, const ob::SpaceInformationPtr &si)
        {
            try
            {
                switch (env.motionCheck)
                {
                    case MotionCheck::DISCRETE:
                        if (env.spaceType == SpaceType::DUBINS)
                            si->setMotionValidator(std::make_shared<ob::DubinsMotionValidator>(si));
                        else if (env.spaceType == SpaceType::REEDS_SHEPP)
                            si->setMotionValidator(std::make_shared<ob::ReedsSheppMotionValidator>(si));
                        break;
                    case MotionCheck::EXACT:
                        if (env.spaceType == SpaceType::TERRAIN)
                            throw std::invalid_argument(
                                "terrain motions are surface geodesics, not chart lines: use discrete");
                        if (env.spaceType == SpaceType::S2 || env.spaceType == SpaceType::SE3)
                            throw std::invalid_argument(std::string("no exact motion test on ") +
                                                        toString(env.spaceType) + "; use certified");
                        si->setMotionValidator(std::make_shared<collision::ExactPlanarMotionValidator>(
                            si,
                            std::static_pointer_cast<collision::PlanarValidityChecker>(si->getStateValidityChecker())));
                        break;
                    case MotionCheck::CERTIFIED:
                        if (env.spaceType == SpaceType::TERRAIN)
                            throw std::invalid_argument("no certified motion check on terrain: use discrete");
                        si->setMotionValidator(
                            std::make_shared<collision::CertifiedMotionValidator>(si, certifiedSweepBound(env, si)));
                        break;
                }
            }
            catch (const std::invalid_argument &e)
            {
                throw EnvironmentError(env.file, lineOf(env, "motion_validation"), "motion_validation", e.what());
            }
            if (isCar(env.spaceType))
                si->setMotionValidator(
                    std::make_shared<spaces::CurveBoundsMotionValidator>(si, si->getMotionValidator()));
        }

        /** Sets start and goal; throws an EnvironmentError naming the key if one is out of bounds or invalid. */
        void setStartAndGoal(const Environment &env, og::SimpleSetup &setup)
        {
            const ob::SpaceInformationPtr &si = setup.getSpaceInformation();
            ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
            setState(env, env.start, s);
            setState(env, env.goal, g);
            for (const auto &[key, state] :
                 {std::pair<std::string, const ob::ScopedState<> *>{"start", &s}, {"goal", &g}})
            {
                if (!spaces::satisfiesPoseBounds(*si->getStateSpace(), state->get()))
                    throw EnvironmentError(env.file, lineOf(env, key), key, "out of the space's bounds");
                if (!si->isValid(state->get()))
                    throw EnvironmentError(env.file, lineOf(env, key), key,
                                           env.clearance > 0.0 ? "in collision or closer than the clearance margin " +
                                                                     std::to_string(env.clearance) + " to an obstacle" :
                                                                 std::string("in collision"));
            }
            setup.setStartAndGoalStates(s, g);
        }
    }  // namespace

    og::SimpleSetupPtr Environment::makeSimpleSetup() const
    {
        const ob::StateSpacePtr space = makeStateSpace(*this);
        auto setup = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        setValidityChecker(*this, si);
        space->setLongestValidSegmentFraction(segmentFraction(*this, *space));
        setMotionValidator(*this, si);
        si->setup();
        setStartAndGoal(*this, *setup);
        return setup;
    }

    og::PathGeometric Environment::loadInitialPath(const ob::SpaceInformationPtr &si) const
    {
        const int line = lineOf(*this, "initial_path");
        std::ifstream in(initialPath);
        if (!in)
            throw EnvironmentError(file, line, "initial_path", "cannot open '" + initialPath + "'");
        og::PathGeometric path(si);
        const ob::StateSpacePtr &space = si->getStateSpace();
        std::string row;
        int rowNumber = 0;
        ob::State *state = si->allocState();
        std::vector<double> probe;
        space->copyToReals(probe, state);
        const std::size_t dimension = probe.size();
        try
        {
            while (std::getline(in, row))
            {
                ++rowNumber;
                std::istringstream values(row);
                std::vector<double> reals;
                double v;
                while (values >> v)
                    reals.push_back(v);
                if (reals.empty())
                    continue;
                const std::string where = initialPath + " row " + std::to_string(rowNumber);
                if (reals.size() != dimension)
                    throw EnvironmentError(file, line, "initial_path",
                                           where + " has " + std::to_string(reals.size()) + " numbers, expected " +
                                               std::to_string(dimension));
                if (spaceType == SpaceType::SE3)
                {
                    // Files that print few digits leave a quaternion just off unit norm, which OMPL's SO(3) bounds
                    // (1e-9) reject: normalise it, unless it is far from a rotation.
                    const double norm = Eigen::Vector4d(reals[3], reals[4], reals[5], reals[6]).norm();
                    if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance))
                        throw EnvironmentError(file, line, "initial_path",
                                               where + ": the quaternion's norm is " + std::to_string(norm));
                    for (std::size_t i = 3; i < 7; ++i)
                        reals[i] /= norm;
                }
                space->copyFromReals(state, reals);
                spaces::wrapAngles(*space, state);  // OMPL writes yaw +π; OMPL 1.5's SO(2) distance needs [−π, π)
                if (!si->isValid(state))
                    throw EnvironmentError(file, line, "initial_path", where + " is out of bounds or in collision");
                if (path.getStateCount() > 0 && !si->checkMotion(path.getStates().back(), state))
                    throw EnvironmentError(file, line, "initial_path", where + ": motion to it is invalid");
                path.append(state);
            }
        }
        catch (...)
        {
            si->freeState(state);
            throw;
        }
        si->freeState(state);
        if (path.getStateCount() < 2)
            throw EnvironmentError(file, line, "initial_path", "'" + initialPath + "' has fewer than two states");
        return path;
    }
}  // namespace ompl_ext::environment
