// Tests for gratin/engine/io/ImageFile.h: EXR and PNG reading and writing, atomic writes, errors.
//
// The tests cannot use OpenEXR or libpng themselves (the engine links them privately), so the
// unusual files they need (half, Y-only, data windows, grey and palette PNGs) are written
// byte by byte by the small encoders of Testing/Support/RawImageFiles.h.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "RawImageFiles.h"
#include "SharedData.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/ImageFile.h"

namespace fs = std::filesystem;

namespace gratin {
namespace {

using namespace gratin::testing;

// ------------------------------------------------------------------------------------------------
// Helpers

// A fresh directory per test, removed afterwards; the pid keeps parallel test processes apart.
class ImageFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path() /
                ("gratin-imagefile-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(m_dir, ignored);
    }

    std::string path(const std::string& name) const { return (m_dir / name).string(); }

    // Files whose name says they are a writer's temporary ("<name>.tmp-<pid>").
    std::vector<std::string> temporaries() const {
        std::vector<std::string> found;
        for (const auto& entry : fs::recursive_directory_iterator(m_dir)) {
            const std::string name = entry.path().filename().string();
            if (name.find(".tmp-") != std::string::npos) found.push_back(name);
        }
        return found;
    }

    fs::path m_dir;
};

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

// Runs @p body, expecting a gratin::Error whose what() names @p file.
void expectErrorNaming(const std::function<void()>& body, const std::string& file,
                       const std::string& alsoContains = "") {
    try {
        body();
        ADD_FAILURE() << "no gratin::Error thrown for " << file;
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file), std::string::npos) << "what(): " << what;
        if (!alsoContains.empty()) {
            EXPECT_NE(what.find(alsoContains), std::string::npos) << "what(): " << what;
        }
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected gratin::Error, got another exception: " << e.what();
    }
}

// Distinct values per component, including HDR (> 1), negative and tiny ones.
Image makeHdrImage(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            float* p = image.pixel(x, y);
            p[0] = float(x) * 0.37f + float(y) * 11.1f;     // up to HDR values
            p[1] = -float(x + 1) / 3.f;                     // negative, not representable exactly
            p[2] = 1e-7f * float(y + 1) + 1e4f * float(x);  // tiny and large
            p[3] = float(x + y) / float(width + height);
        }
    }
    image.pixel(0, 0)[0] = 65504.f * 16.f;  // beyond half range: must survive as float
    image.pixel(1, 0)[1] = std::numeric_limits<float>::infinity();
    image.pixel(0, 1)[2] = -0.f;
    return image;
}

// Values in [0,1] whose sRGB encoding is spread over the byte range.
Image makeLdrImage(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            float* p = image.pixel(x, y);
            p[0] = float(x) / float(width - 1);
            p[1] = float(y) / float(height - 1);
            p[2] = float((x * 7 + y * 13) % 101) / 100.f;
            p[3] = float((x + y) % 5) / 4.f;
        }
    }
    return image;
}

// Incompressible values, so that a truncated file really lacks image data.
Image makeNoise(int width, int height) {
    Image image(width, height);
    std::uint32_t state = 12345;
    for (float& v : image.pixels) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        v = float(state % 1000) / 999.f;
    }
    return image;
}

void expectBitExact(const Image& expected, const Image& actual) {
    ASSERT_EQ(expected.width, actual.width);
    ASSERT_EQ(expected.height, actual.height);
    ASSERT_EQ(expected.pixels.size(), actual.pixels.size());
    EXPECT_EQ(std::memcmp(expected.pixels.data(), actual.pixels.data(),
                          expected.pixels.size() * sizeof(float)),
              0);
}

float decoded8(int byte) {
    return srgbToLinear(float(byte) / 255.f);
}
float decoded16(int value) {
    return srgbToLinear(float(value) / 65535.f);
}

// ------------------------------------------------------------------------------------------------
// Transfer functions

TEST(SrgbTransfer, KnownValues) {
    EXPECT_EQ(linearToSrgb(0.f), 0.f);
    EXPECT_EQ(linearToSrgb(1.f), 1.f);
    EXPECT_EQ(srgbToLinear(0.f), 0.f);
    EXPECT_EQ(srgbToLinear(1.f), 1.f);
    // Linear 0.5 is sRGB 0.7354, byte 188; byte 188 decodes to 0.50289.
    EXPECT_NEAR(linearToSrgb(0.5f), 0.735357f, 1e-6f);
    EXPECT_EQ(std::lround(linearToSrgb(0.5f) * 255.f), 188);
    EXPECT_NEAR(srgbToLinear(188.f / 255.f), 0.502886f, 1e-6f);
    // The linear segment near black, on both sides of the breakpoints.
    EXPECT_FLOAT_EQ(linearToSrgb(0.002f), 0.002f * 12.92f);
    EXPECT_FLOAT_EQ(srgbToLinear(0.04f), 0.04f / 12.92f);
    EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-6f);
}

TEST(SrgbTransfer, EveryByteSurvivesARoundTrip) {
    for (int i = 0; i < 256; ++i) {
        const float linear = srgbToLinear(float(i) / 255.f);
        EXPECT_EQ(std::lround(linearToSrgb(linear) * 255.f), i) << "byte " << i;
    }
}

// ------------------------------------------------------------------------------------------------
// EXR

TEST_F(ImageFileTest, ExrRoundTripIsBitExact) {
    const Image image = makeHdrImage(13, 7);
    const std::string file = path("hdr.exr");
    writeExr(file, {ImageLayer{"", image}});
    expectBitExact(image, readImage(file));
    expectBitExact(image, readExrLayer(file, ""));
    EXPECT_EQ(exrLayerNames(file), std::vector<std::string>{""});
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ImageFileTest, ExrIsZipCompressedFloatRgba) {
    const std::string file = path("format.exr");
    writeImage(file, makeHdrImage(4, 3));
    const auto attributes = exrAttributes(file);
    ASSERT_TRUE(attributes.count("compression"));
    ASSERT_EQ(attributes.at("compression").second.size(), 1u);
    EXPECT_EQ(attributes.at("compression").second[0], 3);  // ZIP_COMPRESSION
    ASSERT_TRUE(attributes.count("channels"));
    const auto channels = parseChannelList(attributes.at("channels").second);
    const std::vector<std::pair<std::string, int>> expected = {
        {"A", 2}, {"B", 2}, {"G", 2}, {"R", 2}};  // sorted by OpenEXR; 2 = FLOAT
    EXPECT_EQ(channels, expected);
}

TEST_F(ImageFileTest, MultiLayerExr) {
    const Image diffuse = makeHdrImage(6, 4);
    Image normal = makeLdrImage(6, 4);
    normal.pixel(5, 3)[0] = -1.f;
    const Image albedo = makeLdrImage(6, 4);
    const std::string file = path("layers.exr");
    writeExr(file, {{"diffuse", diffuse}, {"normal", normal}, {"albedo", albedo}});

    const auto channels = parseChannelList(exrAttributes(file).at("channels").second);
    ASSERT_EQ(channels.size(), 12u);
    EXPECT_EQ(channels.front().first, "albedo.A");
    EXPECT_EQ(channels.back().first, "normal.R");

    // OpenEXR sorts channels by name, so layers come back alphabetically.
    const std::vector<std::string> names = {"albedo", "diffuse", "normal"};
    EXPECT_EQ(exrLayerNames(file), names);
    expectBitExact(diffuse, readExrLayer(file, "diffuse"));
    expectBitExact(normal, readExrLayer(file, "normal"));
    expectBitExact(albedo, readExrLayer(file, "albedo"));
    // No unprefixed channels: readImage() takes the first layer.
    expectBitExact(albedo, readImage(file));
    expectErrorNaming([&] { readExrLayer(file, "specular"); }, file, "'diffuse'");
    expectErrorNaming([&] { readExrLayer(file, ""); }, file);
}

TEST_F(ImageFileTest, MultiLayerExrWithAnUnnamedLayer) {
    const Image beauty = makeHdrImage(5, 5);
    const Image depth = makeLdrImage(5, 5);
    const std::string file = path("mixed.exr");
    writeExr(file, {{"depth", depth}, {"", beauty}});
    // Upper case sorts first: A, B, G, R, then depth.A ...
    EXPECT_EQ(exrLayerNames(file), (std::vector<std::string>{"", "depth"}));
    expectBitExact(beauty, readImage(file));
    expectBitExact(depth, readExrLayer(file, "depth"));
}

TEST_F(ImageFileTest, ExrWriteRejectsBadLayers) {
    const std::string file = path("bad.exr");
    expectErrorNaming(
        [&] {
            writeExr(file, {{"a", Image(4, 4)}, {"b", Image(4, 5)}});
        },
        file, "4x4 vs 4x5");
    expectErrorNaming([&] { writeExr(file, {{"a", Image(4, 4)}, {"a", Image(4, 4)}}); }, file);
    expectErrorNaming([&] { writeExr(file, {}); }, file);
    expectErrorNaming([&] { writeExr(file, {{"", Image()}}); }, file);
    Image wrongBuffer(4, 4);
    wrongBuffer.pixels.pop_back();
    expectErrorNaming([&] { writeExr(file, {{"", wrongBuffer}}); }, file);
    EXPECT_FALSE(fs::exists(file));
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ImageFileTest, ExrHalfLuminanceWithOffsetDataWindow) {
    // Only a Y channel, data window (3,5)-(6,7): the image is the data window, grey, alpha 1.
    const std::string file = path("luminance.exr");
    auto value = [](std::size_t, int x, int y) { return float(x + 10 * y) / 64.f; };
    writeRawExr(file, {{"Y", 1}}, 3, 5, 4, 3, value);
    const Image image = readImage(file);
    ASSERT_EQ(image.width, 4);
    ASSERT_EQ(image.height, 3);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 4; ++x) {
            const float expected = value(0, x + 3, y + 5);
            const float* p = image.pixel(x, y);
            EXPECT_EQ(p[0], expected) << x << "," << y;
            EXPECT_EQ(p[1], expected);
            EXPECT_EQ(p[2], expected);
            EXPECT_EQ(p[3], 1.f);
        }
    }
}

TEST_F(ImageFileTest, ExrHalfRgbWithNegativeOriginAndNoAlpha) {
    const std::string file = path("rgb-half.exr");
    // Channels sorted: B, G, R. Values exact in half: HDR, negative, fractional.
    auto value = [](std::size_t c, int x, int y) {
        return c == 2 ? float(x) * 256.f + 3.f : c == 1 ? -float(y) * 0.25f : 0.125f;
    };
    writeRawExr(file, {{"B", 1}, {"G", 1}, {"R", 1}}, -2, -1, 3, 2, value);
    const Image image = readImage(file);
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 3; ++x) {
            const float* p = image.pixel(x, y);
            EXPECT_EQ(p[0], value(2, x - 2, y - 1));
            EXPECT_EQ(p[1], value(1, x - 2, y - 1));
            EXPECT_EQ(p[2], value(0, x - 2, y - 1));
            EXPECT_EQ(p[3], 1.f);
        }
    }
    EXPECT_EQ(image.pixel(0, 0)[0], -509.f);
}

TEST_F(ImageFileTest, ExrFloatLayerWithMissingChannels) {
    // "mask.A" and "mask.R" only: G and B read 0; FLOAT samples are exact.
    const std::string file = path("mask.exr");
    auto value = [](std::size_t c, int x, int y) {
        return c == 0 ? 0.1f * float(x) : 3.3f * float(y);
    };
    writeRawExr(file, {{"mask.A", 2}, {"mask.R", 2}}, 0, 0, 2, 2, value);
    EXPECT_EQ(exrLayerNames(file), std::vector<std::string>{"mask"});
    const Image image = readExrLayer(file, "mask");
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            const float* p = image.pixel(x, y);
            EXPECT_EQ(p[0], value(1, x, y));
            EXPECT_EQ(p[1], 0.f);
            EXPECT_EQ(p[2], 0.f);
            EXPECT_EQ(p[3], value(0, x, y));
        }
    }
}

TEST_F(ImageFileTest, ExrLuminanceChromaIsConvertedToRgb) {
    // Y = 0.5 with 2x2-subsampled chroma RY = (R - Y) / Y = 1, BY = 0: R = 1, B = 0.5 and G
    // from Rec. 709 luminance weights, (0.5 - 0.2126 - 0.0361) / 0.7152.
    const std::string file = path("yc.exr");
    writeRawExr(file, {{"BY", 1, 2, 2}, {"RY", 1, 2, 2}, {"Y", 1}}, 2, -2, 4, 4,
                [](std::size_t c, int, int) { return c == 0   ? 0.f
                                                     : c == 1 ? 1.f
                                                              : 0.5f; });
    const Image image = readImage(file);
    ASSERT_EQ(image.width, 4);
    ASSERT_EQ(image.height, 4);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        EXPECT_NEAR(image.pixels[i + 0], 1.f, 3e-3f);
        EXPECT_NEAR(image.pixels[i + 1], 0.3516f, 3e-3f);
        EXPECT_NEAR(image.pixels[i + 2], 0.5f, 3e-3f);
        EXPECT_EQ(image.pixels[i + 3], 1.f);
    }
}

TEST_F(ImageFileTest, ExtensionIsCaseInsensitive) {
    const Image hdr = makeHdrImage(3, 2);
    writeImage(path("upper.EXR"), hdr);
    expectBitExact(hdr, readImage(path("upper.EXR")));
    const Image ldr = makeLdrImage(3, 2);
    writeImage(path("mixed.Png"), ldr);
    EXPECT_EQ(readImage(path("mixed.Png")).width, 3);
}

// ------------------------------------------------------------------------------------------------
// PNG

TEST_F(ImageFileTest, PngRoundTripWithinHalfAByte) {
    const Image image = makeLdrImage(17, 9);
    const std::string file = path("ldr.png");
    writePng(file, image);
    const Image back = readImage(file);
    ASSERT_EQ(back.width, 17);
    ASSERT_EQ(back.height, 9);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        // Compare where the quantisation happens: in the encoded (sRGB, byte) domain.
        const bool alpha = i % 4 == 3;
        const float expected = alpha ? image.pixels[i] : linearToSrgb(image.pixels[i]);
        const float actual = alpha ? back.pixels[i] : linearToSrgb(back.pixels[i]);
        EXPECT_NEAR(actual, expected, 0.5f / 255.f + 1e-6f) << "component " << i;
    }
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ImageFileTest, PngAndExrCarryTextFieldsAndTheirPixelsUnchanged) {
    // A pipeline's worth of text (compressed in the PNG), UTF-8, and an empty value.
    std::string pipeline = "<?xml version=\"1.0\"?>\n<gratin>";
    for (int i = 0; i < 5000; ++i) pipeline += "<node name=\"n" + std::to_string(i) + "\"/>\n";
    pipeline += "</gratin>\n";
    const ImageText text = {{"gratin.pipeline", pipeline},
                            {"gratin.inputs", "statue:mesh\tÉtude/Angel.vtp\t3f2a"},
                            {"gratin.frame", ""}};
    const Image image = makeLdrImage(7, 5);
    for (const char* name : {"text.png", "text.exr"}) {
        const std::string file = path(name);
        writeImage(file, image, text);
        EXPECT_EQ(readImageText(file).size() >= text.size(), true) << name;
        ImageText back, expected = text;
        for (const auto& field : readImageText(file))
            if (field.first.rfind("gratin.", 0) == 0) back.push_back(field);
        if (std::string(name) == "text.exr") std::sort(expected.begin(), expected.end());
        EXPECT_TRUE(back == expected) << name << ": " << back.size() << " fields back";
        writeImage(path(std::string("plain-") + name), image);
        EXPECT_EQ(readImage(file).pixels, readImage(path(std::string("plain-") + name)).pixels);
    }
    EXPECT_TRUE(readImageText(path("plain-text.png")).empty());
    EXPECT_THROW(writePng(path("key.png"), image, {{std::string(80, 'k'), "v"}}), Error);
    EXPECT_THROW(readImageText(path("missing.png")), Error);
}

TEST_F(ImageFileTest, PngKnownValues) {
    Image image(2, 1);
    float* p = image.pixel(0, 0);
    p[0] = 0.5f;  // sRGB byte 188
    p[1] = 0.f;
    p[2] = 1.f;
    p[3] = 0.5f;  // alpha is linear: byte 128
    const std::string file = path("known.png");
    writePng(file, image);
    const Image back = readImage(file);
    const float* q = back.pixel(0, 0);
    EXPECT_EQ(q[0], decoded8(188));
    EXPECT_NEAR(q[0], 0.50289f, 1e-5f);
    EXPECT_EQ(q[1], 0.f);
    EXPECT_EQ(q[2], 1.f);
    EXPECT_EQ(q[3], 128.f / 255.f);
}

TEST_F(ImageFileTest, PngWriteClampsAndWritesNanAsZero) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    Image image(3, 1);
    const float values[12] = {-1.f, 2.f, nan, 7.f, inf, -inf, 1e-9f, nan, 0.f, 1.f, 0.5f, -3.f};
    std::copy(values, values + 12, image.pixels.begin());
    const std::string file = path("clamp.png");
    writePng(file, image);
    const Image back = readImage(file);
    const float expected[12] = {0.f, 1.f, 0.f, 1.f, 1.f,           0.f,
                                0.f, 0.f, 0.f, 1.f, decoded8(188), 0.f};
    for (int i = 0; i < 12; ++i) EXPECT_EQ(back.pixels[std::size_t(i)], expected[i]) << i;
}

TEST_F(ImageFileTest, PngGrey8AndGreyAlpha8) {
    const std::string grey = path("grey8.png");
    writeBytes(grey, makePng(3, 1, 8, 0, {{0, 188, 255}}));
    Image image = readImage(grey);
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 1);
    const int bytes[3] = {0, 188, 255};
    for (int x = 0; x < 3; ++x) {
        const float* p = image.pixel(x, 0);
        EXPECT_EQ(p[0], decoded8(bytes[x]));
        EXPECT_EQ(p[1], p[0]);
        EXPECT_EQ(p[2], p[0]);
        EXPECT_EQ(p[3], 1.f);
    }

    const std::string greyAlpha = path("greyalpha8.png");
    writeBytes(greyAlpha, makePng(2, 2, 8, 4, {{10, 0, 188, 51}, {255, 255, 0, 128}}));
    image = readImage(greyAlpha);
    EXPECT_EQ(image.pixel(1, 0)[1], decoded8(188));
    EXPECT_EQ(image.pixel(1, 0)[3], 51.f / 255.f);
    EXPECT_EQ(image.pixel(0, 1)[2], 1.f);
    EXPECT_EQ(image.pixel(1, 1)[3], 128.f / 255.f);
    EXPECT_EQ(image.pixel(0, 0)[3], 0.f);
}

TEST_F(ImageFileTest, Png16BitGreyAndRgba) {
    const std::string grey = path("grey16.png");
    writeBytes(grey, makePng(2, 1, 16, 0, {{0x80, 0x00, 0xff, 0xff}}));
    Image image = readImage(grey);
    EXPECT_EQ(image.pixel(0, 0)[0], decoded16(0x8000));
    EXPECT_EQ(image.pixel(0, 0)[2], decoded16(0x8000));
    EXPECT_EQ(image.pixel(1, 0)[1], 1.f);
    EXPECT_EQ(image.pixel(0, 0)[3], 1.f);

    // RGBA 16: big-endian samples; alpha stays linear.
    const std::string rgba = path("rgba16.png");
    writeBytes(rgba, makePng(1, 1, 16, 6, {{0x12, 0x34, 0x00, 0x01, 0xff, 0xfe, 0x40, 0x00}}));
    image = readImage(rgba);
    const float* p = image.pixel(0, 0);
    EXPECT_EQ(p[0], decoded16(0x1234));
    EXPECT_EQ(p[1], decoded16(0x0001));
    EXPECT_EQ(p[2], decoded16(0xfffe));
    EXPECT_EQ(p[3], float(0x4000) / 65535.f);

    // RGB 16 without alpha.
    const std::string rgb = path("rgb16.png");
    writeBytes(rgb, makePng(1, 1, 16, 2, {{0xff, 0xff, 0x00, 0x00, 0x80, 0x00}}));
    image = readImage(rgb);
    EXPECT_EQ(image.pixel(0, 0)[0], 1.f);
    EXPECT_EQ(image.pixel(0, 0)[1], 0.f);
    EXPECT_EQ(image.pixel(0, 0)[2], decoded16(0x8000));
    EXPECT_EQ(image.pixel(0, 0)[3], 1.f);
}

TEST_F(ImageFileTest, PngPaletteWithTransparency) {
    const std::string file = path("palette.png");
    const std::vector<unsigned char> palette = {255, 0, 0, 0, 188, 0, 10, 20, 30};
    const std::vector<unsigned char> alpha = {128, 255};  // entry 2 is opaque by default
    writeBytes(file, makePng(3, 1, 8, 3, {{0, 1, 2}}, palette, alpha));
    const Image image = readImage(file);
    ASSERT_EQ(image.width, 3);
    const float* p = image.pixel(0, 0);
    EXPECT_EQ(p[0], 1.f);
    EXPECT_EQ(p[1], 0.f);
    EXPECT_EQ(p[3], 128.f / 255.f);
    EXPECT_EQ(image.pixel(1, 0)[1], decoded8(188));
    EXPECT_EQ(image.pixel(1, 0)[3], 1.f);
    EXPECT_EQ(image.pixel(2, 0)[2], decoded8(30));
    EXPECT_EQ(image.pixel(2, 0)[3], 1.f);
}

// ------------------------------------------------------------------------------------------------
// Real files from the shared data folder

TEST(ImageFileSharedData, BrightRingsHalfExr) {
    const fs::path file = sharedDataDir() / "hdr" / "BrightRings.exr";
    GRATIN_REQUIRE_SHARED_DATA(file);
    const Image image = readImage(file.string());
    ASSERT_EQ(image.width, 800);
    ASSERT_EQ(image.height, 800);
    float low = std::numeric_limits<float>::max();
    float high = std::numeric_limits<float>::lowest();
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            low = std::min(low, image.pixels[i + c]);
            high = std::max(high, image.pixels[i + c]);
        }
        ASSERT_EQ(image.pixels[i + 3], 1.f) << "alpha of pixel " << i / 4;
    }
    // Half values, converted exactly: the documented range is [0.5, 1025].
    EXPECT_EQ(low, 0.5f);
    EXPECT_EQ(high, 1025.f);
    EXPECT_EQ(exrLayerNames(file.string()), std::vector<std::string>{""});
}

TEST(ImageFileSharedData, EveryCompressionAndLayoutReads) {
    struct Case {
        const char* file;
        int width;
        int height;
    };
    // PIZ with alpha, B44 (lossy), tiled ZIP mipmap, ZIP, PIZ; then RGB8 PNG.
    const Case cases[] = {{"hdr/Desk.exr", 644, 874},
                          {"hdr/Cannon.exr", 780, 566},
                          {"hdr/StageEnvLatLong.exr", 1000, 500},
                          {"hdr/BrightRings.exr", 800, 800},
                          {"hdr/Rec709.exr", 610, 406},
                          {"photos/coffee.png", 600, 400}};
    for (const Case& c : cases) GRATIN_REQUIRE_SHARED_DATA(sharedDataDir() / c.file);
    for (const Case& c : cases) {
        const fs::path file = sharedDataDir() / c.file;
        const Image image = readImage(file.string());
        EXPECT_EQ(image.width, c.width) << c.file;
        EXPECT_EQ(image.height, c.height) << c.file;
        std::size_t nonFinite = 0;
        for (float v : image.pixels) nonFinite += std::isfinite(v) ? 0 : 1;
        EXPECT_EQ(nonFinite, 0u) << c.file;
    }
}

TEST(ImageFileSharedData, ChelseaRgb8Png) {
    const fs::path file = sharedDataDir() / "photos" / "chelsea.png";
    GRATIN_REQUIRE_SHARED_DATA(file);
    const Image image = readImage(file.string());
    ASSERT_EQ(image.width, 451);
    ASSERT_EQ(image.height, 300);
    bool coloured = false;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            ASSERT_GE(image.pixels[i + c], 0.f);
            ASSERT_LE(image.pixels[i + c], 1.f);
        }
        ASSERT_EQ(image.pixels[i + 3], 1.f);
        coloured = coloured || image.pixels[i] != image.pixels[i + 2];
    }
    EXPECT_TRUE(coloured);
    // Every value is one of the 256 decoded bytes.
    const float v = image.pixel(200, 150)[1];
    const long byte = std::lround(linearToSrgb(v) * 255.f);
    EXPECT_EQ(v, decoded8(int(byte)));
}

// ------------------------------------------------------------------------------------------------
// Failures

TEST_F(ImageFileTest, MissingFileThrowsNamingIt) {
    for (const char* name : {"missing.exr", "missing.png"}) {
        const std::string file = path(name);
        expectErrorNaming([&] { readImage(file); }, file, "cannot open");
    }
    const std::string exr = path("missing.exr");
    expectErrorNaming([&] { exrLayerNames(exr); }, exr, "cannot open");
    expectErrorNaming([&] { readExrLayer(exr, "x"); }, exr, "cannot open");
}

TEST_F(ImageFileTest, UnknownExtensionThrowsListingSupportedTypes) {
    const std::string tiff = path("picture.tiff");
    writeText(tiff, "not really");
    expectErrorNaming([&] { readImage(tiff); }, tiff, ".exr");
    expectErrorNaming([&] { readImage(tiff); }, tiff, ".png");
    const std::string jpg = path("out.jpg");
    expectErrorNaming([&] { writeImage(jpg, Image(2, 2)); }, jpg, ".png");
    const std::string none = path("no-extension");
    expectErrorNaming([&] { writeImage(none, Image(2, 2)); }, none, ".exr");
    EXPECT_FALSE(fs::exists(jpg));
    EXPECT_FALSE(fs::exists(none));
}

TEST_F(ImageFileTest, TruncatedPngThrows) {
    const std::string good = path("good.png");
    writePng(good, makeNoise(64, 64));
    std::vector<unsigned char> bytes = readBytes(good);
    ASSERT_GT(bytes.size(), 10000u);

    const std::string truncated = path("truncated.png");
    writeBytes(truncated, {bytes.begin(), bytes.begin() + long(bytes.size() / 2)});
    expectErrorNaming([&] { readImage(truncated); }, truncated);

    const std::string headerOnly = path("header-only.png");
    writeBytes(headerOnly, {bytes.begin(), bytes.begin() + 20});
    expectErrorNaming([&] { readImage(headerOnly); }, headerOnly);

    const std::string garbage = path("garbage.png");
    std::vector<unsigned char> junk(bytes.begin(), bytes.begin() + 8);
    for (int i = 0; i < 500; ++i) junk.push_back(static_cast<unsigned char>(i * 37 + 11));
    writeBytes(garbage, junk);
    expectErrorNaming([&] { readImage(garbage); }, garbage);

    const std::string text = path("text.png");
    writeText(text, "This is a text file, not a PNG.\n");
    expectErrorNaming([&] { readImage(text); }, text, "not a PNG");

    const std::string empty = path("empty.png");
    writeText(empty, "");
    expectErrorNaming([&] { readImage(empty); }, empty);
}

TEST_F(ImageFileTest, CorruptExrThrows) {
    const std::string good = path("good.exr");
    writeExr(good, {{"", makeNoise(40, 30)}});
    const std::vector<unsigned char> bytes = readBytes(good);

    const std::string truncated = path("truncated.exr");
    writeBytes(truncated, {bytes.begin(), bytes.begin() + long(bytes.size() / 2)});
    expectErrorNaming([&] { readImage(truncated); }, truncated);

    const std::string headerCut = path("header-cut.exr");
    writeBytes(headerCut, {bytes.begin(), bytes.begin() + 40});
    expectErrorNaming([&] { readImage(headerCut); }, headerCut);
    expectErrorNaming([&] { exrLayerNames(headerCut); }, headerCut);

    const std::string garbage = path("garbage.exr");
    std::vector<unsigned char> junk(bytes.begin(), bytes.begin() + 8);
    for (int i = 0; i < 500; ++i) junk.push_back(static_cast<unsigned char>(i * 53 + 7));
    writeBytes(garbage, junk);
    expectErrorNaming([&] { readImage(garbage); }, garbage);

    const std::string text = path("text.exr");
    writeText(text, "This is a text file, not an EXR.\n");
    expectErrorNaming([&] { readImage(text); }, text);
    expectErrorNaming([&] { exrLayerNames(text); }, text);
    expectErrorNaming([&] { readExrLayer(text, ""); }, text);
}

// @p bytes (an EXR written by writeExr) with an attribute added at the end of its header,
// declaring @p declared bytes for @p value, and its line offsets moved along.
std::vector<unsigned char> withExrAttribute(std::vector<unsigned char> bytes,
                                            const std::string& name, const std::string& type,
                                            const std::string& value, std::uint32_t declared) {
    auto int32At = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (int i = 3; i >= 0; --i) v = v << 8 | bytes[at + std::size_t(i)];
        return v;
    };
    std::size_t end = 8;  // after the magic number and the version
    while (bytes[end] != 0) {
        end += std::strlen(reinterpret_cast<const char*>(&bytes[end])) + 1;
        end += std::strlen(reinterpret_cast<const char*>(&bytes[end])) + 1;
        end += 4 + int32At(end);
    }
    std::vector<unsigned char> attribute(name.begin(), name.end());
    attribute.push_back(0);
    attribute.insert(attribute.end(), type.begin(), type.end());
    attribute.push_back(0);
    for (int i = 0; i < 4; ++i) attribute.push_back(static_cast<unsigned char>(declared >> 8 * i));
    attribute.insert(attribute.end(), value.begin(), value.end());
    // The offset table follows the header; its first offset is where the table ends.
    const std::size_t table = end + 1;
    std::uint64_t first = 0;
    for (int i = 7; i >= 0; --i) first = first << 8 | bytes[table + std::size_t(i)];
    for (std::size_t entry = table; entry < first; entry += 8) {
        std::uint64_t offset = 0;
        for (int i = 7; i >= 0; --i) offset = offset << 8 | bytes[entry + std::size_t(i)];
        offset += attribute.size();
        for (int i = 0; i < 8; ++i) bytes[entry + std::size_t(i)] = (offset >> 8 * i) & 0xff;
    }
    bytes.insert(bytes.begin() + long(end), attribute.begin(), attribute.end());
    return bytes;
}

// OpenEXR allocates what an attribute declares (a string, a vector, an unknown type) before
// reading it, and a data window's line buffers before any check: fuzzed files of a few hundred
// bytes declaring 1 to 2 GB, or a data window 16.7 million pixels wide, took nothing natively
// (pages never touched) but 8 to 38 s each under ASan (found by fuzzing, kept in
// Bad/Fuzz/image-reader). Their header is now read first, and they are refused before OpenEXR
// allocates, on every path that opens an EXR.
TEST_F(ImageFileTest, ExrHeaderDeclaringMoreThanTheFileIsRefusedBeforeOpenExrAllocates) {
    const std::string good = path("good.exr");
    writeExr(good, {{"", makeNoise(8, 4)}});
    const std::vector<unsigned char> bytes = readBytes(good);

    // An attribute of an unknown type and a string, with their bytes: they read as before.
    const std::string opaque = path("opaque.exr");
    writeBytes(opaque, withExrAttribute(bytes, "note", "mystery", "abc", 3));
    EXPECT_EQ(readImage(opaque).width, 8);
    const std::string text = path("text.exr");
    writeBytes(text, withExrAttribute(bytes, "comments", "string", "kept", 4));
    EXPECT_EQ(readImage(text).width, 8);
    bool found = false;
    for (const auto& [key, value] : readImageText(text))
        found |= key == "comments" && value == "kept";
    EXPECT_TRUE(found);

    // The same declaring 1 GiB.
    for (const char* type : {"mystery", "string"}) {
        const std::string huge = path(std::string("huge-") + type + ".exr");
        writeBytes(huge, withExrAttribute(bytes, "note", type, "abc", 1u << 30));
        const std::string expected = std::string("header attribute 'note' of type '") + type +
                                     "' declares 1073741824 bytes, more than the ";
        expectErrorNaming([&] { readImage(huge); }, huge, expected);
        expectErrorNaming([&] { exrLayerNames(huge); }, huge, expected);
        expectErrorNaming([&] { readExrLayer(huge, ""); }, huge, expected);
        expectErrorNaming([&] { readImageText(huge); }, huge, expected);
        expectErrorNaming([&] { readExrMetadata(huge); }, huge, expected);
    }

    // The fuzzed files.
    const std::string fuzzed = std::string(GRATIN_TEST_DATA_DIR) + "/Bad/Fuzz/image-reader/";
    const std::pair<const char*, const char*> kept[] = {
        {"exr-attribute-of-1215289581-bytes.exr", "declares 1215289581 bytes, more than the 558"},
        {"exr-attribute-of-1634231040-bytes.exr", "declares 1634231040 bytes, more than the 665"},
        {"exr-attribute-of-1768712291-bytes-in-264.exr", "declares 1768712291 bytes"},
        {"exr-attribute-of-1879048192-bytes.exr", "declares 1879048192 bytes"},
        {"exr-attribute-of-1929380639-bytes.exr", "declares 1929380639 bytes"},
        {"exr-attribute-of-2048534310-bytes.exr", "declares 2048534310 bytes"},
        {"exr-channel-named-by-ab-bytes-then-attribute-of-1634231040-bytes.exr",
         "declares 1634231040 bytes"},
        {"exr-channel-named-by-ff-bytes-then-attribute-of-1634231040-bytes.exr",
         "declares 1634231040 bytes"},
        {"exr-jpeg-icc-profile-as-an-attribute-of-1869479936-bytes.exr",
         "header attribute 'acspAPPL' of type '' declares 1869479936 bytes"},
        {"exr-jpeg-icc-profile-as-an-attribute-of-1869479936-bytes-other-pixels.exr",
         "declares 1869479936 bytes"},
        {"exr-screen-window-of-unknown-type-of-1660944384-bytes.exr",
         "header attribute 'screenWindow' of type '\\x01' declares 1660944384 bytes, more than "
         "the 464 left in the file"},
        {"exr-data-window-16711681-pixels-wide.exr", "unsupported data window size 16711681x1"},
        {"exr-data-window-16778016-by-800.exr", "unsupported data window size 16778016x800"}};
    for (const auto& [name, expected] : kept) {
        const std::string file = fuzzed + name;
        expectErrorNaming([&] { readImage(file); }, file, expected);
        expectErrorNaming([&] { exrLayerNames(file); }, file, expected);
        expectErrorNaming([&] { readImageText(file); }, file, expected);
    }
}

// Cut at every few bytes, a file either reads (when only trailing chunks are lost) or throws
// gratin::Error: never another exception, never a crash.
TEST_F(ImageFileTest, EveryTruncationThrowsErrorOrReads) {
    for (const char* name : {"sweep.png", "sweep.exr"}) {
        const std::string good = path(name);
        writeImage(good, makeNoise(24, 16));
        const std::vector<unsigned char> bytes = readBytes(good);
        const std::string cut = path(std::string("cut-") + name);
        int errors = 0;
        for (std::size_t size = 0; size < bytes.size(); size += 1 + size / 64) {
            writeBytes(cut, {bytes.begin(), bytes.begin() + long(size)});
            try {
                const Image image = readImage(cut);
                EXPECT_EQ(image.width, 24) << name << " cut at " << size;
            } catch (const Error& e) {
                ++errors;
                EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
            } catch (const std::exception& e) {
                ADD_FAILURE() << name << " cut at " << size
                              << ": not a gratin::Error: " << e.what();
            }
        }
        EXPECT_GT(errors, 10) << name;
    }
}

TEST_F(ImageFileTest, WritingIntoAMissingDirectoryThrows) {
    for (const char* name : {"out.exr", "out.png"}) {
        const std::string file = path(std::string("no-such-dir/") + name);
        expectErrorNaming([&] { writeImage(file, makeLdrImage(4, 4)); }, file);
    }
    EXPECT_FALSE(fs::exists(m_dir / "no-such-dir"));
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ImageFileTest, FailedWriteLeavesNoTemporary) {
    // The target is a directory: the temporary is written, then the rename fails.
    for (const char* name : {"target.exr", "target.png"}) {
        const std::string file = path(name);
        fs::create_directory(file);
        writeText(path(std::string(name) + "/keep"), "x");
        expectErrorNaming([&] { writeImage(file, makeLdrImage(4, 4)); }, file);
        EXPECT_TRUE(fs::is_directory(file));
    }
    EXPECT_TRUE(temporaries().empty());

    expectErrorNaming([&] { writePng(path("empty.png"), Image()); }, path("empty.png"));
    EXPECT_FALSE(fs::exists(path("empty.png")));
    EXPECT_TRUE(temporaries().empty());
}

TEST_F(ImageFileTest, WriteReplacesAnExistingFile) {
    const std::string file = path("replace.exr");
    writeImage(file, makeHdrImage(4, 4));
    const Image second = makeLdrImage(6, 2);
    writeImage(file, second);
    expectBitExact(second, readImage(file));

    const std::string png = path("replace.png");
    writeImage(png, makeLdrImage(4, 4));
    writeImage(png, makeLdrImage(5, 3));
    EXPECT_EQ(readImage(png).width, 5);
    EXPECT_TRUE(temporaries().empty());
}

TEST(ImageFromInterleaved, GreyAlphaSrgbAndRowOrderAreAsDeclared) {
    // 2x2, grey + alpha, 8-bit, VTK's row order: the first two values pairs are the bottom row.
    const std::vector<float> values = {188, 255, 0, 0, 255, 128, 10, 51};
    const Image image = imageFromInterleaved(
        values.data(), values.size(),
        {.width = 2, .height = 2, .channels = 2, .srgb8 = true, .bottomRowFirst = true});
    EXPECT_NEAR(image.pixel(0, 1)[0], srgbToLinear(188.f / 255.f), 1e-7f) << "bottom row";
    EXPECT_EQ(image.pixel(0, 1)[1], image.pixel(0, 1)[0]) << "grey fills G and B";
    EXPECT_FLOAT_EQ(image.pixel(0, 1)[3], 1.f);
    EXPECT_FLOAT_EQ(image.pixel(0, 0)[0], 1.f) << "the top row comes last";
    EXPECT_NEAR(image.pixel(0, 0)[3], 128.f / 255.f, 1e-7f) << "alpha stays linear";
    // Values as they are, top row first; a missing alpha is 1.
    const std::vector<float> rgb = {1500.f, -2.f, 0.25f};
    const Image dem =
        imageFromInterleaved(rgb.data(), rgb.size(), {.width = 1, .height = 1, .channels = 3});
    EXPECT_FLOAT_EQ(dem.pixel(0, 0)[0], 1500.f);
    EXPECT_FLOAT_EQ(dem.pixel(0, 0)[1], -2.f);
    EXPECT_FLOAT_EQ(dem.pixel(0, 0)[3], 1.f);
    EXPECT_THROW(
        imageFromInterleaved(rgb.data(), rgb.size(), {.width = 2, .height = 1, .channels = 3}),
        Error);
    EXPECT_THROW(
        imageFromInterleaved(rgb.data(), rgb.size(), {.width = 1, .height = 1, .channels = 5}),
        Error);
}

}  // namespace
}  // namespace gratin
