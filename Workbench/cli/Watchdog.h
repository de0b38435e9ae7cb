#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "gratin/engine/core/Graph.h"

namespace gratin::cli {

/**
 * @brief `--timeout`: ends the process when a render runs past its time, saying which node was
 *        running. As the graph's ApplyObserver it names the node being applied and waits for its
 *        GPU work at the end of it (glFinish()), so that a shader that never ends is caught in
 *        its own node, not in whichever call waits for it later. Exit status 2.
 */
class Watchdog final : public ApplyObserver {
public:
    Watchdog(double seconds, std::string what);
    ~Watchdog() override;
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    /** @brief What runs now outside a node ("frame 12: reading back node 'sheet'"). */
    void doing(const std::string& what);
    void beforeApply(const Node& node) override;
    void afterApply(const Node& node) override;

private:
    void watch();

    double m_seconds;
    std::string m_what;  ///< the command, for the message
    std::string m_doing;
    bool m_stopped = false;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::thread m_thread;
};

}  // namespace gratin::cli
