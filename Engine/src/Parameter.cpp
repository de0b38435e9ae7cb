#include "gratin/engine/Parameter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "gratin/engine/Error.h"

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

const TypeInfo& info(ParameterType type) { return kTypes[static_cast<int>(type)]; }

std::string formatNumber(double value, bool integral) {
    char buffer[64];
    auto result = integral ? std::to_chars(buffer, buffer + sizeof buffer, std::llround(value))
                           : std::to_chars(buffer, buffer + sizeof buffer, float(value));
    return std::string(buffer, result.ptr);
}

}  // namespace

const char* toString(ParameterType type) { return info(type).name; }
const char* glslType(ParameterType type) { return info(type).glsl; }
int componentCount(ParameterType type) { return info(type).components; }
bool isIntegral(ParameterType type) { return info(type).integral; }

std::optional<ParameterType> parameterTypeFromString(const std::string& name) {
    for (const TypeInfo& t : kTypes)
        if (name == t.name) return t.type;
    return std::nullopt;
}

bool isGlslIdentifier(const std::string& name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    if (name.rfind("gl_", 0) == 0) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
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
    m_enumItems = std::move(items);
    return *this;
}

Parameter::Components Parameter::rounded(const std::vector<double>& components) const {
    Components out = m_value;
    const std::size_t n = std::min(components.size(), std::size_t(size()));
    for (std::size_t i = 0; i < n; ++i) {
        double v = components[i];
        if (m_type == ParameterType::Bool) v = v != 0.0 ? 1.0 : 0.0;
        else if (isIntegral(m_type)) v = double(std::llround(v));
        else v = double(float(v));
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
        if (m_type == ParameterType::Bool) out += components[std::size_t(i)] != 0.0 ? "true" : "false";
        else out += formatNumber(components[std::size_t(i)], isIntegral(m_type));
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
            long long i = 0;
            auto r = std::from_chars(token.data(), end, i);
            ok = r.ec == std::errc() && r.ptr == end;
            v = double(i);
        } else {
            auto r = std::from_chars(token.data(), end, v);
            ok = r.ec == std::errc() && r.ptr == end && std::isfinite(v);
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
        throw Error("parameter '" + m_name + "' of type " + toString(m_type) + " has no component " +
                    std::to_string(component));
    if (curve.empty()) m_curves.erase(component);
    else m_curves[component] = std::move(curve);
    return *this;
}

std::vector<int> Parameter::animatedComponents() const {
    std::vector<int> out;
    for (const auto& [component, curve] : m_curves) out.push_back(component);
    return out;
}

std::vector<double> Parameter::valueAt(double time) const {
    std::vector<double> values(m_value.begin(), m_value.begin() + size());
    for (const auto& [component, curve] : m_curves) values[std::size_t(component)] = curve.evaluate(time);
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
    if (!isGlslIdentifier(parameter.name()))
        throw Error("parameter name '" + parameter.name() + "' is not a valid GLSL identifier");
    if (find(parameter.name())) throw Error("parameter '" + parameter.name() + "' already exists");
    m_parameters.push_back(std::move(parameter));
    return m_parameters.back();
}

void ParameterSet::remove(const std::string& name) {
    std::erase_if(m_parameters, [&](const Parameter& p) { return p.name() == name; });
}

const Parameter* ParameterSet::find(const std::string& name) const {
    for (const Parameter& p : m_parameters)
        if (p.name() == name) return &p;
    return nullptr;
}

const Parameter& ParameterSet::at(const std::string& name) const {
    if (const Parameter* p = find(name)) return *p;
    std::string known;
    for (const Parameter& p : m_parameters) known += (known.empty() ? "" : ", ") + p.name();
    throw Error("no parameter '" + name + "'" + (known.empty() ? "" : " (parameters: " + known + ")"));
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
