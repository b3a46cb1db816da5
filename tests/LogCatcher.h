#ifndef OMPL_EXT_TESTS_LOG_CATCHER_
#define OMPL_EXT_TESTS_LOG_CATCHER_

#include <ompl/util/Console.h>

#include <string>

namespace ompl_ext::test
{
    /** Collects, while it lives, the messages OMPL's console logs at exactly \e level (OMPL_ERROR, OMPL_WARN, ...)
        instead of printing them; the log level is lowered to \e level meanwhile, so none is filtered out. */
    class LogCatcher : public ompl::msg::OutputHandler
    {
    public:
        explicit LogCatcher(ompl::msg::LogLevel level)
          : level_(level), previous_(ompl::msg::getOutputHandler()), previousLevel_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(level);
        }
        ~LogCatcher() override
        {
            ompl::msg::useOutputHandler(previous_);
            ompl::msg::setLogLevel(previousLevel_);
        }
        LogCatcher(const LogCatcher &) = delete;
        LogCatcher &operator=(const LogCatcher &) = delete;

        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level == level_)
                text_ += text + "\n";
        }

        /** The messages caught, one per line. */
        const std::string &text() const
        {
            return text_;
        }

    private:
        ompl::msg::LogLevel level_;
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel previousLevel_;
        std::string text_;
    };
}  // namespace ompl_ext::test

#endif
