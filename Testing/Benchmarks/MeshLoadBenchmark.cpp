// Mesh loading: Gratin's reader (VTK reader + triangulation + normals + conversion) and the
// upload to the GPU, against the bare VTK reader on the same file, in the same run. Uses the
// largest meshes of the shared data; skips with a message when they are not there.
#include <benchmark/benchmark.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>

#include <filesystem>

#include "BenchmarkContext.h"
#include "gratin/engine/gl/Mesh.h"
#include "gratin/readers/MeshReader.h"

namespace fs = std::filesystem;

namespace {

std::string sharedMesh(const char* name) {
    return (fs::path(GRATIN_SHARED_DATA_DIR) / "meshes" / name).lexically_normal().string();
}

void BM_VtkReaderOnly(benchmark::State& state, const char* name) {
    const std::string path = sharedMesh(name);
    if (!fs::exists(path)) return state.SkipWithError(("no " + path).c_str());
    for (auto _ : state) {
        if (fs::path(path).extension() == ".ply") {
            vtkNew<vtkPLYReader> reader;
            reader->SetFileName(path.c_str());
            reader->Update();
            benchmark::DoNotOptimize(reader->GetOutput()->GetNumberOfPoints());
        } else {
            vtkNew<vtkOBJReader> reader;
            reader->SetFileName(path.c_str());
            reader->Update();
            benchmark::DoNotOptimize(reader->GetOutput()->GetNumberOfPoints());
        }
    }
}

void BM_GratinReadAndUpload(benchmark::State& state, const char* name) {
    gratin::testing::benchmarkContext();
    const std::string path = sharedMesh(name);
    if (!fs::exists(path)) return state.SkipWithError(("no " + path).c_str());
    for (auto _ : state) {
        const gratin::MeshData data = gratin::readers::readMesh(path);
        gratin::gl::Mesh mesh(data);
        glFinish();
        benchmark::DoNotOptimize(mesh.triangleCount());
    }
}

}  // namespace

BENCHMARK_CAPTURE(BM_VtkReaderOnly, bunny_ply, "bunny.ply")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_GratinReadAndUpload, bunny_ply, "bunny.ply")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_VtkReaderOnly, armadillo_obj, "armadillo.obj")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_GratinReadAndUpload, armadillo_obj, "armadillo.obj")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
