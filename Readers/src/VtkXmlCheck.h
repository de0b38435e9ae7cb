#pragma once

#include <string>

namespace gratin::readers {

/**
 * @brief Checks the compressed arrays of a VTK XML file (.vti, .vtp) before VTK reads them:
 *        the block count and the compressed block sizes in each array's header must fit in
 *        the bytes that follow. vtkXMLDataParser allocates what the header declares (a fuzzed
 *        .vti asked for 8 GB), inline (base64) and appended (raw or base64) data alike.
 * @throws Error naming the file, the array's line and what was declared and found.
 */
void checkVtkXml(const std::string& path);

}  // namespace gratin::readers
