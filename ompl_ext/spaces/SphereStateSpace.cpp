#include "ompl_ext/spaces/SphereStateSpace.h"

#include <ompl/base/ProjectionEvaluator.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <cstring>

namespace ompl_ext::spaces
{
    namespace ob = ompl::base;

    namespace
    {
        constexpr double pi = boost::math::constants::pi<double>();
        constexpr double boundsTolerance = 1e-9;

        using Vector = Eigen::Map<Eigen::Vector3d>;
        using ConstVector = Eigen::Map<const Eigen::Vector3d>;

        ConstVector vec(const ob::State *state)
        {
            return ConstVector(state->as<SphereStateSpace::StateType>()->values);
        }

        Vector vec(ob::State *state)
        {
            return Vector(state->as<SphereStateSpace::StateType>()->values);
        }

        /** A unit vector orthogonal to \e p, depending on p alone (used when no direction is defined). */
        Eigen::Vector3d anyTangent(const Eigen::Vector3d &p)
        {
            Eigen::Index smallest;
            p.cwiseAbs().minCoeff(&smallest);
            return p.cross(Eigen::Vector3d::Unit(smallest)).normalized();
        }

        /** The point at angle \e angle along the great circle leaving \e p in unit tangent direction \e u. */
        Eigen::Vector3d exponential(const Eigen::Vector3d &p, const Eigen::Vector3d &u, double angle)
        {
            return (std::cos(angle) * p + std::sin(angle) * u).normalized();
        }

        /** A uniformly distributed unit tangent vector at \e p. */
        Eigen::Vector3d randomTangent(ompl::RNG &rng, const Eigen::Vector3d &p)
        {
            const Eigen::Vector3d e1 = anyTangent(p);
            const Eigen::Vector3d e2 = p.cross(e1);
            const double heading = rng.uniformReal(0.0, 2.0 * pi);
            return std::cos(heading) * e1 + std::sin(heading) * e2;
        }

        /** The embedding (x, y, z) as a projection, for planners that use a grid (KPIECE, ProjEST, ...). */
        class SphereProjection : public ob::ProjectionEvaluator
        {
        public:
            explicit SphereProjection(const ob::StateSpace *space) : ob::ProjectionEvaluator(space)
            {
            }

            unsigned int getDimension() const override
            {
                return 3;
            }

            void defaultCellSizes() override
            {
                cellSizes_.assign(3, 0.1);
            }

            void project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                projection = vec(state);
            }
        };
    }  // namespace

    double SphereStateSpace::StateType::longitude() const
    {
        const double lambda = std::atan2(values[1], values[0]);
        return lambda < 0.0 ? lambda + 2.0 * pi : lambda;
    }

    double SphereStateSpace::StateType::colatitude() const
    {
        return std::atan2(std::hypot(values[0], values[1]), values[2]);
    }

    void SphereStateSpace::StateType::setLongitudeColatitude(double longitude, double colatitude)
    {
        values[0] = std::sin(colatitude) * std::cos(longitude);
        values[1] = std::sin(colatitude) * std::sin(longitude);
        values[2] = std::cos(colatitude);
    }

    void SphereStateSpace::StateType::setXYZ(double x, double y, double z)
    {
        const double norm = std::sqrt(x * x + y * y + z * z);
        if (norm > 0.0 && std::isfinite(norm))
        {
            values[0] = x / norm;
            values[1] = y / norm;
            values[2] = z / norm;
        }
        else
        {
            values[0] = 0.0;
            values[1] = 0.0;
            values[2] = 1.0;
        }
    }

    void SphereStateSampler::sampleUniform(ob::State *state)
    {
        state->as<SphereStateSpace::StateType>()->setXYZ(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
    }

    void SphereStateSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
    {
        // Uniform in the cap of angular radius r: cos(angle) is uniform in [cos r, 1] (Archimedes).
        const double radius = std::min(std::max(distance, 0.0), pi);
        const double angle = std::acos(rng_.uniformReal(std::cos(radius), 1.0));
        const Eigen::Vector3d p = vec(near);
        vec(state) = exponential(p, randomTangent(rng_, p), angle);
    }

    void SphereStateSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
    {
        const Eigen::Vector3d p = vec(mean);
        const Eigen::Vector3d e1 = anyTangent(p);
        const Eigen::Vector3d tangent = stdDev * (rng_.gaussian01() * e1 + rng_.gaussian01() * p.cross(e1));
        const double angle = tangent.norm();
        vec(state) = angle > 0.0 ? exponential(p, tangent / angle, angle) : p;
    }

    SphereStateSpace::SphereStateSpace()
    {
        setName("Sphere" + getName());
    }

    unsigned int SphereStateSpace::getDimension() const
    {
        return 2;
    }

    double SphereStateSpace::getMaximumExtent() const
    {
        return pi;
    }

    double SphereStateSpace::getMeasure() const
    {
        return 4.0 * pi;
    }

    void SphereStateSpace::enforceBounds(ob::State *state) const
    {
        if (satisfiesBounds(state))
            return;
        const Eigen::Vector3d p = vec(state);
        state->as<StateType>()->setXYZ(p.x(), p.y(), p.z());
    }

    bool SphereStateSpace::satisfiesBounds(const ob::State *state) const
    {
        return std::abs(vec(state).norm() - 1.0) <= boundsTolerance;
    }

    void SphereStateSpace::copyState(ob::State *destination, const ob::State *source) const
    {
        vec(destination) = vec(source);
    }

    unsigned int SphereStateSpace::getSerializationLength() const
    {
        return 3 * sizeof(double);
    }

    void SphereStateSpace::serialize(void *serialization, const ob::State *state) const
    {
        std::memcpy(serialization, state->as<StateType>()->values, 3 * sizeof(double));
    }

    void SphereStateSpace::deserialize(ob::State *state, const void *serialization) const
    {
        std::memcpy(state->as<StateType>()->values, serialization, 3 * sizeof(double));
    }

    double SphereStateSpace::distance(const ob::State *state1, const ob::State *state2) const
    {
        const ConstVector a = vec(state1);
        const ConstVector b = vec(state2);
        return std::atan2(a.cross(b).norm(), a.dot(b));
    }

    bool SphereStateSpace::equalStates(const ob::State *state1, const ob::State *state2) const
    {
        return vec(state1) == vec(state2);
    }

    void SphereStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const
    {
        if (t <= 0.0)
            return copyState(state, from);
        if (t >= 1.0)
            return copyState(state, to);
        const Eigen::Vector3d a = vec(from);
        const Eigen::Vector3d b = vec(to);
        const double angle = distance(from, to);
        if (angle < 1e-9)
        {
            // The chord and the arc agree to O(angle³): interpolate linearly and project.
            vec(state) = ((1.0 - t) * a + t * b).normalized();
            return;
        }
        // Tangent at a toward b; its length is sin(angle), which vanishes only at the antipode.
        Eigen::Vector3d tangent = b - a.dot(b) * a;
        const double tangentNorm = tangent.norm();
        tangent = tangentNorm > 1e-12 ? Eigen::Vector3d(tangent / tangentNorm) : anyTangent(a);
        tangent = (tangent - tangent.dot(a) * a).normalized();
        vec(state) = exponential(a, tangent, t * angle);
    }

    ob::StateSamplerPtr SphereStateSpace::allocDefaultStateSampler() const
    {
        return std::make_shared<SphereStateSampler>(this);
    }

    ob::State *SphereStateSpace::allocState() const
    {
        return new StateType();
    }

    void SphereStateSpace::freeState(ob::State *state) const
    {
        delete static_cast<StateType *>(state);
    }

    double *SphereStateSpace::getValueAddressAtIndex(ob::State *state, unsigned int index) const
    {
        return index < 3 ? state->as<StateType>()->values + index : nullptr;
    }

    void SphereStateSpace::printState(const ob::State *state, std::ostream &out) const
    {
        const auto *s = state->as<StateType>();
        out << "SphereState [" << s->x() << " " << s->y() << " " << s->z() << "] (longitude " << s->longitude()
            << ", colatitude " << s->colatitude() << ")" << std::endl;
    }

    void SphereStateSpace::printSettings(std::ostream &out) const
    {
        out << "Unit sphere state space '" << getName() << "'" << std::endl;
    }

    void SphereStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<SphereProjection>(this));
    }
}  // namespace ompl_ext::spaces
