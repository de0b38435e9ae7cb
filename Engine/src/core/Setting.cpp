#include "gratin/engine/core/Setting.h"

#include <algorithm>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin {
namespace {

std::optional<int> parseWholeInt(const std::string& text) {
    int value = 0;
    if (!parseInt(text.c_str(), value)) return std::nullopt;
    return value;
}

}  // namespace

std::optional<Size> parseSize(const std::string& text) {
    const auto x = text.find_first_of("xX");
    if (x == std::string::npos) return std::nullopt;
    const auto w = parseWholeInt(text.substr(0, x));
    const auto h = parseWholeInt(text.substr(x + 1));
    if (!w || !h || !Size{*w, *h}.valid()) return std::nullopt;
    return Size{*w, *h};
}

Setting::Setting(std::string name, SettingType type) : m_name(std::move(name)), m_type(type) {}

Setting Setting::file(std::string name, FileKind kind, std::vector<std::string> extensions,
                      FileMode mode) {
    Setting s(std::move(name), SettingType::File);
    s.m_fileKind = kind;
    s.m_fileMode = mode;
    s.m_extensions = std::move(extensions);
    return s;
}

Setting Setting::integer(std::string name, int minimum, int maximum) {
    Setting s(std::move(name), SettingType::Integer);
    s.m_min = minimum;
    s.m_max = maximum;
    return s;
}

Setting Setting::enumeration(std::string name, std::vector<std::string> items) {
    Setting s(std::move(name), SettingType::Enum);
    s.m_items = std::move(items);
    return s;
}

Setting Setting::flag(std::string name) {
    return Setting(std::move(name), SettingType::Flag);
}

Setting Setting::text(std::string name) {
    return Setting(std::move(name), SettingType::Text);
}

Setting Setting::size(std::string name) {
    return Setting(std::move(name), SettingType::Size);
}

Setting& Setting::setLabel(std::string label) {
    m_label = std::move(label);
    return *this;
}

Setting& Setting::setHelp(std::string help) {
    m_help = std::move(help);
    return *this;
}

Setting& Setting::setRequired(bool required) {
    m_required = required;
    return *this;
}

Setting& Setting::setOmittedAtDefault(bool omitted) {
    m_omittedAtDefault = omitted;
    return *this;
}

Setting& Setting::bindText(std::function<std::string()> get,
                           std::function<void(const std::string&)> set) {
    m_get = std::move(get);
    m_set = std::move(set);
    return *this;
}

Setting& Setting::bindInteger(std::function<int()> get, std::function<void(int)> set) {
    return bindText([get] { return std::to_string(get()); },
                    [set](const std::string& text) { set(*parseWholeInt(text)); });
}

Setting& Setting::bindFlag(std::function<bool()> get, std::function<void(bool)> set) {
    return bindText([get] { return std::string(get() ? "true" : "false"); },
                    [set](const std::string& text) { set(text == "true"); });
}

Setting& Setting::bindSize(std::function<gratin::Size()> get,
                           std::function<void(gratin::Size)> set) {
    return bindText([get] { return get().toString(); },
                    [set](const std::string& text) { set(*parseSize(text)); });
}

std::string Setting::text() const {
    return m_get();
}

std::string Setting::expects() const {
    switch (m_type) {
        case SettingType::File:
            return m_extensions.empty() ? "a file path"
                                        : "a path to a ." + join(m_extensions, ", .") + " file";
        case SettingType::Integer:
            return "an integer from " + std::to_string(m_min) + " to " + std::to_string(m_max);
        case SettingType::Enum:
            return "one of " + join(m_items);
        case SettingType::Flag:
            return "true or false";
        case SettingType::Text:
            return "text";
        case SettingType::Size:
            return "a size WxH, each side from 1 to " + std::to_string(kMaxTextureSize);
    }
    return "";
}

std::string Setting::normalize(const std::string& text) const {
    auto refuse = [&]() -> std::string {
        throw Error("setting '" + m_name + "' must be " + expects() + ", got '" + text + "'");
    };
    switch (m_type) {
        case SettingType::File:
        case SettingType::Text:
            return text;
        case SettingType::Integer: {
            const auto value = parseWholeInt(text);
            if (!value || *value < m_min || *value > m_max) return refuse();
            return std::to_string(*value);
        }
        case SettingType::Enum:
            if (std::find(m_items.begin(), m_items.end(), text) == m_items.end()) return refuse();
            return text;
        case SettingType::Flag:
            if (text == "true" || text == "1") return "true";
            if (text == "false" || text == "0") return "false";
            return refuse();
        case SettingType::Size: {
            const auto size = parseSize(text);
            if (!size) return refuse();
            return size->toString();
        }
    }
    return refuse();
}

void Setting::setText(const std::string& text) const {
    m_set(normalize(text));
}

void SettingSet::declare(Setting setting) {
    if (!setting.m_get || !setting.m_set)
        throw LogicError("setting '" + setting.name() + "' is declared without a binding");
    if (find(setting.name()))
        throw LogicError("setting '" + setting.name() + "' is declared twice");
    setting.m_default = setting.text();
    // A kind's own settings come before those every node of its family has (declared first,
    // by the base class, and omitted at their default): the node's file, then its precision.
    auto at = m_settings.end();
    if (!setting.omittedAtDefault())
        at = std::find_if(m_settings.begin(), m_settings.end(),
                          [](const Setting& s) { return s.omittedAtDefault(); });
    m_settings.insert(at, std::move(setting));
}

const Setting* SettingSet::find(const std::string& name) const {
    for (const Setting& s : m_settings)
        if (s.name() == name) return &s;
    return nullptr;
}

const Setting& SettingSet::at(const std::string& name) const {
    if (const Setting* s = find(name)) return *s;
    std::vector<std::string> names;
    for (const Setting& s : m_settings) names.push_back(s.name());
    throw Error("no setting '" + name + "' (settings: " + (names.empty() ? "none" : join(names)) +
                ")");
}

}  // namespace gratin
