#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

// One fixed global seed, set before any OMPL RNG exists, makes every sampler in the suite reproducible.
int main(int argc, char **argv)
{
    ompl::RNG::setSeed(20261214);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
