#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/NodeRegistry.h"
#include "gratin/engine/core/Setting.h"
#include "gratin/engine/core/Size.h"

namespace gratin::cli {

/** @brief Exit codes of every command: compare uses all three. */
enum ExitCode { kSuccess = 0, kFailure = 1, kError = 2 };

/**
 * @brief Arguments of one command: positionals, and options of the form "--name value"
 *        (repeatable) or "--flag". Unknown options are an error, so typos do not pass silently.
 */
class Arguments {
public:
    /**
     * @param valueOptions options that take a value, e.g. {"--node", "--set"}
     * @param flags options without value, e.g. {"--help"}
     * @throws std::invalid_argument with a message for unknown options or missing values
     */
    Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions,
              const std::vector<std::string>& flags);

    const std::vector<std::string>& positionals() const { return m_positionals; }
    bool has(const std::string& option) const { return m_values.count(option) > 0; }
    /** @brief Last value given for @p option, if any. */
    std::optional<std::string> value(const std::string& option) const;
    /** @brief Every value given for a repeatable option, in order. */
    std::vector<std::string> values(const std::string& option) const;

private:
    std::vector<std::string> m_positionals;
    std::map<std::string, std::vector<std::string>> m_values;
};

/** @brief What every command shares: its name, help text, options and positional count. */
struct CommandSpec {
    const char* name;  ///< "render"
    const char* help;  ///< printed by --help and after a usage error
    std::vector<std::string> valueOptions;
    std::vector<std::string> flags;  ///< --help is always accepted
    std::size_t positionals;         ///< exact number of positional arguments
    const char* positionalsText;     ///< "one PIPELINE file", for the usage error
};

/**
 * @brief Parses @p args for @p spec, answers --help, checks the positionals, then runs @p body.
 *        Exceptions become "gratin NAME: message" on standard error and exit status 2.
 */
int runCommand(const CommandSpec& spec, const std::vector<std::string>& args,
               const std::function<int(const Arguments&)>& body);

/**
 * @brief Every node type: the built-in ones, then the node files and plugins of the node
 *        library's search path (NodeLibrary). Files that fail to load are reported on standard
 *        error as warnings; they do not stop the command.
 */
std::unique_ptr<NodeRegistry> loadNodeTypes();

/** @brief A setting's type in one phrase: "file (mesh: .obj, .ply)", "integer [1, 4096]",
 *         "enum {fine-to-coarse, coarse-to-fine}", "flag", "text", "size". */
std::string describeType(const Setting& setting);

int runRender(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runCompare(const std::vector<std::string>& args);
int runNodes(const std::vector<std::string>& args);
int runExtract(const std::vector<std::string>& args);

}  // namespace gratin::cli
