// Terrain rasters through GDAL (GeoTIFF, ESRI ASCII grid, USGS DEM, SRTM HGT), the name chosen
// from the content as a user's file would be named.

#include "FuzzSupport.h"
#include "ReaderChecks.h"
#include "gratin/readers/TerrainReader.h"

namespace {

std::string fileName(std::string_view bytes) {
    using gratin::fuzzing::startsWith;
    if (startsWith(bytes, "II*") || startsWith(bytes, "MM")) return "input.tif";
    if (startsWith(bytes, "ncols") || startsWith(bytes, "NCOLS")) return "input.asc";
    // SRTM tiles are named by their corner and are 1201² or 3601² big-endian samples.
    if (bytes.size() == 2 * 1201 * 1201 || bytes.size() == 2 * 3601 * 3601) return "N45E006.hgt";
    return "input.dem";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace gratin;
    const std::string_view bytes = fuzzing::text(data, size);
    const std::string path = fuzzing::writeInput(bytes, fileName(bytes));
    try {
        readers::TerrainOptions header;
        header.headerOnly = true;
        readers::readTerrainFile(path, header);
        const readers::Terrain terrain = readers::readTerrainFile(path);
        fuzzing::checkImage(terrain.elevation, path);
        readers::describeTerrain(terrain);
    } catch (const Error&) {
    }
    return 0;
}
