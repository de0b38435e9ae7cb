#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "CommandLine.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Node.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/library/NodeLibrary.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin nodes [--verbose | --json | --markdown]\n"
    "\n"
    "Lists every installed node type: string id, version, library path and name, and the file\n"
    "it comes from. Node files (.gratin-node) and plugins (.so) are looked for in:\n"
    "  the built-in directory (lib/gratin/nodes beside the gratin executable),\n"
    "  the node-path=DIR:DIR line of ~/.config/gratin/settings.ini,\n"
    "  the GRATIN_NODE_PATH environment variable (DIR:DIR).\n"
    "--verbose also prints ports, description, and each directory searched.\n"
    "--json prints the catalogue: for every type its id, version, category, help, ports,\n"
    "parameters (type, range, default) and settings (type, file kind and extensions, range,\n"
    "choices, default). --markdown prints the same as the page Documentation/nodes.md.\n";

/** One node type as the catalogue shows it: its description and a fresh instance. */
struct Entry {
    const NodeTypeInfo& info;
    std::unique_ptr<Node> node;
};

std::vector<Entry> catalogue(const NodeRegistry& registry) {
    std::vector<Entry> entries;
    for (const NodeHandle* handle : registry.handles())
        entries.push_back({handle->info(), handle->createInstance()});
    return entries;
}

// --- JSON -------------------------------------------------------------------------------------

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char escaped[8];
                    std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
                    out += escaped;
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

std::string quotedList(const std::vector<std::string>& items) {
    std::vector<std::string> parts;
    for (const std::string& item : items) parts.push_back(quoted(item));
    return "[" + join(parts) + "]";
}

std::string number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string parameterJson(const Parameter& p) {
    std::string out =
        "{\"name\": " + quoted(p.name()) + ", \"type\": " + quoted(toString(p.type())) +
        ", \"label\": " + quoted(p.label()) + ", \"default\": " + quoted(p.formatDefault()) +
        ", \"min\": " + number(p.minimum()) + ", \"max\": " + number(p.maximum());
    if (!p.enumItems().empty()) out += ", \"items\": " + quotedList(p.enumItems());
    return out + "}";
}

std::string settingJson(const Setting& s) {
    std::string out = "{\"name\": " + quoted(s.name()) +
                      ", \"type\": " + quoted(toString(s.type())) +
                      ", \"label\": " + quoted(s.label()) + ", \"help\": " + quoted(s.help()) +
                      ", \"default\": " + quoted(s.defaultText()) +
                      ", \"required\": " + (s.required() ? "true" : "false");
    switch (s.type()) {
        case SettingType::File:
            out += ", \"fileKind\": " + quoted(toString(s.fileKind())) +
                   ", \"mode\": " + quoted(s.fileMode() == FileMode::Write ? "write" : "read") +
                   ", \"extensions\": " + quotedList(s.extensions());
            break;
        case SettingType::Integer:
            out += ", \"min\": " + std::to_string(s.minimum()) +
                   ", \"max\": " + std::to_string(s.maximum());
            break;
        case SettingType::Enum:
            out += ", \"items\": " + quotedList(s.items());
            break;
        default:
            break;
    }
    return out + "}";
}

void printJson(const std::vector<Entry>& entries) {
    std::cout << "[\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const NodeTypeInfo& info = entries[i].info;
        const Node& node = *entries[i].node;
        std::vector<std::string> parameters, settings;
        for (const Parameter& p : node.parameters()) parameters.push_back(parameterJson(p));
        for (const Setting& s : node.settings()) settings.push_back(settingJson(s));
        std::cout << "  {\"id\": " << quoted(info.id) << ", \"version\": " << info.version
                  << ", \"name\": " << quoted(info.name) << ", \"category\": " << quoted(info.path)
                  << ",\n   \"description\": " << quoted(info.description)
                  << ",\n   \"help\": " << quoted(info.help)
                  << ",\n   \"library\": " << quoted(info.library)
                  << ",\n   \"inputs\": " << quotedList(node.inputNames())
                  << ", \"outputs\": " << quotedList(node.outputNames())
                  << ", \"userParameters\": " << (node.acceptsUserParameters() ? "true" : "false")
                  << ",\n   \"parameters\": [" << join(parameters, ",\n      ") << "]"
                  << ",\n   \"settings\": [" << join(settings, ",\n      ") << "]}"
                  << (i + 1 < entries.size() ? "," : "") << "\n";
    }
    std::cout << "]\n";
}

// --- Markdown ---------------------------------------------------------------------------------

std::string cell(std::string text) {
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2)
        text.replace(at, 1, "\\|");
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

void printMarkdown(const std::vector<Entry>& entries) {
    std::cout << "# Node catalogue\n\n"
                 "Every node type built into Gratin, generated by `gratin nodes --markdown` (the\n"
                 "test `docs.nodes-catalogue` fails when this page and the registry differ; run\n"
                 "`cmake --build build --target nodes-doc` to regenerate it). Settings are\n"
                 "changed in the workbench's node panel, in the `<settings>` of a pipeline file,\n"
                 "or headless with `gratin render --set NODE:SETTING=VALUE`.\n";
    for (const Entry& e : entries) {
        const Node& node = *e.node;
        std::cout << "\n## " << e.info.name << "\n\n`" << e.info.id << "` version "
                  << e.info.version << ", in *" << e.info.path << "*";
        if (!e.info.library.empty())
            std::cout << ", from `" << std::filesystem::path(e.info.library).filename().string()
                      << "`";
        std::cout << "\n\n";
        if (!e.info.description.empty()) std::cout << e.info.description << "\n\n";
        if (!e.info.help.empty()) std::cout << cell(e.info.help) << "\n\n";
        auto ports = [](const std::vector<std::string>& names) {
            return names.empty() ? std::string("none") : "`" + join(names, "`, `") + "`";
        };
        std::cout << "- inputs: " << ports(node.inputNames())
                  << "\n- outputs: " << ports(node.outputNames()) << "\n";
        if (node.acceptsUserParameters())
            std::cout << "- ports, parameters and GLSL are the user's (a generic node)\n";
        if (!node.parameters().empty()) {
            std::cout << "\n| parameter | type | default | range |\n|---|---|---|---|\n";
            for (const Parameter& p : node.parameters())
                std::cout << "| `" << p.name() << "` | " << toString(p.type()) << " | "
                          << cell(p.formatDefault()) << " | " << number(p.minimum()) << " to "
                          << number(p.maximum()) << " |\n";
        }
        if (!node.settings().empty()) {
            std::cout << "\n| setting | type | default | what |\n|---|---|---|---|\n";
            for (const Setting& s : node.settings())
                std::cout << "| `" << s.name() << "` | " << cell(describeType(s)) << " | "
                          << (s.defaultText().empty() ? "" : "`" + cell(s.defaultText()) + "`")
                          << " | " << cell(s.help()) << (s.required() ? " (required)" : "")
                          << " |\n";
        }
    }
}

void printList(const std::vector<Entry>& entries, bool verbose) {
    for (const Entry& e : entries) {
        const NodeTypeInfo& info = e.info;
        std::cout << info.id << " v" << info.version << "  " << info.path << info.name;
        if (!info.library.empty()) std::cout << "  (" << info.library << ")";
        std::cout << "\n";
        if (!verbose) continue;
        std::cout << "    inputs: " << (info.inputs.empty() ? "none" : join(info.inputs))
                  << "; outputs: " << (info.outputs.empty() ? "none" : join(info.outputs)) << "\n";
        if (!info.description.empty()) std::cout << "    " << info.description << "\n";
        for (const Setting& s : e.node->settings())
            std::cout << "    setting " << s.name() << " : " << describeType(s) << "\n";
    }
}

}  // namespace

int runNodes(const std::vector<std::string>& rawArgs) {
    const CommandSpec spec{"nodes", kHelp,        {}, {"--verbose", "--json", "--markdown"},
                           0,       "no argument"};
    return runCommand(spec, rawArgs, [](const Arguments& args) {
        if (int(args.has("--verbose")) + int(args.has("--json")) + int(args.has("--markdown")) > 1)
            throw Error("choose one of --verbose, --json and --markdown");
        if (args.has("--verbose"))
            for (const std::string& dir : NodeLibrary::searchPath())
                std::cout << "searching " << dir << "\n";
        const auto registry = loadNodeTypes();
        const std::vector<Entry> entries = catalogue(*registry);
        if (args.has("--json"))
            printJson(entries);
        else if (args.has("--markdown"))
            printMarkdown(entries);
        else
            printList(entries, args.has("--verbose"));
        return kSuccess;
    });
}

}  // namespace gratin::cli
