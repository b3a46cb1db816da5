#include "BenchmarkLog.h"

#include <ompl/base/PlannerStatus.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ompl_ext::benchmarks
{
    namespace ob = ompl::base;

    namespace
    {
        int leadingNumber(const std::string &line)
        {
            return std::stoi(line.substr(0, line.find(' ')));
        }

        /** The values of an OMPL run line ("v1; v2; ...; "); an empty value is a property the run lacks. */
        std::vector<std::string> runValues(const std::string &line)
        {
            std::vector<std::string> values;
            std::size_t start = 0;
            for (std::size_t end; (end = line.find(';', start)) != std::string::npos; start = end + 1)
            {
                const std::size_t first = line.find_first_not_of(' ', start);
                values.push_back(first < end ? line.substr(first, end - first) : "");
            }
            return values;
        }
    }  // namespace

    Log readLog(const std::string &file)
    {
        std::ifstream in(file);
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);)
            lines.push_back(line);
        Log log;
        std::size_t i = 0;
        const auto isPlannerCount = [](const std::string &line) {
            const auto space = line.find(' ');
            return space != std::string::npos && space > 0 && line.substr(space) == " planners" &&
                   std::all_of(line.begin(), line.begin() + static_cast<long>(space), ::isdigit);
        };
        while (i < lines.size() && !isPlannerCount(lines[i]))
            log.header.push_back(lines[i++]);
        if (i >= lines.size())
            throw std::runtime_error("malformed log " + file);
        ++i;  // "1 planners"
        PlannerBlock &p = log.planner;
        p.name = lines.at(i++);
        const int common = leadingNumber(lines.at(i));
        for (int k = 0; k <= common; ++k)
            p.header.push_back(lines.at(i++));
        const int properties = leadingNumber(lines.at(i));
        p.header.push_back(lines.at(i++));
        for (int k = 0; k < properties; ++k)
        {
            p.propertyNames.push_back(lines.at(i));
            p.header.push_back(lines.at(i++));
        }
        const int runs = leadingNumber(lines.at(i++));
        for (int k = 0; k < runs; ++k)
            p.runs.push_back(lines.at(i++));
        if (lines.at(i) != ".")
        {
            const int progress = leadingNumber(lines.at(i));
            for (int k = 0; k <= progress; ++k)
                p.progressHeader.push_back(lines.at(i++));
            const int progressRuns = leadingNumber(lines.at(i++));
            for (int k = 0; k < progressRuns; ++k)
                p.progressRuns.push_back(lines.at(i++));
        }
        return log;
    }

    void appendRuns(PlannerBlock &block, const PlannerBlock &from)
    {
        std::vector<std::vector<std::string>> rows;
        for (const std::string &line : block.runs)
            rows.push_back(runValues(line));
        for (const std::string &name : from.propertyNames)
            if (std::find(block.propertyNames.begin(), block.propertyNames.end(), name) == block.propertyNames.end())
                block.propertyNames.push_back(name);
        for (const std::string &line : from.runs)
        {
            const std::vector<std::string> values = runValues(line);
            std::vector<std::string> row(block.propertyNames.size());
            for (std::size_t k = 0; k < from.propertyNames.size() && k < values.size(); ++k)
                row[static_cast<std::size_t>(
                    std::find(block.propertyNames.begin(), block.propertyNames.end(), from.propertyNames[k]) -
                    block.propertyNames.begin())] = values[k];
            rows.push_back(row);
        }
        block.runs.clear();
        for (std::vector<std::string> &row : rows)
        {
            row.resize(block.propertyNames.size());
            std::ostringstream line;
            for (const std::string &value : row)
                line << value << "; ";
            block.runs.push_back(line.str());
        }
        const std::size_t common = static_cast<std::size_t>(leadingNumber(block.header.at(0))) + 1;
        block.header.resize(common);
        block.header.push_back(std::to_string(block.propertyNames.size()) + " properties for each run");
        block.header.insert(block.header.end(), block.propertyNames.begin(), block.propertyNames.end());
        block.progressRuns.insert(block.progressRuns.end(), from.progressRuns.begin(), from.progressRuns.end());
    }

    std::string crashedRun(const std::vector<std::string> &propertyNames, double timeLimit)
    {
        std::ostringstream line;
        for (const std::string &name : propertyNames)
        {
            if (name == "solved BOOLEAN" || name == "approximate solution BOOLEAN")
                line << "0";
            else if (name == "status ENUM")
                line << static_cast<int>(ob::PlannerStatus::CRASH);
            else if (name == "time REAL")
                line << timeLimit;
            line << "; ";
        }
        return line.str();
    }

    void writeLog(const std::string &target, const std::vector<std::string> &header,
                  const std::vector<PlannerBlock> &blocks, unsigned int runs)
    {
        std::ofstream merged(target);
        for (const std::string &line : header)
            merged << (line.find(" runs per planner") != std::string::npos ?
                           std::to_string(runs) + " runs per planner" :
                           line)
                   << "\n";
        merged << blocks.size() << " planners\n";
        for (const PlannerBlock &block : blocks)
        {
            merged << block.name << "\n";
            for (const std::string &line : block.header)
                merged << line << "\n";
            merged << block.runs.size() << " runs\n";
            for (const std::string &line : block.runs)
                merged << line << "\n";
            if (!block.progressHeader.empty())
            {
                for (const std::string &line : block.progressHeader)
                    merged << line << "\n";
                merged << block.progressRuns.size() << " runs\n";
                for (const std::string &line : block.progressRuns)
                    merged << line << "\n";
            }
            merged << ".\n";
        }
    }
}  // namespace ompl_ext::benchmarks
