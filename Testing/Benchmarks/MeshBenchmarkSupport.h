#pragma once

#include <vector>

#include "gratin/engine/gl/Texture.h"

namespace gratin::testing {

/** @brief A g-buffer of view-space normals and positions (outputs "normal" and "position"), as
 *         Examples/pipelines/deferred-shading.gratin draws it. */
extern const char* const kGBufferVertex;
extern const char* const kGBufferFragment;

/** @brief Pixels of @p texture whose alpha is above 0.5: what a mesh covers. */
int coveredPixels(const gl::Texture2D& texture);

/** @brief The median of @p values (the upper one of an even count). */
double median(std::vector<double> values);

/** @brief Makes the engine's context current again when it goes out of scope: GL objects of the
 *         engine declared before it are then deleted in their own context. */
struct EngineContextBack {
    ~EngineContextBack();
};

}  // namespace gratin::testing
