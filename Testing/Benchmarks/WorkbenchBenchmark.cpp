// Responsiveness of the workbench (issues 6 and 18): how long the UI thread is held per edit
// and per repaint, and the time from a parameter change to the updated viewer, on a 50-node
// pipeline at 1024² evaluated in the engine thread; against the engine alone evaluating the
// same pipeline in the same run. Needs a display (Xvfb in ctest).
#include <benchmark/benchmark.h>

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <memory>

#include "Application.h"
#include "BuiltinRegistry.h"
#include "document/Document.h"
#include "document/EngineThread.h"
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

/** Milliseconds since @p timer started. */
double elapsedMs(const QElapsedTimer& timer) {
    return double(timer.nsecsElapsed()) * 1e-6;
}

/** The pipeline open in a document, its last node in an 800×800 viewer, evaluated once. */
struct Bench {
    Document doc{*g_gpu, registry()};
    ViewerWidget viewer{doc};
    int frames = 0;         // viewer repaints after a new frame
    double finishMs = 0.0;  // the viewer's draws, waited for after each repaint

    explicit Bench(int size) {
        doc.openText(chainPipeline(size), "");
        viewer.resize(800, 800);
        viewer.show();
        viewer.setSource({QString("pass %1").arg(kNodes - 1), 0});
        waitForFrame();
    }
    ~Bench() { doc.undoStack().setClean(); }

    /** Runs the event loop until the engine thread's frame is in the viewer. */
    void waitForFrame() {
        while (doc.evaluationPending())
            QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
        repaintViewer();
    }
    /** The edit, handled as the event of a slider's move is: the engine taken for it, and let
     *  go after (see Application::notify). Returns how long the UI thread was held. */
    double edit(const QString& node, double gain) {
        QElapsedTimer held;
        held.start();
        doc.setParameter(node, "gain", {gain});
        EngineThread::letGoAll();
        return elapsedMs(held);
    }
    /** A repaint of the viewer and its composition into the window (the update requests it
     *  posts): how long they held the UI thread; then how long the viewer's own draw took the
     *  GPU (llvmpipe: the CPU) after that (added to finishMs). */
    double repaintViewer() {
        QElapsedTimer held;
        held.start();
        viewer.repaint();
        QCoreApplication::sendPostedEvents(nullptr, QEvent::UpdateRequest);
        const double paintMs = elapsedMs(held);
        viewer.makeCurrent();
        glFinish();  // the pixels are on screen once the GPU is done
        viewer.doneCurrent();
        finishMs += elapsedMs(held) - paintMs;
        ++frames;
        return paintMs;
    }
};

/** One edit at a time: each waits for its frame. UI time held per edit, and the latency from
 *  the edit to the new frame in the viewer. */
void BM_EditToViewer(benchmark::State& state) {
    Bench bench(int(state.range(0)));
    const QString node = changedNode(state);
    double gain = 1.0, editMs = 0.0, paintMs = 0.0, maxHeldMs = 0.0, latencyMs = 0.0;
    for (auto _ : state) {
        gain = gain == 1.0 ? 0.999 : 1.0;
        QElapsedTimer latency;
        latency.start();
        const double e = bench.edit(node, gain);
        while (bench.doc.evaluationPending())
            QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
        const double p = bench.repaintViewer();
        latencyMs += elapsedMs(latency);
        editMs += e;
        paintMs += p;
        maxHeldMs = std::max({maxHeldMs, e, p});
    }
    const auto average = benchmark::Counter::kAvgIterations;
    state.counters["edit_held_ms"] = benchmark::Counter(editMs, average);
    state.counters["paint_held_ms"] = benchmark::Counter(paintMs, average);
    state.counters["viewer_draw_ms"] = benchmark::Counter(bench.finishMs, average);
    state.counters["max_held_ms"] = maxHeldMs;
    state.counters["latency_ms"] = benchmark::Counter(latencyMs, average);
}

/** A slider dragged at 60 events a second: an edit every 16 ms whatever the engine does, the
 *  viewer repainted whenever a frame is complete. UI time held per edit and per repaint (the
 *  edit waits for the engine thread to stop between two nodes), the frames shown, and the
 *  latency from the last edit to its frame in the viewer. */
void BM_SliderDrag(benchmark::State& state) {
    Bench bench(int(state.range(0)));
    const QString node = changedNode(state);
    bool repaint = false;
    QObject::connect(&bench.doc, &Document::frameReady, [&] { repaint = true; });
    double gain = 1.0, editMs = 0.0, paintMs = 0.0, maxEditMs = 0.0, maxPaintMs = 0.0;
    int paints = 0;
    const int framesBefore = bench.frames;
    for (auto _ : state) {
        QElapsedTimer tick;
        tick.start();
        gain = gain == 1.0 ? 0.999 : 1.0;
        const double e = bench.edit(node, gain);
        editMs += e;
        maxEditMs = std::max(maxEditMs, e);
        for (qint64 left; (left = 16 - tick.elapsed()) > 0;) {
            QEventLoop wait;  // asleep until the next edit is due or a frame is ready
            QTimer::singleShot(int(left), &wait, &QEventLoop::quit);
            QObject::connect(&bench.doc, &Document::frameReady, &wait, &QEventLoop::quit);
            wait.exec();
            if (repaint) {
                repaint = false;
                const double p = bench.repaintViewer();
                paintMs += p;
                maxPaintMs = std::max(maxPaintMs, p);
                ++paints;
            }
        }
    }
    QElapsedTimer latency;
    latency.start();
    bench.waitForFrame();
    const auto average = benchmark::Counter::kAvgIterations;
    state.counters["edit_held_ms"] = benchmark::Counter(editMs, average);
    state.counters["edit_held_max_ms"] = maxEditMs;
    state.counters["paint_held_ms"] = paints ? paintMs / paints : 0.0;
    state.counters["paint_held_max_ms"] = maxPaintMs;
    state.counters["frames_per_edit"] =
        benchmark::Counter(double(bench.frames - framesBefore), average);
    state.counters["last_edit_to_frame_ms"] = elapsedMs(latency);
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
BENCHMARK(BM_EditToViewer)
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Args({64, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SliderDrag)
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Iterations(60)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EngineOnly)
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Args({64, 0})
    ->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    configureOpenGL();
    Application app(argc, argv);
    GpuContext gpu;
    g_gpu = &gpu;
    benchmark::AddCustomContext("renderer", gpu.description().toStdString());
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    g_gpu = nullptr;
    return 0;
}
