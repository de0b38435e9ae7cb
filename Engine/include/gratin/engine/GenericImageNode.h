#pragma once

#include <memory>

#include "gratin/engine/GenericNode.h"
#include "gratin/engine/gl/FullscreenTriangle.h"

namespace gratin {

/**
 * @brief The generic image node (paper Figure 6): a fragment shader written by the user, drawn
 *        over the whole output; inputs are sampled at `texcoord`.
 */
class GenericImageNode final : public GenericNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.image";
    static constexpr int kVersion = 1;
    static std::unique_ptr<NodeHandle> makeHandle();

    explicit GenericImageNode(const NodeHandle& handle);

    std::vector<gl::ShaderStage> editableStages() const override;
    std::string header(gl::ShaderStage stage) const override;
    std::string defaultSource(gl::ShaderStage stage) const override;

    void init() override;
    void clean() override;
    void apply() override;

protected:
    std::vector<gl::ShaderSource> programSources() const override;

private:
    std::unique_ptr<gl::FullscreenTriangle> m_triangle;
};

}  // namespace gratin
