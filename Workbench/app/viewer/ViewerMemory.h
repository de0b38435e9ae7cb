#pragma once

#include <QString>
#include <optional>

#include "viewer/ViewSettings.h"
#include "viewer/ViewerWidget.h"

namespace gratin::workbench {

/** @brief What the viewer shows of a pipeline, and how. */
struct ViewerState {
    OutputRef source;
    ViewSettings settings;
};

/**
 * @name The viewer's state per pipeline file, kept in the user's settings: each pipeline opens
 *       on the output it showed when it was last saved or closed, with its own exposure and
 *       channel (one HDR's EV -4 does not darken the next pipeline). The 64 most recent files
 *       are kept.
 */
///@{
std::optional<ViewerState> rememberedViewerState(const QString& pipelineFile);
void rememberViewerState(const QString& pipelineFile, const ViewerState& state);
///@}

}  // namespace gratin::workbench
