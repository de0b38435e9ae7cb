#pragma once

namespace gratin::gl {

/** @brief Routes KHR_debug messages of the current context to the engine log (synchronously,
 *         so a message arrives next to the call that caused it). No-op without KHR_debug. */
void enableDebugOutput();

}  // namespace gratin::gl
