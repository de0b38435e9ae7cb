#pragma once

#include <string>

namespace gratin::readers {

/**
 * @brief Checks a legacy VTK POLYDATA file (ASCII or BINARY) against its own counts before
 *        vtkPolyDataReader reads it: each section (POINTS, VERTICES, LINES, POLYGONS,
 *        TRIANGLE_STRIPS in the old and the 5.1 OFFSETS / CONNECTIVITY layouts, and the point
 *        and cell arrays) must hold the values its header declares. vtkPolyDataReader crashed
 *        on a file cut inside its cells (found by cutting a file at many lengths).
 * @throws Error naming the file, the section and what was declared and found.
 */
void checkLegacyVtk(const std::string& path);

}  // namespace gratin::readers
