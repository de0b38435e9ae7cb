#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkNew.h>
#include <vtkTIFFWriter.h>

#include <filesystem>
#include <fstream>

#include "SharedData.h"
#include "TempDir.h"
#include "gratin/engine/core/Error.h"
#include "gratin/readers/ImageReader.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

fs::path sharedData() {
    return gratin::testing::sharedDataDir();
}

/** A 4x2 VTK image whose top row (VTK's y = 1) is bright and bottom row dark. */
vtkNew<vtkImageData> topBright(int type, int components) {
    vtkNew<vtkImageData> image;
    image->SetDimensions(4, 2, 1);
    image->AllocateScalars(type, components);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < components; ++c)
                image->SetScalarComponentFromDouble(
                    x, y, 0, c, y == 1 ? (type == VTK_FLOAT ? 1234.5 : 255.0) : 0.0);
    return image;
}

void expectError(const std::string& path, const std::string& fragment) {
    try {
        readers::readImageFile(path);
        ADD_FAILURE() << path;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(ImageReader, JpegIsDecodedFromSrgbTopRowFirst) {
    gratin::testing::TempDir dir("readers");
    const std::string file = (dir.path / "rows.jpg").string();
    vtkNew<vtkJPEGWriter> writer;
    writer->SetInputData(topBright(VTK_UNSIGNED_CHAR, 3));
    writer->SetQuality(100);
    writer->SetFileName(file.c_str());
    writer->Write();
    const Image image = readers::readImageFile(file);
    ASSERT_EQ(image.width, 4);
    ASSERT_EQ(image.height, 2);
    EXPECT_GT(image.pixel(1, 0)[0], 0.9f) << "row 0 is the top";
    EXPECT_LT(image.pixel(1, 1)[0], 0.1f);
    EXPECT_EQ(image.pixel(1, 1)[3], 1.f);
}

TEST(ImageReader, TiffRowsAreInTheRightOrder) {
    // The same picture as TIFF and as PNG (both made by ffmpeg from chelsea-240.png).
    const Image tiff =
        readers::readImageFile(std::string(GRATIN_TEST_DATA_DIR) + "/chelsea-48.tif");
    const Image png = readers::readImageFile(std::string(GRATIN_TEST_DATA_DIR) + "/chelsea-48.png");
    ASSERT_EQ(tiff.width, png.width);
    ASSERT_EQ(tiff.height, png.height);
    EXPECT_EQ(tiff.pixels, png.pixels);
}

TEST(ImageReader, FloatTiffKeepsItsValues) {
    gratin::testing::TempDir dir("readers");
    const std::string file = (dir.path / "data.tif").string();
    vtkNew<vtkTIFFWriter> writer;
    writer->SetInputData(topBright(VTK_FLOAT, 1));
    writer->SetFileName(file.c_str());
    writer->Write();
    const Image image = readers::readImageFile(file);
    ASSERT_EQ(image.width, 4);
    // vtkTIFFWriter puts VTK's top row (y = 1) first in the file: it is the image's row 0.
    EXPECT_EQ(image.pixel(2, 0)[0], 1234.5f) << "data, not colour";
    EXPECT_EQ(image.pixel(2, 0)[2], 1234.5f) << "one channel reads as grey";
    EXPECT_EQ(image.pixel(2, 1)[0], 0.f);
}

TEST(ImageReader, RealFilesFromTheSharedData) {
    GRATIN_REQUIRE_SHARED_DATA(sharedData());
    const Image rocket = readers::readImageFile((sharedData() / "photos" / "rocket.jpg").string());
    EXPECT_EQ(rocket.width, 640);
    EXPECT_EQ(rocket.height, 427);
    const Image dem =
        readers::readImageFile((sharedData() / "terrain" / "elev_vinschgau.tif").string());
    EXPECT_EQ(dem.width, 252);
    EXPECT_EQ(dem.height, 194);
    float lo = 1e30f, hi = -1e30f;
    for (int y = 0; y < dem.height; ++y)
        for (int x = 0; x < dem.width; ++x) {
            const float h = dem.pixel(x, y)[0];
            if (h < -1e30f) continue;  // nodata
            lo = std::min(lo, h);
            hi = std::max(hi, h);
        }
    EXPECT_NEAR(lo, 388.f, 1.f);
    EXPECT_NEAR(hi, 3863.f, 1.f);
}

TEST(ImageReader, BadFilesAreErrorsNamingTheFile) {
    gratin::testing::TempDir dir("readers");
    expectError((dir.path / "missing.jpg").string(), "no such file");
    const std::string text = (dir.path / "text.jpg").string();
    std::ofstream(text) << "this is not a JPEG";
    expectError(text, "corrupt or unsupported JPEG file: Not a JPEG file");
    const std::string tiff = (dir.path / "text.tiff").string();
    std::ofstream(tiff) << "II*\0garbage";
    expectError(tiff, "TIFF file");
    expectError((dir.path / "picture.bmp").string(),
                "unsupported image file type '.bmp' (supported: .exr");
    // A JPEG cut in the middle (the first 3000 bytes of the shared rocket.jpg, committed).
    const std::string cut = std::string(GRATIN_TEST_DATA_DIR) + "/Bad/rocket-cut.jpg";
    try {
        const Image image = readers::readImageFile(cut);
        ADD_FAILURE() << "a truncated JPEG read as " << image.width << "x" << image.height;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("rocket-cut.jpg"), std::string::npos) << e.what();
    }
}
