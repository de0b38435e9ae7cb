#pragma once

#include <functional>
#include <string>

namespace gratin {

enum class LogLevel { Debug, Info, Warning, Error };

/** @brief Receives every log message; the default sink prints warnings and errors to stderr. */
using LogSink = std::function<void(LogLevel, const std::string&)>;

/** @brief Replaces the log sink (the workbench routes it to its log dock). Returns the old one. */
LogSink setLogSink(LogSink sink);

void log(LogLevel level, const std::string& message);
inline void logDebug(const std::string& m) {
    log(LogLevel::Debug, m);
}
inline void logInfo(const std::string& m) {
    log(LogLevel::Info, m);
}
inline void logWarning(const std::string& m) {
    log(LogLevel::Warning, m);
}
inline void logError(const std::string& m) {
    log(LogLevel::Error, m);
}

const char* toString(LogLevel level);

}  // namespace gratin
