#pragma once

#include <epoxy/gl.h>  // before any Qt header

#include <QHash>
#include <QPointF>
#include <QRect>

#include "gratin/engine/gl/Program.h"
#include "gratin/engine/gl/Texture.h"
#include "viewer/ViewSettings.h"

class QOpenGLContext;

namespace gratin::workbench {

/** @brief Where a texture goes: a rectangle of the current framebuffer (GL convention, origin at
 *         the bottom left) and the texel window shown in it. */
struct TexturePlacement {
    QRect viewport;     ///< framebuffer pixels
    QPointF centre;     ///< level-0 texel shown at the rectangle's centre
    double zoom = 1.0;  ///< framebuffer pixels per level-0 texel
};

/**
 * @brief Draws engine textures with the view settings (textureDisplay.glsl), in whatever
 *        context of the application's share group is current: the program is shared, the
 *        empty vertex array (which is not shareable) is made once per context.
 */
class TextureDrawer {
public:
    /** @brief Builds the program in the current context; throws gratin::Error if it fails. */
    TextureDrawer();

    /** @brief Draws @p texture; with @p b, shows @p b right of framebuffer column @p wipeX. */
    void draw(const gl::Texture2D& texture, const TexturePlacement& placement,
              const ViewSettings& settings, const gl::Texture2D* b = nullptr, float wipeX = 0.f);

    /** @brief The zoom that fits @p size into @p viewport (whole texture visible). */
    static double fitZoom(QSize textureSize, QSize viewport);

private:
    GLuint vertexArrayOfCurrentContext();

    gl::Program m_program{gl::NoCreate};
    QHash<QOpenGLContext*, GLuint> m_vertexArrays;
};

}  // namespace gratin::workbench
