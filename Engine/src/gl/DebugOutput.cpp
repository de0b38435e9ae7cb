#include "gratin/engine/gl/DebugOutput.h"

#include <epoxy/gl.h>

#include <string>

#include "gratin/engine/core/Log.h"

namespace gratin::gl {
namespace {

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void*) {
    // Compile errors reach the user through the node's shader messages already.
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION || source == GL_DEBUG_SOURCE_SHADER_COMPILER)
        return;
    LogLevel level = LogLevel::Debug;
    if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH)
        level = LogLevel::Error;
    else if (severity == GL_DEBUG_SEVERITY_MEDIUM)
        level = LogLevel::Warning;
    log(level, "GL [" + std::to_string(id) + "] " + std::string(message, std::size_t(length)));
}

}  // namespace

void enableDebugOutput() {
    if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, nullptr);
}

}  // namespace gratin::gl
