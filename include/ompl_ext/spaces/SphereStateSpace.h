#ifndef OMPL_EXT_SPACES_SPHERE_STATE_SPACE_
#define OMPL_EXT_SPACES_SPHERE_STATE_SPACE_

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/util/ClassForward.h>

namespace ompl_ext::spaces
{
    OMPL_CLASS_FORWARD(SphereStateSpace);

    /** \brief Uniform sampler on the unit sphere: normalised Gaussian vectors (uniform), a uniform point of the
        geodesic cap of the given radius (near), and the exponential map of a tangent Gaussian (gaussian). */
    class SphereStateSampler : public ompl::base::StateSampler
    {
    public:
        /** \brief A sampler of \e space, a SphereStateSpace. */
        explicit SphereStateSampler(const ompl::base::StateSpace *space) : ompl::base::StateSampler(space)
        {
        }

        /** \brief A uniform point of S² (a normalised Gaussian vector). */
        void sampleUniform(ompl::base::State *state) override;
        /** \brief A uniform point of the cap of great-circle radius \e distance around \e near. */
        void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
        /** \brief The exponential map at \e mean of a tangent Gaussian of standard deviation \e stdDev. */
        void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;
    };

    /** \brief The unit sphere S² with its round metric.

        A state is a unit vector p = (x, y, z) ∈ R³, so there are no pole singularities; longitude λ ∈ [0, 2π)
        and colatitude θ ∈ [0, π] are accessors: p = (sin θ cos λ, sin θ sin λ, cos θ).
        - distance(a, b) = atan2(|a × b|, a · b), the great-circle angle, accurate for all angles (acos(a·b) is
          not near 0 and π). Symmetric, satisfies the triangle inequality, at most π.
        - interpolate(a, b, t) = cos(tφ) a + sin(tφ) u with φ = distance(a, b) and u the unit tangent at a toward
          b: the minor great-circle arc traced at constant speed, so distance(a, interpolate(a, b, t)) = tφ.
          t = 0 and t = 1 return a and b exactly; for antipodal a, b (no unique geodesic) u is a fixed tangent
          determined by a alone, so the result is deterministic.
        - bounds: a state satisfies them when |p| = 1 (within 1e-9); enforceBounds normalises p if it does not. */
    class SphereStateSpace : public ompl::base::StateSpace
    {
    public:
        /** \brief A point of S², stored as a unit vector. */
        class StateType : public ompl::base::State
        {
        public:
            /** \brief The unit vector's coordinates. */
            ///@{
            double x() const
            {
                return values[0];
            }
            double y() const
            {
                return values[1];
            }
            double z() const
            {
                return values[2];
            }
            ///@}

            /** \brief Longitude λ in [0, 2π). */
            double longitude() const;

            /** \brief Colatitude θ in [0, π] (0 at the north pole). */
            double colatitude() const;

            /** \brief Set from longitude λ and colatitude θ (radians). */
            void setLongitudeColatitude(double longitude, double colatitude);

            /** \brief Set from a vector of R³; it is normalised (a zero vector gives the north pole). */
            void setXYZ(double x, double y, double z);

            double values[3];  ///< (x, y, z), of norm 1
        };

        /** \brief The space, named "Sphere" followed by OMPL's space number. */
        SphereStateSpace();

        /** \brief 2. */
        unsigned int getDimension() const override;
        /** \brief π, the largest great-circle distance. */
        double getMaximumExtent() const override;
        /** \brief 4π, the sphere's area. */
        double getMeasure() const override;
        /** \brief Normalises the state's vector (a zero vector becomes the north pole). */
        void enforceBounds(ompl::base::State *state) const override;
        /** \brief True if the state's vector has norm 1 within 1e-9. */
        bool satisfiesBounds(const ompl::base::State *state) const override;
        /** \brief Copies the vector. */
        void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;
        /** \brief Three doubles. */
        unsigned int getSerializationLength() const override;
        /** \brief Writes (x, y, z). */
        void serialize(void *serialization, const ompl::base::State *state) const override;
        /** \brief Reads (x, y, z). */
        void deserialize(ompl::base::State *state, const void *serialization) const override;
        /** \brief The great-circle angle atan2(|a × b|, a · b). */
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        /** \brief True if the vectors are exactly equal. */
        bool equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        /** \brief The point at fraction \e t of the minor great-circle arc from \e from to \e to. */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;
        /** \brief A SphereStateSampler. */
        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
        /** \brief A new StateType, not initialised. */
        ompl::base::State *allocState() const override;
        /** \brief Frees a state of allocState(). */
        void freeState(ompl::base::State *state) const override;
        /** \brief The address of x, y or z (index 0, 1, 2); null for other indices. */
        double *getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const override;
        /** \brief Prints (x, y, z). */
        void printState(const ompl::base::State *state, std::ostream &out) const override;
        /** \brief Prints the space's name. */
        void printSettings(std::ostream &out) const override;

        /** \brief Registers the embedding (x, y, z) as the default projection. */
        void registerProjections() override;
    };
}  // namespace ompl_ext::spaces

#endif
