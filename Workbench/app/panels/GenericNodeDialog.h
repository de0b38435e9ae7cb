#pragma once

#include <QDialog>
#include <memory>
#include <string>
#include <vector>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/generic/RenderSettings.h"

class QComboBox;
class QLineEdit;
class QTableWidget;

namespace gratin {
class NodeRegistry;
}

namespace gratin::workbench {

class RenderSettingsFields;

/** @brief The types a user parameter can have, as written in files. */
inline constexpr const char* kUserParameterTypes[] = {
    "float", "int", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "color", "mat4"};

/** @brief What the generic node dialog asks for (paper Figure 5). */
struct GenericNodeSpec {
    std::string kind = "gratin.generic.image";  ///< type id of the generic kind
    std::vector<std::string> inputs;
    std::vector<std::string> outputs{"result"};
    std::string glslVersion = "450 core";
    RenderSettings render;
    struct ParameterSpec {
        std::string name, type, defaultValue;
        double min = 0, max = 1;
    };
    std::vector<ParameterSpec> parameters;
};

/**
 * @brief A new generic node of @p spec, its code the kind's default for its ports.
 * @throws Error naming the field at fault (a port that is not a GLSL identifier, an unknown
 *         parameter type, a default value that does not parse).
 */
std::unique_ptr<Node> makeGenericNode(const NodeRegistry& registry, const GenericNodeSpec& spec);

/** @brief The dialog creating any kind of generic node with its settings, inputs, outputs and
 *         parameters. */
class GenericNodeDialog : public QDialog {
    Q_OBJECT

public:
    GenericNodeDialog(const NodeRegistry& registry, const std::string& glslVersion,
                      QWidget* parent = nullptr);
    GenericNodeSpec spec() const;
    /** @brief The node made on "Create" (nullptr before, or when it was refused). */
    std::unique_ptr<Node> takeNode() { return std::move(m_node); }

    /** @brief Makes the node; on an error shows it and stays open. */
    void accept() override;

private:
    const NodeRegistry& m_registry;
    QComboBox* m_kind;
    QLineEdit* m_inputs;
    QLineEdit* m_outputs;
    QLineEdit* m_glsl;
    RenderSettingsFields* m_render;
    QTableWidget* m_parameters;
    std::unique_ptr<Node> m_node;
};

}  // namespace gratin::workbench
