#pragma once

#include <QString>

namespace gratin::workbench {

/**
 * @brief Whether a pipeline file opens as a template: a shipped example (under the bundled
 *        Examples/ folder) or a file the user cannot write. Save goes to Save As for it, so
 *        pressing Return in a prompt never overwrites an example.
 */
bool isTemplateFile(const QString& path);

}  // namespace gratin::workbench
