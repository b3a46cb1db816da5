// Repetition counts of sampling-heavy tests.
#ifndef OMPL_EXT_TESTS_TEST_SCALE_
#define OMPL_EXT_TESTS_TEST_SCALE_

namespace ompl_ext::test
{
    /** \e full in a normal build; a tenth of it (at least 1) in a sanitizer build (OMPL_EXT_SANITIZE), which looks
        for memory and undefined-behaviour errors, not for rare geometric cases. CI runs both builds. */
    constexpr int scaledForSanitizers(int full)
    {
#ifdef OMPL_EXT_SANITIZED_BUILD
        return full / 10 > 0 ? full / 10 : 1;
#else
        return full;
#endif
    }
}  // namespace ompl_ext::test

#endif
