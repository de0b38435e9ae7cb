#pragma once

#include "gratin/engine/gl/HeadlessContext.h"

namespace gratin::testing {

/** @brief The benchmarks' headless context, made once on first use and kept until exit. The
 *         main() of GlBenchmarkMain.cpp makes it before any benchmark and records its renderer;
 *         a benchmark that also draws in another context makes it current again. */
gl::HeadlessContext& benchmarkContext();

}  // namespace gratin::testing
