#include <gtest/gtest.h>

#include "gratin/engine/gl/Program.h"

using namespace gratin;

TEST(ShaderLog, ParsesTheCommonDriverFormats) {
    auto mesa = gl::parseShaderLog(gl::ShaderStage::Fragment, "0:12(5): error: `x' undeclared\n");
    ASSERT_EQ(mesa.size(), 1u);
    EXPECT_EQ(mesa[0].line, 12);
    EXPECT_EQ(mesa[0].text, "`x' undeclared");
    auto nvidia = gl::parseShaderLog(gl::ShaderStage::Vertex,
                                     "0(7) : error C1008: undefined variable \"x\"\n0(9) : warning "
                                     "C7022: unrecognized profile\n");
    ASSERT_EQ(nvidia.size(), 2u);
    EXPECT_EQ(nvidia[0].line, 7);
    EXPECT_TRUE(nvidia[0].isError);
    EXPECT_EQ(nvidia[1].line, 9);
    EXPECT_FALSE(nvidia[1].isError);
    auto other =
        gl::parseShaderLog(gl::ShaderStage::Fragment, "ERROR: 0:4: 'x' : undeclared identifier\n");
    ASSERT_EQ(other.size(), 1u);
    EXPECT_EQ(other[0].line, 4);
}
