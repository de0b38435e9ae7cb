#pragma once

#include <memory>
#include <string>

#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/gl/FullscreenTriangle.h"

namespace gratin {

/**
 * @brief What the generic kinds drawn over the whole output share (image, ping-pong, pyramid):
 *        one editable fragment stage, the full-screen vertex shader, and the image header with
 *        the kind's own declarations. Kinds differ in how many passes they draw, into what.
 */
class FullscreenGenericNode : public GenericNode {
public:
    explicit FullscreenGenericNode(const NodeHandle& handle);

    std::vector<gl::ShaderStage> editableStages() const override;
    std::string header(gl::ShaderStage stage) const override;
    std::string defaultSource(gl::ShaderStage stage) const override;

    void init() override;
    void clean() override;
    /** @brief The first connected input's place (georeferencing rescaled to this node's
     *         output size), with new values: see derivedRaster(). */
    const RasterMetadata* outputMetadata(int port) const override;

protected:
    /** @brief Declarations the kind adds to the header (before `in vec2 texcoord;`). */
    virtual std::string kindDeclarations() const { return {}; }
    std::vector<gl::ShaderSource> programSources() const override;
    /** @brief One full-screen pass of @p program into @p target, inputs and parameters bound
     *         (texture units 0..inputs-1; a kind binds its own samplers after them). */
    void drawPass(const gl::Program& program, const gl::Framebuffer& target) const;

private:
    std::unique_ptr<gl::FullscreenTriangle> m_triangle;
    mutable RasterMetadata m_derived;  ///< what outputMetadata() last returned
};

}  // namespace gratin
