#pragma once

#include <epoxy/gl.h>  // before any Qt header: Qt's GL headers must not declare GL first

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QString>
#include <map>
#include <memory>

#include "document/EngineThread.h"
#include "viewer/TextureDrawer.h"

namespace gratin::workbench {

/**
 * @brief Sets the application-wide OpenGL format (4.5 core, depth buffer) and one share group
 *        for every context (Qt::AA_ShareOpenGLContexts), and lets the engine's context be made
 *        current in the engine thread as well. Call before QApplication exists.
 */
void configureOpenGL();

/**
 * @brief The context the engine evaluates pipelines in: an offscreen surface in the
 *        application's share group, so the viewer and the graph's thumbnails sample the engine's
 *        textures directly, without readback. Framebuffers and vertex arrays are not shared
 *        between contexts, so every engine call (evaluation, node creation and destruction)
 *        runs with this context current — Document makes sure of it.
 *
 * Evaluations run in its EngineThread, which hands the context to the UI thread when that
 * needs the engine: makeCurrent() takes the engine first.
 */
class GpuContext {
public:
    /** @brief Creates the context; throws gratin::Error when no OpenGL 4.5 core context exists. */
    GpuContext();
    ~GpuContext();
    GpuContext(const GpuContext&) = delete;
    GpuContext& operator=(const GpuContext&) = delete;

    /** @brief Takes the engine from the engine thread (EngineThread::hold) and makes the
     *         context current in the calling (UI) thread. */
    void makeCurrent();
    EngineThread& engine() { return *m_engine; }
    /** @brief Whether the engine's context is current in the calling thread. */
    bool isCurrent() const { return QOpenGLContext::currentContext() == &m_context; }
    /** @brief "4.5 (Core Profile) Mesa 22.3.6, llvmpipe ..." */
    const QString& description() const { return m_description; }

    /** @brief After an evaluation: a fence other contexts wait on before sampling its results
     *         (on the GPU: the CPU does not block). In the engine's context, in either thread. */
    void publishFrame();
    /** @brief Before the engine writes again what widgets sampled: waits (on the GPU) for
     *         their draws since the last call. In the engine's context. */
    void waitForReaders();
    /**
     * @brief Draws an engine texture in the current context (any of the share group; see
     *        TextureDrawer::draw), after making its GPU commands wait for the last published
     *        frame — so no widget samples a texture the engine is still rendering — and
     *        fences its draw for waitForReaders().
     */
    void drawTexture(const gl::Texture2D& texture, const TexturePlacement& placement,
                     const ViewSettings& settings, const gl::Texture2D* b = nullptr,
                     float wipeX = 0.f);

private:
    QOffscreenSurface m_surface;
    QOpenGLContext m_context;
    QString m_description;
    GLsync m_fence = nullptr;
    // The newest fence after a widget's draw, per context (a context's commands end in order).
    std::map<const QOpenGLContext*, GLsync> m_readers;
    std::unique_ptr<TextureDrawer> m_drawer;
    std::unique_ptr<EngineThread> m_engine;  // last: stopped before the context goes
};

}  // namespace gratin::workbench
