// Shared by the libFuzzer targets: each writes its input to a file in a scratch directory (which also links the
// meshes and height maps of environments/ and tests/data/, so inputs may name them) and loads it. Any error must
// name the file (environment errors: file, line and key); one that does not aborts, so libFuzzer keeps the input.
#ifndef OMPL_EXT_TESTS_FUZZ_SUPPORT_
#define OMPL_EXT_TESTS_FUZZ_SUPPORT_

#include "ScratchDirectory.h"

#include "ompl_ext/environment/Environment.h"

#include <ompl/util/Console.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace ompl_ext::fuzz
{
    namespace fs = std::filesystem;

    /** The scratch directory, made once per process (with links to the bundled environments and test data) and
        removed when it exits normally. */
    inline const fs::path &scratch()
    {
        static const ompl_ext::test::ScratchDirectory made("ompl_ext_fuzz_");
        static const bool linked = [] {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            for (const char *source : {OMPL_EXT_SOURCE_DIR "/environments", OMPL_EXT_SOURCE_DIR "/tests/data"})
                for (const auto &entry : fs::directory_iterator(source))
                    if (entry.is_regular_file() && !fs::exists(made.path() / entry.path().filename()))
                        fs::create_symlink(entry.path(), made.path() / entry.path().filename());
            return true;
        }();
        static_cast<void>(linked);
        return made.path();
    }

    /** Writes the input to scratch()/name (replacing a link of that name) and returns the path. */
    inline std::string writeInput(const std::uint8_t *data, std::size_t size, const std::string &name)
    {
        const fs::path file = scratch() / name;
        fs::remove(file);
        std::ofstream(file, std::ios::binary)
            .write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
        return file.string();
    }

    [[noreturn]] inline void escaped(const std::string &what)
    {
        std::fprintf(stderr, "error escaped without naming file, line and key: %s\n", what.c_str());
        std::abort();
    }

    /** Runs \e load; an EnvironmentError must name \e file, a line and a key; any other exception (the height-map
        reader's) must name "file:". */
    template <typename Load>
    void expectNamedErrors(const std::string &file, Load &&load)
    {
        try
        {
            load();
        }
        catch (const environment::EnvironmentError &e)
        {
            if (e.file() != file || e.key().empty() || e.line() < 1)
                escaped(e.what());
        }
        catch (const std::exception &e)
        {
            if (std::string(e.what()).find(file + ":") == std::string::npos)
                escaped(e.what());
        }
    }
}  // namespace ompl_ext::fuzz

#endif
