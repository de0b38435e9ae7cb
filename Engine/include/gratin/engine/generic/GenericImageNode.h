#pragma once

#include <memory>

#include "gratin/engine/generic/FullscreenGenericNode.h"

namespace gratin {

/**
 * @brief The generic image node (paper Figure 6): a fragment shader written by the user, drawn
 *        over the whole output; inputs are sampled at `texcoord`.
 */
class GenericImageNode final : public FullscreenGenericNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.image";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit GenericImageNode(const NodeHandle& handle);
    void apply() override;
};

}  // namespace gratin
