#include <gtest/gtest.h>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Parameter.h"
#include "gratin/engine/core/Text.h"

using namespace gratin;

TEST(Parameter, EveryTypeHasAGlslTypeAndComponentCount) {
    const std::pair<ParameterType, const char*> expected[] = {
        {ParameterType::Float, "float"}, {ParameterType::Int, "int"},
        {ParameterType::Bool, "bool"},   {ParameterType::Vec2, "vec2"},
        {ParameterType::Vec3, "vec3"},   {ParameterType::Vec4, "vec4"},
        {ParameterType::IVec2, "ivec2"}, {ParameterType::IVec3, "ivec3"},
        {ParameterType::IVec4, "ivec4"}, {ParameterType::Color, "vec4"},
        {ParameterType::Enum, "int"},    {ParameterType::Mat4, "mat4"}};
    for (const auto& [type, glsl] : expected) {
        EXPECT_STREQ(glslType(type), glsl);
        EXPECT_EQ(parameterTypeFromString(toString(type)), type);
    }
    EXPECT_EQ(componentCount(ParameterType::Mat4), 16);
    EXPECT_EQ(componentCount(ParameterType::Color), 4);
    EXPECT_FALSE(parameterTypeFromString("double"));
}

TEST(Parameter, FormatsShortestExactText) {
    Parameter p("v", ParameterType::Vec3);
    p.setValue({0.1, 2.0, -3.25});
    EXPECT_EQ(p.formatValue(), "0.1 2 -3.25");
    const Parameter::Components stored = p.value();
    p.setValue(p.parse(p.formatValue()));
    EXPECT_EQ(p.value(), stored) << "text round trip keeps the exact stored value";
    Parameter b("flag", ParameterType::Bool);
    b.setValue({1});
    EXPECT_EQ(b.formatValue(), "true");
    Parameter m("m", ParameterType::Mat4);
    EXPECT_EQ(m.formatValue(), "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1") << "defaults to identity";
}

TEST(Parameter, RoundsToItsType) {
    Parameter i("n", ParameterType::IVec2);
    i.setValue({1.6, -2.4});
    EXPECT_EQ(i.formatValue(), "2 -2");
    Parameter f("f", ParameterType::Float);
    f.setValue({0.1});
    EXPECT_EQ(f.component(0), double(0.1f)) << "float precision, as the GPU sees it";
}

TEST(Parameter, RejectsTextOfTheWrongType) {
    Parameter f("f", ParameterType::Float);
    EXPECT_THROW(f.parse("abc"), Error);
    EXPECT_THROW(f.parse("1 2"), Error);
    EXPECT_THROW(f.parse(""), Error);
    EXPECT_THROW(f.parse("nan"), Error);
    Parameter i("i", ParameterType::Int);
    EXPECT_THROW(i.parse("1.5"), Error);
    Parameter v("v", ParameterType::Vec4);
    try {
        v.parse("1 2 3");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("expects 4 numbers"), std::string::npos) << e.what();
    }
}

TEST(Parameter, EnumAcceptsIndexOrItemName) {
    Parameter e("mode", ParameterType::Enum);
    e.setEnumItems({"add", "multiply", "screen"});
    EXPECT_EQ(e.parse("screen"), std::vector<double>{2});
    EXPECT_EQ(e.parse("1"), std::vector<double>{1});
    EXPECT_THROW(e.parse("3"), Error);
    EXPECT_THROW(e.parse("overlay"), Error);
}

TEST(ParameterSet, NotifiesChangesAndRefusesBadNames) {
    ParameterSet set;
    int changes = 0;
    set.setChangeCallback([&](const Parameter&) { ++changes; });
    set.add(Parameter("gain", ParameterType::Float));
    set.setValueFromText("gain", "2");
    EXPECT_EQ(changes, 1);
    EXPECT_EQ(set.at("gain").component(0), 2.0);
    EXPECT_THROW(set.add(Parameter("gain", ParameterType::Int)), Error);
    EXPECT_THROW(set.add(Parameter("2x", ParameterType::Int)), Error);
    EXPECT_NO_THROW(set.add(Parameter("inverse", ParameterType::Bool)))
        << "plugins may use any identifier";
    EXPECT_FALSE(isGlslIdentifier("inverse")) << "but not a generic node, whose header declares it";
    EXPECT_FALSE(isGlslIdentifier("gl_Position"));
    EXPECT_TRUE(isGlslIdentifier("gain2"));
    EXPECT_THROW(set.setValue("missing", {1}), Error);
}

TEST(Text, ByteCountsReadForPeopleWithThreeSignificantDigits) {
    EXPECT_EQ(formatBytes(0), "0 B");
    EXPECT_EQ(formatBytes(1023), "1023 B");
    EXPECT_EQ(formatBytes(1024), "1 KiB");
    EXPECT_EQ(formatBytes(12800), "12.5 KiB");
    EXPECT_EQ(formatBytes(std::size_t(3.42 * 1024 * 1024)), "3.42 MiB");
    EXPECT_EQ(formatBytes(std::size_t(5) << 30), "5 GiB");
    EXPECT_EQ(formatBytes(1024000), "1000 KiB");  // not 1e+03
    EXPECT_EQ(formatBytes(1048575), "1 MiB");
    EXPECT_EQ(formatBytes(std::size_t(286.14 * 1024 * 1024)), "286 MiB");
}

TEST(Text, SplitIsJoinsInverseAndKeepsEmptyPieces) {
    EXPECT_EQ(split("a,,b", ','), (std::vector<std::string>{"a", "", "b"}));
    EXPECT_EQ(split("", ','), (std::vector<std::string>{""}));
    EXPECT_EQ(split("x\n", '\n'), (std::vector<std::string>{"x", ""}));
    EXPECT_EQ(join(split("4,8,12", ','), ","), "4,8,12");
}
