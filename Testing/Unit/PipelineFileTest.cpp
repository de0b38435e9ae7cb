#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "BuiltinRegistry.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

const NodeRegistry& registry() {
    return gratin::testing::builtinRegistry();
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const char* kValid = R"(<?xml version="1.0" encoding="UTF-8"?>
<gratin format="1" width="64" height="32">
  <timeline first="0" last="100" fps="25" frame="0" />
  <node type="gratin.generic.image" version="1" name="gen" x="1.5" y="-2">
    <parameter name="a" type="float" value="0.25" default="0.5" min="0" max="2" label="Gain" />
    <parameter name="mode" type="enum" value="1" default="0" min="0" max="1" items="add|mul" />
    <settings glsl="450 core">
      <output name="color" />
      <shader stage="fragment"><![CDATA[void main() { color = vec4(a); }
]]></shader>
    </settings>
  </node>
  <node type="gratin.generic.image" version="1" name="use" x="0" y="0">
    <size width="16" height="8" />
    <settings glsl="450 core">
      <input name="src" />
      <output name="result" />
      <shader stage="fragment"><![CDATA[void main() { result = texture(src, texcoord); }
]]></shader>
    </settings>
  </node>
  <connection from="gen" output="color" to="use" input="src" />
</gratin>
)";

/** Parses @p text, expecting an Error whose text names the file, @p line and @p element. */
void expectLoadError(const std::string& text, int line, const std::string& element,
                     const std::string& fragment) {
    try {
        parsePipeline(text, registry(), "bad.gratin");
        ADD_FAILURE() << "no error for: " << fragment;
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad.gratin:" + std::to_string(line) + ":"), std::string::npos) << what;
        if (!element.empty()) {
            EXPECT_NE(what.find("<" + element + ">"), std::string::npos) << what;
        }
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

}  // namespace

TEST(PipelineFile, ParsesNodesParametersSettingsAndConnections) {
    auto graph = parsePipeline(kValid, registry(), "valid.gratin");
    EXPECT_EQ(graph->nodeCount(), 2u);
    EXPECT_EQ(graph->defaultOutputSize(), (Size{64, 32}));
    auto& gen = dynamic_cast<GenericImageNode&>(*graph->findNode("gen"));
    EXPECT_EQ(gen.position().x, 1.5f);
    EXPECT_EQ(gen.parameters().at("a").component(0), 0.25);
    EXPECT_EQ(gen.parameters().at("a").defaultValue()[0], 0.5);
    EXPECT_EQ(gen.parameters().at("a").label(), "Gain");
    EXPECT_EQ(gen.parameters().at("mode").enumItems(), (std::vector<std::string>{"add", "mul"}));
    EXPECT_EQ(gen.outputNames(), std::vector<std::string>{"color"});
    EXPECT_EQ(gen.source(gl::ShaderStage::Fragment), "void main() { color = vec4(a); }\n");
    const Node& use = *graph->findNode("use");
    EXPECT_EQ(use.sizeOverride(), (Size{16, 8}));
    EXPECT_EQ(graph->source(use.id(), 0)->node, gen.id());
}

TEST(PipelineFile, LoadThenSaveIsByteIdentical) {
    auto graph = parsePipeline(kValid, registry());
    EXPECT_EQ(serializePipeline(*graph), kValid);
}

TEST(PipelineFile, ExamplesAndTestPipelinesAreInCanonicalForm) {
    // Load then save gives the same bytes: the settings serializer changes no file.
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(GRATIN_EXAMPLES_DIR) / "pipelines"))
        files.push_back(entry.path());
    for (const auto& entry : fs::directory_iterator(GRATIN_TEST_DATA_DIR))
        files.push_back(entry.path());
    int checked = 0;
    for (const fs::path& path : files) {
        if (path.extension() != ".gratin") continue;
        const std::string text = readFile(path);
        auto graph = parsePipeline(text, registry(), path.string());
        EXPECT_EQ(serializePipeline(*graph), text) << path;
        ++checked;
    }
    EXPECT_GE(checked, 15);
}

TEST(PipelineFile, SaveIsAtomicAndReloads) {
    const fs::path dir = fs::temp_directory_path() / ("gratin-save-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "p.gratin";
    {
        std::ofstream old(file);
        old << "previous contents";
    }
    auto graph = parsePipeline(kValid, registry());
    savePipeline(*graph, file.string());
    EXPECT_EQ(readFile(file), kValid);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
        << "no temporary file left behind";
    auto reloaded = loadPipeline(file.string(), registry());
    EXPECT_EQ(serializePipeline(*reloaded), kValid);
    EXPECT_THROW(savePipeline(*graph, (dir / "missing" / "p.gratin").string()), Error);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    fs::remove_all(dir);
}

TEST(PipelineFile, MissingFileIsAnError) {
    try {
        loadPipeline("/nonexistent/dir/p.gratin", registry());
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/p.gratin"), std::string::npos);
    }
}

TEST(PipelineFile, WhatIsNotAPipelineFileSaysWhatItIs) {
    auto expectMessage = [](const std::string& path, const std::string& message) {
        try {
            loadPipeline(path, registry());
            ADD_FAILURE() << path << " loaded";
        } catch (const Error& e) {
            EXPECT_EQ(e.context().file, path);
            EXPECT_EQ(e.message(), message);
        }
    };
    const fs::path dir = fs::path(::testing::TempDir()) / "not-a-pipeline";
    fs::create_directories(dir / "folder.gratin");
    expectMessage((dir / "folder.gratin").string(), "is a directory, not a pipeline file");
    expectMessage((dir / "absent.gratin").string(), "no such pipeline file");
    auto write = [&](const std::string& name, const std::string& bytes) {
        std::ofstream(dir / name, std::ios::binary) << bytes;
        return (dir / name).string();
    };
    expectMessage(write("empty.gratin", " \n"), "not a Gratin pipeline: the file is empty");
    expectMessage(write("mesh.gratin", "ply\nformat ascii 1.0\n"),
                  "not a Gratin pipeline: the file is not XML");
    expectMessage(write("image.gratin", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)),
                  "not a Gratin pipeline: the file is not XML (it holds binary data)");
    // UTF-16 is XML: it gets past the check to the root element.
    const std::string utf16("\xff\xfe<\0s\0v\0g\0/\0>\0", 14);
    expectMessage(write("utf16.gratin", utf16),
                  "not a Gratin pipeline: the root element is <svg>, expected <gratin>");
    expectMessage(write("other.gratin", "<svg/>"),
                  "not a Gratin pipeline: the root element is <svg>, expected <gratin>");
}

TEST(PipelineFile, MalformedXml) {
    expectLoadError(replaced(kValid, "<connection from", "<connection <from"), 22, "",
                    "malformed XML");
    expectLoadError("<gratin format=\"1\">\n  <node>\n</gratin>\n", 3, "", "malformed XML");
}

TEST(PipelineFile, UnknownNodeType) {
    expectLoadError(replaced(kValid, "gratin.generic.image\" version=\"1\" name=\"use\"",
                             "gratin.generic.imaje\" version=\"1\" name=\"use\""),
                    13, "node", "unknown node type 'gratin.generic.imaje'");
}

TEST(PipelineFile, UnsupportedVersionNamesTheInstalledOnes) {
    expectLoadError(
        replaced(kValid, "version=\"1\" name=\"gen\"", "version=\"7\" name=\"gen\""), 4, "node",
        "version 7 of node type 'gratin.generic.image' is not installed (installed: 1)");
}

TEST(PipelineFile, MissingPort) {
    expectLoadError(replaced(kValid, "input=\"src\"", "input=\"img3\""), 22, "connection",
                    "node 'use' has no input 'img3' (inputs: src)");
    expectLoadError(replaced(kValid, "output=\"color\"", "output=\"colour\""), 22, "connection",
                    "node 'gen' has no output 'colour' (outputs: color)");
    expectLoadError(replaced(kValid, "to=\"use\"", "to=\"nobody\""), 22, "connection",
                    "no node named 'nobody'");
}

TEST(PipelineFile, ValueOfTheWrongType) {
    expectLoadError(replaced(kValid, "value=\"0.25\"", "value=\"abc\""), 5, "parameter",
                    "parameter 'a' of type float expects 1 number, got 'abc'");
    expectLoadError(replaced(kValid, "type=\"float\"", "type=\"double\""), 5, "parameter",
                    "unknown type 'double'");
    expectLoadError(replaced(kValid, "width=\"64\"", "width=\"wide\""), 2, "gratin",
                    "attribute 'width' must be an integer");
    expectLoadError(replaced(kValid, "x=\"1.5\"", "x=\"left\""), 4, "node",
                    "attribute 'x' must be a number");
}

TEST(PipelineFile, CycleInTheFile) {
    std::string text = kValid;
    text = replaced(text, "      <output name=\"color\" />",
                    "      <input name=\"back\" />\n      <output name=\"color\" />");
    text = replaced(
        text, "</gratin>",
        "  <connection from=\"use\" output=\"result\" to=\"gen\" input=\"back\" />\n</gratin>");
    expectLoadError(text, 24, "connection", "would make a cycle");
}

TEST(PipelineFile, StructuralMistakes) {
    expectLoadError("<pipeline format=\"1\" />", 1, "pipeline", "not a Gratin pipeline");
    expectLoadError(replaced(kValid, "format=\"1\"", "format=\"9\""), 2, "gratin",
                    "format version 9 is not supported");
    expectLoadError(replaced(kValid, "name=\"use\"", "name=\"gen\""), 13, "node",
                    "two nodes are named 'gen'");
    expectLoadError(replaced(kValid, " name=\"use\"", ""), 13, "node", "missing attribute 'name'");
    expectLoadError(replaced(kValid, "<size width", "<sise width"), 14, "sise", "unknown element");
    expectLoadError(replaced(kValid, "stage=\"fragment\"><![CDATA[void main() { result",
                             "stage=\"geometry\"><![CDATA[void main() { result"),
                    18, "shader", "has no editable geometry stage");
    expectLoadError(replaced(kValid, "<input name=\"src\" />", "<input name=\"a b\" />"), 15,
                    "settings", "is not a usable GLSL identifier");
}

namespace {

/** A graph holding one generic image node, built through the API. */
std::unique_ptr<Graph> oneImageNode(GenericImageNode*& node) {
    auto graph = std::make_unique<Graph>();
    auto created = registry().create(GenericImageNode::kTypeId, GenericImageNode::kVersion);
    node = dynamic_cast<GenericImageNode*>(created.get());
    graph->addNode(std::move(created), "n");
    return graph;
}

}  // namespace

TEST(PipelineFile, AParameterCannotTakeTheNameOfAnInputsMetadataUniform) {
    GenericImageNode* node = nullptr;
    auto graph = oneImageNode(node);
    node->setPortNames({"dem"}, {"shade"});
    EXPECT_THROW(node->addUserParameter(Parameter("dem_cellSize", ParameterType::Vec2)), Error);
    node->addUserParameter(Parameter("img_range", ParameterType::Vec2));
    // ... nor an input be renamed so that a parameter becomes one.
    EXPECT_THROW(node->setPortNames({"img"}, {"shade"}), Error);
    EXPECT_EQ(node->inputNames(), std::vector<std::string>{"dem"});
}

TEST(PipelineFile, RoundTripOfTrickyContent) {
    GenericImageNode* node = nullptr;
    auto graph = oneImageNode(node);
    // Code holding the CDATA terminator, ports renamed so that a parameter can take the
    // default port's name, an enum, and extreme but valid values.
    node->setPortNames({"src"}, {"dst"});
    node->setSource(gl::ShaderStage::Fragment,
                    "// a ]]> b ]]]]> c\nvoid main() { dst = vec4(image); }\n");
    node->addUserParameter(Parameter("image", ParameterType::Float).setDefault({3.4e38}));
    node->addUserParameter(Parameter("n", ParameterType::Int).setDefault({-2147483648.0}));
    node->addUserParameter(
        Parameter("mode", ParameterType::Enum).setEnumItems({"a b", "c"}).setDefault({1}));
    node->addUserParameter(Parameter("tiny", ParameterType::Float).setDefault({1e-45}));
    const std::string text = serializePipeline(*graph);
    auto reloaded = parsePipeline(text, registry());
    const auto& again = dynamic_cast<const GenericImageNode&>(*reloaded->findNode("n"));
    EXPECT_EQ(again.source(gl::ShaderStage::Fragment), node->source(gl::ShaderStage::Fragment));
    EXPECT_EQ(again.parameters().at("image").component(0), double(3.4e38f));
    EXPECT_EQ(again.parameters().at("n").component(0), -2147483648.0);
    EXPECT_EQ(again.parameters().at("mode").enumItems(), (std::vector<std::string>{"a b", "c"}));
    EXPECT_EQ(again.parameters().at("tiny").component(0), double(1e-45f));
    EXPECT_EQ(serializePipeline(*reloaded), text);
}

TEST(PipelineFile, ValuesOutsideTheGpuTypesAreRefused) {
    expectLoadError(replaced(kValid, "value=\"0.25\"", "value=\"1e39\""), 5, "parameter",
                    "expects 1 number");
    expectLoadError(replaced(kValid, "<parameter name=\"a\" type=\"float\" value=\"0.25\"",
                             "<parameter name=\"a\" type=\"int\" value=\"3000000000\""),
                    5, "parameter", "expects 1 integer");
    expectLoadError(replaced(kValid, " items=\"add|mul\"", ""), 6, "parameter",
                    "needs at least one item");
    expectLoadError(replaced(kValid, "<size width=\"16\"", "<size width=\"100000\""), 14, "size",
                    "output size 100000x8 is not between 1x1 and 16384x16384");
    // In memory, out-of-range values are clamped to what the GPU type holds.
    Parameter f("f", ParameterType::Float);
    f.setValue({1e300});
    EXPECT_EQ(f.formatValue(), "3.4028235e+38");
    EXPECT_THROW(Parameter("e", ParameterType::Enum).setEnumItems({"a|b"}), Error);
}

TEST(PipelineFile, DuplicatesAndEmptyNamesAreErrors) {
    expectLoadError(replaced(kValid, "name=\"gen\"", "name=\"\""), 4, "node",
                    "the node name is empty");
    expectLoadError(replaced(kValid, "<parameter name=\"mode\"", "<parameter name=\"a\""), 6,
                    "parameter", "a second parameter 'a'");
    expectLoadError(
        replaced(kValid, "<size width=\"16\" height=\"8\" />",
                 "<size width=\"16\" height=\"8\" />\n    <size width=\"1\" height=\"1\" />"),
        15, "size", "a second <size>");
    expectLoadError(replaced(kValid, "<settings glsl=\"450 core\">",
                             "<settings glsl=\"450 core\" colour=\"red\">"),
                    7, "settings", "unknown attribute 'colour'");
    expectLoadError(replaced(kValid, "<output name=\"color\" />",
                             "<output name=\"color\" />\n      <uniform />"),
                    9, "uniform", "unknown element <uniform>");
    expectLoadError(replaced(kValid, "<input name=\"src\" />", "<input name=\"texture\" />"), 15,
                    "settings", "port name 'texture' is not a usable GLSL identifier");
}

TEST(PipelineFile, ImageLoaderSettingsAreChecked) {
    const std::string loader =
        "<gratin format=\"1\">\n  <node type=\"gratin.image.load\" version=\"1\" name=\"l\">\n"
        "    <settings %s />\n  </node>\n</gratin>\n";
    auto with = [&](const std::string& attributes) {
        std::string text = loader;
        return text.replace(text.find("%s"), 2, attributes);
    };
    expectLoadError(with(""), 3, "settings", "missing attribute 'file'");
    expectLoadError(with("fiel=\"x.png\""), 3, "settings", "unknown attribute 'fiel'");
    EXPECT_NO_THROW(parsePipeline(with("file=\"x.png\""), registry()));
    // A loader whose file is not chosen yet round-trips (the workbench's undo needs it).
    const std::string once = serializePipeline(*parsePipeline(with("file=\"\""), registry()));
    EXPECT_NE(once.find("file=\"\""), std::string::npos);
    EXPECT_EQ(serializePipeline(*parsePipeline(once, registry())), once);
}

TEST(PipelineFile, EveryCutAndFlippedByteOfTheExamplesIsAnErrorOrAPipeline) {
    // Truncation at many offsets and bytes flipped at many places, over every example: parsing
    // (settings, generic content, groups, curves) either gives a pipeline or a gratin::Error
    // naming the file, never another exception or a crash.
    int cases = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(GRATIN_EXAMPLES_DIR) / "pipelines")) {
        if (entry.path().extension() != ".gratin") continue;
        const std::string text = readFile(entry.path());
        auto attempt = [&](const std::string& bad) {
            ++cases;
            try {
                parsePipeline(bad, registry(), "cut.gratin");
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("cut.gratin"), std::string::npos) << e.what();
            }
        };
        const std::size_t step = std::max<std::size_t>(1, text.size() / 97);
        for (std::size_t at = 0; at < text.size(); at += step) {
            attempt(text.substr(0, at));
            std::string flipped = text;
            flipped[at] = char(flipped[at] ^ 0x5a);
            attempt(flipped);
        }
    }
    EXPECT_GT(cases, 2000);
}
