#pragma once

#include "gratin/engine/gl/HeadlessContext.h"

namespace gratin::testing {

/** @brief The benchmarks' headless context, made once and current until exit. The main() of
 *         GlBenchmarkMain.cpp makes it before any benchmark and records its renderer. */
gl::HeadlessContext& benchmarkContext();

}  // namespace gratin::testing
