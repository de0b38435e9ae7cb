#pragma once

#include <string>

#include "gratin/engine/gl/VertexArray.h"

namespace gratin::gl {

/**
 * @brief Draws one triangle covering the viewport, its vertices made from gl_VertexID (no vertex
 *        buffer). The matching vertex shader writes `out vec2 texcoord` in [0,1].
 */
class FullscreenTriangle {
public:
    /** @brief The vertex shader, with the same `#version` as the stage it is linked with. */
    static std::string vertexShader(const std::string& glslVersion);
    void draw() const;

private:
    VertexArray m_vao;
};

}  // namespace gratin::gl
