#include "gratin/engine/core/Error.h"

namespace gratin {

std::string formatContext(const ErrorContext& c) {
    std::string out;
    auto append = [&out](const std::string& part) {
        if (part.empty()) return;
        out += part;
        out += ": ";
    };
    if (!c.file.empty()) append(c.line ? c.file + ":" + std::to_string(*c.line) : c.file);
    if (!c.element.empty()) append("<" + c.element + ">");
    if (!c.node.empty()) append("node '" + c.node + "'");
    if (!c.port.empty()) append("port '" + c.port + "'");
    if (!c.stage.empty())
        append(c.shaderLine ? c.stage + " shader line " + std::to_string(*c.shaderLine)
                            : c.stage + " shader");
    return out;
}

Error::Error(std::string message, ErrorContext context)
    : std::runtime_error(formatContext(context) + message),
      m_message(std::move(message)),
      m_context(std::move(context)) {}

}  // namespace gratin
