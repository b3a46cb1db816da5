#include "ompl_ext/terrain/HeightField.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_ext::terrain
{
    namespace
    {
        // 5-point Gauss-Legendre nodes and weights on [0, 1].
        constexpr double kNodes[5] = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                      0.95308992296933200};
        constexpr double kWeights[5] = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                        0.23931433524968324, 0.11846344252809454};

        void checkRectangle(const Eigen::Vector2d &low, const Eigen::Vector2d &high)
        {
            if (!low.allFinite() || !high.allFinite() || !(low.array() < high.array()).all())
                throw std::invalid_argument("HeightField: the rectangle needs finite low < high in x and y");
        }
    }  // namespace

    HeightField::HeightField(Eigen::Vector2d low, Eigen::Vector2d high) : low_(std::move(low)), high_(std::move(high))
    {
        checkRectangle(low_, high_);
    }

    double HeightField::segmentLength(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        const Eigen::Vector2d d = b - a;
        const double chart = d.norm();
        if (chart == 0.0)
            return 0.0;
        // Sub-pieces of at most featureLength / 32: where the slope along d changes sign (a crest) the
        // integrand has a rounded kink that one 5-point rule over a long piece underestimates.
        const int pieces = std::max(1, static_cast<int>(std::ceil(32.0 * chart / featureLength())));
        const Eigen::Vector2d step = d / pieces;
        const double step2 = step.squaredNorm();
        double length = 0.0;
        for (int i = 0; i < pieces; ++i)
            for (int k = 0; k < 5; ++k)
            {
                const double slope = gradient(a + (i + kNodes[k]) * step).dot(step);
                length += kWeights[k] * std::sqrt(step2 + slope * slope);
            }
        return length;
    }

    CorrugatedSurface::CorrugatedSurface(double amplitude, double frequency, Eigen::Vector2d low, Eigen::Vector2d high)
      : HeightField(std::move(low), std::move(high)), amplitude_(amplitude), frequency_(frequency)
    {
        if (!std::isfinite(amplitude) || !std::isfinite(frequency) || frequency <= 0.0)
            throw std::invalid_argument("CorrugatedSurface: amplitude must be finite and frequency finite and > 0");
    }

    double CorrugatedSurface::height(const Eigen::Vector2d &p) const
    {
        return amplitude_ * std::sin(frequency_ * p.x());
    }

    Eigen::Vector2d CorrugatedSurface::gradient(const Eigen::Vector2d &p) const
    {
        return {amplitude_ * frequency_ * std::cos(frequency_ * p.x()), 0.0};
    }

    double CorrugatedSurface::maxSlope() const
    {
        return std::abs(amplitude_ * frequency_);
    }

    double CorrugatedSurface::featureLength() const
    {
        return 2.0 * M_PI / frequency_;
    }

    double CorrugatedSurface::unrolledX(double x) const
    {
        // Composite 5-point Gauss-Legendre, 32 panels per period: error far below 1e-12 for this smooth integrand.
        const int panels = 1 + static_cast<int>(std::ceil(32.0 * std::abs(x) / featureLength()));
        const double h = x / panels;
        double s = 0.0;
        for (int i = 0; i < panels; ++i)
            for (int k = 0; k < 5; ++k)
            {
                const double slope = amplitude_ * frequency_ * std::cos(frequency_ * (i + kNodes[k]) * h);
                s += kWeights[k] * std::sqrt(1.0 + slope * slope);
            }
        return s * h;
    }

    double CorrugatedSurface::exactLength(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        return std::hypot(unrolledX(b.x()) - unrolledX(a.x()), b.y() - a.y());
    }

    GaussianSurface::GaussianSurface(std::vector<Hill> hills, Eigen::Vector2d low, Eigen::Vector2d high)
      : HeightField(std::move(low), std::move(high)), hills_(std::move(hills))
    {
        for (const Hill &hill : hills_)
            if (!hill.center.allFinite() || !std::isfinite(hill.height) || !std::isfinite(hill.sigma) ||
                hill.sigma <= 0.0)
                throw std::invalid_argument(
                    "GaussianSurface: every hill needs a finite center and height and sigma > 0");
    }

    double GaussianSurface::height(const Eigen::Vector2d &p) const
    {
        double h = 0.0;
        for (const Hill &hill : hills_)
            h += hill.height * std::exp(-(p - hill.center).squaredNorm() / (2.0 * hill.sigma * hill.sigma));
        return h;
    }

    Eigen::Vector2d GaussianSurface::gradient(const Eigen::Vector2d &p) const
    {
        Eigen::Vector2d g = Eigen::Vector2d::Zero();
        for (const Hill &hill : hills_)
        {
            const double s2 = hill.sigma * hill.sigma;
            g -= hill.height * std::exp(-(p - hill.center).squaredNorm() / (2.0 * s2)) / s2 * (p - hill.center);
        }
        return g;
    }

    double GaussianSurface::maxSlope() const
    {
        // One hill's slope peaks at |a| / σ · e^{-1/2}; the sum bounds the slope of their sum.
        double bound = 0.0;
        for (const Hill &hill : hills_)
            bound += std::abs(hill.height) / hill.sigma * std::exp(-0.5);
        return bound;
    }

    double GaussianSurface::featureLength() const
    {
        double length = (high() - low()).maxCoeff();
        for (const Hill &hill : hills_)
            length = std::min(length, hill.sigma);
        return length;
    }

    FunctionSurface::FunctionSurface(Height height, Gradient gradient, double maxSlope, double featureLength,
                                     Eigen::Vector2d low, Eigen::Vector2d high)
      : HeightField(std::move(low), std::move(high))
      , height_(std::move(height))
      , gradient_(std::move(gradient))
      , maxSlope_(maxSlope)
      , featureLength_(featureLength)
    {
        if (!height_ || !gradient_)
            throw std::invalid_argument("FunctionSurface: height and gradient functions are required");
        if (!(maxSlope_ >= 0.0) || !std::isfinite(maxSlope_) || !(featureLength_ > 0.0) ||
            !std::isfinite(featureLength_))
            throw std::invalid_argument("FunctionSurface: maxSlope must be >= 0 and featureLength > 0, both finite");
    }

    double FunctionSurface::height(const Eigen::Vector2d &p) const
    {
        return height_(p);
    }

    Eigen::Vector2d FunctionSurface::gradient(const Eigen::Vector2d &p) const
    {
        return gradient_(p);
    }

    double FunctionSurface::maxSlope() const
    {
        return maxSlope_;
    }

    double FunctionSurface::featureLength() const
    {
        return featureLength_;
    }
}  // namespace ompl_ext::terrain
