#include "TestRasters.h"

#include <cpl_conv.h>
#include <gdal.h>
#include <gdal_utils.h>
#include <ogr_srs_api.h>

namespace gratin::testing {

bool writeTestRaster(const std::string& path, const TestRaster& r) {
    GDALAllRegister();
    GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), r.width, r.height, 1,
                                 GDT_Float32, nullptr);
    if (!ds) return false;
    if (r.transform) GDALSetGeoTransform(ds, const_cast<double*>(r.transform));
    if (r.epsg) {
        OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
        OSRImportFromEPSG(srs, r.epsg);
        char* wkt = nullptr;
        OSRExportToWkt(srs, &wkt);
        GDALSetProjection(ds, wkt);
        CPLFree(wkt);
        OSRDestroySpatialReference(srs);
    }
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    if (r.unit) GDALSetRasterUnitType(band, r.unit);
    if (r.nodata) GDALSetRasterNoDataValue(band, *r.nodata);
    const bool written =
        GDALRasterIO(band, GF_Write, 0, 0, r.width, r.height, const_cast<float*>(r.values.data()),
                     r.width, r.height, GDT_Float32, 0, 0) == CE_None;
    GDALClose(ds);
    return written;
}

std::vector<float> sampleField(int width, int height, double cellX, double cellY,
                               const std::function<double(double, double)>& f) {
    std::vector<float> values;
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col)
            values.push_back(float(f((col + 0.5) * cellX, (height - 1 - row + 0.5) * cellY)));
    return values;
}

GDALDatasetH runGdaldem(GDALDatasetH source, const std::string& mode,
                        std::vector<std::string> args) {
    args.insert(args.begin(), {"-of", "MEM", "-q"});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    GDALDEMProcessingOptions* options = GDALDEMProcessingOptionsNew(argv.data(), nullptr);
    GDALDatasetH out = GDALDEMProcessing("", source, mode.c_str(), nullptr, options, nullptr);
    GDALDEMProcessingOptionsFree(options);
    return out;
}

}  // namespace gratin::testing
