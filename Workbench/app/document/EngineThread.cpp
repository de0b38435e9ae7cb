#include "document/EngineThread.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <algorithm>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"

namespace gratin::workbench {
namespace {

std::vector<EngineThread*>& allThreads() {
    static std::vector<EngineThread*> threads;  // touched by the UI thread only
    return threads;
}

}  // namespace

EngineThread::EngineThread(QOpenGLContext& context, QOffscreenSurface& surface)
    : m_context(context), m_surface(surface) {
    allThreads().push_back(this);
    m_thread = std::thread([this] { run(); });
}

EngineThread::~EngineThread() {
    m_stop = true;
    {
        std::lock_guard lock(m_mutex);
        m_changed.notify_all();
    }
    m_thread.join();
    std::erase(allThreads(), this);
    // Back to the UI thread, which frees what is left in the context.
    if (!m_uiHolds) hold();
}

void EngineThread::hold() {
    if (m_uiHolds) return;
    if (std::this_thread::get_id() == m_thread.get_id())
        throw LogicError("the engine thread asked for the engine it has (a UI call in a job)");
    m_uiWaiting = true;  // the worker's pause: it stops after the node it runs
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return m_owner == Owner::Nobody; });
    m_owner = Owner::Ui;
    m_uiWaiting = false;
    m_uiHolds = true;
}

bool EngineThread::tryHold() {
    if (m_uiHolds) return true;
    std::lock_guard lock(m_mutex);
    if (m_owner != Owner::Nobody) return false;
    m_owner = Owner::Ui;
    m_uiHolds = true;
    return true;
}

void EngineThread::letGo() {
    if (!m_uiHolds) return;
    // A context is current in one thread at a time: the worker makes it current next.
    if (QOpenGLContext::currentContext() == &m_context) m_context.doneCurrent();
    std::lock_guard lock(m_mutex);
    m_owner = Owner::Nobody;
    m_uiHolds = false;
    m_changed.notify_all();
}

void EngineThread::request(const void* owner, Job job) {
    std::lock_guard lock(m_mutex);
    m_jobs[owner] = std::move(job);
    m_changed.notify_all();
}

void EngineThread::cancel(const void* owner) {
    std::lock_guard lock(m_mutex);
    m_jobs.erase(owner);
}

std::vector<EngineThread*> EngineThread::notHeld() {
    std::vector<EngineThread*> threads;
    for (EngineThread* thread : allThreads())
        if (!thread->held()) threads.push_back(thread);
    return threads;
}

void EngineThread::letGoAll() {
    for (EngineThread* thread : allThreads()) thread->letGo();
}

void EngineThread::run() {
    const auto pause = [this] { return m_uiWaiting.load() || m_stop.load(); };
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_changed.wait(lock, [&] {
            return m_stop || (m_owner == Owner::Nobody && !m_uiWaiting && !m_jobs.empty());
        });
        if (m_stop) return;
        m_owner = Owner::Worker;
        const void* owner = m_jobs.begin()->first;
        Job job = std::move(m_jobs.begin()->second);
        m_jobs.erase(m_jobs.begin());
        lock.unlock();
        m_context.makeCurrent(&m_surface);
        bool done = true;
        try {
            done = job(pause);
        } catch (const std::exception& e) {
            logError(std::string("evaluation stopped: ") + e.what());
        }
        m_context.doneCurrent();
        lock.lock();
        // Stopped between two nodes: queued again, to go on from there. (Its owner cannot have
        // asked anew meanwhile: asking needs the engine, which this thread had.)
        if (!done) m_jobs.try_emplace(owner, std::move(job));
        m_owner = Owner::Nobody;
        m_changed.notify_all();
    }
}

}  // namespace gratin::workbench
