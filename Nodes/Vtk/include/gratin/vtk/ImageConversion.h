#pragma once

#include <vtkSmartPointer.h>

#include "gratin/engine/core/Image.h"

class vtkImageData;

namespace gratin {

/** @brief How pixels are stored in a vtkImageData made from a Gratin image. */
enum class VtkPixelEncoding {
    Float,  ///< float, the values as they are (linear, HDR kept)
    Srgb8,  ///< unsigned char, colour sRGB-encoded and clamped, alpha linear: for display
};

/**
 * @brief A 2D vtkImageData of @p image: 4 components (RGBA), extent (0, w-1, 0, h-1, 0, 0),
 *        spacing 1, and VTK's rows bottom first (the image's top row is VTK's row h-1).
 */
vtkSmartPointer<vtkImageData> toVtkImage(const Image& image,
                                         VtkPixelEncoding encoding = VtkPixelEncoding::Float);

/**
 * @brief The Gratin image of a 2D vtkImageData's point scalars, rows flipped to top first.
 *        Unsigned char scalars are sRGB-encoded colour (what VTK's PNG and JPEG readers give)
 *        and are decoded to linear, alpha kept linear; every other type is taken as values
 *        (a DEM, a CT slice). 1 component: grey (R = G = B, A = 1); 2: grey and alpha; 3:
 *        RGB, A = 1; 4: RGBA.
 * @throws Error for no scalars, more than 4 components, or more than one slice.
 */
Image fromVtkImage(vtkImageData* image);

}  // namespace gratin
