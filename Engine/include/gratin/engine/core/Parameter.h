#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/Curve.h"

namespace gratin {

/** @brief The types a node parameter can have; each maps to one GLSL uniform type. */
enum class ParameterType {
    Float,
    Int,
    Bool,
    Vec2,
    Vec3,
    Vec4,
    IVec2,
    IVec3,
    IVec4,
    Color,
    Enum,
    Mat4
};

/** @brief "float", "int", "bool", "vec2" ... "color", "enum", "mat4" (the names used in files). */
const char* toString(ParameterType type);
std::optional<ParameterType> parameterTypeFromString(const std::string& name);
/** @brief GLSL type of the uniform: color is vec4, enum is int. */
const char* glslType(ParameterType type);
int componentCount(ParameterType type);
/** @brief Int, Bool, IVecN and Enum hold integers. */
bool isIntegral(ParameterType type);

/**
 * @brief A typed, named value with a default, a range and a label. All types store their
 *        components as doubles (integers exactly; floats rounded to float precision, as the
 *        GPU sees them). The range is what widgets offer; values set by files or the CLI are not
 *        clamped to it.
 */
class Parameter {
public:
    static constexpr int kMaxComponents = 16;
    using Components = std::array<double, kMaxComponents>;

    Parameter(std::string name, ParameterType type);

    const std::string& name() const { return m_name; }
    ParameterType type() const { return m_type; }
    int size() const { return componentCount(m_type); }

    const std::string& label() const { return m_label.empty() ? m_name : m_label; }
    Parameter& setLabel(std::string label);
    double minimum() const { return m_min; }
    double maximum() const { return m_max; }
    Parameter& setRange(double min, double max);
    /** @brief Names of the choices of an Enum parameter (its value is the index). */
    const std::vector<std::string>& enumItems() const { return m_enumItems; }
    Parameter& setEnumItems(std::vector<std::string> items);

    double component(int i) const { return m_value[std::size_t(i)]; }
    const Components& value() const { return m_value; }
    const Components& defaultValue() const { return m_default; }
    /** @brief Sets the value from up to size() components (rounded for the type). */
    Parameter& setValue(const std::vector<double>& components);
    /** @brief Sets both the default and the current value. */
    Parameter& setDefault(const std::vector<double>& components);

    /** @brief Components as text, space-separated, shortest exact form ("0.5 1 0.25"). */
    std::string formatValue() const { return format(m_value); }
    std::string formatDefault() const { return format(m_default); }
    /**
     * @brief Parses text in the form formatValue() writes (an enum also accepts an item name,
     *        a bool also "true"/"false").
     * @throws Error saying what was expected when the text does not fit the type.
     */
    std::vector<double> parse(const std::string& text) const;

    /** @brief Same name, type, label, range, items and default (not the current value). */
    bool sameDeclaration(const Parameter& other) const;

    /** @name Animation: any component may follow a keyframe curve.
     *  @{ */
    bool isAnimated() const { return !m_curves.empty(); }
    /** @brief The curve of @p component, nullptr when that component is not animated. */
    const Curve* curve(int component) const;
    /** @brief Animates @p component (an empty curve removes the animation). */
    Parameter& setCurve(int component, Curve curve);
    /** @brief Components that carry a curve, ascending. */
    std::vector<int> animatedComponents() const;
    /** @brief The value at @p time: curves where present, the current value elsewhere, rounded
     *         for the type. */
    std::vector<double> valueAt(double time) const;
    /** @} */

private:
    std::string format(const Components& components) const;
    Components rounded(const std::vector<double>& components) const;

    std::string m_name;
    ParameterType m_type;
    std::string m_label;
    double m_min = 0.0;
    double m_max = 1.0;
    std::vector<std::string> m_enumItems;
    Components m_value{};
    Components m_default{};
    std::map<int, Curve> m_curves;
};

/**
 * @brief The parameters of a node, in declaration order. Changes go through this class so the
 *        owner hears about them (a node marks itself dirty).
 */
class ParameterSet {
public:
    using ChangeCallback = std::function<void(const Parameter&)>;

    /** @brief Adds a parameter; throws Error if the name is taken or is not a GLSL identifier. */
    Parameter& add(Parameter parameter);
    void remove(const std::string& name);
    void clear();

    std::size_t size() const { return m_parameters.size(); }
    bool empty() const { return m_parameters.empty(); }
    const Parameter& operator[](std::size_t i) const { return m_parameters[i]; }
    const Parameter* find(const std::string& name) const;
    /** @brief The parameter named @p name; throws Error when there is none. */
    const Parameter& at(const std::string& name) const;

    void setValue(const std::string& name, const std::vector<double>& components);
    /** @brief Parses @p text for the parameter's type and sets it (throws Error when invalid). */
    void setValueFromText(const std::string& name, const std::string& text);

    void setChangeCallback(ChangeCallback callback) { m_onChange = std::move(callback); }
    /** @brief Called when a parameter is added or removed (a generic node's header changes). */
    void setStructureCallback(std::function<void()> callback) {
        m_onStructureChange = std::move(callback);
    }

    /** @brief Animates one component of a parameter (throws Error for a bad component). */
    void setCurve(const std::string& name, int component, Curve curve);
    /** @brief True when any parameter carries a curve. */
    bool isAnimated() const;
    /** @brief Sets every animated parameter to its value at @p time; notifies real changes only.
     *  @return true when some value changed */
    bool applyTime(double time);

    auto begin() const { return m_parameters.begin(); }
    auto end() const { return m_parameters.end(); }

private:
    Parameter& mutableAt(const std::string& name);
    std::vector<Parameter> m_parameters;
    ChangeCallback m_onChange;
    std::function<void()> m_onStructureChange;
};

/** @brief True for [A-Za-z_][A-Za-z0-9_]* (what any parameter name must be). */
bool isIdentifier(const std::string& name);
/** @brief An identifier that is not a GLSL keyword or common built-in function and does not
 *         start with "gl_" (what a generic node's port and parameter names must be: each
 *         becomes a name in the generated header). */
bool isGlslIdentifier(const std::string& name);

}  // namespace gratin
