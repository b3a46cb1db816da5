#ifndef OMPL_EXT_DETAIL_JOIN_NAMES_
#define OMPL_EXT_DETAIL_JOIN_NAMES_

#include <string>
#include <vector>

/* For the library's messages; not installed. */
namespace ompl_ext::detail
{
    /** \e names comma-separated, e.g. "rrtconnect, rrtstar". */
    inline std::string joinNames(const std::vector<std::string> &names)
    {
        std::string text;
        for (const std::string &name : names)
            text += (text.empty() ? "" : ", ") + name;
        return text;
    }
}  // namespace ompl_ext::detail

#endif
