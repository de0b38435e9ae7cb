#include "gratin/nodes/VolumeNode.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/core/Text.h"
#include "gratin/readers/VolumeReader.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> VolumeNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Volume";
    info.path = "Generic/";
    info.description = "A volume file ray-marched (or sliced) by your fragment shader.";
    info.help =
        "Reads the 'volume' file (.vti, .mhd, .mha, .nhdr, .nrrd, .vtk, .slc, .nii, .nii.gz, or\n"
        "a DICOM folder; relative to the pipeline's folder) into a 3D texture of the smallest\n"
        "exact format, uploaded once. Your fragment shader runs once per pixel with the header\n"
        "of Documentation/volumes.md: sampler3D volume, Ray pixelRay() (eye, direction, box\n"
        "entry and exit), raySteps(ray), volumeValue/Normalized/Gradient(p) in world units,\n"
        "transferAt(tf, v), windowDepth(p), stepSize and the camera's view and proj. The default\n"
        "shader composites front to back through the 'transfer' input (a transfer-function\n"
        "node). A new node, or another file, frames the volume; the camera is saved with the\n"
        "node.";
    info.inputs = {"transfer"};
    info.outputs = {"color"};
    return makeNodeHandle<VolumeNode>(std::move(info));
}

VolumeNode::VolumeNode(const NodeHandle& handle) : GenericVolumeNode(handle) {
    declareSetting(Setting::file("volume", FileKind::Volume, readers::volumeFileExtensions())
                       .setLabel("Volume")
                       .setHelp("the volume file, or a DICOM folder")
                       .bindText([this] { return m_file; },
                                 [this](const std::string& path) { setVolumeFile(path); }));
    declareSetting(Setting::text("array")
                       .setLabel("Array")
                       .setHelp("the file's point array to draw (empty: its active scalars)")
                       .bindText([this] { return m_array; },
                                 [this](const std::string& name) { setArrayName(name); }));
    declareMarchingSettings();
    for (gl::ShaderStage stage : editableStages()) setSource(stage, defaultSource(stage));
}

// The setters only say what to draw; the texture is replaced by updateVolume(), inside apply().

void VolumeNode::setVolumeFile(std::string path) {
    if (m_given) {
        m_given = false;
        m_loaded.clear();
        frameNextVolume();
        markDirty();
    }
    if (path == m_file) return;
    if (!m_file.empty() && resolvePath(path) != resolvePath(m_file)) frameNextVolume();
    m_file = std::move(path);
    markDirty();
}

void VolumeNode::setArrayName(std::string name) {
    if (name == m_array) return;
    m_array = std::move(name);
    markDirty();
}

void VolumeNode::setVolumeData(VolumeData volume) {
    checkVolume(volume);
    if (volume.ranges.empty()) computeRanges(volume);
    if (m_given || !m_file.empty()) frameNextVolume();
    m_data = std::make_unique<VolumeData>(std::move(volume));
    m_histogram.clear();
    m_given = true;
    m_uploaded = false;
    m_file.clear();
    m_loaded.clear();
    m_summary.clear();
    markDirty();
}

void VolumeNode::updateVolume() {
    std::string source = "volume given in code";
    if (!m_given) {
        if (m_file.empty()) throw Error("no volume file set");
        const std::string resolved = resolvePath(m_file);
        const std::string key = resolved + '\n' + m_array;
        if (!m_data || key != m_loaded) {
            m_data = std::make_unique<VolumeData>(readers::readVolume(resolved, m_array));
            m_histogram.clear();
            m_loaded = key;
            m_uploaded = false;
        }
        source = std::filesystem::path(resolved).filename().string();
    }
    if (m_uploaded && hasVolume()) return;
    adoptVolume(*m_data);
    m_uploaded = true;
    const gl::VolumeFormat format = *gpuFormat();
    m_summary = describeVolume(*m_data) + "; on the GPU as " +
                gl::formatName(format.internalFormat) + (format.converted ? " (converted)" : "") +
                ", " + formatBytes(m_data->voxelCount() * format.bytesPerVoxel);
    logInfo(source + ": " + m_summary);
}

const std::vector<std::size_t>& VolumeNode::histogram() const {
    if (!m_data || !m_histogram.empty() || m_data->ranges.empty()) return m_histogram;
    m_histogram.assign(kHistogramBins, 0);
    const double lo = m_data->ranges[0].x, span = std::max(m_data->ranges[0].y - lo, 1e-30);
    for (std::size_t v = 0; v < m_data->voxelCount(); ++v) {
        const double x = (m_data->value(v) - lo) / span;
        if (!std::isnan(x))
            m_histogram[std::size_t(std::clamp(int(x * kHistogramBins), 0, kHistogramBins - 1))] +=
                1;
    }
    return m_histogram;
}

std::string VolumeNode::summary() const {
    const bool current = m_given || (m_data && m_loaded == resolvePath(m_file) + '\n' + m_array);
    return current && m_uploaded ? m_summary : std::string();
}

}  // namespace gratin::nodes
