#include "gratin/engine/io/NodeFile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "PipelineXml.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/AtomicFile.h"

namespace gratin {
namespace {

/** A node type defined by a node file: the stored node, re-read for every instance. */
class NodeFileHandle final : public NodeHandle {
public:
    NodeFileHandle(NodeTypeInfo info, std::shared_ptr<const NodeHandle> base, std::string text,
                   const NodeRegistry& registry)
        : m_info(std::move(info)),
          m_base(std::move(base)),
          m_text(std::move(text)),
          m_registry(registry) {}

    const NodeTypeInfo& info() const override { return m_info; }

    std::unique_ptr<Node> createInstanceAs(const NodeHandle& reported) const override {
        std::unique_ptr<Node> node = m_base->createInstanceAs(reported);
        pugi::xml_document doc;
        doc.load_buffer(m_text.data(), m_text.size());  // parsed once already, when loaded
        const XmlReader r(m_text, m_info.library);
        readNodeContents(r, doc.document_element().child("node"), *node, m_registry,
                         std::filesystem::path(m_info.library).parent_path().string());
        return node;
    }

    void setPorts(std::vector<std::string> inputs, std::vector<std::string> outputs) {
        m_info.inputs = std::move(inputs);
        m_info.outputs = std::move(outputs);
    }

private:
    NodeTypeInfo m_info;
    std::shared_ptr<const NodeHandle> m_base;  // the class the instances are made of
    std::string m_text;
    const NodeRegistry& m_registry;
};

}  // namespace

std::string serializeNodeFile(const Node& node, const NodeTypeInfo& info) {
    pugi::xml_document doc;
    pugi::xml_node root = startDocument(doc, "gratin-node");
    root.append_attribute("format") = kNodeFileFormatVersion;
    root.append_attribute("id") = info.id.c_str();
    root.append_attribute("version") = info.version;
    root.append_attribute("name") = info.name.c_str();
    root.append_attribute("path") = info.path.c_str();
    root.append_child("description").text() = info.description.c_str();
    root.append_child("help").text() = info.help.c_str();
    writeNodeElement(node, root);
    return documentText(doc);
}

void saveNodeFile(const Node& node, const NodeTypeInfo& info, const std::string& path) {
    writeFileAtomically(path, serializeNodeFile(node, info));
}

std::shared_ptr<NodeHandle> loadNodeFile(const std::string& path, const NodeRegistry& registry) {
    std::string text = readFileText(path, "node file");
    pugi::xml_document doc;
    pugi::xml_node root =
        openDocument(doc, text, path, "gratin-node", "node file", kNodeFileFormatVersion);
    const XmlReader r(text, path);
    NodeTypeInfo info;
    info.id = r.required(root, "id");
    if (info.id.empty()) r.fail(root, "the node type id is empty");
    info.version = r.requiredInt(root, "version");
    info.name = r.required(root, "name");
    info.path = root.attribute("path").value();
    info.description = root.child("description").text().get();
    info.help = root.child("help").text().get();
    info.library = std::filesystem::absolute(path).lexically_normal().string();
    pugi::xml_node stored = root.child("node");
    if (!stored) r.fail(root, "a node file needs the <node> it defines");
    const std::string baseId = r.required(stored, "type");
    const int baseVersion = r.requiredInt(stored, "version");
    const NodeHandle* base = registry.find(baseId, baseVersion);
    if (!base) {
        try {
            registry.create(baseId, baseVersion);  // for its message naming installed versions
        } catch (const Error& e) {
            r.fail(stored, e.message());
        }
    }
    // Nodes take their first ports from the type they report: the stored class's until the
    // probe below tells the file's (a stored node without <settings> keeps the class's).
    info.inputs = base->info().inputs;
    info.outputs = base->info().outputs;
    auto handle =
        std::make_shared<NodeFileHandle>(info, base->shared_from_this(), std::move(text), registry);
    // One instance now: it checks the whole file and tells the ports.
    std::unique_ptr<Node> probe = handle->createInstance();
    handle->setPorts(probe->inputNames(), probe->outputNames());
    return handle;
}

}  // namespace gratin
