// A temporary directory for a test's files, removed with its contents when the test is done.
#ifndef OMPL_EXT_TESTS_SCRATCH_DIRECTORY_
#define OMPL_EXT_TESTS_SCRATCH_DIRECTORY_

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace ompl_ext::test
{
    /** A fresh directory TMPDIR/<prefix>XXXXXX (mkdtemp), removed with everything in it on destruction: a static
        one lives until the process exits normally. */
    class ScratchDirectory
    {
    public:
        /** Throws std::runtime_error if the directory cannot be made. */
        explicit ScratchDirectory(const std::string &prefix)
        {
            std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "XXXXXX")).string();
            if (mkdtemp(pattern.data()) == nullptr)
                throw std::runtime_error("cannot make a scratch directory " + pattern);
            path_ = pattern;
        }

        ~ScratchDirectory()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }

        ScratchDirectory(const ScratchDirectory &) = delete;
        ScratchDirectory &operator=(const ScratchDirectory &) = delete;

        const std::filesystem::path &path() const
        {
            return path_;
        }

    private:
        std::filesystem::path path_;
    };
}  // namespace ompl_ext::test

#endif
