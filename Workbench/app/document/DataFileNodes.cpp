#include "document/DataFileNodes.h"

#include <algorithm>
#include <map>
#include <memory>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/core/Text.h"

namespace gratin::workbench {
namespace {

/** @p text escaped for an XML attribute value: the five special characters, and tab and line
 *  ends, which the parser would make spaces. */
std::string xmlEscaped(const std::string& text) {
    static const std::map<char, const char*> kEntities = {
        {'&', "&amp;"},   {'<', "&lt;"},  {'>', "&gt;"},   {'"', "&quot;"},
        {'\'', "&apos;"}, {'\t', "&#9;"}, {'\n', "&#10;"}, {'\r', "&#13;"}};
    std::string out;
    for (char c : text) {
        const auto entity = kEntities.find(c);
        if (entity == kEntities.end())
            out += c;
        else
            out += entity->second;
    }
    return out;
}

}  // namespace

std::vector<DataFileReader> readersOf(const NodeRegistry& registry, const std::string& path) {
    const std::string dotted = lowercaseExtension(path);
    const std::string ext = dotted.empty() ? "" : dotted.substr(1);
    // "gz" stands for ".nii.gz" in the volume readers' list, not for any gzipped file.
    if (ext == "gz" && lowercaseExtension(path.substr(0, path.size() - 3)) != ".nii") return {};
    // Built-in types first: a plugin or node-file type whose id sorts before them must not
    // take their files.
    std::vector<const NodeHandle*> handles = registry.handles();
    std::stable_partition(handles.begin(), handles.end(),
                          [](const NodeHandle* h) { return h->info().library.empty(); });
    std::vector<DataFileReader> found;
    for (const NodeHandle* handle : handles) {
        const NodeTypeInfo& info = handle->info();
        if (registry.findLatest(info.id) != handle) continue;  // one version of each type
        std::unique_ptr<Node> node;
        try {
            node = registry.create(info.id, info.version);
        } catch (const std::exception&) {
            continue;  // a type that cannot be made here reads nothing
        }
        for (const Setting& s : node->settings()) {
            if (s.type() != SettingType::File || s.fileMode() != FileMode::Read ||
                s.fileKind() == FileKind::Any)
                continue;
            const auto& extensions = s.extensions();
            const bool reads =
                std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
            const bool kindTaken =
                std::any_of(found.begin(), found.end(),
                            [&](const DataFileReader& r) { return r.kind == s.fileKind(); });
            if (reads && !kindTaken)
                found.push_back(
                    {info.id, info.version, s.name(), s.fileKind(), info.path + info.name});
        }
    }
    return found;
}

std::string meshViewerNodes(const std::string& path) {
    return R"(<?xml version="1.0" encoding="UTF-8"?>
<gratin format="1">
  <node type="gratin.generic.object" version="1" name="mesh" x="0" y="0">
    <settings glsl="450 core" mesh=")" +
           xmlEscaped(path) + R"(">
      <output name="normal" />
      <output name="depth" />
      <shader stage="vertex"><![CDATA[// A g-buffer of the mesh: view-space normals, and depth (distance to the eye).
out vec3 normalV;
out vec3 positionV;
void main() {
    vec4 p = view * model * vec4(inVertex, 1.0);
    normalV = normalMatrix * inNormal;
    positionV = p.xyz;
    gl_Position = proj * p;
}
]]></shader>
      <shader stage="fragment"><![CDATA[in vec3 normalV;
in vec3 positionV;
void main() {
    vec3 n = normalize(normalV);
    normal = vec4(gl_FrontFacing ? n : -n, 1.0);  // alpha 1 marks the surface
    depth = vec4(vec3(length(positionV)), 1.0);
}
]]></shader>
    </settings>
  </node>
  <node type="gratin.generic.image" version="1" name="shading" x="220" y="0">
    <parameter name="colour" type="color" value="0.8 0.78 0.74 1" default="0.8 0.78 0.74 1" min="0" max="1" />
    <settings glsl="450 core">
      <input name="normal" />
      <output name="shaded" />
      <shader stage="fragment"><![CDATA[// A key light from the upper left and a dim fill from the right, on the mesh's normals.
void main() {
    vec4 n = texture(normal, texcoord);
    if (n.a < 0.5) {
        shaded = vec4(0.0);  // no surface: transparent
        return;
    }
    vec3 N = normalize(n.xyz);
    float key = max(dot(N, normalize(vec3(-0.5, 0.6, 0.65))), 0.0);
    float fill = max(dot(N, normalize(vec3(0.7, -0.2, 0.4))), 0.0);
    shaded = vec4(colour.rgb * (0.12 + 0.78 * key + 0.25 * fill), 1.0);
}
]]></shader>
    </settings>
  </node>
  <connection from="mesh" output="normal" to="shading" input="normal" />
</gratin>
)";
}

}  // namespace gratin::workbench
