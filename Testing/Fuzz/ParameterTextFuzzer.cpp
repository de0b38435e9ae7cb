// Parameter values and curves, as pipeline files and --set write them. The first line is a
// value for the type its first byte chooses: what parses must format and parse back to itself.
// The rest is a <parameter> element (curves and keys included) of a generic node: what loads
// is evaluated across time.

#include <cmath>

#include "FuzzSupport.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Parameter.h"
#include "gratin/engine/io/PipelineFile.h"

namespace {

using namespace gratin;

constexpr ParameterType kTypes[] = {
    ParameterType::Float, ParameterType::Int,   ParameterType::Bool,  ParameterType::Vec2,
    ParameterType::Vec3,  ParameterType::Vec4,  ParameterType::IVec2, ParameterType::IVec3,
    ParameterType::IVec4, ParameterType::Color, ParameterType::Enum,  ParameterType::Mat4};

void valueRoundTrip(std::uint8_t selector, const std::string& value) {
    Parameter parameter("p", kTypes[selector % std::size(kTypes)]);
    if (parameter.type() == ParameterType::Enum) parameter.setEnumItems({"low", "high", "2"});
    std::vector<double> components;
    try {
        components = parameter.parse(value);
    } catch (const Error&) {
        return;
    }
    parameter.setValue(components);
    const std::string formatted = parameter.formatValue();
    try {
        Parameter again = parameter;
        again.setValue(again.parse(formatted));
        if (again.formatValue() != formatted)
            fuzzing::finding("'" + value + "' formats as '" + formatted + "', which reads as '" +
                             again.formatValue() + "'");
    } catch (const Error& e) {
        fuzzing::finding("'" + value + "' formats as '" + formatted +
                         "', which does not parse: " + e.what());
    }
}

void parameterElement(const std::string& element) {
    const std::string pipeline =
        "<gratin format=\"1\" width=\"16\" height=\"16\">\n"
        "<node type=\"gratin.generic.image\" version=\"1\" name=\"n\" x=\"0\" y=\"0\">\n" +
        element + "\n</node>\n</gratin>\n";
    std::unique_ptr<Graph> graph;
    try {
        graph = parsePipeline(pipeline, fuzzing::registry(), "/fuzz/input.gratin");
    } catch (const Error&) {
        return;
    }
    for (NodeId id : graph->nodeIds())
        for (const Parameter& p : graph->node(id).parameters())
            for (double t : {-1e6, -3.5, -1.0, 0.0, 0.25, 1.0, 2.0, 7.75, 1e6}) p.valueAt(t);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string rest(fuzzing::text(data + 1, size - 1));
    const auto newline = rest.find('\n');
    valueRoundTrip(data[0], rest.substr(0, newline));
    if (newline != std::string::npos) parameterElement(rest.substr(newline + 1));
    return 0;
}
