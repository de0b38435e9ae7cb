#include "MeshBenchmarkSupport.h"

#include <algorithm>

#include "BenchmarkContext.h"
#include "gratin/engine/gl/GpuTransfer.h"

namespace gratin::testing {

const char* const kGBufferVertex =
    "out vec3 normalV;\n"
    "out vec3 positionV;\n"
    "void main() {\n"
    "    normalV = normalMatrix * inNormal;\n"
    "    vec4 p = view * model * vec4(inVertex, 1.0);\n"
    "    positionV = p.xyz;\n"
    "    gl_Position = proj * p;\n"
    "}\n";
const char* const kGBufferFragment =
    "in vec3 normalV;\n"
    "in vec3 positionV;\n"
    "void main() {\n"
    "    normal = vec4(normalize(normalV), 1.0);\n"
    "    position = vec4(positionV, 1.0);\n"
    "}\n";

int coveredPixels(const gl::Texture2D& texture) {
    const Image image = gl::readbackImage(texture);
    int covered = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) covered += image.pixel(x, y)[3] > 0.5f;
    return covered;
}

double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2),
                     values.end());
    return values[values.size() / 2];
}

EngineContextBack::~EngineContextBack() {
    benchmarkContext().makeCurrent();
}

}  // namespace gratin::testing
