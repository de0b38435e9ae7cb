#include "document/GpuContext.h"

#include <QAbstractEventDispatcher>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QSurfaceFormat>

#include "gratin/engine/core/Error.h"

namespace gratin::workbench {

void configureOpenGL() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    QSurfaceFormat::setDefaultFormat(format);
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    // The engine's context moves between the UI and the engine thread (EngineThread).
    QCoreApplication::setAttribute(Qt::AA_DontCheckOpenGLContextThreadAffinity);
}

GpuContext::GpuContext() {
    m_surface.setFormat(QSurfaceFormat::defaultFormat());
    m_surface.create();
    m_context.setFormat(QSurfaceFormat::defaultFormat());
    m_context.setShareContext(QOpenGLContext::globalShareContext());
    if (!m_context.create() || !m_context.makeCurrent(&m_surface))
        throw Error("cannot create an OpenGL context through Qt (platform '" +
                    QGuiApplication::platformName().toStdString() + "')");
    const QSurfaceFormat got = m_context.format();
    if (got.version() < qMakePair(4, 5) || got.profile() != QSurfaceFormat::CoreProfile)
        throw Error("the workbench needs OpenGL 4.5 core; the display offers " +
                    std::to_string(got.majorVersion()) + "." + std::to_string(got.minorVersion()));
    m_description = QString::fromLatin1(reinterpret_cast<const char*>(glGetString(GL_VERSION))) +
                    ", " +
                    QString::fromLatin1(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    m_drawer = std::make_unique<TextureDrawer>();
    m_engine = std::make_unique<EngineThread>(m_context, m_surface);
    // Code outside any event (start-up) may hold the engine: the loop lets go before it sleeps.
    QObject::connect(QAbstractEventDispatcher::instance(), &QAbstractEventDispatcher::aboutToBlock,
                     &m_surface, [this] { m_engine->letGo(); });
}

GpuContext::~GpuContext() {
    m_engine.reset();
    makeCurrent();
    if (m_fence) glDeleteSync(m_fence);
    for (const auto& [context, reader] : m_readers) glDeleteSync(reader);
    m_drawer.reset();
    m_context.doneCurrent();
}

void GpuContext::makeCurrent() {
    if (m_engine) m_engine->hold();
    if (QOpenGLContext::currentContext() != &m_context) m_context.makeCurrent(&m_surface);
}

void GpuContext::publishFrame() {
    if (m_fence) glDeleteSync(m_fence);
    m_fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();  // the fence must reach the GPU before another context waits on it
}

void GpuContext::drawTexture(const gl::Texture2D& texture, const TexturePlacement& placement,
                             const ViewSettings& settings, const gl::Texture2D* b, float wipeX) {
    m_engine->hold();  // the fences are the engine's (held already by whoever asked the copy)
    if (m_fence) glWaitSync(m_fence, 0, GL_TIMEOUT_IGNORED);
    m_drawer->draw(texture, placement, settings, b, wipeX);
    GLsync& reader = m_readers[QOpenGLContext::currentContext()];
    if (reader) glDeleteSync(reader);
    reader = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();  // the engine's context waits on it
}

void GpuContext::waitForReaders() {
    for (const auto& [context, reader] : m_readers) {
        glWaitSync(reader, 0, GL_TIMEOUT_IGNORED);
        glDeleteSync(reader);
    }
    m_readers.clear();
}
}  // namespace gratin::workbench
