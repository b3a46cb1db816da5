#include "ompl_ext/spaces/DubinsStateSpace.h"

#include "ompl_ext/spaces/PoseBounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_ext::spaces
{
    namespace ob = ompl::base;

    namespace
    {
        using Path = ob::DubinsStateSpace::DubinsPath;
        using Segment = ob::DubinsStateSpace::DubinsPathSegmentType;

        constexpr double kTwoPi = 2.0 * M_PI;

        /** The curves last computed on this thread, by space, turning radius, symmetry and end poses (a space freed
            and another made at its address cannot match with other parameters): a planner or optimiser asks for the
            same curve many times in a row (distance, then interpolation at many fractions), and each solve costs
            six words' worth of trigonometry. An entry is the exact result, so the cache changes no value. */
        class CurveCache
        {
        public:
            using Key = std::array<double, 8>;  ///< turning radius, symmetric, the two poses

            const Path *find(const void *space, const Key &key) const
            {
                for (const Entry &entry : entries_)
                    if (entry.space == space && entry.key == key)
                        return &entry.path;
                return nullptr;
            }

            const Path &insert(const void *space, const Key &key, const Path &path)
            {
                Entry &entry = entries_[next_];
                next_ = (next_ + 1) % entries_.size();
                entry = {space, key, path};
                return entry.path;
            }

        private:
            struct Entry
            {
                const void *space{nullptr};
                Key key{};
                Path path;
            };
            std::array<Entry, 8> entries_;
            std::size_t next_{0};
        };

        CurveCache &threadCurveCache()
        {
            thread_local CurveCache cache;
            return cache;
        }

        /** A piece of a car's curve: its turn (+1 left, -1 right, 0 straight, signed by the gear) and length. */
        struct Piece
        {
            int turn;
            double length;
        };

        /** The fractions of a curve of \e pieces (total length \e total, starting at heading \e heading) at which
            its position can be extreme: the joints of the pieces and, on arcs, where the heading is a multiple
            of π/2. Between two of them, both coordinates are monotone. */
        std::vector<double> extremeFractions(double heading, const std::vector<Piece> &pieces, double total)
        {
            constexpr double kQuarter = 0.5 * M_PI;
            std::vector<double> fractions;
            double done = 0.0;
            for (const Piece &piece : pieces)
            {
                if (piece.turn != 0)
                {
                    double u = piece.turn > 0 ? std::ceil(heading / kQuarter) * kQuarter - heading :
                                                heading - std::floor(heading / kQuarter) * kQuarter;
                    for (; u < piece.length; u += kQuarter)
                        fractions.push_back((done + u) / total);
                    heading += piece.turn * piece.length;
                }
                done += piece.length;
                fractions.push_back(done / total);
            }
            return fractions;
        }

        /** Walks \e fractions (increasing) of the curve from \e from to \e to, evaluated by \e at, and says if
            \e inBounds holds at both ends and at all of them. \e lastInside, if not null, receives the last
            fraction before the first that fails (1 if none does). */
        template <typename At, typename InBounds>
        bool firstExit(const ob::State *from, const ob::State *to, const std::vector<double> &fractions, At &&at,
                       InBounds &&inBounds, double *lastInside)
        {
            double last = 0.0;
            bool inside = inBounds(from);
            for (std::size_t i = 0; inside && i < fractions.size(); ++i)
            {
                const double t = std::min(fractions[i], 1.0);
                inside = inBounds(t < 1.0 ? at(t) : to);
                if (inside)
                    last = t;
            }
            if (lastInside != nullptr)
                *lastInside = inside ? 1.0 : last;
            return inside;
        }
        /** End-pose tolerance of a word, in turning radii (OMPL's DUBINS_EPS). */
        constexpr double kEndTolerance = 1e-6;

        /** Tolerance below zero under which a word's discriminant or angle still counts as zero. */
        constexpr double kZero = -1e-7;

        /** x mod 2π in [0, 2π), with values within rounding of 0 or 2π snapped to 0 (as OMPL 1.5.2). */
        double mod2pi(double x)
        {
            if (x < 0 && x > kZero)
                return 0;
            const double xm = x - kTwoPi * std::floor(x / kTwoPi);
            return kTwoPi - xm < .5 * kEndTolerance ? 0.0 : xm;
        }

        /** Where the word (\e type, \e t, \e p, \e q) started at (0, 0, alpha) ends, compared with (d, 0, beta). */
        bool reachesGoal(const Segment *type, const double lengths[3], double d, double alpha, double beta)
        {
            double x = 0.0, y = 0.0, phi = alpha;
            for (int i = 0; i < 3; ++i)
            {
                const double v = lengths[i];
                switch (type[i])
                {
                    case ob::DubinsStateSpace::DUBINS_LEFT:
                        x += std::sin(phi + v) - std::sin(phi);
                        y += -std::cos(phi + v) + std::cos(phi);
                        phi += v;
                        break;
                    case ob::DubinsStateSpace::DUBINS_RIGHT:
                        x += -std::sin(phi - v) + std::sin(phi);
                        y += std::cos(phi - v) - std::cos(phi);
                        phi -= v;
                        break;
                    case ob::DubinsStateSpace::DUBINS_STRAIGHT:
                        x += v * std::cos(phi);
                        y += v * std::sin(phi);
                        break;
                }
            }
            const double headingError = std::abs(std::remainder(phi - beta, kTwoPi));
            return std::abs(x - d) < kEndTolerance && std::abs(y) < kEndTolerance && headingError < kEndTolerance;
        }

        /** The normalised input of the solver: the distance \e d in turning radii, the headings \e alpha and \e beta
            relative to the line joining the positions, and their cosines and sines (computed once for all words). */
        struct WordInput
        {
            WordInput(double d, double alpha, double beta)
              : d(d)
              , alpha(alpha)
              , beta(beta)
              , ca(std::cos(alpha))
              , sa(std::sin(alpha))
              , cb(std::cos(beta))
              , sb(std::sin(beta))
            {
            }
            double d, alpha, beta, ca, sa, cb, sb;
        };

        /** One word's segment lengths (t, p, q), or nothing where the word does not exist. Formulas of Shkel &
            Lumelsky as in OMPL 1.5.2, so lengths agree with OMPL's bit for bit. */
        std::optional<Path> word(int index, const WordInput &in)
        {
            const double d = in.d, alpha = in.alpha, beta = in.beta, ca = in.ca, sa = in.sa, cb = in.cb, sb = in.sb;
            const Segment *type = ob::DubinsStateSpace::dubinsPathType[index];
            double t = 0.0, p = 0.0, q = 0.0;
            switch (index)
            {
                case 0:  // LSL
                {
                    const double tmp = 2. + d * d - 2. * (ca * cb + sa * sb - d * (sa - sb));
                    if (!(tmp >= kZero))
                        return std::nullopt;
                    const double theta = std::atan2(cb - ca, d + sa - sb);
                    t = mod2pi(-alpha + theta);
                    p = std::sqrt(std::max(tmp, 0.));
                    q = mod2pi(beta - theta);
                    break;
                }
                case 1:  // RSR
                {
                    const double tmp = 2. + d * d - 2. * (ca * cb + sa * sb - d * (sb - sa));
                    if (!(tmp >= kZero))
                        return std::nullopt;
                    const double theta = std::atan2(ca - cb, d - sa + sb);
                    t = mod2pi(alpha - theta);
                    p = std::sqrt(std::max(tmp, 0.));
                    q = mod2pi(-beta + theta);
                    break;
                }
                case 2:  // RSL
                {
                    const double tmp = d * d - 2. + 2. * (ca * cb + sa * sb - d * (sa + sb));
                    if (!(tmp >= kZero))
                        return std::nullopt;
                    p = std::sqrt(std::max(tmp, 0.));
                    const double theta = std::atan2(ca + cb, d - sa - sb) - std::atan2(2., p);
                    t = mod2pi(alpha - theta);
                    q = mod2pi(beta - theta);
                    break;
                }
                case 3:  // LSR
                {
                    const double tmp = -2. + d * d + 2. * (ca * cb + sa * sb + d * (sa + sb));
                    if (!(tmp >= kZero))
                        return std::nullopt;
                    p = std::sqrt(std::max(tmp, 0.));
                    const double theta = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2., p);
                    t = mod2pi(-alpha + theta);
                    q = mod2pi(-beta + theta);
                    break;
                }
                case 4:  // RLR
                {
                    const double tmp = .125 * (6. - d * d + 2. * (ca * cb + sa * sb + d * (sa - sb)));
                    if (!(std::abs(tmp) < 1.))
                        return std::nullopt;
                    p = kTwoPi - std::acos(tmp);
                    const double theta = std::atan2(ca - cb, d - sa + sb);
                    t = mod2pi(alpha - theta + .5 * p);
                    q = mod2pi(alpha - beta - t + p);
                    break;
                }
                default:  // LRL
                {
                    const double tmp = .125 * (6. - d * d + 2. * (ca * cb + sa * sb - d * (sa - sb)));
                    if (!(std::abs(tmp) < 1.))
                        return std::nullopt;
                    p = kTwoPi - std::acos(tmp);
                    const double theta = std::atan2(-ca + cb, d + sa - sb);
                    t = mod2pi(-alpha + theta + .5 * p);
                    q = mod2pi(beta - alpha - t + p);
                    break;
                }
            }
            return Path(type, t, p, q);
        }
    }  // namespace

    Path dubinsShortestPath(double d, double alpha, double beta)
    {
        if (d < kEndTolerance && std::abs(alpha - beta) < kEndTolerance)
            return Path(ob::DubinsStateSpace::dubinsPathType[0], 0, d, 0);

        // The words that exist, shortest first (equal ones in OMPL's order): the answer is the first that reaches
        // the goal, so the longer ones need not be integrated.
        const WordInput in(d, alpha, beta);
        const double none = Path().length();
        std::array<Path, 6> candidates;
        std::size_t count = 0;
        for (int index = 0; index < 6; ++index)
            if (const std::optional<Path> candidate = word(index, in); candidate && candidate->length() < none)
                candidates[count++] = *candidate;
        std::stable_sort(candidates.begin(), candidates.begin() + count,
                         [](const Path &a, const Path &b) { return a.length() < b.length(); });
        for (std::size_t k = 0; k < count; ++k)
            if (reachesGoal(candidates[k].type_, candidates[k].length_, d, alpha, beta))
                return candidates[k];
        return Path();
    }

    DubinsStateSpace::DubinsStateSpace(double turningRadius, bool isSymmetric)
      : ob::DubinsStateSpace(turningRadius, isSymmetric)
    {
        if (!(turningRadius > 0.0) || !std::isfinite(turningRadius))
            throw std::invalid_argument(
                "ompl_ext::spaces::DubinsStateSpace: turning radius must be positive and finite, got " +
                std::to_string(turningRadius));
        setName("OmplExtDubins" + getName());
    }

    DubinsStateSpace::DubinsPath DubinsStateSpace::dubins(const ob::State *state1, const ob::State *state2) const
    {
        const auto *s1 = state1->as<StateType>();
        const auto *s2 = state2->as<StateType>();
        const double dx = s2->getX() - s1->getX(), dy = s2->getY() - s1->getY();
        const double d = std::sqrt(dx * dx + dy * dy) / rho_, th = std::atan2(dy, dx);
        return dubinsShortestPath(d, mod2pi(s1->getYaw() - th), mod2pi(s2->getYaw() - th));
    }

    double DubinsStateSpace::distance(const ob::State *state1, const ob::State *state2) const
    {
        // curve() is the shorter of the two directions when symmetric, as the distance is.
        return rho_ * curve(state1, state2).length();
    }

    void DubinsStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const
    {
        bool firstTime = true;
        DubinsPath path;
        interpolate(from, to, t, firstTime, path, state);
    }

    void DubinsStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, bool &firstTime,
                                       DubinsPath &path, ob::State *state) const
    {
        if (firstTime)
        {
            if (t >= 1.0)
            {
                if (to != state)
                    copyState(state, to);
                return;
            }
            if (t <= 0.0)
            {
                if (from != state)
                    copyState(state, from);
                return;
            }
            path = curve(from, to);
            firstTime = false;
        }
        interpolate(from, path, t, state);
    }

    DubinsStateSpace::DubinsPath DubinsStateSpace::curve(const ob::State *from, const ob::State *to) const
    {
        CurveCache &cache = threadCurveCache();
        const auto *a = from->as<StateType>();
        const auto *b = to->as<StateType>();
        const CurveCache::Key key{
            rho_, isSymmetric_ ? 1.0 : 0.0, a->getX(), a->getY(), a->getYaw(), b->getX(), b->getY(), b->getYaw()};
        if (const DubinsPath *cached = cache.find(this, key))
            return *cached;
        DubinsPath path = dubins(from, to);
        if (isSymmetric_)
        {
            DubinsPath reverse = dubins(to, from);
            if (reverse.length() < path.length())
            {
                reverse.reverse_ = true;
                path = reverse;
            }
        }
        return cache.insert(this, key, path);
    }

    void DubinsStateSpace::clearCurveCache()
    {
        threadCurveCache() = CurveCache();
    }

    std::array<DubinsStateSpace::CurvePiece, 3> DubinsStateSpace::curvePieces(const ob::State *from,
                                                                              const ob::State *to) const
    {
        const DubinsPath path = curve(from, to);
        std::array<CurvePiece, 3> pieces;
        for (int k = 0; k < 3; ++k)
        {
            const int i = path.reverse_ ? 2 - k : k;
            pieces[k] = {rho_ * path.length_[i], path.type_[i] != DUBINS_STRAIGHT};
        }
        return pieces;
    }

    bool DubinsStateSpace::curveSatisfiesBounds(const ob::State *from, const ob::State *to, double *lastInside) const
    {
        const DubinsPath path = curve(from, to);
        std::vector<double> fractions{1.0};
        if (path.length() > 0.0)
        {
            // Interpolation walks a reversed path from its end, backwards: pieces in reverse order, turns flipped.
            std::vector<Piece> pieces;
            for (int k = 0; k < 3; ++k)
            {
                const int i = path.reverse_ ? 2 - k : k;
                const int turn = path.type_[i] == DUBINS_LEFT ? 1 : path.type_[i] == DUBINS_RIGHT ? -1 : 0;
                pieces.push_back({path.reverse_ ? -turn : turn, path.length_[i]});
            }
            fractions = extremeFractions(from->as<StateType>()->getYaw(), pieces, path.length());
        }
        ob::State *state = allocState();
        const bool inside = firstExit(
            from, to, fractions,
            [&](double t) {
                interpolate(from, path, t, state);
                return state;
            },
            [this](const ob::State *s) { return satisfiesPoseBounds(*this, s); }, lastInside);
        freeState(state);
        return inside;
    }

    bool ReedsSheppStateSpace::curveSatisfiesBounds(const ob::State *from, const ob::State *to,
                                                    double *lastInside) const
    {
        const ReedsSheppPath path = reedsShepp(from, to);
        std::vector<double> fractions{1.0};
        if (path.length() > 0.0)
        {
            std::vector<Piece> pieces;
            for (int i = 0; i < 5; ++i)
            {
                const int turn = path.type_[i] == RS_LEFT ? 1 : path.type_[i] == RS_RIGHT ? -1 : 0;
                pieces.push_back({path.length_[i] < 0.0 ? -turn : turn, std::abs(path.length_[i])});
            }
            fractions = extremeFractions(from->as<StateType>()->getYaw(), pieces, path.length());
        }
        ob::State *state = allocState();
        const bool inside = firstExit(
            from, to, fractions,
            [&](double t) {
                ob::ReedsSheppStateSpace::interpolate(from, path, t, state);
                return state;
            },
            [this](const ob::State *s) { return satisfiesPoseBounds(*this, s); }, lastInside);
        freeState(state);
        return inside;
    }

    unsigned int curveSegmentCount(const ob::StateSpace &space, double length)
    {
        const double segments =
            std::ceil(space.getValidSegmentCountFactor() * length / space.getLongestValidSegmentLength());
        return segments >= 1.0 ? (segments < 1e9 ? static_cast<unsigned int>(segments) : 1000000000u) : 1u;
    }

    unsigned int DubinsStateSpace::validSegmentCount(const ob::State *state1, const ob::State *state2) const
    {
        return curveSegmentCount(*this, distance(state1, state2));
    }

    unsigned int ReedsSheppStateSpace::validSegmentCount(const ob::State *state1, const ob::State *state2) const
    {
        return curveSegmentCount(*this, distance(state1, state2));
    }
}  // namespace ompl_ext::spaces
