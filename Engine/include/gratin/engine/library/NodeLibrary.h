#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/NodeRegistry.h"

namespace gratin {

/** @brief What loading node directories did: one line per file, loaded or refused. */
struct LibraryReport {
    std::vector<std::string> loaded;  ///< "path: id v1, id2 v1"
    std::vector<std::string> errors;  ///< "path: why" — the rest still loaded
};

/**
 * @brief Finds node types on disk (paper section 3, Extensibility): node files (.gratin-node:
 *        groups and exported generic nodes) and plugins (.so, see Plugin.h), in
 *          1. the built-in directory, gratin/nodes beside the engine library (lib/ of the build or
 *             install tree: the same for gratin, the workbench and a user's program)
 *             (build/lib/gratin/nodes for build/bin/gratin; PREFIX/lib/gratin/nodes installed);
 *          2. the directories of the "node-path" line of the settings file
 *             ($XDG_CONFIG_HOME/gratin/settings.ini, else ~/.config/gratin/settings.ini);
 *          3. the directories of GRATIN_NODE_PATH (':'-separated).
 *        A type already installed at the same version is reported and skipped, so a user
 *        directory cannot silently replace a built-in type.
 */
class NodeLibrary {
public:
    /** @brief The directories above, in order, existing or not. */
    static std::vector<std::string> searchPath();

    /** @brief $XDG_CONFIG_HOME/gratin/settings.ini, else ~/.config/gratin/settings.ini ("" when
     *         neither variable is set). */
    static std::string settingsFile();
    /** @brief The directories of the settings file's "node-path" line. */
    static std::vector<std::string> settingsNodePath();
    /** @brief Rewrites the "node-path" line (other lines stay); throws Error when it cannot. */
    static void setSettingsNodePath(const std::vector<std::string>& directories);

    /** @brief Loads every node file and plugin of @p directories into @p registry. */
    static LibraryReport load(NodeRegistry& registry, const std::vector<std::string>& directories);

    /** @brief Loads one plugin (dlopen); throws Error saying why it is refused. */
    static std::vector<std::string> loadPlugin(NodeRegistry& registry, const std::string& path);
};

}  // namespace gratin
