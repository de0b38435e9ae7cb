#pragma once

#include <string>

namespace gratin::readers {

/**
 * @name Checks of volume headers against their data, before VTK reads them.
 * VTK's MetaImage and NRRD readers read what is there: a raw file that is too short, or a
 * compressed block whose CompressedDataSize is wrong, leaves slices unfilled without an error.
 * These checks read the header's fields and compare the data they describe with the bytes
 * found (inflating compressed data to count it), and throw Error naming the file and the field.
 * @{
 */
/** @brief A .mhd / .mha header (MetaImage): DimSize, ElementType, ElementNumberOfChannels,
 *         ElementDataFile, CompressedData, CompressedDataSize, HeaderSize. */
void checkMetaImage(const std::string& path);
/** @brief A .nhdr / .nrrd header: sizes, type, encoding (raw, gzip), data file (one file or a
 *         numbered list), byte skip. */
void checkNrrd(const std::string& path);
/** @brief A single-file NIfTI-1 or NIfTI-2 volume (.nii, or .nii.gz inflated as it is read):
 *         magic, dimensions, data type, voxel offset, and the voxel bytes the file holds.
 *         vtkNIFTIImageReader allocates what the header declares, before it reads. */
void checkNifti(const std::string& path);
/** @} */

}  // namespace gratin::readers
