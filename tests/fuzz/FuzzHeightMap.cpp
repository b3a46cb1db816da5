// libFuzzer target: a height map, as CSV or PGM (the first byte chooses), loaded as a terrain surface.
#include "FuzzSupport.h"

#include "ompl_ext/terrain/GridHeightMap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    const std::string file =
        ompl_ext::fuzz::writeInput(data + 1, size - 1, data[0] % 2 == 0 ? "input.csv" : "input.pgm");
    ompl_ext::fuzz::expectNamedErrors(file, [&] { ompl_ext::terrain::GridHeightMap::load(file, 0.5, 1.0); });
    return 0;
}
