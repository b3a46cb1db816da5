#ifndef OMPL_EXT_ARM_SPHERE_ARM_
#define OMPL_EXT_ARM_SPHERE_ARM_

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_ext::arm
{
    /** \brief World positions of an arm's collision spheres, as a structure of arrays (x, y, z per sphere), so that
        distance computations over all spheres vectorise. */
    struct SphereCenters
    {
        Eigen::ArrayXd x;  ///< of every sphere centre
        Eigen::ArrayXd y;  ///< of every sphere centre
        Eigen::ArrayXd z;  ///< of every sphere centre
    };

    /** \brief A serial or tree-shaped arm of revolute joints whose collision geometry is a set of spheres on its
        links, as in the spherised URDFs of VAMP and MotionBenchMaker. Read from a URDF (revolute and fixed joints,
        `<collision>` spheres with their origins) and an SRDF (`<disable_collisions>` pairs). The configuration is
        the vector of revolute joint angles in the order they appear in the URDF.

        Self-collision is checked between the spheres of every pair of links that the SRDF does not disable.
        sweep() is the bound of Schwarzer, Saha and Latombe (IEEE T-RO 2005): along a linear motion of the joints,
        no sphere centre moves farther than Σ_j |Δq_j|·r_js, where r_js bounds the distance of sphere s from the axis
        of joint j over all configurations (the sum of the joint offsets between them plus the sphere's offset in its
        link, or its exact distance from the axis of its own link's joint). */
    class SphereArm
    {
    public:
        /** \brief One revolute joint of the configuration. */
        struct Joint
        {
            std::string name;   ///< the URDF's joint name
            double lower{0.0};  ///< the URDF's lower limit [rad]
            double upper{0.0};  ///< the URDF's upper limit [rad]
        };

        /** \brief Reads \e urdfFile and, if not empty, \e srdfFile. Throws environment::EnvironmentError naming the
            file, the line and the element or attribute for a file that cannot be read, a malformed number, a
            joint type other than revolute or fixed, a link with two parents or a missing one, a revolute joint
            without limits, or no sphere at all. */
        static std::shared_ptr<SphereArm> fromUrdf(const std::string &urdfFile, const std::string &srdfFile = "");

        /** \brief The number of revolute joints. */
        unsigned int dimension() const
        {
            return static_cast<unsigned int>(joints_.size());
        }
        /** \brief The revolute joints, in configuration order. */
        const std::vector<Joint> &joints() const
        {
            return joints_;
        }
        /** \brief The index of the revolute joint named \e name, or -1. */
        int jointIndex(const std::string &name) const;

        /** \brief The number of collision spheres. */
        std::size_t sphereCount() const
        {
            return sphereLink_.size();
        }
        /** \brief The radii of the spheres, in the order of sphereCenters(). */
        const Eigen::ArrayXd &radii() const
        {
            return radii_;
        }
        /** \brief The link each sphere belongs to (an index into linkNames()). */
        const std::vector<int> &sphereLinks() const
        {
            return sphereLink_;
        }
        /** \brief The URDF's link names. */
        const std::vector<std::string> &linkNames() const
        {
            return linkNames_;
        }
        /** \brief The sphere index pairs checked for self-collision. */
        const std::vector<std::pair<int, int>> &selfCollisionPairs() const
        {
            return selfPairs_;
        }

        /** \brief The spheres of one link, which are consecutive in sphereCenters(), and a sphere in the link's
            frame that encloses them all (for culling). */
        struct LinkSpheres
        {
            int link{0};                                      ///< an index into linkNames()
            int first{0};                                     ///< its first sphere
            int count{0};                                     ///< its number of spheres
            Eigen::Vector3d center{Eigen::Vector3d::Zero()};  ///< of the enclosing sphere, in the link's frame
            double radius{0.0};                               ///< of the enclosing sphere
        };
        /** \brief The links that have spheres. */
        const std::vector<LinkSpheres> &linkSpheres() const
        {
            return linkSpheres_;
        }
        /** \brief The pairs of linkSpheres() indices checked for self-collision: selfCollisionPairs() are the
            sphere pairs between them. */
        const std::vector<std::pair<int, int>> &selfCollisionLinkPairs() const
        {
            return selfLinkPairs_;
        }

        /** \brief The pose of every link (in linkNames()' order) at joint angles \e q (dimension() values). */
        std::vector<Eigen::Isometry3d> linkPoses(const double *q) const;
        /** \brief The same into \e poses (resized), without allocating once it has the size. */
        void linkPoses(const double *q, std::vector<Eigen::Isometry3d> &poses) const;
        /** \brief The world positions of the spheres at joint angles \e q. */
        void sphereCenters(const double *q, SphereCenters &out) const;
        /** \brief The world positions of the spheres and of the links' enclosing spheres (in linkSpheres()' order)
            from link poses \e poses. */
        void sphereCenters(const std::vector<Eigen::Isometry3d> &poses, SphereCenters &out,
                           SphereCenters &linkCenters) const;
        /** \brief A bound on how far any sphere centre moves along the linear joint motion qa → qb. */
        double sweep(const double *qa, const double *qb) const;
        /** \brief r_js of the sweep bound: row j, column s. */
        const Eigen::MatrixXd &sweepRadii() const
        {
            return sweepRadii_;
        }

    private:
        struct Link
        {
            int parent{-1};                                           ///< parent link, -1 for the root
            Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< joint origin in the parent's frame
            Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
            int joint{-1};  ///< revolute joint index moving this link relative to its parent, -1 if fixed
        };

        std::vector<Joint> joints_;
        std::vector<std::string> linkNames_;
        std::vector<Link> links_;  ///< in an order where every parent comes before its children
        std::vector<int> sphereLink_;
        Eigen::Matrix3Xd localCenters_;  ///< sphere centres in their links' frames
        Eigen::ArrayXd radii_;
        std::vector<std::pair<int, int>> selfPairs_;
        std::vector<LinkSpheres> linkSpheres_;
        std::vector<std::pair<int, int>> selfLinkPairs_;
        Eigen::MatrixXd sweepRadii_;
    };
}  // namespace ompl_ext::arm

#endif
