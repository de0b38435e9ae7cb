#include "gratin/engine/core/RasterMetadata.h"

namespace gratin {

RasterMetadata resampled(const RasterMetadata& data, Size from, Size to) {
    RasterMetadata out = data;
    if (from.empty() || to.empty() || from == to) return out;
    const double sx = double(from.width) / to.width, sy = double(from.height) / to.height;
    auto& t = out.geoTransform;
    t[1] *= sx, t[4] *= sx, t[2] *= sy, t[5] *= sy;
    out.cellSizeMetres *= glm::dvec2(sx, sy);
    return out;
}

RasterMetadata derivedRaster(const RasterMetadata& data, Size from, Size to) {
    RasterMetadata out;  // values of unknown unit
    const RasterMetadata place = resampled(data, from, to);
    out.geoTransform = place.geoTransform;
    out.crsWkt = place.crsWkt;
    out.cellSizeMetres = place.cellSizeMetres;
    return out;
}

}  // namespace gratin
