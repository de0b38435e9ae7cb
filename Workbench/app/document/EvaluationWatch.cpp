#include "document/EvaluationWatch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/io/AtomicFile.h"

namespace gratin::workbench {

EvaluationWatch::EvaluationWatch(gl::NodeTimer& timer, double limitSeconds)
    : m_timer(timer),
      // A setting from a file: a limit of 0, NaN or days would make the watch useless or wrong.
      m_limit(std::isfinite(limitSeconds) ? std::clamp(limitSeconds, 0.05, 3600.0) : 5.0),
      m_thread([this] { watch(); }) {}

EvaluationWatch::~EvaluationWatch() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    m_thread.join();
}

void EvaluationWatch::setMarkerFile(const std::string& path) {
    {
        std::lock_guard lock(m_mutex);
        m_markerFile = path;
    }
    m_wake.notify_all();
}

void EvaluationWatch::beforeApply(const Node& node) {
    m_timer.beforeApply(node);
    {
        std::lock_guard lock(m_mutex);
        m_running = node.name();
        m_started = std::chrono::steady_clock::now();
    }
    m_wake.notify_all();
}

void EvaluationWatch::afterApply(const Node& node) {
    m_timer.afterApply(node);
    if (m_finishEachNode) glFinish();
    std::lock_guard lock(m_mutex);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_started).count();
    if (seconds > m_limit) m_slow.push_back({m_running, seconds});
    m_running.clear();
    if (m_markerWritten) {
        std::error_code ignored;
        std::filesystem::remove(m_markerFile, ignored);
        m_markerWritten = false;
    }
}

std::vector<RunningNode> EvaluationWatch::evaluationEnded() {
    m_finishEachNode = false;
    std::lock_guard lock(m_mutex);
    return std::exchange(m_slow, {});
}

void EvaluationWatch::watch() {
    const auto limit = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(m_limit));
    std::unique_lock lock(m_mutex);
    while (!m_stop) {
        if (m_running.empty() || m_markerWritten || m_markerFile.empty()) {
            m_wake.wait(lock);
            continue;
        }
        // The node running now may have started after the wait began: its own deadline.
        if (std::chrono::steady_clock::now() < m_started + limit) {
            m_wake.wait_until(lock, m_started + limit);
            continue;
        }
        try {
            writeFileAtomically(m_markerFile, m_running + "\n" + std::to_string(m_limit) + "\n");
        } catch (const std::exception&) {
            // not writable: the log still reports the node once it ends
        }
        m_markerWritten = true;
    }
}

std::optional<RunningNode> EvaluationWatch::readMarker(const std::string& path) {
    std::ifstream in(path);
    RunningNode running;
    if (!std::getline(in, running.node) || running.node.empty()) return std::nullopt;
    in >> running.seconds;
    return running;
}

}  // namespace gratin::workbench
