#include "gratin/engine/gl/NodeTimer.h"

namespace gratin::gl {

NodeTimer::~NodeTimer() {
    reset();
    if (!m_free.empty()) glDeleteQueries(GLsizei(m_free.size()), m_free.data());
}

GLuint NodeTimer::takeQuery() {
    if (m_free.empty()) {
        GLuint query = 0;
        glGenQueries(1, &query);
        return query;
    }
    const GLuint query = m_free.back();
    m_free.pop_back();
    return query;
}

void NodeTimer::beforeApply(const Node& node) {
    m_running = node.id();
    m_runningQuery = takeQuery();
    glBeginQuery(GL_TIME_ELAPSED, m_runningQuery);
    m_cpuStart = std::chrono::steady_clock::now();
}

void NodeTimer::afterApply(const Node& node) {
    if (m_running != node.id()) return;
    const auto cpu = std::chrono::steady_clock::now() - m_cpuStart;
    glEndQuery(GL_TIME_ELAPSED);
    m_timings[node.id()].cpuMilliseconds =
        std::chrono::duration<double, std::milli>(cpu).count();
    m_pending.push_back({node.id(), m_runningQuery});
    m_running.reset();
}

int NodeTimer::collect() {
    int arrived = 0;
    // Results become available in submission order, so the first unavailable one ends the scan.
    while (!m_pending.empty()) {
        const Pending p = m_pending.front();
        GLint available = GL_FALSE;
        glGetQueryObjectiv(p.query, GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) break;
        GLuint64 nanoseconds = 0;
        glGetQueryObjectui64v(p.query, GL_QUERY_RESULT, &nanoseconds);
        NodeTiming& t = m_timings[p.node];
        t.gpuMilliseconds = double(nanoseconds) * 1e-6;
        ++t.samples;
        m_free.push_back(p.query);
        m_pending.pop_front();
        ++arrived;
    }
    return arrived;
}

std::optional<NodeTiming> NodeTimer::timing(NodeId node) const {
    const auto it = m_timings.find(node);
    if (it == m_timings.end() || it->second.samples == 0) return std::nullopt;
    return it->second;
}

void NodeTimer::reset() {
    for (const Pending& p : m_pending) m_free.push_back(p.query);
    m_pending.clear();
    m_timings.clear();
    m_running.reset();
}

}  // namespace gratin::gl
