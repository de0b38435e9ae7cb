#include "VtkWindowSupport.h"

#include <vtkRenderWindow.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gratin::testing {

void requireXDisplay() {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        throw std::runtime_error(
            "VTK renders through GLX and needs an X display: DISPLAY is not set "
            "(run under xvfb-run -a)");
}

std::string glRenderer(vtkRenderWindow* window, bool withVersion) {
    // ReportCapabilities() lists "OpenGL vendor/version/renderer string:  ..." lines.
    std::istringstream lines(window->ReportCapabilities());
    std::string line, out;
    std::vector<std::string> keys = {"OpenGL renderer string:"};
    if (withVersion) keys.push_back("OpenGL version string:");
    for (const std::string& key : keys) {
        lines.clear();
        lines.seekg(0);
        while (std::getline(lines, line))
            if (line.rfind(key, 0) == 0)
                out += (out.empty() ? "" : ", ") +
                       line.substr(line.find_first_not_of(' ', key.size()));
    }
    return out.empty() ? "?" : out;
}

}  // namespace gratin::testing
