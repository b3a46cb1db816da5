// The sphere-model Panda read from VAMP's spherised URDF: forward kinematics against poses worked out by hand from
// the URDF's joint origins, the sweep bound against measured sphere displacements, and the reader's errors.
#include "ompl_ext/arm/SphereArm.h"
#include "ompl_ext/environment/Environment.h"

#include "ScratchDirectory.h"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <fstream>

namespace
{
    namespace oa = ompl_ext::arm;

    const std::string kPanda = std::string(OMPL_EXT_SOURCE_DIR) + "/environments/motionbenchmaker/panda/";

    std::shared_ptr<oa::SphereArm> panda()
    {
        return oa::SphereArm::fromUrdf(kPanda + "panda_spherized.urdf", kPanda + "panda.srdf");
    }

    int linkIndex(const oa::SphereArm &arm, const std::string &name)
    {
        for (std::size_t i = 0; i < arm.linkNames().size(); ++i)
            if (arm.linkNames()[i] == name)
                return static_cast<int>(i);
        return -1;
    }

    /** The error a reader throws on \e text written to a file, as "FILE:LINE: KEY: problem". */
    std::string urdfError(const std::string &text, const std::string &srdf = "")
    {
        ompl_ext::test::ScratchDirectory dir("sphere_arm");
        const std::string urdfFile = (dir.path() / "robot.urdf").string();
        std::ofstream(urdfFile) << text;
        std::string srdfFile;
        if (!srdf.empty())
        {
            srdfFile = (dir.path() / "robot.srdf").string();
            std::ofstream(srdfFile) << srdf;
        }
        try
        {
            oa::SphereArm::fromUrdf(urdfFile, srdfFile);
        }
        catch (const ompl_ext::environment::EnvironmentError &e)
        {
            const std::string what = e.what();
            const std::string folder = dir.path().string() + "/";
            return what.rfind(folder, 0) == 0 ? what.substr(folder.size()) : what;  // without the scratch directory
        }
        return "no error";
    }

    const std::string kTwoLinks = R"(<robot name="r">
  <link name="base"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1"/>
  </joint>
</robot>
)";
}  // namespace

TEST(SphereArm, ReadsThePandasJointsSpheresAndSelfCollisionPairs)
{
    const auto arm = panda();
    ASSERT_EQ(arm->dimension(), 7u);
    EXPECT_EQ(arm->sphereCount(), 59u);  // as VAMP's generated Panda (n_spheres = 59)
    EXPECT_EQ(arm->joints()[0].name, "panda_joint1");
    EXPECT_DOUBLE_EQ(arm->joints()[3].lower, -3.1416);
    EXPECT_DOUBLE_EQ(arm->joints()[5].upper, 3.8223);
    // Disabled in the SRDF: link0-link1 (adjacent), hand-link7; checked: link0-link5, hand-link0.
    const auto pairsBetween = [&](const std::string &a, const std::string &b) {
        int count = 0;
        for (const auto &[s, t] : arm->selfCollisionPairs())
        {
            const std::string &la = arm->linkNames()[static_cast<std::size_t>(arm->sphereLinks()[s])];
            const std::string &lb = arm->linkNames()[static_cast<std::size_t>(arm->sphereLinks()[t])];
            count += (la == a && lb == b) || (la == b && lb == a);
        }
        return count;
    };
    EXPECT_EQ(pairsBetween("panda_link0", "panda_link1"), 0);
    EXPECT_EQ(pairsBetween("panda_hand", "panda_link7"), 0);
    EXPECT_EQ(pairsBetween("panda_link0", "panda_link5"), 1 * 12);  // one sphere on link0, twelve on link5
    EXPECT_GT(pairsBetween("panda_hand", "panda_link0"), 0);
}

TEST(SphereArm, ForwardKinematicsMatchesPosesWorkedOutFromTheJointOrigins)
{
    // At q = 0 the joint origins compose to: link1 (0, 0, 0.333); link2 rotated -90° about x, so link3's offset
    // (0, -0.316, 0) points up: link3 (0, 0, 0.649); link4 (0.0825, 0, 0.649); link5 (0, 0, 1.033); link7
    // (0.088, 0, 1.033), rotated 180° about x, so link8's (0, 0, 0.107) points down: the flange at (0.088, 0, 0.926).
    const auto arm = panda();
    const double zero[7] = {0, 0, 0, 0, 0, 0, 0};
    const auto poses = arm->linkPoses(zero);
    const auto at = [&](const std::string &link) {
        return poses[static_cast<std::size_t>(linkIndex(*arm, link))].translation();
    };
    EXPECT_LT((at("panda_link1") - Eigen::Vector3d(0, 0, 0.333)).norm(), 1e-9);
    EXPECT_LT((at("panda_link3") - Eigen::Vector3d(0, 0, 0.649)).norm(), 1e-9);
    EXPECT_LT((at("panda_link4") - Eigen::Vector3d(0.0825, 0, 0.649)).norm(), 1e-9);
    EXPECT_LT((at("panda_link5") - Eigen::Vector3d(0, 0, 1.033)).norm(), 1e-9);
    EXPECT_LT((at("panda_link7") - Eigen::Vector3d(0.088, 0, 1.033)).norm(), 1e-9);
    EXPECT_LT((at("panda_link8") - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-9);
    const Eigen::Matrix3d flipped = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    EXPECT_LT((poses[static_cast<std::size_t>(linkIndex(*arm, "panda_link8"))].linear() - flipped).norm(), 1e-9);

    // Joint 1 turns the arm about the world z axis: the flange goes to (0, 0.088, 0.926).
    const double turned[7] = {M_PI / 2, 0, 0, 0, 0, 0, 0};
    EXPECT_LT((arm->linkPoses(turned)[static_cast<std::size_t>(linkIndex(*arm, "panda_link8"))].translation() -
               Eigen::Vector3d(0, 0.088, 0.926))
                  .norm(),
              1e-9);
    // Joint 2's axis is the world y axis at q = 0; +90° tips the arm forward about (0, 0, 0.333): the flange's offset
    // (0.088, 0, 0.593) from there becomes (0.593, 0, -0.088).
    const double tipped[7] = {0, M_PI / 2, 0, 0, 0, 0, 0};
    EXPECT_LT((arm->linkPoses(tipped)[static_cast<std::size_t>(linkIndex(*arm, "panda_link8"))].translation() -
               Eigen::Vector3d(0.593, 0, 0.245))
                  .norm(),
              1e-9);

    // A sphere's centre is its link's pose applied to the URDF's collision origin: link0's one sphere at
    // (0, 0, 0.05), link1's first at (0, -0.08, 0) in link1's frame, i.e. (0.08, 0, 0.333) when joint 1 is at +90°.
    oa::SphereCenters c;
    arm->sphereCenters(turned, c);
    EXPECT_NEAR(c.z(0), 0.05, 1e-12);
    EXPECT_LT((Eigen::Vector3d(c.x(1), c.y(1), c.z(1)) - Eigen::Vector3d(0.08, 0, 0.333)).norm(), 1e-9);
    EXPECT_DOUBLE_EQ(arm->radii()(0), 0.08);
}

TEST(SphereArm, NoSphereMovesFartherThanTheSweepBound)
{
    // Along linear joint motions, the largest displacement of any sphere centre between densely spaced samples,
    // summed, never exceeds sweep() of the whole motion (4 seeds, 2500 motions each).
    const auto arm = panda();
    for (std::uint_fast32_t seed : {1u, 2u, 3u, 4u})
    {
        ompl::RNG rng(seed);
        double worstRatio = 0.0;
        for (int m = 0; m < 2500; ++m)
        {
            double a[7], b[7];
            for (unsigned int j = 0; j < 7; ++j)
            {
                a[j] = rng.uniformReal(arm->joints()[j].lower, arm->joints()[j].upper);
                b[j] = a[j] + rng.uniformReal(-0.5, 0.5);
            }
            oa::SphereCenters start, end;
            arm->sphereCenters(a, start);
            arm->sphereCenters(b, end);
            const double bound = arm->sweep(a, b);
            const double moved = ((end.x - start.x).square() + (end.y - start.y).square() + (end.z - start.z).square())
                                     .sqrt()
                                     .maxCoeff();
            ASSERT_LE(moved, bound + 1e-12) << "seed " << seed << " motion " << m;
            worstRatio = std::max(worstRatio, moved / bound);
        }
        // The bound is not vacuous: some motions move a sphere by at least a third of it.
        EXPECT_GT(worstRatio, 0.33) << "seed " << seed;
    }
}

TEST(SphereArm, TheSweepBoundHoldsAlongTheMotionNotOnlyAtItsEnds)
{
    const auto arm = panda();
    ompl::RNG rng(5);
    for (int m = 0; m < 300; ++m)
    {
        double a[7], b[7], q[7];
        for (unsigned int j = 0; j < 7; ++j)
        {
            a[j] = rng.uniformReal(arm->joints()[j].lower, arm->joints()[j].upper);
            b[j] = a[j] + rng.uniformReal(-1.0, 1.0);
        }
        oa::SphereCenters start, at;
        arm->sphereCenters(a, start);
        const double bound = arm->sweep(a, b);
        for (int k = 1; k <= 50; ++k)
        {
            const double t = k / 50.0;
            for (unsigned int j = 0; j < 7; ++j)
                q[j] = a[j] + t * (b[j] - a[j]);
            arm->sphereCenters(q, at);
            const double moved =
                ((at.x - start.x).square() + (at.y - start.y).square() + (at.z - start.z).square()).sqrt().maxCoeff();
            ASSERT_LE(moved, t * bound + 1e-12) << "motion " << m << " t " << t;
        }
    }
}

TEST(SphereArm, MalformedFilesNameTheFileLineAndKey)
{
    EXPECT_EQ(urdfError(kTwoLinks), "no error");
    EXPECT_NE(urdfError("<robot><link name=\"a\">").find("robot.urdf:1: xml:"), std::string::npos)
        << urdfError("<robot><link name=\"a\">");
    std::string text = kTwoLinks;
    text.replace(text.find("lower=\"-1\""), 10, "lower=\"x1\"");
    EXPECT_NE(urdfError(text).find("robot.urdf:6: limit.lower: 'x1' is not a finite number"), std::string::npos)
        << urdfError(text);
    text = kTwoLinks;
    text.replace(text.find("type=\"revolute\""), 15, "type=\"prismatic\"");
    EXPECT_NE(urdfError(text).find("robot.urdf:4: joint.type: joint 'j' is 'prismatic'"), std::string::npos)
        << urdfError(text);
    text = kTwoLinks;
    text.replace(text.find("<limit lower=\"-1\" upper=\"1\"/>"), 29, "");
    EXPECT_NE(urdfError(text).find("robot.urdf:4: joint.limit: revolute joint 'j' needs"), std::string::npos)
        << urdfError(text);
    text = kTwoLinks;
    text.replace(text.find("<sphere radius=\"0.05\"/>"), 23, "<box size=\"1 1 1\"/>");
    EXPECT_NE(urdfError(text).find("robot.urdf:3: collision.geometry: link 'arm': only <sphere>"), std::string::npos)
        << urdfError(text);
    text = kTwoLinks;
    text.replace(text.find("<origin xyz=\"0 0 1\"/>"), 21, "<origin xyz=\"0 0\"/>");
    EXPECT_NE(urdfError(text).find("robot.urdf:5: origin.xyz: needs 3 numbers, has 2"), std::string::npos)
        << urdfError(text);
    text = kTwoLinks;
    text.replace(text.find("<child link=\"arm\"/>"), 19, "<child link=\"hand\"/>");
    EXPECT_NE(urdfError(text).find("robot.urdf:4: joint: joint 'j' names link 'hand', which is not defined"),
              std::string::npos)
        << urdfError(text);
    EXPECT_NE(urdfError(kTwoLinks, "<robot>\n<disable_collisions link1=\"base\" link2=\"elbow\"/>\n</robot>")
                  .find("robot.srdf:2: disable_collisions: link 'elbow' is not in"),
              std::string::npos);
    EXPECT_NE(urdfError(kTwoLinks, "<robot>\n<disable_collisions link1=\"base\"/>\n</robot>")
                  .find("robot.srdf:2: disable_collisions.link2: missing"),
              std::string::npos);
}
