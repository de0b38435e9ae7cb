// Poisson and FFT at 1024^2 on the GPU (the built-in plugin nodes, through a graph) against CPU
// references in the same run: Eigen's conjugate gradient on the same discrete Poisson problem,
// to at least the same residual, and Eigen's FFT (kissfft) and FFTW on the same two complex
// signals.
#include <benchmark/benchmark.h>
#include <fftw3.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <cmath>
#include <complex>
#include <memory>
#include <unsupported/Eigen/FFT>

#include "BenchmarkContext.h"
#include "BuiltinRegistry.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/GpuTransfer.h"

using namespace gratin;

namespace {

/** The benchmark problem: u fixed on the border and on a grid of dots, f = 0.05 elsewhere. */
bool isFixed(int x, int y, int n) {
    return x == 0 || y == 0 || x == n - 1 || y == n - 1 || (x % 32 == 16 && y % 32 == 16);
}
float fixedValue(int x, int y, int n) {
    return float(std::sin(6.0 * x / n) * std::cos(4.0 * y / n));
}

const char* kConstraintsBody =
    "void main() {\n"
    "    ivec2 p = ivec2(gl_FragCoord.xy);\n"
    "    int n = int(size);\n"
    "    bool fixedPixel = p.x == 0 || p.y == 0 || p.x == n - 1 || p.y == n - 1 ||\n"
    "                      (p.x % 32 == 16 && p.y % 32 == 16);\n"
    "    float v = sin(6.0 * float(p.x) / size) * cos(4.0 * float(p.y) / size);\n"
    "    constraints = vec4(vec3(fixedPixel ? v : 0.0), fixedPixel ? 1.0 : 0.0);\n"
    "    rhs = vec4(vec3(0.05), 0.0);\n"
    "}\n";

/** A generic image node with outputs @p outputs and code @p body, added to @p graph. */
GenericImageNode& addGenerator(Graph& graph, std::vector<std::string> outputs,
                               const std::string& body) {
    auto node = gratin::testing::builtinRegistry().create(GenericImageNode::kTypeId, 1);
    auto& generator = dynamic_cast<GenericImageNode&>(*node);
    generator.setPortNames({}, std::move(outputs));
    generator.setSource(gl::ShaderStage::Fragment, body);
    graph.addNode(std::move(node), "generator");
    return generator;
}

/** Both solvers must reach this max residual (the GPU's float32 multigrid gets about 1e-5 in 10
 *  cycles): a solver that stops converging is an error, not a slow benchmark. */
constexpr double kMaxResidual = 1e-4;

/** Max residual of the solution's red channel, on the CPU (for the report, not timed). */
double residualOf(const Image& u, int n) {
    double worst = 0;
    for (int y = 1; y < n - 1; ++y)
        for (int x = 1; x < n - 1; ++x) {
            if (isFixed(x, n - 1 - y, n)) continue;  // image rows are top-first
            const double lap = u.pixel(x + 1, y)[0] + u.pixel(x - 1, y)[0] + u.pixel(x, y + 1)[0] +
                               u.pixel(x, y - 1)[0] - 4.0 * u.pixel(x, y)[0];
            worst = std::max(worst, std::abs(0.05 - lap));
        }
    return worst;
}

void BM_PoissonGpuMultigrid(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    const int n = int(state.range(0));
    Graph graph;
    graph.setDefaultOutputSize({n, n});
    GenericImageNode& problem = addGenerator(graph, {"constraints", "rhs"}, kConstraintsBody);
    Parameter size("size", ParameterType::Float);
    size.setDefault({double(n)});
    problem.addUserParameter(size);
    const NodeId s = problem.id();
    const NodeId poisson = graph.addNode(
        gratin::testing::builtinRegistry().create("gratin.filter.poisson", 1), "poisson");
    graph.connect(s, 0, poisson, 0);
    graph.connect(s, 1, poisson, 1);
    graph.node(poisson).parameters().setValue("cycles", {double(state.range(1))});
    graph.evaluate();
    glFinish();
    for (auto _ : state) {
        graph.markDirty(poisson);
        graph.evaluate();
        glFinish();
    }
    const double residual = residualOf(gl::readbackImage(*graph.node(poisson).outputTexture(0)), n);
    state.counters["residual"] = residual;
    if (!(residual < kMaxResidual)) state.SkipWithError("the GPU solver did not converge");
    // The reduction a V-cycle brings, from the residuals after 1 and 3 cycles (before float32's
    // floor), not timed.
    auto residualAfter = [&](int cycles) {
        graph.node(poisson).parameters().setValue("cycles", {double(cycles)});
        graph.evaluate();
        return residualOf(gl::readbackImage(*graph.node(poisson).outputTexture(0)), n);
    };
    state.counters["per_cycle"] = std::sqrt(residualAfter(3) / residualAfter(1));
}

void BM_PoissonCpuEigenCG(benchmark::State& state) {
    const int n = int(state.range(0));
    // Unknowns: the free pixels. Equations: -lap(u) = -f (symmetric positive definite).
    std::vector<int> index(std::size_t(n) * std::size_t(n), -1);
    int unknowns = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            if (!isFixed(x, y, n)) index[std::size_t(y * n + x)] = unknowns++;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd b = Eigen::VectorXd::Constant(unknowns, -0.05);
    for (int y = 1; y < n - 1; ++y)
        for (int x = 1; x < n - 1; ++x) {
            const int i = index[std::size_t(y * n + x)];
            if (i < 0) continue;
            entries.emplace_back(i, i, 4.0);
            for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int qx = x + dx, qy = y + dy;
                const int j = index[std::size_t(qy * n + qx)];
                if (j >= 0)
                    entries.emplace_back(i, j, -1.0);
                else
                    b[i] += fixedValue(qx, qy, n);
            }
        }
    Eigen::SparseMatrix<double> a(unknowns, unknowns);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-6);  // relative: well below the GPU solver's float32 residual
    cg.compute(a);
    Eigen::VectorXd u;
    for (auto _ : state) {
        u = cg.solve(b);
        benchmark::DoNotOptimize(u.data());
    }
    const double residual = (a * u - b).cwiseAbs().maxCoeff();
    state.counters["residual"] = residual;
    if (!(residual < kMaxResidual)) state.SkipWithError("the CPU solver did not converge");
    state.counters["iterations"] = double(cg.iterations());
}

void BM_FftGpu(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    const int n = int(state.range(0));
    Graph graph;
    graph.setDefaultOutputSize({n, n});
    const NodeId s = addGenerator(graph, {"signal"},
                                  "void main() { signal = vec4(sin(40.0 * texcoord.x), 0.0, "
                                  "cos(9.0 * texcoord.y), 0.0); }\n")
                         .id();
    const NodeId fft =
        graph.addNode(gratin::testing::builtinRegistry().create("gratin.filter.fft", 1), "fft");
    graph.connect(s, 0, fft, 0);
    graph.evaluate();
    glFinish();
    for (auto _ : state) {
        graph.markDirty(fft);
        graph.evaluate();
        glFinish();
    }
}

void BM_FftCpuEigen(benchmark::State& state) {
    // The same work: two complex n x n signals (the GPU node's R+iG and B+iA), rows then columns.
    const int n = int(state.range(0));
    const std::vector<std::complex<float>> input(std::size_t(2 * n * n), {0.5f, 0.25f});
    std::vector<std::complex<float>> signals;
    std::vector<std::complex<float>> line(static_cast<std::size_t>(n)),
        out(static_cast<std::size_t>(n));
    Eigen::FFT<float> fft;
    for (auto _ : state) {
        signals = input;  // the same data every time (transforming in place would overflow)
        for (int s = 0; s < 2; ++s) {
            std::complex<float>* image = signals.data() + std::size_t(s * n * n);
            for (int y = 0; y < n; ++y) {
                std::copy_n(image + std::size_t(y * n), n, line.begin());
                fft.fwd(out, line);
                std::copy_n(out.begin(), n, image + std::size_t(y * n));
            }
            for (int x = 0; x < n; ++x) {
                for (int y = 0; y < n; ++y) line[std::size_t(y)] = image[std::size_t(y * n + x)];
                fft.fwd(out, line);
                for (int y = 0; y < n; ++y) image[std::size_t(y * n + x)] = out[std::size_t(y)];
            }
        }
        benchmark::DoNotOptimize(signals.data());
    }
}

void BM_FftCpuFftw(benchmark::State& state) {
    // The same two complex n x n signals through FFTW's single-precision 2D plan (one thread),
    // planned with FFTW_MEASURE before the timing.
    const int n = int(state.range(0));
    const int sizes[2] = {n, n};
    auto* in = fftwf_alloc_complex(std::size_t(2 * n * n));
    auto* out = fftwf_alloc_complex(std::size_t(2 * n * n));
    fftwf_plan plan = fftwf_plan_many_dft(2, sizes, 2, in, nullptr, 1, n * n, out, nullptr, 1,
                                          n * n, FFTW_FORWARD, FFTW_MEASURE);
    for (int i = 0; i < 2 * n * n; ++i) {  // after planning, which overwrites the arrays
        in[i][0] = 0.5f;
        in[i][1] = 0.25f;
    }
    for (auto _ : state) {
        fftwf_execute(plan);
        benchmark::DoNotOptimize(out);
    }
    fftwf_destroy_plan(plan);
    fftwf_free(in);
    fftwf_free(out);
}

}  // namespace

BENCHMARK(BM_PoissonGpuMultigrid)
    ->Args({1024, 10})
    ->Args({64, 10})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PoissonCpuEigenCG)->Arg(1024)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FftGpu)->Arg(1024)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FftCpuEigen)->Arg(1024)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FftCpuFftw)->Arg(1024)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();
