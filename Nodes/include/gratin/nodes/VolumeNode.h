#pragma once

#include <memory>
#include <string>

#include "gratin/engine/generic/GenericVolumeNode.h"

namespace gratin::nodes {

/**
 * @brief The generic volume node: a volume file read through Readers/ (VTI, MetaImage, NRRD,
 *        legacy VTK, SLC, NIfTI, DICOM), drawn by GenericVolumeNode with the user's fragment
 *        shader. The file is read again only when its path or the array changes; the voxels are
 *        uploaded once and kept on the CPU too (for probes and histograms). A new volume is
 *        framed by the camera at the run that reads it, unless a camera was chosen for it.
 */
class VolumeNode final : public GenericVolumeNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.volume";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit VolumeNode(const NodeHandle& handle);

    const std::string& volumeFile() const { return m_file; }
    /** @brief Draws the volume of file (or DICOM folder) @p path; a volume given before is
     *         dropped. */
    void setVolumeFile(std::string path);
    const std::string& arrayName() const { return m_array; }
    /** @brief Chooses the file's point array @p name ("" = its active scalars). */
    void setArrayName(std::string name);
    /** @brief Draws @p volume, given by a program, instead of a file (the "volume" setting
     *         becomes empty; a saved pipeline does not keep it). @throws Error (checkVolume()). */
    void setVolumeData(VolumeData volume);
    /** @brief The voxels drawn (on the CPU); nullptr before the first run. */
    const VolumeData* volumeData() const { return m_data.get(); }
    static constexpr int kHistogramBins = 128;
    /** @brief Voxel counts of the first component over its range, in kHistogramBins bins:
     *         counted once per volume (for the transfer-function editor); empty before. */
    const std::vector<std::size_t>& histogram() const;
    /** @brief Dimensions, type, range, GPU format and memory of the volume read; "" before. */
    std::string summary() const override;

protected:
    void updateVolume() override;

private:
    std::string m_file;
    std::string m_array;
    std::string m_loaded;  ///< resolved path + array of m_data; "" for a volume given in code
    bool m_given = false;
    bool m_uploaded = false;  ///< m_data is on the GPU
    std::unique_ptr<VolumeData> m_data;
    std::string m_summary;
    mutable std::vector<std::size_t> m_histogram;  ///< of m_data, empty until asked
};

}  // namespace gratin::nodes
