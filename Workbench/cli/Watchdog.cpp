#include "Watchdog.h"

#include <epoxy/gl.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace gratin::cli {

Watchdog::Watchdog(double seconds, std::string what)
    : m_seconds(seconds),
      m_what(std::move(what)),
      m_doing("starting"),
      m_thread([this] { watch(); }) {}

Watchdog::~Watchdog() {
    {
        std::lock_guard lock(m_mutex);
        m_stopped = true;
    }
    m_wake.notify_one();
    m_thread.join();
}

void Watchdog::doing(const std::string& what) {
    std::lock_guard lock(m_mutex);
    m_doing = what;
}

void Watchdog::beforeApply(const Node& node) {
    doing("node '" + node.name() + "' was running");
}

void Watchdog::afterApply(const Node& node) {
    glFinish();  // the node's own GPU work ends here, or the timeout names it
    doing("node '" + node.name() + "' had run; what followed it was running");
}

void Watchdog::watch() {
    std::unique_lock lock(m_mutex);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(m_seconds));
    if (m_wake.wait_until(lock, deadline, [this] { return m_stopped; })) return;
    // The render thread may be stuck in the driver: say why and leave from here.
    std::fprintf(stderr,
                 "gratin render: %s: timed out after %g s: %s (a shader that never ends, or a "
                 "pipeline too heavy for the time given)\n",
                 m_what.c_str(), m_seconds, m_doing.c_str());
    std::fflush(stderr);
    std::_Exit(2);
}

}  // namespace gratin::cli
