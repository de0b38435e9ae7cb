#pragma once

#include <gtest/gtest.h>

#include "gratin/engine/gl/HeadlessContext.h"

namespace gratin::testing {

/** @brief The process-wide headless context, nullptr when none could be made (reason kept). */
gl::HeadlessContext* sharedContext();
const std::string& contextFailure();
/** @brief True when GRATIN_REQUIRE_GL=1: a missing context fails instead of skipping. */
bool contextRequired();

}  // namespace gratin::testing

/** Skips the test (or fails it when GRATIN_REQUIRE_GL=1) when no GL context exists. */
#define GRATIN_REQUIRE_CONTEXT()                                                          \
    do {                                                                                  \
        if (!::gratin::testing::sharedContext()) {                                        \
            if (::gratin::testing::contextRequired())                                     \
                FAIL() << "no OpenGL context: " << ::gratin::testing::contextFailure();   \
            GTEST_SKIP() << "no OpenGL context: " << ::gratin::testing::contextFailure(); \
        }                                                                                 \
    } while (false)
