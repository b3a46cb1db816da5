// Google Benchmark: the cost of one TerrainStateSpace::distance (a geodesic solve) and how it scales with the
// solver's discretisation (pieces per surface feature) and with the distance between the points, on the
// corrugated surface h = sin 3x, where each setting's error against the exact unrolled length is also reported
// (counter max_rel_error). Run: ompl_ext_terrain_distance --benchmark_format=json.
#include "ompl_ext/spaces/TerrainStateSpace.h"

#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <string>
#include <vector>

using namespace ompl_ext;
namespace ob = ompl::base;

namespace
{
    /** Point pairs per setting; the error is measured over all of them. */
    constexpr std::size_t kPairs = 64;

    void terrainDistance(benchmark::State &state)
    {
        const double piecesPerFeature = static_cast<double>(state.range(0));
        const double chart = static_cast<double>(state.range(1));
        auto surface = std::make_shared<terrain::CorrugatedSurface>(1.0, 3.0, Eigen::Vector2d(0.0, 0.0),
                                                                    Eigen::Vector2d(10.0, 10.0));
        spaces::TerrainStateSpace::Options options;
        options.segmentLength = surface->featureLength() / piecesPerFeature;
        options.maxSegments = 1024;
        auto space = std::make_shared<spaces::TerrainStateSpace>(surface, options);
        space->setup();
        // kPairs pairs at the given chart distance, alternated so no call hits the one-curve cache.
        ompl::RNG rng(1);
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> pairs;
        while (pairs.size() < kPairs)
        {
            const Eigen::Vector2d a(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 10.0));
            const double angle = rng.uniformReal(0.0, 2.0 * M_PI);
            const Eigen::Vector2d b = a + chart * Eigen::Vector2d(std::cos(angle), std::sin(angle));
            if ((b.array() >= 0.0).all() && (b.array() <= 10.0).all())
                pairs.emplace_back(a, b);
        }
        ob::ScopedState<> a(space), b(space);
        double worst = 0.0;
        std::size_t i = 0;
        for (auto _ : state)
        {
            const auto &[p, q] = pairs[i++ % pairs.size()];
            a[0] = p.x();
            a[1] = p.y();
            b[0] = q.x();
            b[1] = q.y();
            const double d = space->distance(a.get(), b.get());
            benchmark::DoNotOptimize(d);
            if (i <= pairs.size())
                worst = std::max(worst, std::abs(d - surface->exactLength(p, q)) / surface->exactLength(p, q));
        }
        state.counters["max_rel_error"] = worst;
    }
}  // namespace

BENCHMARK(terrainDistance)
    ->ArgNames({"pieces_per_feature", "chart_distance"})
    ->ArgsProduct({{4, 8, spaces::TerrainStateSpace::kDefaultPiecesPerFeature, 32}, {1, 4}})
    ->Unit(benchmark::kMicrosecond);

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("pairs", std::to_string(kPairs));
    benchmark::AddCustomContext("default_pieces_per_feature",
                                std::to_string(spaces::TerrainStateSpace::kDefaultPiecesPerFeature));
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
