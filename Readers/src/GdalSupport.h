#pragma once

#include <string>

namespace gratin::readers {

/** @brief Registers GDAL's drivers once per process. */
void ensureGdalRegistered();

/**
 * @brief Collects what GDAL reports while it lives (instead of GDAL printing to stderr), so that
 *        an Error can say why a read or a write failed. GDAL's handler stack is per thread.
 */
class GdalMessages {
public:
    GdalMessages();
    ~GdalMessages();
    GdalMessages(const GdalMessages&) = delete;
    GdalMessages& operator=(const GdalMessages&) = delete;

    /** @brief The failures reported so far, "; "-separated; "" when none. */
    const std::string& failures() const { return m_failures; }
    /** @brief Forgets the failures so far (those of opening a file whose open succeeded: an
     *         unreadable .aux.xml beside it, say), so that later checks see only their own. */
    void clear() {
        m_failures.clear();
        m_count = 0;
    }
    /** @brief @p fallback followed by GDAL's own failure messages, when it gave any. */
    std::string explain(const std::string& fallback) const;

private:
    static void handle(int errorClass, int code, const char* message);
    static constexpr int kKept = 5;  ///< messages kept; the rest are counted
    std::string m_failures;
    long m_count = 0;
};

}  // namespace gratin::readers
