#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

class QOffscreenSurface;
class QOpenGLContext;

namespace gratin::workbench {

/**
 * @brief The thread that evaluates pipelines, and the hand-over of the engine between it and
 *        the UI thread. The engine (every graph, node and GL object of the engine's context) has
 *        one owner at a time: the worker, or the UI thread; the owner has the engine's context
 *        current, and nobody else touches the engine.
 *
 * - The UI thread takes the engine with hold() when it first needs it (Document's accessors,
 *   GpuContext::makeCurrent): the worker stops between two nodes (Graph's pause), so the UI
 *   waits for one node at most. It keeps it until letGo(): at the end of the event that took it
 *   (Application), at the end of a paint that took it (Borrow), and before the event loop
 *   sleeps. Code outside the event loop (start-up, tests) keeps it until it waits for events.
 * - Jobs are what a document asks to be evaluated: one per document, so that edits made while
 *   one runs join it (latest wins, nothing is queued twice). A job stopped by the UI goes on from
 *   where it stopped the next time the worker has the engine.
 *
 * Why one context handed over rather than a second one: framebuffers and vertex arrays are
 * not shared between contexts, and nodes make them when they are created (on the UI thread).
 */
class EngineThread {
public:
    /** @brief Evaluates until done or until @p pause answers true between two nodes; returns
     *         true when done. Runs on the worker with the engine's context current. */
    using Job = std::function<bool(const std::function<bool()>& pause)>;

    /** @brief Starts the worker; the calling (UI) thread holds the engine. */
    EngineThread(QOpenGLContext& context, QOffscreenSurface& surface);
    /** @brief Stops the worker between two nodes and joins it. */
    ~EngineThread();
    EngineThread(const EngineThread&) = delete;
    EngineThread& operator=(const EngineThread&) = delete;

    /** @name UI thread
     *  @{ */
    /** @brief Takes the engine (no-op when held): waits for the worker to stop between nodes. */
    void hold();
    /** @brief Takes the engine only if the worker is not using it; returns whether held. */
    bool tryHold();
    /** @brief Gives the engine to the worker (no-op when not held). */
    void letGo();
    bool held() const { return m_uiHolds; }
    /** @brief Asks for @p owner's job to run (replacing a job of the same owner not run yet). */
    void request(const void* owner, Job job);
    /** @brief Forgets @p owner's job (a document closed). */
    void cancel(const void* owner);
    /** @brief Lets go, when it ends, of what was taken during its life (nothing when the engine
     *         was held already): for a widget's paint, whose compositing needs no engine. */
    class Borrow {
    public:
        explicit Borrow(EngineThread& thread) : m_thread(thread), m_wasHeld(thread.held()) {}
        ~Borrow() {
            if (!m_wasHeld) m_thread.letGo();
        }
        Borrow(const Borrow&) = delete;
        Borrow& operator=(const Borrow&) = delete;

    private:
        EngineThread& m_thread;
        const bool m_wasHeld;
    };
    /** @brief Every engine thread of the process not held now: the application lets go of
     *         them after an event. */
    static std::vector<EngineThread*> notHeld();
    /** @brief Lets go of every engine thread: for code outside the event loop that now waits
     *         for the engine thread (a test). GpuContext does it before the loop sleeps. */
    static void letGoAll();
    /** @} */

private:
    enum class Owner { Nobody, Ui, Worker };
    void run();

    QOpenGLContext& m_context;
    QOffscreenSurface& m_surface;
    std::mutex m_mutex;  // guards m_owner and m_jobs; the hand-over's happens-before
    std::condition_variable m_changed;
    Owner m_owner = Owner::Ui;
    bool m_uiHolds = true;  // read and written by the UI thread only
    std::map<const void*, Job> m_jobs;
    std::atomic<bool> m_uiWaiting{false};
    std::atomic<bool> m_stop{false};
    std::thread m_thread;
};

}  // namespace gratin::workbench
