#ifndef OMPL_EXT_ENVIRONMENT_ENVIRONMENT_
#define OMPL_EXT_ENVIRONMENT_ENVIRONMENT_

#include "ompl_ext/collision/PlanarWorld.h"
#include "ompl_ext/collision/SpatialWorld.h"
#include "ompl_ext/collision/SphereCapValidityChecker.h"
#include "ompl_ext/terrain/HeightField.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_ext::environment
{
    /** \brief A problem file that cannot be used. what() reads "FILE:LINE: KEY: problem" (LINE 1-based, 0 if
        unknown). */
    class EnvironmentError : public std::runtime_error
    {
    public:
        /** \brief The error \e problem at \e key, on \e line of \e file. */
        EnvironmentError(const std::string &file, int line, const std::string &key, const std::string &problem);

        /** \brief The file. */
        const std::string &file() const
        {
            return file_;
        }
        /** \brief Its line, 1-based (0 if unknown). */
        int line() const
        {
            return line_;
        }
        /** \brief The key at fault, e.g. "space.type". */
        const std::string &key() const
        {
            return key_;
        }

    private:
        std::string file_;
        int line_;
        std::string key_;
    };

    /** \brief The state space of an environment (`space.type`). */
    enum class SpaceType
    {
        R2,           ///< "r2": the plane
        S2,           ///< "s2": the unit sphere (spaces::SphereStateSpace)
        SE2,          ///< "se2": a planar rigid body
        DUBINS,       ///< "dubins": a forward-only car (spaces::DubinsStateSpace)
        REEDS_SHEPP,  ///< "reedsshepp": a car that also reverses (spaces::ReedsSheppStateSpace)
        TERRAIN,      ///< "terrain": a height-field surface (spaces::TerrainStateSpace)
        SE3           ///< "se3": a rigid body in 3D (ompl::base::SE3StateSpace)
    };

    /** \brief The kind of a terrain surface (`space.surface.type`). */
    enum class SurfaceType
    {
        CORRUGATED,  ///< "corrugated": h = amplitude · sin(frequency · x)
        GAUSSIANS,   ///< "gaussians": a sum of Gaussian hills
        HEIGHTMAP    ///< "heightmap": a .csv or .pgm grid
    };

    /** \brief How motions are checked (`motion_validation`). */
    enum class MotionCheck
    {
        DISCRETE,  ///< "discrete": OMPL's resolution-based check (the space's own validator)
        EXACT,     ///< "exact": collision::ExactPlanarMotionValidator (point/disc robot, R²/SE(2), primitives)
        CERTIFIED  ///< "certified": collision::CertifiedMotionValidator (endpoint-clearance bisection at the margin)
    };

    /** \brief The name environment files use, e.g. "reedsshepp". */
    const char *toString(SpaceType type);
    /** \brief The name environment files use, e.g. "gaussians". */
    const char *toString(SurfaceType type);
    /** \brief The name environment files use: "discrete", "exact" or "certified". */
    const char *toString(MotionCheck check);

    /** \brief The value toString() names \e name; false (and \e value unchanged) if none. */
    bool fromString(const std::string &name, SpaceType *value);
    /** \brief The value toString() names \e name; false (and \e value unchanged) if none. */
    bool fromString(const std::string &name, SurfaceType *value);
    /** \brief The value toString() names \e name; false (and \e value unchanged) if none. */
    bool fromString(const std::string &name, MotionCheck *value);

    /** \brief Every name of \e Enum (SpaceType, SurfaceType or MotionCheck), comma-separated, for messages. */
    template <typename Enum>
    std::string allNames();

    /** \brief Dubins and Reeds-Shepp: the spaces with a turning radius. */
    bool isCar(SpaceType type);

    /** \brief How far from 1 the norm of an SE(3) quaternion in a file (start, goal, initial path) may be; within it
        the quaternion is normalised (files print a few digits), beyond it the file is rejected. */
    inline constexpr double kQuaternionNormTolerance = 1e-3;

    /** \brief The smallest resolution (OMPL's longest valid segment fraction) a file may set or the automatic one may
        reach: below it a discrete check of one motion across the space would take over 10⁵ state checks.
        OMPL itself needs the fraction in (ε, 1 − ε). */
    inline constexpr double kMinResolution = 1e-5;

    /** \brief Numbers in a start or goal: 2 on R², S² and terrain, 3 (x, y, yaw) on the SE(2)-like spaces, 7 on SE(3)
        (x, y, z and the quaternion qx, qy, qz, qw, as OMPL prints SE(3) states). */
    std::size_t poseDimension(SpaceType type);

    /** \brief The surface of a terrain environment, as written in the file. */
    struct TerrainSurface
    {
        SurfaceType type{SurfaceType::CORRUGATED};          ///< corrugated, gaussians or heightmap
        double amplitude{0.0};                              ///< corrugated: h = amplitude · sin(frequency · x)
        double frequency{0.0};                              ///< corrugated
        std::vector<terrain::GaussianSurface::Hill> hills;  ///< gaussians
        std::string file;                                   ///< heightmap: .csv or .pgm, resolved to a full path
        double metresPerPixel{1.0};                         ///< heightmap; its origin is the bounds' low corner
        double heightScale{1.0};                            ///< heightmap: height = value × heightScale

        /** \brief The height field over [low, high]. Throws std::runtime_error for an unreadable height map. */
        terrain::HeightFieldPtr make(const Eigen::Vector2d &low, const Eigen::Vector2d &high) const;
    };

    /** \brief The 3D part of an SE(3) environment: position bounds, robot and obstacles. */
    struct SpatialScene
    {
        Eigen::Vector3d low{0.0, 0.0, 0.0};                 ///< position bounds
        Eigen::Vector3d high{1.0, 1.0, 1.0};                ///< position bounds
        collision::SpatialRobot robot;                      ///< the rigid body
        std::vector<collision::SpatialObstacle> obstacles;  ///< fixed obstacles
    };

    /** \brief Benchmark settings a problem file may carry (OMPL.app's `[benchmark]` section). */
    struct BenchmarkDefaults
    {
        std::optional<double> timeLimit;       ///< seconds per run
        std::optional<double> memoryLimit;     ///< MB
        std::optional<unsigned int> runCount;  ///< runs per planner
    };

    /** \brief A planning problem (docs/environments.md): space, robot, obstacles, start, goal and optional known
        lengths. Loaded from YAML or an OMPL.app .cfg (see EnvironmentLoader.h) and turned into an
       ompl::geometric::SimpleSetup. */
    struct Environment
    {
        std::string name;                                  ///< the problem's name (the file's stem unless it names one)
        std::string file;                                  ///< where it was loaded from (for messages)
        SpaceType spaceType{SpaceType::R2};                ///< `space.type`
        Eigen::Vector2d low{0.0, 0.0};                     ///< planar bounds
        Eigen::Vector2d high{1.0, 1.0};                    ///< planar bounds
        double turningRadius{1.0};                         ///< dubins, reedsshepp
        TerrainSurface surface;                            ///< terrain
        collision::PlanarRobot robot;                      ///< planar spaces
        double bodyRadius{0.0};                            ///< s2: geodesic radius of the body
        std::vector<collision::PlanarObstacle> obstacles;  ///< planar spaces and terrain
        std::vector<collision::SphericalCap> caps;         ///< s2: the obstacles
        SpatialScene spatial;                              ///< se3: bounds, robot and obstacles
        std::vector<double> start;        ///< r2 [x, y]; se2-like [x, y, yaw]; s2 [longitude, colatitude]; se3
                                          ///< (poseDimension)
        std::vector<double> goal;         ///< as start
        std::optional<double> optimum;    ///< exact shortest length, if known
        std::optional<double> bestKnown;  ///< best length found so far, if recorded
        std::string initialPath;          ///< optional path file (OMPL printAsMatrix), resolved to a full path
        MotionCheck motionCheck{MotionCheck::DISCRETE};  ///< how motions are checked (`motion_check`)
        double resolution{0.0};       ///< state validity checking resolution; 0 = automatic (see makeSimpleSetup)
        double clearance{0.0};        ///< clearance margin δ: a state is valid iff the robot is >= δ from obstacles
        bool defaultMargin{false};    ///< clearance is omplAppDefaultMargin() (an OMPL.app problem's), which
                                      ///< fitMarginToInitialPath() may lower; setClearance() clears it
        BenchmarkDefaults benchmark;  ///< from OMPL.app's [benchmark] section, if any
        std::map<std::string, int> lines;  ///< line of each top-level key in the file, for messages

        /** \brief Space, validity checker (with the clearance margin), motion validator, start and goal. The
            automatic resolution is the smallest of OMPL's 1%, a step of a quarter of the thinnest obstacle (so thin
            walls are not tunnelled through) and, with a margin δ > 0, a step along which no point of the robot
            moves more than δ: then every motion passing a discrete check is collision-free (each point between
            two samples is within δ/2 of a sample that is δ from obstacles). Throws EnvironmentError (key
            "clearance" for a negative or NaN margin; "resolution" for one outside [kMinResolution, 1); "clearance"
            or "obstacles" if the thinnest obstacle, or under the discrete check the margin, would put the automatic
            resolution below kMinResolution (other checks keep kMinResolution there); "start"/"goal" if start or
            goal is out of bounds, in collision, or closer than δ to an obstacle). */
        ompl::geometric::SimpleSetupPtr makeSimpleSetup() const;

        /** \brief The initial path from initialPath, checked against \e si (every state valid, every motion
            valid). Throws EnvironmentError naming the file and row. */
        ompl::geometric::PathGeometric loadInitialPath(const ompl::base::SpaceInformationPtr &si) const;

        /** \brief Set the clearance margin δ (as --clearance does). A known optimum or best length belongs to the
            file's margin: if \e margin differs from it, they are dropped. */
        void setClearance(double margin);

        /** \brief The reference length for reports: optimum if known, else bestKnown, else NaN. */
        double referenceLength() const;
    };

    /** \brief The strictest motion check \e environment supports: exact for point and disc robots among boxes, circles
        and polygons on R² and SE(2), discrete on Reeds-Shepp and terrain (no certified check exists there: their
        motions are not chart lines or arc-length curves), certified otherwise. It is also the default when a file names
        none. */
    MotionCheck strictestMotionCheck(const Environment &environment);

    /** \brief True if every motion that \e environment's motion check accepts is valid all along, not only at the
        states it looks at: the exact and certified checks, and the discrete check at the automatic resolution
        with a margin δ > 0 (no point of the robot then moves more than δ between samples; car curves are also
        checked against the bounds in closed form). False for a discrete check at δ = 0 or at a resolution the
        file sets: a taut path may then graze an obstacle between samples. */
    bool motionCheckIsSound(const Environment &environment);

    /** \brief The margin δ of an OMPL.app problem, as a fraction of the robot's narrowest extent. */
    inline constexpr double kOmplAppMarginFraction = 0.01;

    /** \brief OMPL.app plans with OMPL's discrete check at this resolution (OMPL's default), with no margin. */
    inline constexpr double kOmplAppResolution = 0.01;

    /** \brief The margin δ an OMPL.app problem is checked at unless a tool is told otherwise:
        kOmplAppMarginFraction of the robot's narrowest extent, but at most half the contact distance of the start
        and of the goal, so that both stay valid. Throws EnvironmentError ("start"/"goal") if one is out of bounds
        or in collision. */
    double omplAppDefaultMargin(const Environment &environment);

    /** \brief How many times fitMarginToInitialPath() may halve the margin. */
    inline constexpr unsigned int kMaxMarginHalvings = 6;

    /** \brief For an OMPL.app problem's default margin (Environment::defaultMargin) and an initial path: lowers the
        margin until every state and motion of the path is valid at it (halving it up to kMaxMarginHalvings times,
        then 0), since OMPL.app checked its own solutions discretely at δ = 0 and they need not keep the default.
        The check stays the same (sound). Returns true if the margin was lowered; throws the last EnvironmentError if
        the path is invalid even at δ = 0. Does nothing if the margin is not the default or there is no initial
        path. */
    bool fitMarginToInitialPath(Environment &environment);

    /** \brief The motion check names the tools take (--motion-check): "file", "discrete", "exact", "certified",
        "strict" and "omplapp". */
    const std::vector<std::string> &motionCheckChoices();

    /** \brief Sets the motion check a tool runs on \e environment. \e choice is one of motionCheckChoices():
        "file" keeps the file's own check (an OMPL.app .cfg's is the strictest check at omplAppDefaultMargin());
        "discrete", "exact" and "certified" name one; "strict" is strictestMotionCheck(); "omplapp" is OMPL.app's
        own check (OMPL's discrete check at kOmplAppResolution, δ = 0), which is not sound. A \e clearance >= 0 (a
        tool's --clearance) then sets the margin δ. Throws std::invalid_argument for another name. */
    void chooseMotionCheck(Environment &environment, const std::string &choice, double clearance = -1.0);

    /** \brief One line for a tool to print before it runs: empty if \e environment's motion check is sound
        (motionCheckIsSound), else a warning naming the check and what is not guaranteed. */
    std::string unsoundCheckWarning(const Environment &environment);

    /** \brief The world of a planar environment (its obstacles in FCL). */
    collision::PlanarWorldPtr makeWorld(const Environment &environment);

    /** \brief The world of an SE(3) environment. */
    collision::SpatialWorldPtr makeSpatialWorld(const Environment &environment);

}  // namespace ompl_ext::environment

#endif
