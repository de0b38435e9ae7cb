#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>
#include <vector>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/GlObject.h"

namespace gratin::gl {

/** @brief Measured cost of one node's apply(): the last run's, and the median of the last
 *         NodeTimer::kRecent runs, which a slow first run (the shader's compile) or a stray
 *         one does not move. */
struct NodeTiming {
    double gpuMilliseconds = 0.0;  ///< GPU time between the start and end of apply() (timestamps)
    double cpuMilliseconds = 0.0;  ///< wall time apply() took on the calling thread
    double gpuMedianMilliseconds = 0.0;
    double cpuMedianMilliseconds = 0.0;
    std::uint64_t samples = 0;    ///< GPU measurements received so far
    std::size_t outputBytes = 0;  ///< texture bytes of the outputs after the last apply()
};

/**
 * @brief Times each node of a graph (Graph::setApplyObserver): GPU timestamps before and after
 *        every apply(), read back later without stalling — collect() takes only the results the
 *        GPU has already made available, so a frame never waits for the GPU. Queries belong to
 *        the context current at evaluation; call collect() with that context current.
 */
class NodeTimer final : public ApplyObserver {
public:
    /** @brief How many of the last runs the medians are of. */
    static constexpr std::size_t kRecent = 16;

    NodeTimer() = default;
    ~NodeTimer() override;
    NodeTimer(const NodeTimer&) = delete;
    NodeTimer& operator=(const NodeTimer&) = delete;

    void beforeApply(const Node& node) override;
    void afterApply(const Node& node) override;

    /** @brief Reads the queries whose results are available; returns how many arrived. */
    int collect();
    /** @brief Timing of @p node, nullopt before its first GPU measurement. */
    std::optional<NodeTiming> timing(NodeId node) const;
    const std::unordered_map<NodeId, NodeTiming>& timings() const { return m_timings; }
    /** @brief Queries issued and not yet read. */
    std::size_t pending() const { return m_pending.size(); }
    /** @brief Forgets every timing (a new pipeline); pending queries are dropped. */
    void reset();

private:
    struct Pending {
        NodeId node;
        GLuint start, end;  // GL_TIMESTAMP queries around apply()
    };
    GLuint takeQuery();

    std::vector<GLuint> m_free;
    std::deque<Pending> m_pending;
    std::unordered_map<NodeId, NodeTiming> m_timings;
    struct Recent {
        std::deque<double> gpu, cpu;  // the last kRecent measurements, oldest first
    };
    std::unordered_map<NodeId, Recent> m_recent;
    std::optional<NodeId> m_running;
    GLuint m_runningQuery = 0;
    std::chrono::steady_clock::time_point m_cpuStart;
};

}  // namespace gratin::gl
