#include "ompl_ext/Trail.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ompl_ext
{
    Trail::Trail(ompl::base::SpaceInformationPtr si, const ompl::geometric::PathGeometric &path)
      : Trail(si, path, arcLengths(*si, path))
    {
    }

    Trail::Trail(ompl::base::SpaceInformationPtr si, const ompl::geometric::PathGeometric &path,
                 std::vector<double> arcs)
      : si_(std::move(si)), states_(path.getStateCount()), arc_(std::move(arcs))
    {
        for (std::size_t i = 0; i < states_.size(); ++i)
            states_[i] = path.getState(i);
        if (states_.empty() || arc_.size() != states_.size())
            throw std::invalid_argument("Trail: a path of " + std::to_string(states_.size()) + " state(s) with " +
                                        std::to_string(arc_.size()) +
                                        " arc length(s); at least one state, an arc "
                                        "length per state");
    }

    std::vector<double> Trail::arcLengths(const ompl::base::SpaceInformation &si,
                                          const ompl::geometric::PathGeometric &path)
    {
        return arcLengths(si, path, ompl::base::plannerNonTerminatingCondition());
    }

    std::vector<double> Trail::arcLengths(const ompl::base::SpaceInformation &si,
                                          const ompl::geometric::PathGeometric &path,
                                          const ompl::base::PlannerTerminationCondition &ptc)
    {
        std::vector<double> arcs(path.getStateCount(), 0.0);
        for (std::size_t i = 1; i < arcs.size(); ++i)
        {
            if (ptc)
                return {};
            arcs[i] = arcs[i - 1] + si.distance(path.getState(i - 1), path.getState(i));
        }
        return arcs;
    }

    void Trail::pointAt(double s, ompl::base::State *out) const
    {
        if (s <= 0.0)
            return si_->copyState(out, states_.front());
        if (s >= length())
            return si_->copyState(out, states_.back());
        const auto upper = std::upper_bound(arc_.begin(), arc_.end(), s);
        const std::size_t i = static_cast<std::size_t>(upper - arc_.begin()) - 1;
        const double segment = arc_[i + 1] - arc_[i];
        if (segment <= 0.0 || s == arc_[i])
            return si_->copyState(out, states_[i]);
        si_->getStateSpace()->interpolate(states_[i], states_[i + 1], (s - arc_[i]) / segment, out);
    }

    std::size_t Trail::vertexAt(double s) const
    {
        const auto at = std::lower_bound(arc_.begin(), arc_.end(), s);
        return at != arc_.end() && *at == s ? static_cast<std::size_t>(at - arc_.begin()) : kNoVertex;
    }

    std::size_t Trail::nextVertexIndex(double s) const
    {
        return static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
    }

    double Trail::nextVertexArc(double s) const
    {
        const std::size_t next = nextVertexIndex(s);
        return next == arc_.size() ? length() : arc_[next];
    }

    double Trail::previousVertexArc(double s) const
    {
        const auto upper = std::upper_bound(arc_.begin(), arc_.end(), s);
        return upper == arc_.begin() ? 0.0 : *(upper - 1);
    }
}  // namespace ompl_ext
