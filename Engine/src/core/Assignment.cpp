#include "gratin/engine/core/Assignment.h"

#include <filesystem>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Grouping.h"

namespace gratin {

bool assign(Graph& graph, const std::string& target, const std::string& value) {
    const auto colon = target.rfind(':');
    const auto dot = colon == std::string::npos ? target.rfind('.') : colon;
    if (dot == std::string::npos || dot == 0 || dot + 1 == target.size())
        throw Error("expected NODE.PARAM or NODE:SETTING, got '" + target + "'");
    const std::string nodeName = target.substr(0, dot);
    Node* node = findNodeByPath(graph, nodeName);
    if (!node) throw Error("no node named '" + nodeName + "'");
    const std::string name = target.substr(dot + 1);
    try {
        if (colon != std::string::npos) {
            std::string text = value;
            const Setting& setting = node->settings().at(name);
            if (setting.type() == SettingType::File && !text.empty())
                text = std::filesystem::absolute(text).lexically_normal().string();
            node->setSetting(name, text);
            return false;
        }
        // Parsed first: a value that does not fit leaves the keyframes as they were.
        const Parameter& p = node->parameters().at(name);
        const std::vector<double> components = p.parse(value);
        const bool replaced = p.isAnimated();
        for (int component : p.animatedComponents())
            node->parameters().setCurve(name, component, Curve());
        node->parameters().setValue(name, components);
        return replaced;
    } catch (const Error& e) {
        throw Error(e.message(), ErrorContext{.node = nodeName});
    }
}

}  // namespace gratin
