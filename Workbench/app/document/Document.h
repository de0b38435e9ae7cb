#pragma once

#include <QElapsedTimer>
#include <QHash>
#include <QObject>
#include <QPointF>
#include <QStringList>
#include <QTimer>
#include <QUndoStack>
#include <deque>
#include <memory>
#include <optional>

#include "document/DataFileNodes.h"
#include "document/EvaluationWatch.h"
#include "document/FrameStore.h"
#include "document/GpuContext.h"
#include "gratin/engine/core/Camera.h"
#include "gratin/engine/core/Curve.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/NodeRegistry.h"
#include "gratin/engine/gl/NodeTimer.h"
#include "gratin/engine/gl/Program.h"

namespace gratin::workbench {

/**
 * @brief The open pipeline: its graph, file and undo history, and its evaluation in the
 *        application's GPU context. Every edit goes through here as an undoable command and
 *        every engine call runs with the GPU context current. Structural edits are the
 *        engine's invertible GraphEdits: undo touches only the nodes an edit names. Nodes are
 *        named by path ("group/inner"), as the user sees them.
 *
 * Evaluations run in the engine thread (EngineThread): edits are made on the UI thread, which
 * takes the engine between two nodes, and join the running evaluation. Widgets draw the last
 * complete frame (texture(), thumbnail(): copies in a FrameStore) while the next one runs.
 *
 * Edits throw gratin::Error with the reason when refused (a cycle, a missing port) and then
 * leave the pipeline unchanged.
 */
class Document : public QObject {
    Q_OBJECT

public:
    Document(GpuContext& gpu, const NodeRegistry& registry, QObject* parent = nullptr);
    ~Document() override;

    GpuContext& gpu() { return m_gpu; }
    const NodeRegistry& registry() const { return *m_registry; }
    /** @brief Replaces the node types (library reloaded): the pipeline is rebuilt with them. */
    void setRegistry(const NodeRegistry& registry);
    /** @brief The pipeline's graph, the engine held (see EngineThread). */
    Graph& graph();
    QUndoStack& undoStack() { return m_undo; }

    /** @name Files
     *  @{ */
    const QString& filePath() const { return m_filePath; }
    bool isModified() const { return !m_undo.isClean(); }
    void newPipeline();
    /** @brief Loads a .gratin file; on error the current pipeline stays and Error is thrown. */
    void open(const QString& path);
    /** @brief A pipeline from text (autosave recovery), marked modified, saved as @p path. */
    void openText(const std::string& text, const QString& path);
    /** @brief Saves atomically; the file path becomes @p path. Throws Error. */
    void save(const QString& path);
    std::string text() const;
    /** @} */

    /** @brief The node at @p path, nullptr when none. */
    Node* node(const QString& path);
    /** @brief Output @p port of node @p path in the last complete frame, nullptr when none
     *         (yet: an output first asked for inside another context's paint is copied at the
     *         engine thread's next turn, and evaluated() follows). */
    const gl::Texture2D* texture(const QString& path, int port) { return copyOf(path, port, 0); }
    /** @brief The same, shrunk to fit a node's thumbnail. */
    const gl::Texture2D* thumbnail(const QString& path) { return copyOf(path, 0, kThumbnailBox); }

    /** @name Undoable edits
     *  @{ */
    QString addNode(const std::string& typeId, int version, QPointF position);
    /** @brief Adds a node made elsewhere (the generic node dialog). */
    QString addNode(std::unique_ptr<Node> node, QPointF position);
    void removeNodes(const QStringList& names);
    void connectPorts(const QString& from, int output, const QString& to, int input);
    void disconnectInput(const QString& to, int input) { disconnectInputs({{to, input}}); }
    /** @brief Removes the edges into these inputs, as one edit. */
    void disconnectInputs(const QList<QPair<QString, int>>& inputs);
    void moveNodes(const QHash<QString, QPointF>& positions);
    void setParameter(const QString& node, const QString& parameter, std::vector<double> value);
    /** @brief Sets or removes (empty curve) the keyframes of one component. */
    void setCurve(const QString& node, const QString& parameter, int component, const Curve& curve);
    void setSource(const QString& node, gl::ShaderStage stage, const QString& code);
    /** @brief Sets the camera of mesh node @p node, and of the mesh nodes @p linked (views of a
     *         comparison), as one edit. Drags merge into one undo step; @p label ("Frame %1")
     *         names a step of its own that never merges. */
    void setCamera(const QString& node, const Camera& camera, const QStringList& linked = {},
                   const QString& label = {});
    void setTimeline(const Timeline& timeline);
    /** @brief Sets declared setting @p setting of node @p name from its text. */
    void setSetting(const QString& name, const QString& setting, const QString& value);
    /** @brief Fixes (or with nullopt frees) the output size of node @p name. */
    void setSizeOverride(const QString& name, std::optional<Size> size);
    /** @brief Any other change of node @p name (a generic node's ports, GLSL version, OpenGL
     *         settings, user parameters) made by @p change; undo rebuilds that node alone. */
    void editNode(const QString& name, const QString& label,
                  const std::function<void(Node&)>& change);
    QString groupNodes(const QStringList& names);
    QStringList ungroupNode(const QString& name);
    /** @brief Renames node @p path (undoable); returns its new path ("group/name" inside a
     *         group). @throws Error for a name taken or not usable (see Graph::renameNode). */
    QString renameNode(const QString& path, const QString& name);
    /** @brief Adds the nodes of pipeline text (the clipboard), moved by @p offset; renamed when
     *         their names are taken. Returns the new names. */
    QStringList paste(const std::string& text, QPointF offset);
    /**
     * @brief Adds what shows the data file @p path at @p position, as one undo step ("Add
     *        angel.vtp"): for a mesh read by the object node, a g-buffer and a shading node
     *        (meshViewerNodes()); otherwise @p reader's node with its file set. Returns the
     *        names added, the node that shows the data last.
     */
    QStringList addDataFile(const QString& path, const DataFileReader& reader, QPointF position);
    /** @brief readersOf() @p path in this document's registry, with its context current. */
    std::vector<DataFileReader> readersOf(const QString& path);
    /**
     * @brief Copies of top-level node @p name, one for each of @p values of its parameter
     *        @p parameter (a value's components separated by spaces), fed by the same inputs and
     *        placed below it, as one edit: the variants a comparison shows side by side.
     *        Returns the copies' names. @throws Error for an unknown node or parameter, or a
     *        value that does not fit the parameter (nothing is then added).
     */
    QStringList addVariants(const QString& name, const QString& parameter,
                            const QStringList& values);
    /** @} */
    /** @brief Pipeline text holding @p names and the edges between them (for the clipboard). */
    std::string copy(const QStringList& names) const;

    /** @name Time (not an edit: the current frame is not part of the undo history) */
    void setFrame(int frame);

    /** @name Evaluation
     *  @{ */
    /**
     * @brief Whether every node's outputs stay (on, the default: any edit re-runs only what it
     *        reaches). Off, the outputs no later node reads are freed once read, as in batch
     *        renders (Graph::setTransientOutputs): GPU memory follows the graph's width, the
     *        viewed nodes and the thumbnails stay (as copies), and an edit re-runs the dropped
     *        nodes upstream of it.
     */
    bool keepsIntermediates() const { return m_keepIntermediates; }
    void setKeepIntermediates(bool keep);
    /** @brief When off, edits wait for apply() (the "apply" button). */
    bool autoUpdate() const { return m_autoUpdate; }
    void setAutoUpdate(bool on);
    bool needsApply() const { return m_needsApply; }
    /** @brief Evaluates in the engine thread once the UI thread lets go of the engine (the
     *         current event handled: several edits, one evaluation), unless auto-update is off. */
    void requestEvaluation();
    /** @brief Runs node @p path again at the next evaluation (a saver allowed to write now). */
    void runAgain(const QString& path);
    /** @brief True from a request until its evaluation has ended and evaluated() was emitted:
     *         the views show an older frame meanwhile. */
    bool evaluationPending() const { return m_evaluationQueued; }
    /** @brief Evaluates what changed, auto-update on or off (the "apply" button). */
    void apply();
    const gl::NodeTimer& timer() const {
        m_gpu.engine().hold();
        return m_timer;
    }
    /** @brief Watches for nodes that run past the evaluation limit (QSettings
     *         "evaluationLimitSeconds", 5 by default). */
    EvaluationWatch& watch() { return m_watch; }
    /** @brief Evaluations during the last second. */
    double framesPerSecond() const;
    /** @brief Evaluations stopped between two nodes for an edit (they went on afterwards). */
    int stoppedEvaluations() const {
        m_gpu.engine().hold();
        return m_stopped;
    }
    /** @brief CPU time of the last evaluation (issuing the GPU work), in the engine thread. */
    double lastEvaluationMilliseconds() const {
        m_gpu.engine().hold();
        return m_lastEvaluationMs;
    }
    /** @brief Whether mesh node @p node covered no pixel at its last draw (its camera looks
     *         away from the mesh, or is inside it): the viewer says so over the empty view. */
    bool drewNothing(const QString& node) const {
        m_gpu.engine().hold();
        return m_drewNothing.contains(node);
    }
    /** @} */

signals:
    /** Nodes or edges were added or removed, or the whole graph was replaced. */
    void structureChanged();
    /** A node's parameters, code, camera or position changed. */
    void nodeChanged(const QString& name);
    void evaluated();
    /** New copies of the shown outputs (after evaluated(), or after copying what was newly
     *  asked for): the views repaint. */
    void frameReady();
    void timingsUpdated();
    void frameChanged(int frame);
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);
    /** A node's shader code changed (an edit, its undo or redo): emitted before the new code
     *  is evaluated, so that the work can be autosaved first. */
    void codeChanged(const QString& name);
    void autoUpdateChanged(bool on);

private:
    friend class GraphEditCommand;
    friend class ParameterCommand;
    friend class CurveCommand;
    friend class SourceCommand;
    friend class CameraCommand;
    friend class MoveCommand;

    /** @brief Applies @p edit to the graph of group @p groupPath ("" for the pipeline) and puts
     *         it on the undo stack; returns it for its results. Throws Error when refused. */
    template <class Edit>
    Edit& applyEdit(const QString& label, std::unique_ptr<Edit> edit,
                    const QString& groupPath = "");
    /** @brief The graph of group @p groupPath: the pipeline's for "". */
    Graph& graphAt(const QString& groupPath);
    /** @brief Tells the views that an edit or its undo changed the structure. */
    void structureEdited();
    void replaceGraph(std::unique_ptr<Graph> graph);
    Node& requireNode(const QString& path);
    void nodeEdited(const QString& name);
    void codeEdited(const QString& name);
    void collectTimings();
    const gl::Texture2D* copyOf(const QString& path, int port, int box);
    /** The top-level nodes whose outputs the views show (kept when intermediates are dropped). */
    std::vector<NodeId> viewedNodes() const;
    /** Asks the engine thread to evaluate (when @p evaluate) and to copy what is shown. */
    void requestEngine(bool evaluate);
    /** The engine thread's job: see EngineThread::Job. */
    bool runOnEngineThread(const std::function<bool()>& pause);
    /** Back on the UI thread after the job of request @p request: a complete evaluation when
     *  @p graphRan, else copies only. */
    void evaluationEnded(unsigned request, bool graphRan);
    /** Finds the mesh nodes that drew nothing (after an evaluation, in the engine thread), and
     *  logs each newly so. */
    void noteEmptyDraws();

    GpuContext& m_gpu;
    const NodeRegistry* m_registry;
    std::unique_ptr<Graph> m_graph;
    QUndoStack m_undo;
    QString m_filePath;
    gl::NodeTimer m_timer;
    EvaluationWatch m_watch;
    bool m_autoUpdate = true;
    bool m_needsApply = false;
    bool m_evaluationQueued = false;
    // Read by the engine thread's job; written by the UI thread with the engine held.
    unsigned m_requests = 0;  // requests made so far
    bool m_evaluateWanted = false;
    bool m_partial = false;    // an evaluation stopped between nodes: outputs are a mix
    double m_runningMs = 0.0;  // CPU time of the steps of the evaluation in progress
    int m_stopped = 0;
    bool m_keepIntermediates = true;
    static constexpr int kThumbnailBox = 160;
    FrameStore m_frames;
    // The copies after a node run outside its timing: observers end in reverse order.
    ApplyObservers m_observers{{&m_frames, &m_watch}};
    QTimer m_timingPoll;
    std::deque<qint64> m_evaluationTimes;  // ms since m_clock started, of the last second
    QElapsedTimer m_clock;
    double m_lastEvaluationMs = 0.0;
    QStringList m_drewNothing;
};

}  // namespace gratin::workbench
