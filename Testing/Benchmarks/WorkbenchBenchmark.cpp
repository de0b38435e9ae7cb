// Responsiveness of the workbench (issue 6): the time from a parameter change to the updated
// viewer on a 50-node pipeline at 1024², against the engine alone evaluating the same pipeline
// in the same run. Needs a display (Xvfb in ctest).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <memory>

#include "BuiltinRegistry.h"
#include "document/Document.h"
#include "document/GpuContext.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/io/PipelineFile.h"
#include "viewer/ViewerWidget.h"

using namespace gratin;
using namespace gratin::workbench;

namespace {

constexpr int kNodes = 50;
GpuContext* g_gpu = nullptr;

const NodeRegistry& registry() {
    return gratin::testing::builtinRegistry();
}

/** A chain of kNodes image nodes at size², each with a `gain` parameter: node i is "pass i". */
std::string chainPipeline(int size) {
    Graph graph;
    graph.setDefaultOutputSize({size, size});
    NodeId previous = kNoNode;
    for (int i = 0; i < kNodes; ++i) {
        auto node = registry().create(GenericImageNode::kTypeId, GenericImageNode::kVersion);
        auto& image = dynamic_cast<GenericImageNode&>(*node);
        const bool first = i == 0;
        image.setPortNames(first ? std::vector<std::string>{} : std::vector<std::string>{"src"},
                           {"o"});
        Parameter gain("gain", ParameterType::Float);
        gain.setDefault({1.0});
        image.addUserParameter(gain);
        image.setSource(
            gl::ShaderStage::Fragment,
            first ? "void main() { o = gain * vec4(texcoord, 0.5, 1.0); }\n"
                  : "void main() { o = gain * texture(src, texcoord) * 0.99 + vec4(0.01); }\n");
        const NodeId id = graph.addNode(std::move(node), "pass " + std::to_string(i));
        if (!first) graph.connect(previous, 0, id, 0);
        previous = id;
    }
    return serializePipeline(graph);
}

/** Which node changes: the first re-runs all 50, the last only itself. */
QString changedNode(const benchmark::State& state) {
    return QString("pass %1").arg(state.range(1) == 0 ? 0 : kNodes - 1);
}

void BM_ParameterToViewer(benchmark::State& state) {
    Document doc(*g_gpu, registry());
    doc.openText(chainPipeline(int(state.range(0))), "");
    ViewerWidget viewer(doc);
    viewer.resize(800, 800);
    viewer.show();
    viewer.setSource({QString("pass %1").arg(kNodes - 1), 0});
    doc.evaluateNow();
    viewer.repaint();
    const QString node = changedNode(state);
    double gain = 1.0;
    double uiMs = 0.0, evaluateMs = 0.0;
    for (auto _ : state) {
        gain = gain == 1.0 ? 0.999 : 1.0;
        QElapsedTimer ui;
        ui.start();
        doc.setParameter(node, "gain", {gain});  // the edit, as the parameter panel makes it
        doc.evaluateNow();                       // what the event loop runs next
        evaluateMs += double(ui.nsecsElapsed()) * 1e-6;
        viewer.repaint();  // the viewer draws the new texture
        uiMs += double(ui.nsecsElapsed()) * 1e-6;
        viewer.makeCurrent();
        glFinish();  // the pixels are on screen once the GPU is done
    }
    state.counters["ui_thread_ms"] = benchmark::Counter(uiMs, benchmark::Counter::kAvgIterations);
    state.counters["evaluate_ms"] =
        benchmark::Counter(evaluateMs, benchmark::Counter::kAvgIterations);
    doc.undoStack().setClean();
}

void BM_EngineOnly(benchmark::State& state) {
    g_gpu->makeCurrent();
    std::unique_ptr<Graph> graph = parsePipeline(chainPipeline(int(state.range(0))), registry());
    graph->evaluate();
    glFinish();
    Node* node = graph->findNode(changedNode(state).toStdString());
    double gain = 1.0;
    for (auto _ : state) {
        gain = gain == 1.0 ? 0.999 : 1.0;
        node->parameters().setValue("gain", {gain});
        graph->evaluate();
        glFinish();
    }
}

}  // namespace

// Arguments: output size, then 0 (the first node changes: 50 re-run) or 1 (the last: 1 re-runs).
BENCHMARK(BM_ParameterToViewer)
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Args({64, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EngineOnly)
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Args({64, 0})
    ->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    configureOpenGL();
    QApplication app(argc, argv);
    GpuContext gpu;
    g_gpu = &gpu;
    benchmark::AddCustomContext("renderer", gpu.description().toStdString());
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    g_gpu = nullptr;
    return 0;
}
