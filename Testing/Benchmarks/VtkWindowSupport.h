#pragma once

#include <string>

class vtkRenderWindow;

namespace gratin::testing {

/** @brief Throws std::runtime_error unless DISPLAY is set: VTK 9.1 renders through GLX, and
 *         its X window would abort the process without a display. */
void requireXDisplay();

/** @brief @p window's GL_RENDERER (and GL_VERSION when @p withVersion), from VTK's report. */
std::string glRenderer(vtkRenderWindow* window, bool withVersion = false);

}  // namespace gratin::testing
