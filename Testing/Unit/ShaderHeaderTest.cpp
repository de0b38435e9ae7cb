#include <gtest/gtest.h>

#include "gratin/engine/generic/ShaderHeader.h"

using namespace gratin;

TEST(ShaderHeader, Figure6Header) {
    const std::string header =
        imageFragmentHeader({"420 core", {"img1", "img2"}, {"maxColor"}, nullptr});
    EXPECT_EQ(header,
              "#version 420 core\n"
              "layout(location = 0) out vec4 maxColor;\n"
              "uniform sampler2D img1;\n"
              "uniform vec2 img1_cellSize;\n"
              "uniform float img1_zFactor;\n"
              "uniform vec2 img1_range;\n"
              "uniform sampler2D img2;\n"
              "uniform vec2 img2_cellSize;\n"
              "uniform float img2_zFactor;\n"
              "uniform vec2 img2_range;\n"
              "uniform float time;\n"
              "uniform int frame;\n"
              "in vec2 texcoord;\n");
    EXPECT_EQ(lineCount(header), 13);
}

TEST(ShaderHeader, InputMetadataNamesAreTakenForThoseInputsOnly) {
    EXPECT_TRUE(isInputMetadataName("dem_cellSize", {"img", "dem"}));
    EXPECT_TRUE(isInputMetadataName("dem_range", {"dem"}));
    EXPECT_FALSE(isInputMetadataName("dem_cellSize", {"img"}));
    EXPECT_FALSE(isInputMetadataName("cellSize", {"dem"}));
}

TEST(ShaderHeader, OneUniformPerParameterAndOneOutputPerTarget) {
    ParameterSet params;
    params.add(Parameter("a", ParameterType::Float));
    params.add(Parameter("tint", ParameterType::Color));
    params.add(Parameter("mode", ParameterType::Enum).setEnumItems({"a", "b"}));
    params.add(Parameter("xform", ParameterType::Mat4));
    const std::string header = imageFragmentHeader({"450 core", {}, {"normal", "depth"}, &params});
    EXPECT_EQ(header,
              "#version 450 core\n"
              "layout(location = 0) out vec4 normal;\n"
              "layout(location = 1) out vec4 depth;\n"
              "uniform float a;\n"
              "uniform vec4 tint;\n"
              "uniform int mode;\n"
              "uniform mat4 xform;\n"
              "uniform float time;\n"
              "uniform int frame;\n"
              "in vec2 texcoord;\n");
}

TEST(ShaderHeader, DefaultBodyCopiesTheFirstInput) {
    EXPECT_EQ(defaultImageBody({"src", "other"}, {"out0", "out1"}),
              "void main() {\n"
              "    out0 = texture(src, texcoord);\n"
              "    out1 = texture(src, texcoord);\n"
              "}\n");
    EXPECT_EQ(defaultImageBody({}, {"o"}), "void main() {\n    o = vec4(texcoord, 0.0, 1.0);\n}\n");
}
