#include "gratin/engine/core/Log.h"

#include <iostream>
#include <mutex>

namespace gratin {
namespace {

// GL debug callbacks may arrive from a driver thread, so the sink is guarded.
std::mutex g_sinkMutex;

void defaultSink(LogLevel level, const std::string& message) {
    if (level < LogLevel::Warning) return;
    std::cerr << "gratin " << toString(level) << ": " << message << '\n';
}

LogSink& currentSink() {
    static LogSink sink = defaultSink;
    return sink;
}

}  // namespace

const char* toString(LogLevel level) {
    switch (level) {
        case LogLevel::Debug:
            return "debug";
        case LogLevel::Info:
            return "info";
        case LogLevel::Warning:
            return "warning";
        case LogLevel::Error:
            return "error";
    }
    return "?";
}

LogSink setLogSink(LogSink sink) {
    std::lock_guard lock(g_sinkMutex);
    LogSink old = std::move(currentSink());
    currentSink() = sink ? std::move(sink) : LogSink(defaultSink);
    return old;
}

void log(LogLevel level, const std::string& message) {
    std::lock_guard lock(g_sinkMutex);
    currentSink()(level, message);
}

}  // namespace gratin
