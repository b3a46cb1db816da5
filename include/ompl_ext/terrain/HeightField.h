#ifndef OMPL_EXT_TERRAIN_HEIGHT_FIELD_
#define OMPL_EXT_TERRAIN_HEIGHT_FIELD_

#include <ompl/util/ClassForward.h>

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace ompl_ext::terrain
{
    OMPL_CLASS_FORWARD(HeightField);

    /** \brief A surface z = h(x, y) over the rectangle [low, high] of the chart (x, y), with a continuous
        gradient. Its metric is g = I + ∇h ∇hᵀ: a chart step d has surface length sqrt(|d|² + (∇h · d)²). */
    class HeightField
    {
    public:
        /** \brief A surface over the chart rectangle [low, high]. */
        HeightField(Eigen::Vector2d low, Eigen::Vector2d high);
        virtual ~HeightField() = default;

        /** \brief h(p). */
        virtual double height(const Eigen::Vector2d &p) const = 0;

        /** \brief ∇h(p). */
        virtual Eigen::Vector2d gradient(const Eigen::Vector2d &p) const = 0;

        /** \brief An upper bound on |∇h| over the rectangle. */
        virtual double maxSlope() const = 0;

        /** \brief The length over which the surface changes shape (a wavelength, a hill's width, a cell):
            geodesic curves are discretised finer than it. */
        virtual double featureLength() const = 0;

        /** \brief The chart rectangle's lower corner. */
        const Eigen::Vector2d &low() const
        {
            return low_;
        }
        /** \brief The chart rectangle's upper corner. */
        const Eigen::Vector2d &high() const
        {
            return high_;
        }

        /** \brief Surface length of the chart segment from a to b (5-point Gauss-Legendre on sub-pieces of at
            most featureLength / 32). */
        double segmentLength(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;

    private:
        Eigen::Vector2d low_, high_;
    };

    /** \brief A corrugated surface h = A sin(ω x): it unrolls onto the plane (x ↦ arc length of the profile),
        so its geodesics, and their lengths, are known exactly (see exactLength). */
    class CorrugatedSurface : public HeightField
    {
    public:
        /** Throws std::invalid_argument unless A and ω are finite, ω > 0 and low < high. */
        CorrugatedSurface(double amplitude, double frequency, Eigen::Vector2d low, Eigen::Vector2d high);

        double height(const Eigen::Vector2d &p) const override;
        Eigen::Vector2d gradient(const Eigen::Vector2d &p) const override;
        double maxSlope() const override;
        double featureLength() const override;

        /** \brief Arc length of the profile z = A sin(ω x) from 0 to x (signed): the unrolled coordinate. */
        double unrolledX(double x) const;

        /** \brief Exact geodesic distance between a and b: the straight line in the unrolled plane. */
        double exactLength(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;

    private:
        double amplitude_, frequency_;
    };

    /** \brief Sum of Gaussian hills (height > 0) and pits (height < 0): h = Σ aᵢ exp(-|p - cᵢ|² / (2σᵢ²)). */
    class GaussianSurface : public HeightField
    {
    public:
        /** \brief One hill (or pit): a Gaussian of height \e height and width σ centred at \e center. */
        struct Hill
        {
            Eigen::Vector2d center;  ///< cᵢ, in the chart
            double sigma;            ///< σᵢ > 0
            double height;           ///< aᵢ, negative for a pit
        };

        /** Throws std::invalid_argument if a hill has σ <= 0 or a non-finite value, or low >= high. */
        GaussianSurface(std::vector<Hill> hills, Eigen::Vector2d low, Eigen::Vector2d high);

        double height(const Eigen::Vector2d &p) const override;
        Eigen::Vector2d gradient(const Eigen::Vector2d &p) const override;
        double maxSlope() const override;
        double featureLength() const override;

        /** \brief The hills and pits. */
        const std::vector<Hill> &hills() const
        {
            return hills_;
        }

    private:
        std::vector<Hill> hills_;
    };

    /** \brief A user-supplied h and ∇h. */
    class FunctionSurface : public HeightField
    {
    public:
        using Height = std::function<double(const Eigen::Vector2d &)>;             ///< h(p)
        using Gradient = std::function<Eigen::Vector2d(const Eigen::Vector2d &)>;  ///< ∇h(p)

        /** \e maxSlope bounds |∇h|; \e featureLength is the scale on which h changes. Throws
            std::invalid_argument on empty functions or non-positive maxSlope/featureLength. */
        FunctionSurface(Height height, Gradient gradient, double maxSlope, double featureLength, Eigen::Vector2d low,
                        Eigen::Vector2d high);

        double height(const Eigen::Vector2d &p) const override;
        Eigen::Vector2d gradient(const Eigen::Vector2d &p) const override;
        double maxSlope() const override;
        double featureLength() const override;

    private:
        Height height_;
        Gradient gradient_;
        double maxSlope_, featureLength_;
    };
}  // namespace ompl_ext::terrain

#endif
