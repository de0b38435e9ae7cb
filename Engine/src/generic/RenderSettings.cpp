#include "gratin/engine/generic/RenderSettings.h"

namespace gratin {
namespace {

template <class E, std::size_t N>
std::optional<E> fromString(const char* const (&names)[N], const std::string& text) {
    for (std::size_t i = 0; i < N; ++i)
        if (text == names[i]) return static_cast<E>(i);
    return std::nullopt;
}

constexpr const char* kBlends[] = {"none", "add", "alpha"};
constexpr const char* kDepths[] = {"less", "lequal", "greater", "always", "off"};
constexpr const char* kFilters[] = {"nearest", "linear"};
constexpr const char* kWraps[] = {"clamp", "repeat", "mirror", "border"};

}  // namespace

const char* toString(Blend b) { return kBlends[static_cast<int>(b)]; }
const char* toString(DepthTest d) { return kDepths[static_cast<int>(d)]; }
const char* toString(gl::Filter f) { return kFilters[static_cast<int>(f)]; }
const char* toString(gl::Wrap w) { return kWraps[static_cast<int>(w)]; }
std::optional<Blend> blendFromString(const std::string& t) { return fromString<Blend>(kBlends, t); }
std::optional<DepthTest> depthTestFromString(const std::string& t) { return fromString<DepthTest>(kDepths, t); }
std::optional<gl::Filter> filterFromString(const std::string& t) { return fromString<gl::Filter>(kFilters, t); }
std::optional<gl::Wrap> wrapFromString(const std::string& t) { return fromString<gl::Wrap>(kWraps, t); }

namespace gl {

void applyBlend(Blend blend) {
    if (blend == Blend::None) {
        glDisable(GL_BLEND);
        return;
    }
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    if (blend == Blend::Add) glBlendFunc(GL_ONE, GL_ONE);
    else glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void applyDepthTest(DepthTest depth) {
    if (depth == DepthTest::Off) {
        glDisable(GL_DEPTH_TEST);
        return;
    }
    glEnable(GL_DEPTH_TEST);
    const GLenum functions[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_ALWAYS};
    glDepthFunc(functions[static_cast<int>(depth)]);
}

void applySampling(const Texture2D& texture, Filter filter, Wrap wrap) {
    const bool mip = texture.levels() > 1;
    const GLint min = filter == Filter::Nearest ? (mip ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST)
                                                : (mip ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, min);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
    const GLint modes[] = {GL_CLAMP_TO_EDGE, GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER};
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, modes[static_cast<int>(wrap)]);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, modes[static_cast<int>(wrap)]);
}

}  // namespace gl
}  // namespace gratin
