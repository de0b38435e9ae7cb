// Large scans: how loading, uploading and drawing a g-buffer grow with the triangle count, for
// Gratin (its checked PLY reader with normals, the upload, the object node's g-buffer pass) and
// for VTK (vtkPLYReader and vtkPolyDataMapper in an offscreen window), on the same files, in the
// same run. The meshes are made at start from a shared scan, not stored: decimated to
// T / 4^k triangles (OpenMesh quadrics), then refined by k Loop steps (OpenMesh), and written as
// binary PLY files into a temporary folder, removed at the end.
//
//   gratin-bench-large-meshes [--mesh=FILE] [--triangles=N,N,...] [--size=WxH]
//
// Defaults: the shared bunny (69,451 triangles), 100000,1000000,10000000 triangles, 1920x1080.
// Testing/Benchmarks/plot_large_meshes.py runs it and draws Documentation/images/large-meshes.png.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "BenchmarkContext.h"
#include "BuiltinRegistry.h"
#include "MeshBenchmarkSupport.h"
#include "VtkMeshWindow.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Size.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/readers/MeshDecimation.h"
#include "gratin/readers/MeshReader.h"
#include "gratin/readers/MeshSubdivision.h"

using namespace gratin;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

using testing::coveredPixels;
using testing::EngineContextBack;
using testing::kGBufferFragment;
using testing::kGBufferVertex;
using testing::median;

struct Options {
    std::string mesh =
        (fs::path(GRATIN_SHARED_DATA_DIR) / "meshes" / "bunny.ply").lexically_normal().string();
    std::vector<std::size_t> triangles{100000, 1000000, 10000000};
    Size size{1920, 1080};
};

/** @brief A generated mesh on disk, and the camera that frames it (as the object node would). */
struct LargeMesh {
    std::string file;
    std::size_t triangles = 0;
    Camera camera;
};

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/** @brief The resident memory of this process now, in MiB (/proc/self/statm). */
double residentMiB() {
    std::ifstream statm("/proc/self/statm");
    std::size_t total = 0, resident = 0;
    statm >> total >> resident;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void writeBinaryPly(const MeshData& mesh, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << mesh.positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
        << mesh.indices.size() / 3 << "\nproperty list uchar int vertex_indices\nend_header\n";
    out.write(reinterpret_cast<const char*>(mesh.positions.data()),
              std::streamsize(mesh.positions.size() * sizeof(glm::vec3)));
    std::vector<char> faces(mesh.indices.size() / 3 * 13);
    for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        faces[13 * t] = 3;
        std::copy_n(reinterpret_cast<const char*>(&mesh.indices[3 * t]), 12, &faces[13 * t + 1]);
    }
    out.write(faces.data(), std::streamsize(faces.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
}

/** @brief T triangles from the scan: decimated to T / 4^k, then k Loop steps (k the least that
 *         fits the scan's own count). */
LargeMesh makeLargeMesh(const MeshData& scan, std::size_t target, const fs::path& folder) {
    const std::size_t scanTriangles = scan.indices.size() / 3;
    int levels = 0;
    while ((target >> (2 * levels)) > scanTriangles) ++levels;
    MeshData mesh = readers::subdivide(readers::decimate(scan, target >> (2 * levels)), levels);
    LargeMesh large;
    large.triangles = mesh.indices.size() / 3;
    large.file = (folder / ("large-" + std::to_string(target) + ".ply")).string();
    writeBinaryPly(mesh, large.file);
    const auto [lo, hi] = bounds(mesh);
    large.camera.fit(lo, hi);
    return large;
}

/**
 * @brief Gratin, from the file to the first g-buffer: readMesh() (the checked PLY reader and the
 *        normals), then the object node's run, which uploads and draws; then frames alone. The
 *        time of an iteration is the file to the first frame.
 */
void BM_GratinLargeMesh(benchmark::State& state, const Options& options,
                        const LargeMesh& large) try {
    testing::benchmarkContext().makeCurrent();
    std::vector<double> reads, firsts, frames;
    double gpuMiB = 0.0, residentAfterLoad = 0.0;
    int covered = 0;
    for (auto _ : state) {
        Graph graph;
        graph.setDefaultOutputSize(options.size);
        auto node = testing::builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
        auto& object = dynamic_cast<nodes::GenericObjectNode&>(*node);
        object.setPortNames({}, {"normal", "position"});
        object.setSource(gl::ShaderStage::Vertex, kGBufferVertex);
        object.setSource(gl::ShaderStage::Fragment, kGBufferFragment);
        object.setCamera(large.camera);
        graph.addNode(std::move(node), "object");
        const auto start = Clock::now();
        MeshData data = readers::readMesh(large.file);
        reads.push_back(secondsSince(start));
        const auto upload = Clock::now();
        object.setMeshData(std::move(data));  // keeps the camera set while it had no mesh
        if (graph.evaluate().failed) return state.SkipWithError(object.error().c_str());
        glFinish();
        firsts.push_back(secondsSince(upload));
        state.SetIterationTime(reads.back() + firsts.back());
        residentAfterLoad = residentMiB();
        for (int k = 0; k < 3; ++k) {
            const auto frame = Clock::now();
            graph.markDirty(object.id());
            if (graph.evaluate().executed != 1) return state.SkipWithError("the node did not run");
            glFinish();
            frames.push_back(secondsSince(frame));
        }
        covered = coveredPixels(*object.outputTexture(0));
        gpuMiB = double(object.meshGpuBytes()) / (1024.0 * 1024.0);
    }
    state.counters["triangles"] = double(large.triangles);
    state.counters["read_s"] = median(reads);
    state.counters["upload_and_first_frame_s"] = median(firsts);
    state.counters["frame_ms"] = 1e3 * median(frames);
    state.counters["gpu_mesh_MiB"] = gpuMiB;
    state.counters["resident_MiB"] = residentAfterLoad;
    state.counters["covered"] = covered;
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

/** @brief VTK, from the file to the first frame: vtkPLYReader, the mapper's first Render()
 *         (its upload); then frames alone. */
void BM_VtkLargeMesh(benchmark::State& state, const Options& options, const LargeMesh& large) try {
    const EngineContextBack back;
    testing::benchmarkContext().releaseCurrent();  // libglvnd: GLX cannot go current over EGL
    std::vector<double> reads, firsts, frames;
    int covered = 0;
    std::string renderer;
    for (auto _ : state) {
        const auto start = Clock::now();
        testing::VtkMeshWindow window(large.file, options.size, large.camera);
        window.renderAndFinish();  // the constructor's Render() did not wait for the GPU
        const double total = secondsSince(start);
        reads.push_back(window.readSeconds());
        firsts.push_back(total - window.readSeconds());
        state.SetIterationTime(total);
        for (int k = 0; k < 3; ++k) {
            const auto frame = Clock::now();
            window.renderAndFinish();
            frames.push_back(secondsSince(frame));
        }
        covered = window.coveredPixels();
        renderer = window.renderer();
    }
    state.SetLabel(renderer);
    state.counters["triangles"] = double(large.triangles);
    state.counters["read_s"] = median(reads);
    state.counters["upload_and_first_frame_s"] = median(firsts);
    state.counters["frame_ms"] = 1e3 * median(frames);
    state.counters["covered"] = covered;
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

/** @brief Takes --mesh, --triangles and --size out of argv; false (with a message) when
 *         invalid. */
bool parseOptions(int& argc, char** argv, Options& options) {
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--mesh=", 0) == 0) {
            options.mesh = arg.substr(7);
        } else if (arg.rfind("--triangles=", 0) == 0) {
            options.triangles.clear();
            std::istringstream list(arg.substr(12));
            for (std::string item; std::getline(list, item, ',');) {
                char* end = nullptr;
                const unsigned long long n = std::strtoull(item.c_str(), &end, 10);
                if (item.empty() || *end != '\0' || n < 100 || n > 100000000ull) {
                    std::fprintf(stderr,
                                 "gratin-bench-large-meshes: --triangles expects counts from 100 "
                                 "to 100000000 separated by commas, got '%s'\n",
                                 item.c_str());
                    return false;
                }
                options.triangles.push_back(std::size_t(n));
            }
        } else if (arg.rfind("--size=", 0) == 0) {
            const auto size = parseSize(arg.substr(7));
            if (!size) {
                std::fprintf(stderr, "gratin-bench-large-meshes: --size expects WxH, got '%s'\n",
                             arg.c_str() + 7);
                return false;
            }
            options.size = *size;
        } else {
            rest.push_back(argv[i]);
        }
    }
    argc = int(rest.size());
    std::copy(rest.begin(), rest.end(), argv);
    if (!fs::exists(options.mesh)) {
        std::fprintf(stderr, "gratin-bench-large-meshes: no mesh file %s (--mesh=FILE)\n",
                     options.mesh.c_str());
        return false;
    }
    return true;
}

/** @brief A temporary folder, removed with what it holds when it goes out of scope. */
struct TemporaryFolder {
    fs::path path;
    TemporaryFolder() {
        std::string pattern = (fs::temp_directory_path() / "gratin-large-meshes-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary folder");
        path = pattern;
    }
    ~TemporaryFolder() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

}  // namespace

int main(int argc, char** argv) {
    static Options options;
    if (!parseOptions(argc, argv, options)) return 2;
    benchmark::Initialize(&argc, argv);
    try {
        const TemporaryFolder folder;
        const MeshData scan = readers::readMesh(options.mesh);
        static std::vector<LargeMesh> meshes;
        for (std::size_t target : options.triangles) {
            const auto start = Clock::now();
            meshes.push_back(makeLargeMesh(scan, target, folder.path));
            std::fprintf(stderr, "made %zu triangles from %s in %.1f s: %s (%.0f MiB)\n",
                         meshes.back().triangles, options.mesh.c_str(), secondsSince(start),
                         meshes.back().file.c_str(),
                         double(fs::file_size(meshes.back().file)) / (1024.0 * 1024.0));
        }
        benchmark::AddCustomContext("gratin renderer", testing::benchmarkContext().description());
        benchmark::AddCustomContext("scan", options.mesh);
        benchmark::AddCustomContext("size", options.size.toString());
        for (const LargeMesh& large : meshes) {
            const std::string suffix =
                "/" + std::to_string(large.triangles) + "/" + options.size.toString();
            benchmark::RegisterBenchmark(("BM_GratinLargeMesh" + suffix).c_str(),
                                         BM_GratinLargeMesh, options, large)
                ->Unit(benchmark::kMillisecond)
                ->UseManualTime();
            benchmark::RegisterBenchmark(("BM_VtkLargeMesh" + suffix).c_str(), BM_VtkLargeMesh,
                                         options, large)
                ->Unit(benchmark::kMillisecond)
                ->UseManualTime();
        }
        benchmark::RunSpecifiedBenchmarks();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "gratin-bench-large-meshes: %s\n", e.what());
        return 1;
    }
    benchmark::Shutdown();
    return 0;
}
