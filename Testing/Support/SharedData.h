#pragma once

// The public data sets beside the repository (<repo>/../shared/data, see its SOURCES.md): a test
// that needs them skips without them on a user's machine, and fails where they must be there
// (GRATIN_REQUIRE_SHARED_DATA=1, set by .ci/run).
#include <cstdlib>
#include <filesystem>
#include <string>

namespace gratin::testing {

/** @brief <repo>/../shared/data, or the folder GRATIN_SHARED_DATA names. */
inline std::filesystem::path sharedDataDir() {
    const char* elsewhere = std::getenv("GRATIN_SHARED_DATA");
    return std::filesystem::path(elsewhere && *elsewhere ? elsewhere : GRATIN_SHARED_DATA_DIR)
        .lexically_normal();
}

inline bool sharedDataRequired() {
    const char* required = std::getenv("GRATIN_REQUIRE_SHARED_DATA");
    return required && std::string(required) == "1";
}

}  // namespace gratin::testing

/** Skips the test (fails it when GRATIN_REQUIRE_SHARED_DATA=1) when @p path does not exist. */
#define GRATIN_REQUIRE_SHARED_DATA(path)                                       \
    do {                                                                       \
        if (!std::filesystem::exists(path)) {                                  \
            if (::gratin::testing::sharedDataRequired())                       \
                FAIL() << "shared test data not found (required): " << (path); \
            GTEST_SKIP() << "shared test data not found: " << (path);          \
        }                                                                      \
    } while (false)
