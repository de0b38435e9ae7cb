#include <gtest/gtest.h>

#include "GlTestContext.h"
#include "gratin/engine/Error.h"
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
    auto result = gl::Program::build({{gl::ShaderStage::Fragment,
                                       "#version 450 core\nout vec4 c;\nvoid main() { c = nope; }\n"}});
    EXPECT_FALSE(result.ok());
    ASSERT_FALSE(result.messages.empty());
    EXPECT_EQ(result.messages.front().line, 3);
    EXPECT_TRUE(result.messages.front().isError);
}

TEST(ShaderLog, ParsesTheCommonDriverFormats) {
    auto mesa = gl::parseShaderLog(gl::ShaderStage::Fragment, "0:12(5): error: `x' undeclared\n");
    ASSERT_EQ(mesa.size(), 1u);
    EXPECT_EQ(mesa[0].line, 12);
    EXPECT_EQ(mesa[0].text, "`x' undeclared");
    auto nvidia = gl::parseShaderLog(gl::ShaderStage::Vertex,
                                     "0(7) : error C1008: undefined variable \"x\"\n0(9) : warning C7022: unrecognized profile\n");
    ASSERT_EQ(nvidia.size(), 2u);
    EXPECT_EQ(nvidia[0].line, 7);
    EXPECT_TRUE(nvidia[0].isError);
    EXPECT_EQ(nvidia[1].line, 9);
    EXPECT_FALSE(nvidia[1].isError);
    auto other = gl::parseShaderLog(gl::ShaderStage::Fragment, "ERROR: 0:4: 'x' : undeclared identifier\n");
    ASSERT_EQ(other.size(), 1u);
    EXPECT_EQ(other[0].line, 4);
}
