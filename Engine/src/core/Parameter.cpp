#include "gratin/engine/core/Parameter.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>
#include <set>
#include <sstream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin {
namespace {

struct TypeInfo {
    ParameterType type;
    const char* name;
    const char* glsl;
    int components;
    bool integral;
};

constexpr TypeInfo kTypes[] = {
    {ParameterType::Float, "float", "float", 1, false},
    {ParameterType::Int, "int", "int", 1, true},
    {ParameterType::Bool, "bool", "bool", 1, true},
    {ParameterType::Vec2, "vec2", "vec2", 2, false},
    {ParameterType::Vec3, "vec3", "vec3", 3, false},
    {ParameterType::Vec4, "vec4", "vec4", 4, false},
    {ParameterType::IVec2, "ivec2", "ivec2", 2, true},
    {ParameterType::IVec3, "ivec3", "ivec3", 3, true},
    {ParameterType::IVec4, "ivec4", "ivec4", 4, true},
    {ParameterType::Color, "color", "vec4", 4, false},
    {ParameterType::Enum, "enum", "int", 1, true},
    {ParameterType::Mat4, "mat4", "mat4", 16, false},
};

const TypeInfo& info(ParameterType type) {
    return kTypes[static_cast<int>(type)];
}

// GLSL 4.50 keywords, reserved words and the built-in functions a generic node's code is likely
// to call: a port or parameter of that name would break the generated header or the user's code.
const std::set<std::string>& reservedGlslWords() {
    static const std::set<std::string> words = {
        "attribute", "const", "uniform", "varying", "buffer", "shared", "coherent", "volatile",
        "restrict", "readonly", "writeonly", "atomic_uint", "layout", "centroid", "flat", "smooth",
        "noperspective", "patch", "sample", "break", "continue", "do", "for", "while", "switch",
        "case", "default", "if", "else", "subroutine", "in", "out", "inout", "float", "double",
        "int", "void", "bool", "true", "false", "invariant", "precise", "discard", "return", "mat2",
        "mat3", "mat4", "dmat2", "dmat3", "dmat4", "vec2", "vec3", "vec4", "ivec2", "ivec3",
        "ivec4", "bvec2", "bvec3", "bvec4", "dvec2", "dvec3", "dvec4", "uint", "uvec2", "uvec3",
        "uvec4", "lowp", "mediump", "highp", "precision", "sampler1D", "sampler2D", "sampler3D",
        "samplerCube", "sampler2DArray", "sampler2DShadow", "image2D", "struct", "common",
        "partition", "active", "asm", "class", "union", "enum", "typedef", "template", "this",
        "resource", "goto", "inline", "noinline", "public", "static", "extern", "external",
        "interface", "long", "short", "half", "fixed", "unsigned", "superp", "input", "output",
        "filter", "sizeof", "cast", "namespace", "using", "main",
        // built-in functions
        "radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh",
        "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt", "abs", "sign", "floor", "trunc",
        "round", "ceil", "fract", "mod", "modf", "min", "max", "clamp", "mix", "step", "smoothstep",
        "isnan", "isinf", "fma", "length", "distance", "dot", "cross", "normalize", "reflect",
        "refract", "faceforward", "transpose", "inverse", "determinant", "outerProduct",
        "matrixCompMult", "lessThan", "greaterThan", "equal", "notEqual", "any", "all", "not",
        "texture", "textureLod", "textureSize", "texelFetch", "textureGrad", "textureOffset",
        "textureGather", "textureQueryLevels", "imageLoad", "imageStore", "dFdx", "dFdy", "fwidth",
        "emit", "EmitVertex", "EndPrimitive", "barrier"};
    return words;
}

std::string formatNumber(double value, bool integral) {
    char buffer[64];
    auto result = integral ? std::to_chars(buffer, buffer + sizeof buffer, std::llround(value))
                           : std::to_chars(buffer, buffer + sizeof buffer, float(value));
    return std::string(buffer, result.ptr);
}

}  // namespace

const char* toString(ParameterType type) {
    return info(type).name;
}
const char* glslType(ParameterType type) {
    return info(type).glsl;
}
int componentCount(ParameterType type) {
    return info(type).components;
}
bool isIntegral(ParameterType type) {
    return info(type).integral;
}

std::optional<ParameterType> parameterTypeFromString(const std::string& name) {
    for (const TypeInfo& t : kTypes)
        if (name == t.name) return t.type;
    return std::nullopt;
}

bool isIdentifier(const std::string& name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
}

bool isGlslIdentifier(const std::string& name) {
    return isIdentifier(name) && name.rfind("gl_", 0) != 0 && !reservedGlslWords().count(name);
}

Parameter::Parameter(std::string name, ParameterType type) : m_name(std::move(name)), m_type(type) {
    if (type == ParameterType::Mat4) {
        for (int i = 0; i < 4; ++i) m_default[std::size_t(i * 5)] = 1.0;  // identity
        m_value = m_default;
    }
    if (type == ParameterType::Color) {
        m_default[3] = 1.0;  // opaque
        m_value = m_default;
    }
}

Parameter& Parameter::setLabel(std::string label) {
    m_label = std::move(label);
    return *this;
}

Parameter& Parameter::setRange(double min, double max) {
    m_min = min;
    m_max = max;
    return *this;
}

Parameter& Parameter::setEnumItems(std::vector<std::string> items) {
    for (const std::string& item : items)
        if (item.empty() || item.find('|') != std::string::npos)
            throw Error("enum parameter '" + m_name + "': item '" + item +
                        "' must be non-empty and must not contain '|'");
    m_enumItems = std::move(items);
    return *this;
}

Parameter::Components Parameter::rounded(const std::vector<double>& components) const {
    Components out = m_value;
    const std::size_t n = std::min(components.size(), std::size_t(size()));
    for (std::size_t i = 0; i < n; ++i) {
        double v = components[i];
        // Out-of-range values are clamped to what the GPU's type holds (files cannot hold
        // them: parse() refuses them).
        if (std::isnan(v)) v = 0.0;
        if (m_type == ParameterType::Bool)
            v = v != 0.0 ? 1.0 : 0.0;
        else if (m_type == ParameterType::Enum)
            v = std::clamp(double(std::llround(std::clamp(v, 0.0, 1e9))), 0.0,
                           double(std::max<std::size_t>(m_enumItems.size(), 1) - 1));
        else if (isIntegral(m_type))
            v = double(std::llround(std::clamp(v, double(INT_MIN), double(INT_MAX))));
        else
            v = double(float(std::clamp(v, -double(FLT_MAX), double(FLT_MAX))));
        out[i] = v;
    }
    return out;
}

Parameter& Parameter::setValue(const std::vector<double>& components) {
    m_value = rounded(components);
    return *this;
}

Parameter& Parameter::setDefault(const std::vector<double>& components) {
    m_value = rounded(components);
    m_default = m_value;
    return *this;
}

std::string Parameter::format(const Components& components) const {
    std::string out;
    for (int i = 0; i < size(); ++i) {
        if (i) out += ' ';
        if (m_type == ParameterType::Bool)
            out += components[std::size_t(i)] != 0.0 ? "true" : "false";
        else
            out += formatNumber(components[std::size_t(i)], isIntegral(m_type));
    }
    return out;
}

std::vector<double> Parameter::parse(const std::string& text) const {
    std::istringstream in(text);
    std::vector<std::string> tokens;
    for (std::string token; in >> token;) tokens.push_back(token);
    const std::string expected = std::to_string(size()) + " " +
                                 (isIntegral(m_type) ? "integer" : "number") +
                                 (size() > 1 ? "s" : "");
    if (int(tokens.size()) != size())
        throw Error("parameter '" + m_name + "' of type " + toString(m_type) + " expects " +
                    expected + ", got '" + text + "'");
    std::vector<double> values;
    for (const std::string& token : tokens) {
        if (m_type == ParameterType::Bool && (token == "true" || token == "false")) {
            values.push_back(token == "true" ? 1.0 : 0.0);
            continue;
        }
        if (m_type == ParameterType::Enum) {
            auto it = std::find(m_enumItems.begin(), m_enumItems.end(), token);
            if (it != m_enumItems.end()) {
                values.push_back(double(it - m_enumItems.begin()));
                continue;
            }
        }
        double v = 0.0;
        const char* end = token.data() + token.size();
        bool ok = false;
        if (isIntegral(m_type)) {
            int i = 0;  // 32-bit, as the GPU's int
            auto r = std::from_chars(token.data(), end, i);
            ok = r.ec == std::errc() && r.ptr == end;
            v = double(i);
        } else {
            auto r = std::from_chars(token.data(), end, v);
            ok = r.ec == std::errc() && r.ptr == end &&
                 std::abs(v) <= double(FLT_MAX);  // 32-bit float
        }
        if (!ok)
            throw Error("parameter '" + m_name + "' of type " + toString(m_type) + " expects " +
                        expected + ", got '" + text + "'");
        if (m_type == ParameterType::Enum && (v < 0 || v >= double(m_enumItems.size())))
            throw Error("parameter '" + m_name + "': enum index " + token + " out of range (" +
                        std::to_string(m_enumItems.size()) + " items)");
        values.push_back(v);
    }
    return values;
}

bool Parameter::sameDeclaration(const Parameter& o) const {
    return m_name == o.m_name && m_type == o.m_type && m_label == o.m_label && m_min == o.m_min &&
           m_max == o.m_max && m_enumItems == o.m_enumItems && m_default == o.m_default;
}

const Curve* Parameter::curve(int component) const {
    auto it = m_curves.find(component);
    return it == m_curves.end() ? nullptr : &it->second;
}

Parameter& Parameter::setCurve(int component, Curve curve) {
    if (component < 0 || component >= size())
        throw Error("parameter '" + m_name + "' of type " + toString(m_type) +
                    " has no component " + std::to_string(component));
    if (curve.empty())
        m_curves.erase(component);
    else
        m_curves[component] = std::move(curve);
    return *this;
}

std::vector<int> Parameter::animatedComponents() const {
    std::vector<int> out;
    for (const auto& [component, curve] : m_curves) out.push_back(component);
    return out;
}

std::vector<double> Parameter::valueAt(double time) const {
    std::vector<double> values(m_value.begin(), m_value.begin() + size());
    for (const auto& [component, curve] : m_curves)
        values[std::size_t(component)] = curve.evaluate(time);
    const Components r = rounded(values);
    return std::vector<double>(r.begin(), r.begin() + size());
}

void ParameterSet::setCurve(const std::string& name, int component, Curve curve) {
    Parameter& p = mutableAt(name);
    p.setCurve(component, std::move(curve));
    if (m_onChange) m_onChange(p);
}

bool ParameterSet::isAnimated() const {
    return std::any_of(m_parameters.begin(), m_parameters.end(),
                       [](const Parameter& p) { return p.isAnimated(); });
}

bool ParameterSet::applyTime(double time) {
    bool changed = false;
    for (Parameter& p : m_parameters) {
        if (!p.isAnimated()) continue;
        const Parameter::Components before = p.value();
        p.setValue(p.valueAt(time));
        if (p.value() == before) continue;
        changed = true;
        if (m_onChange) m_onChange(p);
    }
    return changed;
}

Parameter& ParameterSet::add(Parameter parameter) {
    if (!isIdentifier(parameter.name()))
        throw Error("parameter name '" + parameter.name() +
                    "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
    if (find(parameter.name())) throw Error("parameter '" + parameter.name() + "' already exists");
    if (parameter.type() == ParameterType::Enum && parameter.enumItems().empty())
        throw Error("enum parameter '" + parameter.name() + "' needs at least one item");
    m_parameters.push_back(std::move(parameter));
    if (m_onStructureChange) m_onStructureChange();
    return m_parameters.back();
}

void ParameterSet::remove(const std::string& name) {
    if (std::erase_if(m_parameters, [&](const Parameter& p) { return p.name() == name; }) &&
        m_onStructureChange)
        m_onStructureChange();
}

void ParameterSet::clear() {
    if (m_parameters.empty()) return;
    m_parameters.clear();
    if (m_onStructureChange) m_onStructureChange();
}

const Parameter* ParameterSet::find(const std::string& name) const {
    for (const Parameter& p : m_parameters)
        if (p.name() == name) return &p;
    return nullptr;
}

const Parameter& ParameterSet::at(const std::string& name) const {
    if (const Parameter* p = find(name)) return *p;
    std::vector<std::string> known;
    for (const Parameter& p : m_parameters) known.push_back(p.name());
    throw Error("no parameter '" + name + "'" +
                (known.empty() ? "" : " (parameters: " + join(known) + ")"));
}

Parameter& ParameterSet::mutableAt(const std::string& name) {
    return const_cast<Parameter&>(at(name));
}

void ParameterSet::setValue(const std::string& name, const std::vector<double>& components) {
    Parameter& p = mutableAt(name);
    p.setValue(components);
    if (m_onChange) m_onChange(p);
}

void ParameterSet::setValueFromText(const std::string& name, const std::string& text) {
    setValue(name, at(name).parse(text));
}

}  // namespace gratin
