#include "RopeShortcut.h"

#include <algorithm>
#include <cmath>

namespace ompl_ext::benchmarks
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** \e path's states with every motion cut into pieces of at most \e delta (the states' copies). */
        og::PathGeometric resampled(const ob::SpaceInformationPtr &si, const og::PathGeometric &path, double delta)
        {
            og::PathGeometric out(si);
            out.append(path.getState(0));
            ob::State *x = si->allocState();
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const double d = si->distance(path.getState(i), path.getState(i + 1));
                const auto pieces = static_cast<unsigned int>(std::max(1.0, std::ceil(d / delta)));
                for (unsigned int k = 1; k < pieces; ++k)
                {
                    si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1),
                                                     static_cast<double>(k) / pieces, x);
                    out.append(x);
                }
                out.append(path.getState(i + 1));
            }
            si->freeState(x);
            return out;
        }

        /** One pull from the first state toward the last. */
        og::PathGeometric pull(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
        {
            og::PathGeometric out(si);
            const std::size_t last = path.getStateCount() - 1;
            out.append(path.getState(0));
            for (std::size_t anchor = 0; anchor < last;)
            {
                std::size_t reach = anchor + 1;
                while (reach < last && si->checkMotion(path.getState(anchor), path.getState(reach + 1)))
                    ++reach;
                out.append(path.getState(reach));
                anchor = reach;
            }
            return out;
        }
    }  // namespace

    bool ropeShortcut(const ob::SpaceInformationPtr &si, og::PathGeometric &path, double delta,
                      double equivalenceTolerance)
    {
        if (path.getStateCount() < 3 || !(delta > 0.0))
            return false;
        const double initial = path.length();
        double length = initial;
        og::PathGeometric current = path;
        for (;;)
        {
            og::PathGeometric forward = pull(si, resampled(si, current, delta));
            forward.reverse();
            og::PathGeometric both = pull(si, forward);
            both.reverse();
            const double shorter = both.length();
            if (!(shorter < length))
                break;
            current = both;
            const bool converged = length - shorter <= equivalenceTolerance * delta;
            length = shorter;
            if (converged)
                break;
        }
        if (!(length < initial))
            return false;
        path = current;
        return true;
    }
}  // namespace ompl_ext::benchmarks
