#ifndef OMPL_EXT_TRAIL_
#define OMPL_EXT_TRAIL_

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace ompl_ext
{
    /** \brief A path as a trail laid at unit speed: its points by arc length (the space's distance along each
        segment, the space's interpolation within it). LocalPursuit's leaders and FormationSimulator's first
        robot replay trails. Views the path's states: the path must outlive the Trail and not change. */
    class Trail
    {
    public:
        /** \brief Index returned by vertexAt() when no vertex lies at the arc length asked. */
        static constexpr std::size_t kNoVertex = std::numeric_limits<std::size_t>::max();

        /** \brief The trail of \e path (at least one state) in \e si's space. */
        Trail(ompl::base::SpaceInformationPtr si, const ompl::geometric::PathGeometric &path);
        /** \brief The trail of \e path whose arc lengths are known: \e arcs as arcLengths() gives them. */
        Trail(ompl::base::SpaceInformationPtr si, const ompl::geometric::PathGeometric &path, std::vector<double> arcs);
        /** \brief Arc length from the start to each state of \e path (at least one state): the space's distances
            summed in order, so the last is exactly PathGeometric::length(). */
        static std::vector<double> arcLengths(const ompl::base::SpaceInformation &si,
                                              const ompl::geometric::PathGeometric &path);

        /** \brief arcLengths(), polling \e ptc before each distance (a distance can be costly: a terrain geodesic):
            empty if it fired before all were summed. */
        static std::vector<double> arcLengths(const ompl::base::SpaceInformation &si,
                                              const ompl::geometric::PathGeometric &path,
                                              const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief The total arc length. */
        double length() const
        {
            return arc_.back();
        }

        /** \brief Number of vertices (the path's states). */
        std::size_t vertexCount() const
        {
            return states_.size();
        }

        /** \brief Vertex \e i. */
        const ompl::base::State *vertex(std::size_t i) const
        {
            return states_[i];
        }

        /** \brief Arc length from the start to vertex \e i. */
        double vertexArc(std::size_t i) const
        {
            return arc_[i];
        }

        /** \brief Writes the point at arc length \e s into \e out; at a vertex's arc length (s <= 0 and s >= length()
            included) that vertex exactly. */
        void pointAt(double s, ompl::base::State *out) const;

        /** \brief Index of the first vertex at arc length exactly \e s, or kNoVertex if none is there. */
        std::size_t vertexAt(double s) const;

        /** \brief Index of the first vertex strictly beyond arc length \e s (vertexCount() if none). */
        std::size_t nextVertexIndex(double s) const;

        /** \brief Arc length of the first vertex strictly beyond \e s (the length if none). */
        double nextVertexArc(double s) const;

        /** \brief Arc length of the last vertex at or before \e s (0 if s is before the start). */
        double previousVertexArc(double s) const;

    private:
        ompl::base::SpaceInformationPtr si_;
        std::vector<const ompl::base::State *> states_;
        std::vector<double> arc_;
    };
}  // namespace ompl_ext

#endif
