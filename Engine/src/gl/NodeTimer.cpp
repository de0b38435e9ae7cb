#include "gratin/engine/gl/NodeTimer.h"

#include <algorithm>
#include <vector>

#include "gratin/engine/gl/Texture.h"

namespace gratin::gl {
namespace {

/** Adds @p value to the last measurements @p recent (at most NodeTimer::kRecent) and returns
 *  their median (the mean of the middle two for an even count). */
double pushAndMedian(std::deque<double>& recent, double value) {
    recent.push_back(value);
    if (recent.size() > NodeTimer::kRecent) recent.pop_front();
    std::vector<double> sorted(recent.begin(), recent.end());
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

}  // namespace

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
    // Two timestamps rather than a GL_TIME_ELAPSED query: llvmpipe answers the latter with a
    // raw timestamp when the node issued no draw.
    glQueryCounter(m_runningQuery, GL_TIMESTAMP);
    m_cpuStart = std::chrono::steady_clock::now();
}

void NodeTimer::afterApply(const Node& node) {
    if (m_running != node.id()) return;
    const auto cpu = std::chrono::steady_clock::now() - m_cpuStart;
    const GLuint end = takeQuery();
    glQueryCounter(end, GL_TIMESTAMP);
    NodeTiming& t = m_timings[node.id()];
    t.cpuMilliseconds = std::chrono::duration<double, std::milli>(cpu).count();
    t.cpuMedianMilliseconds = pushAndMedian(m_recent[node.id()].cpu, t.cpuMilliseconds);
    t.outputBytes = 0;
    for (int port = 0; port < node.outputCount(); ++port)
        if (const Texture2D* texture = node.outputTexture(port)) t.outputBytes += texture->bytes();
    m_pending.push_back({node.id(), m_runningQuery, end});
    m_running.reset();
}

int NodeTimer::collect() {
    int arrived = 0;
    // Results become available in submission order, so the first unavailable one ends the scan.
    while (!m_pending.empty()) {
        const Pending p = m_pending.front();
        GLint available = GL_FALSE;
        glGetQueryObjectiv(p.end, GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) break;
        GLuint64 start = 0, end = 0;
        glGetQueryObjectui64v(p.start, GL_QUERY_RESULT, &start);
        glGetQueryObjectui64v(p.end, GL_QUERY_RESULT, &end);
        NodeTiming& t = m_timings[p.node];
        t.gpuMilliseconds = end > start ? double(end - start) * 1e-6 : 0.0;
        t.gpuMedianMilliseconds = pushAndMedian(m_recent[p.node].gpu, t.gpuMilliseconds);
        ++t.samples;
        m_free.push_back(p.start);
        m_free.push_back(p.end);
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
    for (const Pending& p : m_pending) {
        m_free.push_back(p.start);
        m_free.push_back(p.end);
    }
    m_pending.clear();
    m_timings.clear();
    m_recent.clear();
    m_running.reset();
}

}  // namespace gratin::gl
