// The visibility-graph optimum the tests and the report use as ground truth, against optima worked out by hand: one
// box (the path over its two top corners), two boxes side by side (one straight run along their tops) and one box
// with a margin δ (tangents to the arcs of radius δ round its corners).
#include "VisibilityGraph.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
    namespace oc = ompl_ext::collision;

    const Eigen::Vector2d kLow(-10.0, -10.0), kHigh(10.0, 10.0);

    /** An axis-aligned 2 × 2 box centred at \e (x, y). */
    oc::PlanarObstacle box(double x, double y)
    {
        return oc::Box{Eigen::Vector2d(x, y), Eigen::Vector2d(2.0, 2.0), 0.0};
    }

    double optimum(const std::vector<oc::PlanarObstacle> &obstacles, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                   double margin = 0.0)
    {
        return ompl_ext::reference::VisibilityGraph::length(
            ompl_ext::reference::VisibilityGraph(obstacles, kLow, kHigh, 1e-9, margin).shortestPath(a, b));
    }
}  // namespace

// From (-4, 0) to (4, 0) past a box [-1, 1]²: over (-1, 1) and (1, 1), 2·√(3² + 1²) + 2.
TEST(VisibilityGraph, OneBox)
{
    EXPECT_NEAR(optimum({box(0, 0)}, {-4, 0}, {4, 0}), 2.0 * std::hypot(3.0, 1.0) + 2.0, 1e-6);
}

// Two boxes [-1, 1]² and [3, 5] × [-1, 1], from (-3, 0) to (7, 0): up to (-1, 1), along y = 1 to (5, 1), down:
// 2·√(2² + 1²) + 6 (under them is as long).
TEST(VisibilityGraph, TwoBoxesSideBySide)
{
    EXPECT_NEAR(optimum({box(0, 0), box(4, 0)}, {-3, 0}, {7, 0}), 2.0 * std::hypot(2.0, 1.0) + 6.0, 1e-6);
}

// One box with a margin δ = 0.2: the path keeps δ from it, so it runs tangent from the start to the arc of radius δ
// round (-1, 1), along that arc, straight along y = 1 + δ, and back down the same way. With D the distance from the
// start to the corner, the tangent is √(D² − δ²) long and leaves at the angle φ + asin(δ/D) above the corner's
// direction φ, which the arc turns back to horizontal. The graph replaces each arc by a polygon (π/64 steps), so its
// length exceeds this by at most δ·(1/cos(π/64) − 1) per corner.
TEST(VisibilityGraph, OneBoxWithAMargin)
{
    const double delta = 0.2, d = std::hypot(3.0, 1.0);
    const double turn = std::atan2(1.0, 3.0) + std::asin(delta / d);
    const double exact = 2.0 * (std::sqrt(d * d - delta * delta) + delta * turn) + 2.0;
    const double length = optimum({box(0, 0)}, {-4, 0}, {4, 0}, delta);
    EXPECT_GE(length, exact - 1e-6);
    EXPECT_LE(length, exact + 2.0 * delta * (1.0 / std::cos(M_PI / 64.0) - 1.0) + 1e-6);
    EXPECT_GT(length, optimum({box(0, 0)}, {-4, 0}, {4, 0}) + 0.1) << "the margin lengthens the path";
}
