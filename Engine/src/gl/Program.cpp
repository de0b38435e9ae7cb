#include "gratin/engine/gl/Program.h"

#include <atomic>
#include <glm/gtc/type_ptr.hpp>
#include <regex>
#include <sstream>

#include "gratin/engine/core/Error.h"

namespace gratin::gl {
namespace {

GLenum toGl(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex:
            return GL_VERTEX_SHADER;
        case ShaderStage::TessControl:
            return GL_TESS_CONTROL_SHADER;
        case ShaderStage::TessEvaluation:
            return GL_TESS_EVALUATION_SHADER;
        case ShaderStage::Geometry:
            return GL_GEOMETRY_SHADER;
        case ShaderStage::Fragment:
            return GL_FRAGMENT_SHADER;
    }
    return GL_FRAGMENT_SHADER;
}

/** The info log of a shader or a program, through the matching pair of GL getters. */
template <class GetLength, class GetLog>
std::string infoLog(GLuint object, GetLength getLength, GetLog getLog) {
    GLint length = 0;
    getLength(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    getLog(object, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

std::string shaderLog(GLuint shader) {
    return infoLog(shader, glGetShaderiv, glGetShaderInfoLog);
}
std::string programLog(GLuint program) {
    return infoLog(program, glGetProgramiv, glGetProgramInfoLog);
}

bool mentionsError(const std::string& kind) {
    return kind.find("rror") != std::string::npos || kind.find("RROR") != std::string::npos;
}

}  // namespace

std::vector<ShaderMessage> parseShaderLog(ShaderStage stage, const std::string& log) {
    // Mesa:   0:12(3): error: ...        NVIDIA: 0(12) : error C1008: ...
    // Others: ERROR: 0:12: ...
    static const std::regex mesa(R"(^\s*\d+:(\d+)\(\d+\):\s*(\w+)\s*:?\s*(.*)$)");
    static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(\w+)\s*\w*\s*:?\s*(.*)$)");
    static const std::regex other(R"(^\s*(\w+)\s*:\s*\d+:(\d+)\s*:\s*(.*)$)");
    std::vector<ShaderMessage> messages;
    std::istringstream lines(log);
    std::string line;
    std::smatch m;
    while (std::getline(lines, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        ShaderMessage msg;
        msg.stage = stage;
        if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
            msg.line = std::stoi(m[1]);
            msg.isError = mentionsError(m[2]);
            msg.text = m[3];
        } else if (std::regex_match(line, m, other)) {
            msg.line = std::stoi(m[2]);
            msg.isError = mentionsError(m[1]);
            msg.text = m[3];
        } else {
            msg.isError = line.find("warning") == std::string::npos;
            msg.text = line;
        }
        messages.push_back(std::move(msg));
    }
    return messages;
}

Program Program::buildOrThrow(const std::vector<ShaderSource>& sources, const std::string& what) {
    ProgramBuildResult built = build(sources);
    if (built.ok()) return std::move(built.program);
    std::string messages;
    for (const ShaderMessage& m : built.messages)
        messages += std::string("\n  ") + toString(m.stage) +
                    (m.line > 0 ? " line " + std::to_string(m.line) : "") + ": " + m.text;
    throw Error(what + " does not compile:" + messages);
}

namespace {
std::atomic<std::uint64_t> g_builds{0};
}  // namespace

std::uint64_t Program::buildCount() {
    return g_builds;
}

ProgramBuildResult Program::build(const std::vector<ShaderSource>& sources) {
    ++g_builds;
    ProgramBuildResult result;
    std::vector<GLuint> shaders;
    bool compiled = true;
    for (const ShaderSource& source : sources) {
        GLuint shader = glCreateShader(toGl(source.stage));
        const char* text = source.code.c_str();
        glShaderSource(shader, 1, &text, nullptr);
        glCompileShader(shader);
        GLint status = GL_FALSE;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &status);
        auto messages = parseShaderLog(source.stage, shaderLog(shader));
        if (status != GL_TRUE) {
            compiled = false;
            // A failing compile with an empty log still has to say something.
            if (messages.empty())
                messages.push_back({source.stage, -1, true, false, "compilation failed"});
        }
        result.messages.insert(result.messages.end(), messages.begin(), messages.end());
        shaders.push_back(shader);
    }
    if (compiled) {
        GLuint program = glCreateProgram();
        for (GLuint shader : shaders) glAttachShader(program, shader);
        glLinkProgram(program);
        GLint status = GL_FALSE;
        glGetProgramiv(program, GL_LINK_STATUS, &status);
        const ShaderStage last = sources.empty() ? ShaderStage::Fragment : sources.back().stage;
        for (ShaderMessage& msg : parseShaderLog(last, programLog(program))) {
            msg.fromLinker = true;
            msg.isError = status != GL_TRUE && msg.isError;
            result.messages.push_back(std::move(msg));
        }
        for (GLuint shader : shaders) glDetachShader(program, shader);
        if (status == GL_TRUE) {
            result.program = Program(program);
        } else {
            if (result.messages.empty())
                result.messages.push_back({last, -1, true, true, "link failed"});
            glDeleteProgram(program);
        }
    }
    for (GLuint shader : shaders) glDeleteShader(shader);
    return result;
}

GLint Program::uniformLocation(const std::string& name) const {
    auto it = m_locations.find(name);
    if (it != m_locations.end()) return it->second;
    const GLint location = glGetUniformLocation(id(), name.c_str());
    m_locations.emplace(name, location);
    return location;
}

void Program::setUniform(const std::string& name, float v) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform1f(id(), l, v);
}

void Program::setUniform(const std::string& name, int v) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform1i(id(), l, v);
}

void Program::setUniform(const std::string& name, glm::ivec2 v) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform2i(id(), l, v.x, v.y);
}

void Program::setUniform(const std::string& name, glm::vec2 v) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform2f(id(), l, v.x, v.y);
}

void Program::setUniform(const std::string& name, glm::vec3 v) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform3f(id(), l, v.x, v.y, v.z);
}

void Program::setUniform(const std::string& name, glm::vec4 v) const {
    if (const GLint l = uniformLocation(name); l >= 0)
        glProgramUniform4f(id(), l, v.x, v.y, v.z, v.w);
}

void Program::setUniform(const std::string& name, const glm::mat3& v) const {
    if (const GLint l = uniformLocation(name); l >= 0)
        glProgramUniformMatrix3fv(id(), l, 1, GL_FALSE, glm::value_ptr(v));
}

void Program::setUniform(const std::string& name, const glm::mat4& v) const {
    if (const GLint l = uniformLocation(name); l >= 0)
        glProgramUniformMatrix4fv(id(), l, 1, GL_FALSE, glm::value_ptr(v));
}

void Program::setUniformVec3Array(const std::string& name, const float* xyz, int count) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform3fv(id(), l, count, xyz);
}

void Program::setUniformFloatArray(const std::string& name, const float* values, int count) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform1fv(id(), l, count, values);
}

void Program::setUniformVec4Array(const std::string& name, const float* xyzw, int count) const {
    if (const GLint l = uniformLocation(name); l >= 0) glProgramUniform4fv(id(), l, count, xyzw);
}

void Program::setUniform(const Parameter& p) const {
    const GLint l = uniformLocation(p.name());
    if (l < 0) return;  // declared but unused: the compiler removed it
    const auto& v = p.value();
    auto f = [&](int i) { return float(v[std::size_t(i)]); };
    auto n = [&](int i) { return GLint(v[std::size_t(i)]); };
    switch (p.type()) {
        case ParameterType::Float:
            glProgramUniform1f(id(), l, f(0));
            break;
        case ParameterType::Vec2:
            glProgramUniform2f(id(), l, f(0), f(1));
            break;
        case ParameterType::Vec3:
            glProgramUniform3f(id(), l, f(0), f(1), f(2));
            break;
        case ParameterType::Vec4:
        case ParameterType::Color:
            glProgramUniform4f(id(), l, f(0), f(1), f(2), f(3));
            break;
        case ParameterType::Int:
        case ParameterType::Bool:
        case ParameterType::Enum:
            glProgramUniform1i(id(), l, n(0));
            break;
        case ParameterType::IVec2:
            glProgramUniform2i(id(), l, n(0), n(1));
            break;
        case ParameterType::IVec3:
            glProgramUniform3i(id(), l, n(0), n(1), n(2));
            break;
        case ParameterType::IVec4:
            glProgramUniform4i(id(), l, n(0), n(1), n(2), n(3));
            break;
        case ParameterType::Mat4: {
            float m[16];
            for (int i = 0; i < 16; ++i) m[i] = f(i);  // column-major, as GLSL
            glProgramUniformMatrix4fv(id(), l, 1, GL_FALSE, m);
            break;
        }
    }
}

}  // namespace gratin::gl
