#include "CommandLine.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "gratin/engine/core/Text.h"
#include "gratin/nodes/BuiltinNodes.h"

namespace gratin::cli {

Arguments::Arguments(const std::vector<std::string>& args,
                     const std::vector<std::string>& valueOptions,
                     const std::vector<std::string>& flags) {
    auto contains = [](const std::vector<std::string>& list, const std::string& s) {
        return std::find(list.begin(), list.end(), s) != list.end();
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.size() < 2 || arg.rfind("--", 0) != 0) {
            m_positionals.push_back(arg);
            continue;
        }
        std::string name = arg;
        std::optional<std::string> inlineValue;
        if (auto eq = arg.find('='); eq != std::string::npos) {
            name = arg.substr(0, eq);
            inlineValue = arg.substr(eq + 1);
        }
        if (contains(flags, name) && !inlineValue) {
            m_values[name].push_back("");
        } else if (contains(valueOptions, name)) {
            if (inlineValue) {
                m_values[name].push_back(*inlineValue);
            } else {
                if (i + 1 >= args.size())
                    throw std::invalid_argument("option " + name + " needs a value");
                m_values[name].push_back(args[++i]);
            }
        } else {
            throw std::invalid_argument("unknown option " + name);
        }
    }
}

std::optional<std::string> Arguments::value(const std::string& option) const {
    auto it = m_values.find(option);
    if (it == m_values.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::vector<std::string> Arguments::values(const std::string& option) const {
    auto it = m_values.find(option);
    return it == m_values.end() ? std::vector<std::string>{} : it->second;
}

int runCommand(const CommandSpec& spec, const std::vector<std::string>& rawArgs,
               const std::function<int(const Arguments&)>& body) {
    try {
        std::vector<std::string> flags = spec.flags;
        flags.push_back("--help");
        const Arguments args(rawArgs, spec.valueOptions, flags);
        if (args.has("--help")) {
            std::cout << spec.help;
            return kSuccess;
        }
        if (args.positionals().size() != spec.positionals) {
            std::cerr << "gratin " << spec.name << ": expected " << spec.positionalsText << "\n\n"
                      << spec.help;
            return kError;
        }
        return body(args);
    } catch (const std::exception& e) {
        std::cerr << "gratin " << spec.name << ": " << e.what() << '\n';
        return kError;
    }
}

std::unique_ptr<NodeRegistry> loadNodeTypes() {
    LibraryReport report;
    auto registry = nodes::loadNodeTypes(report);
    for (const std::string& error : report.errors)
        std::cerr << "gratin: warning: " << error << '\n';
    return registry;
}

std::string describeType(const Setting& setting) {
    switch (setting.type()) {
        case SettingType::File: {
            std::string text = std::string("file (") + toString(setting.fileKind());
            if (!setting.extensions().empty()) text += ": ." + join(setting.extensions(), ", .");
            return text + (setting.fileMode() == FileMode::Write ? ", written)" : ")");
        }
        case SettingType::Integer:
            return "integer [" + std::to_string(setting.minimum()) + ", " +
                   std::to_string(setting.maximum()) + "]";
        case SettingType::Enum:
            return "enum {" + join(setting.items()) + "}";
        default:
            return toString(setting.type());
    }
}

}  // namespace gratin::cli
