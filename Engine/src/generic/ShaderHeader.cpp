#include "gratin/engine/generic/ShaderHeader.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace gratin {

std::string versionDirective(const std::string& glslVersion) {
    return "#version " + glslVersion + "\n";
}

std::string cellSizeUniform(const std::string& input) {
    return input + "_cellSize";
}

std::string zFactorUniform(const std::string& input) {
    return input + "_zFactor";
}

std::string rangeUniform(const std::string& input) {
    return input + "_range";
}

std::string samplerUniforms(const std::vector<std::string>& inputs) {
    std::string out;
    for (const std::string& name : inputs)
        out += "uniform sampler2D " + name + ";\nuniform vec2 " + cellSizeUniform(name) +
               ";\nuniform float " + zFactorUniform(name) + ";\nuniform vec2 " +
               rangeUniform(name) + ";\n";
    return out;
}

std::string parameterUniforms(const ParameterSet* parameters) {
    std::string out;
    if (!parameters) return out;
    for (const Parameter& p : *parameters)
        out += std::string("uniform ") + glslType(p.type()) + " " + p.name() + ";\n";
    return out;
}

std::string timeUniforms() {
    return "uniform float time;\nuniform int frame;\n";
}

std::string glslIdentifier(const std::string& name) {
    static const std::set<std::string> kKeywords = {
        "in", "out", "inout", "uniform", "layout", "float", "int", "uint", "bool", "vec2", "vec3",
        "vec4", "mat3", "mat4", "void", "if", "else", "for", "while", "do", "return", "break",
        "const", "true", "false", "flat", "smooth", "discard", "struct", "sampler2D", "sampler3D",
        "highp", "mediump", "lowp", "precision",
        // the rest of GLSL 4.50's keywords and reserved words that a data array may be called
        "attribute", "varying", "centroid", "sample", "patch", "noperspective", "invariant",
        "precise", "buffer", "shared", "coherent", "volatile", "restrict", "readonly", "writeonly",
        "subroutine", "switch", "case", "default", "continue", "double", "dvec2", "dvec3", "dvec4",
        "ivec2", "ivec3", "ivec4", "uvec2", "uvec3", "uvec4", "bvec2", "bvec3", "bvec4", "mat2",
        "dmat2", "dmat3", "dmat4", "common", "partition", "active", "asm", "class", "union", "enum",
        "typedef", "template", "this", "resource", "goto", "inline", "noinline", "public", "static",
        "extern", "external", "interface", "long", "short", "half", "fixed", "unsigned", "superp",
        "input", "output", "hvec2", "hvec3", "hvec4", "fvec2", "fvec3", "fvec4", "filter", "sizeof",
        "cast", "namespace", "using", "sampler1D", "samplerCube", "image1D", "image2D", "image3D",
        "atomic_uint"};
    std::string id = name.empty() ? std::string("a_") : name;
    for (char& c : id)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    if (std::isdigit(static_cast<unsigned char>(id[0])) || id.rfind("gl_", 0) == 0) id = "a_" + id;
    if (kKeywords.count(id)) id += '_';
    return id;
}

bool isReservedName(const std::string& name) {
    return name == "texcoord" || name == "time" || name == "frame";
}

bool isInputMetadataName(const std::string& name, const std::vector<std::string>& inputs) {
    return std::any_of(inputs.begin(), inputs.end(), [&](const std::string& input) {
        return name == cellSizeUniform(input) || name == zFactorUniform(input) ||
               name == rangeUniform(input);
    });
}

std::string fragmentOutputs(const std::vector<std::string>& outputs) {
    std::string out;
    for (std::size_t i = 0; i < outputs.size(); ++i)
        out += "layout(location = " + std::to_string(i) + ") out vec4 " + outputs[i] + ";\n";
    return out;
}

std::string imageFragmentHeader(const ShaderInterface& interface) {
    return versionDirective(interface.glslVersion) + fragmentOutputs(interface.outputs) +
           samplerUniforms(interface.inputs) + parameterUniforms(interface.parameters) +
           timeUniforms() + interface.kindDeclarations + "in vec2 texcoord;\n";
}

std::string defaultImageBody(const std::vector<std::string>& inputs,
                             const std::vector<std::string>& outputs) {
    std::string body = "void main() {\n";
    for (const std::string& out : outputs)
        body +=
            "    " + out + " = " +
            (inputs.empty() ? "vec4(texcoord, 0.0, 1.0)" : "texture(" + inputs[0] + ", texcoord)") +
            ";\n";
    return body + "}\n";
}

int lineCount(const std::string& text) {
    return int(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace gratin
