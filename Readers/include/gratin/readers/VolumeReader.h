#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/VolumeData.h"

class vtkImageData;

namespace gratin::readers {

/**
 * @brief Reads a volume through VTK's readers, by extension: .vti (VTK XML image data), .mhd /
 *        .mha (MetaImage: raw, compressed or inline data), .nhdr / .nrrd, .vtk (legacy
 *        STRUCTURED_POINTS), .slc, .nii / .nii.gz (NIfTI-1), or a DICOM series (a folder, or
 *        one .dcm file of it, whose whole folder is read).
 *
 * Spacing, origin and direction are kept (NIfTI's qform, else its sform, places the volume in
 * world space); every scalar type from 8-bit to double; 1 to 4 components. @p arrayName
 * chooses one of the file's point-data arrays ("" = the file's active scalars, else its first
 * array); every array's name is in VolumeData::arrayNames.
 *
 * @throws Error naming the file (and the header's field and line where one is at fault) when
 *         the file is missing, of an unknown type, truncated, its header does not match its
 *         data (MetaImage's CompressedDataSize included), its type is not supported, or the
 *         array is not there.
 */
VolumeData readVolume(const std::string& path, const std::string& arrayName = "");

/**
 * @brief The voxels of VTK image data's point array @p arrayName ("" = its active scalars,
 *        else its first array), with its spacing, origin and direction. What readVolume() and
 *        the VTK bridge share.
 * @throws Error when there is no such array, its type is not supported, it has more than 4
 *         components, or fewer values than the dimensions need.
 */
VolumeData volumeFromImageData(vtkImageData* image, const std::string& arrayName = "");

/** @brief The extensions readVolume() accepts, lower case without dots ("gz" for .nii.gz). */
const std::vector<std::string>& volumeFileExtensions();

}  // namespace gratin::readers
