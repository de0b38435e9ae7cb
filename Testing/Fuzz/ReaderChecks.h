#pragma once
// What every reader's result must satisfy once it returned (instead of throwing Error): the
// invariants the GPU upload relies on.

#include "FuzzSupport.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Image.h"

namespace gratin::fuzzing {

inline void checkImage(const Image& image, const std::string& what) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        finding(what + ": an image of " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " with " + std::to_string(image.pixels.size()) +
                " floats");
}

/** @brief Runs @p check (one that throws Error), turning its Error into a finding. */
template <typename Check>
void expectValid(const std::string& what, Check&& check) {
    try {
        check();
    } catch (const Error& e) {
        finding(what + " returned a result that fails its own check: " + e.what());
    }
}

}  // namespace gratin::fuzzing
