#include "RunSettings.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ompl_ext::benchmarks
{
    namespace
    {
        /** A command-line value as JSON: a number or a boolean where it reads as one, else the text. */
        nlohmann::json typed(const std::string &text)
        {
            if (text == "true" || text == "false")
                return text == "true";
            double number = 0.0;
            const char *end = text.data() + text.size();
            const auto [parsed, error] = std::from_chars(text.data(), end, number);
            if (!text.empty() && error == std::errc() && parsed == end)
                return number;
            return text;
        }

        nlohmann::json optionValue(const CLI::Option &option)
        {
            const std::vector<std::string> &given = option.results();
            if (given.empty())
                return option.get_default_str().empty() ? nlohmann::json() : typed(option.get_default_str());
            if (given.size() == 1 && option.get_expected_max() <= 1)
                return typed(given.front());
            nlohmann::json values = nlohmann::json::array();
            for (const std::string &value : given)
                values.push_back(typed(value));
            return values;
        }
    }  // namespace

    RunSettings::RunSettings(const CLI::App &app)
    {
        json_["program"] = std::filesystem::path(app.get_name()).filename().string();
        json_["options"] = nlohmann::json::object();
        json_["fixed"] = nlohmann::json::object();
        for (const CLI::Option *option : app.get_options())
        {
            if (option != app.get_help_ptr())
                json_["options"][option->get_single_name()] = optionValue(*option);
        }
    }

    void RunSettings::writeBeside(const std::string &output) const
    {
        std::filesystem::path path(output);
        path.replace_extension(".settings.json");
        std::ofstream out(path);
        out << json_.dump(2) << '\n';
        if (!out)
            throw std::runtime_error("cannot write '" + path.string() + "'");
    }
}  // namespace ompl_ext::benchmarks
