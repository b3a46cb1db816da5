// The settings a benchmark program ran with, written beside each of its outputs so that the report reads them.
#ifndef OMPL_EXT_BENCHMARKS_RUN_SETTINGS_
#define OMPL_EXT_BENCHMARKS_RUN_SETTINGS_

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace ompl_ext::benchmarks
{
    /** \brief What a program ran with: its name, the value of every command-line option, and the fixed settings it
        passes to what it runs. Written beside an output file as OUTPUT_STEM.settings.json (results/x.csv →
        results/x.settings.json), as ompl::tools::Benchmark::addExperimentParameter records settings in a .log, so
        that make_report.py reads settings instead of restating them. Call app.option_defaults()->
        always_capture_default() before declaring options, so that options left at their defaults are recorded. */
    class RunSettings
    {
    public:
        /** \brief Records \e app's name and its options' values (after parsing; --help excluded). */
        explicit RunSettings(const CLI::App &app);

        /** \brief Records a fixed setting, e.g. set("fine_samples_per_step", 50). */
        template <typename T>
        RunSettings &set(const std::string &key, const T &value)
        {
            json_["fixed"][key] = value;
            return *this;
        }

        /** \brief Writes the settings beside \e output; throws std::runtime_error if the file cannot be written. */
        void writeBeside(const std::string &output) const;

        /** \brief The settings as JSON: {"program", "options", "fixed"}. */
        const nlohmann::json &json() const
        {
            return json_;
        }

    private:
        nlohmann::json json_;
    };
}  // namespace ompl_ext::benchmarks

#endif
