#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/NodeTimer.h"

namespace gratin::workbench {

/** @brief What a marker file says: the node that was running, and for how long at least. */
struct RunningNode {
    std::string node;
    double seconds = 0.0;
};

/**
 * @brief The document's apply observer: it forwards to the node timer, and watches for a node
 *        whose evaluation runs past a limit (a shader that loops for minutes on a software
 *        renderer, or for ever). While one does, a watchdog thread writes its name to a marker
 *        file beside the autosave, so that a forced kill leaves it for the recovery to name; the
 *        marker goes once the node ends. The engine thread is the one stuck (and the UI's next
 *        edit waits for it), so the watchdog only writes a file.
 *
 * Draws are queued: a node's GPU work ends later than its apply(). After new code
 * (expectNewCode()) each node of the next evaluation is therefore waited for (glFinish), so that
 * the time and the marker are the right node's.
 */
class EvaluationWatch : public ApplyObserver {
public:
    EvaluationWatch(gl::NodeTimer& timer, double limitSeconds);
    ~EvaluationWatch() override;
    EvaluationWatch(const EvaluationWatch&) = delete;
    EvaluationWatch& operator=(const EvaluationWatch&) = delete;

    double limitSeconds() const { return m_limit; }
    /** @brief Where the marker goes ("" = none). */
    void setMarkerFile(const std::string& path);
    /** @brief The next evaluation runs new code: wait for each of its nodes. */
    void expectNewCode() { m_finishEachNode = true; }
    /** @brief Call after each evaluation: the nodes that ran past the limit since the last call
     *         (name and seconds), and the end of waiting for new code. */
    std::vector<RunningNode> evaluationEnded();

    void beforeApply(const Node& node) override;
    void afterApply(const Node& node) override;

    /** @brief The marker at @p path, nullopt when there is none. */
    static std::optional<RunningNode> readMarker(const std::string& path);

private:
    void watch();

    gl::NodeTimer& m_timer;
    const double m_limit;
    bool m_finishEachNode = false;
    std::vector<RunningNode> m_slow;

    std::mutex m_mutex;  // guards what the watchdog thread reads and writes below
    std::condition_variable m_wake;
    std::string m_markerFile;
    std::string m_running;  // "" when no node runs
    std::chrono::steady_clock::time_point m_started;
    bool m_markerWritten = false;
    bool m_stop = false;
    std::thread m_thread;
};

}  // namespace gratin::workbench
