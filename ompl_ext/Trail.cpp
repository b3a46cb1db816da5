#include "ompl_ext/Trail.h"

#include <algorithm>

namespace ompl_ext
{
    Trail::Trail(ompl::base::SpaceInformationPtr si, const ompl::geometric::PathGeometric &path)
      : si_(std::move(si)), states_(path.getStateCount()), arc_(states_.size(), 0.0)
    {
        for (std::size_t i = 0; i < states_.size(); ++i)
            states_[i] = path.getState(i);
        for (std::size_t i = 1; i < states_.size(); ++i)
            arc_[i] = arc_[i - 1] + si_->distance(states_[i - 1], states_[i]);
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
