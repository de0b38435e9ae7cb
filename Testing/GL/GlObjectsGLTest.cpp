#include <gtest/gtest.h>

#include "GlTestContext.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/gl/Framebuffer.h"
#include "gratin/engine/gl/Program.h"
#include "gratin/engine/gl/Texture.h"

using namespace gratin;

TEST(GlObjects, MoveTransfersOwnershipAndEmptiesTheSource) {
    GRATIN_REQUIRE_CONTEXT();
    gl::Texture2D a(4, 4);
    const GLuint id = a.id();
    ASSERT_NE(id, 0u);
    gl::Texture2D b(std::move(a));
    EXPECT_EQ(a.id(), 0u);
    EXPECT_EQ(b.id(), id);
    gl::Texture2D c(gl::NoCreate);
    c = std::move(b);
    EXPECT_EQ(c.id(), id);
    EXPECT_TRUE(glIsTexture(id));
    { gl::Texture2D dying(std::move(c)); }
    EXPECT_FALSE(glIsTexture(id)) << "deleted exactly when its owner died";
}

TEST(GlObjects, FramebufferTakesUpToEightTargets) {
    GRATIN_REQUIRE_CONTEXT();
    std::vector<gl::Texture2D> textures;
    for (int i = 0; i < 9; ++i) textures.emplace_back(8, 8);
    std::vector<const gl::Texture2D*> eight, nine;
    for (int i = 0; i < 9; ++i) (i < 8 ? eight : nine).push_back(&textures[std::size_t(i)]);
    nine.insert(nine.begin(), eight.begin(), eight.end());
    EXPECT_NO_THROW(gl::Framebuffer{eight});
    EXPECT_THROW(gl::Framebuffer{nine}, Error);
}

TEST(GlObjects, ProgramBuildReportsErrorsAsValues) {
    GRATIN_REQUIRE_CONTEXT();
    auto result =
        gl::Program::build({{gl::ShaderStage::Fragment,
                             "#version 450 core\nout vec4 c;\nvoid main() { c = nope; }\n"}});
    EXPECT_FALSE(result.ok());
    ASSERT_FALSE(result.messages.empty());
    EXPECT_EQ(result.messages.front().line, 3);
    EXPECT_TRUE(result.messages.front().isError);
}

TEST(GlObjects, DebugOutputReachesTheEngineLog) {
    GRATIN_REQUIRE_CONTEXT();
    std::vector<std::string> messages;
    const LogSink previous = setLogSink([&](LogLevel level, const std::string& message) {
        if (level == LogLevel::Error) messages.push_back(message);
    });
    glEnable(GL_TEXTURE_2D);  // not an enable of the core profile: GL_INVALID_ENUM
    glGetError();
    setLogSink(previous);
    ASSERT_FALSE(messages.empty()) << "the test context is a debug context; KHR_debug must report";
    EXPECT_NE(messages.front().find("GL ["), std::string::npos) << messages.front();
}
