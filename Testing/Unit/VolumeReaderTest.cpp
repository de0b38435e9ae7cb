#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "SharedData.h"
#include "TempDir.h"
#include "gratin/engine/core/Error.h"
#include "gratin/readers/MeshReader.h"
#include "gratin/readers/VolumeReader.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

fs::path sharedVolumes() {
    return gratin::testing::sharedDataDir() / "volumes";
}

const fs::path kData = GRATIN_TEST_DATA_DIR;

std::vector<char> bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

void write(const fs::path& path, const std::vector<char>& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

std::vector<char> deflated(const std::vector<char>& bytes) {
    uLongf size = compressBound(uLong(bytes.size()));
    std::vector<char> out(size);
    compress2(reinterpret_cast<Bytef*>(out.data()), &size,
              reinterpret_cast<const Bytef*>(bytes.data()), uLong(bytes.size()), 6);
    out.resize(size);
    return out;
}

/** Expects readVolume(@p path) to fail with a message naming @p file and holding @p fragment. */
void expectError(const fs::path& path, const std::string& fragment, const std::string& file = "") {
    try {
        const VolumeData v = readers::readVolume(path.string());
        ADD_FAILURE() << path << " read as " << describeVolume(v);
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file.empty() ? path.filename().string() : file), std::string::npos)
            << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

const std::string kHeadHeader =
    "NDims = 3\nDimSize = 48 62 42\nElementSpacing = 4 4 4\nElementType = MET_UCHAR\n";

}  // namespace

TEST(VolumeReader, TheCommittedMrHeadIsItsRawFileByteForByte) {
    const VolumeData head = readers::readVolume((kData / "HeadMRVolume.mhd").string());
    EXPECT_EQ(head.dims, (std::array<int, 3>{48, 62, 42}));
    EXPECT_EQ(head.type, VoxelType::UInt8);
    EXPECT_EQ(head.components, 1);
    EXPECT_EQ(head.spacing, glm::vec3(4.f));
    const std::vector<char> raw = bytesOf(kData / "HeadMRVolume.raw");
    ASSERT_EQ(head.voxels.size(), raw.size());
    EXPECT_TRUE(std::equal(raw.begin(), raw.end(), head.voxels.begin(),
                           [](char a, std::uint8_t b) { return std::uint8_t(a) == b; }));
    ASSERT_EQ(head.ranges.size(), 1u);
    EXPECT_EQ(head.ranges[0], glm::dvec2(0.0, 255.0));
}

TEST(VolumeReader, EverySharedVolumeWithItsSizeTypeSpacingAndRange) {
    GRATIN_REQUIRE_SHARED_DATA(sharedVolumes());
    struct Expected {
        const char* file;
        std::array<int, 3> dims;
        VoxelType type;
        glm::vec3 spacing;
        glm::dvec2 range;
    };
    // What gratin/shared/data/SOURCES.md says each reader returned.
    const Expected volumes[] = {
        {"headsq/quarter.nhdr", {64, 64, 93}, VoxelType::Int16, {3.2f, 3.2f, 1.5f}, {0, 3926}},
        {"ironProt.vtk", {68, 68, 68}, VoxelType::UInt8, {1, 1, 1}, {0, 255}},
        {"HeadMRVolume.mhd", {48, 62, 42}, VoxelType::UInt8, {4, 4, 4}, {0, 255}},
        {"hydrogen.vti", {64, 64, 64}, VoxelType::Float32, {1, 1, 1}, {0, 1}},
        {"neghip.slc", {66, 66, 66}, VoxelType::UInt8, {1, 1, 1}, {0, 255}},
        {"dicom-forearm-mr",
         {512, 512, 3},
         VoxelType::UInt16,
         {0.9765625f, 0.9765625f, 12.f},
         {0, 346}},
        {"avg152T1_RL_nifti.nii.gz", {91, 109, 91}, VoxelType::UInt8, {2, 2, 2}, {0, 255}}};
    for (const Expected& e : volumes) {
        const VolumeData v = readers::readVolume((sharedVolumes() / e.file).string());
        EXPECT_EQ(v.dims, e.dims) << e.file;
        EXPECT_EQ(v.type, e.type) << e.file;
        EXPECT_EQ(v.components, 1) << e.file;
        for (int axis = 0; axis < 3; ++axis)
            EXPECT_NEAR(v.spacing[axis], e.spacing[axis], 1e-6f) << e.file;
        ASSERT_EQ(v.ranges.size(), 1u) << e.file;
        EXPECT_NEAR(v.ranges[0].x, e.range.x, 1e-6) << e.file;
        EXPECT_NEAR(v.ranges[0].y, e.range.y, 1e-6) << e.file;
    }
}

TEST(VolumeReader, TheNrrdSliceFilesAreReadInOrderAndNIfTIIsPlacedByItsSform) {
    GRATIN_REQUIRE_SHARED_DATA(sharedVolumes());
    // headsq: 93 little-endian int16 slice files named by the header's pattern, in order. Its
    // space is "3D-left-handed": VTK makes it right-handed by reversing the rows (j) of each
    // slice, and Gratin keeps VTK's order.
    const VolumeData head = readers::readVolume((sharedVolumes() / "headsq/quarter.nhdr").string());
    std::vector<char> slices;
    const std::size_t row = 64 * 2;
    for (int i = 1; i <= 93; ++i) {
        const std::vector<char> slice =
            bytesOf(sharedVolumes() / "headsq" / ("quarter." + std::to_string(i)));
        ASSERT_EQ(slice.size(), 64 * row);
        for (std::size_t j = 64; j-- > 0;)
            slices.insert(slices.end(), slice.begin() + std::ptrdiff_t(j * row),
                          slice.begin() + std::ptrdiff_t((j + 1) * row));
    }
    ASSERT_EQ(head.voxels.size(), slices.size());
    EXPECT_TRUE(std::equal(slices.begin(), slices.end(), head.voxels.begin(),
                           [](char a, std::uint8_t b) { return std::uint8_t(a) == b; }));
    // The MNI template's sform puts voxel (45, 63, 36) at the world origin.
    const VolumeData brain =
        readers::readVolume((sharedVolumes() / "avg152T1_RL_nifti.nii.gz").string());
    EXPECT_EQ(brain.origin, glm::vec3(-90.f, -126.f, -72.f));
    const glm::vec4 centre = brain.indexToWorld() * glm::vec4(45.f, 63.f, 36.f, 1.f);
    EXPECT_EQ(glm::vec3(centre), glm::vec3(0.f));
    // A DICOM file names its series: the folder is read.
    const VolumeData arm =
        readers::readVolume((sharedVolumes() / "dicom-forearm-mr" / "1-2.dcm").string());
    EXPECT_EQ(arm.dims[2], 3);
}

TEST(VolumeReader, AnArrayIsChosenByNameAndAMissingOneListsThoseThere) {
    gratin::testing::TempDir dir("volume-arrays");
    // Two arrays, one with 3 components, and a direction that turns i onto +y.
    write(dir.path / "two.vti",
          "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
          "<ImageData WholeExtent=\"0 1 0 1 0 0\" Origin=\"1 2 3\" Spacing=\"0.5 2 1\" "
          "Direction=\"0 -1 0 1 0 0 0 0 1\">\n"
          "<Piece Extent=\"0 1 0 1 0 0\"><PointData Scalars=\"density\">\n"
          "<DataArray type=\"Float64\" Name=\"density\" format=\"ascii\">0 1 2 3.5</DataArray>\n"
          "<DataArray type=\"Int16\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">"
          "1 2 3 -4 5 6 7 8 9 10 11 -12</DataArray>\n"
          "</PointData><CellData></CellData></Piece></ImageData></VTKFile>\n");
    const std::string file = (dir.path / "two.vti").string();
    const VolumeData density = readers::readVolume(file);
    EXPECT_EQ(density.arrayName, "density");
    EXPECT_EQ(density.arrayNames, (std::vector<std::string>{"density", "velocity"}));
    EXPECT_EQ(density.type, VoxelType::Float64);
    EXPECT_EQ(density.ranges[0], glm::dvec2(0.0, 3.5));
    EXPECT_EQ(density.origin, glm::vec3(1.f, 2.f, 3.f));
    EXPECT_EQ(density.direction[0], glm::vec3(0.f, 1.f, 0.f)) << "i runs along +y";
    EXPECT_EQ(density.direction[1], glm::vec3(-1.f, 0.f, 0.f));
    const VolumeData velocity = readers::readVolume(file, "velocity");
    EXPECT_EQ(velocity.components, 3);
    EXPECT_EQ(velocity.type, VoxelType::Int16);
    ASSERT_EQ(velocity.ranges.size(), 3u);
    EXPECT_EQ(velocity.ranges[0], glm::dvec2(-4.0, 10.0));
    EXPECT_EQ(velocity.ranges[2], glm::dvec2(-12.0, 9.0));
    EXPECT_EQ(velocity.value(3, 2), -12.0);
    try {
        readers::readVolume(file, "pressure");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no point array 'pressure' (the volume has "
                                             "'density', 'velocity')"),
                  std::string::npos)
            << e.what();
    }
}

TEST(VolumeReader, UnsupportedTypesAndComponentCountsAreRefused) {
    gratin::testing::TempDir dir("volume-types");
    auto vti = [&](const std::string& name, const std::string& type, int components) {
        std::string values;
        for (int i = 0; i < 2 * components; ++i) values += std::to_string(i) + " ";
        write(dir.path / name,
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
              "byte_order=\"LittleEndian\"><ImageData WholeExtent=\"0 1 0 0 0 0\" Origin=\"0 0 0\" "
              "Spacing=\"1 1 1\"><Piece Extent=\"0 1 0 0 0 0\"><PointData><DataArray type=\"" +
                  type + "\" Name=\"v\" NumberOfComponents=\"" + std::to_string(components) +
                  "\" format=\"ascii\">" + values +
                  "</DataArray></PointData><CellData></CellData></Piece></ImageData></VTKFile>\n");
        return dir.path / name;
    };
    expectError(vti("int64.vti", "Int64", 1), "array 'v' is of type");
    expectError(vti("five.vti", "Float32", 5), "array 'v' has 5 components; a volume has 1 to 4");
    write(dir.path / "string.mhd", kHeadHeader.substr(0, kHeadHeader.find("ElementType")) +
                                       "ElementType = MET_STRING\nElementDataFile = x.raw\n");
    expectError(dir.path / "string.mhd", "unsupported ElementType 'MET_STRING'");
    write(dir.path / "long.nhdr", "NRRD0004\ntype: int64\nsizes: 2 2 2\ndata file: x.raw\n");
    expectError(dir.path / "long.nhdr", "unsupported NRRD type 'int64'");
}

TEST(VolumeReader, MetaImageDataThatDoesNotMatchItsHeaderIsAnErrorNamingTheField) {
    gratin::testing::TempDir dir("volume-mhd");
    const std::vector<char> raw = bytesOf(kData / "HeadMRVolume.raw");
    // Truncated raw data.
    write(dir.path / "cut.raw", std::vector<char>(raw.begin(), raw.begin() + 1000));
    write(dir.path / "cut.mhd", kHeadHeader + "ElementDataFile = cut.raw\n");
    expectError(dir.path / "cut.mhd",
                "truncated volume data: DimSize 48 62 42 of MET_UCHAR needs 124992 bytes, "
                "1000 bytes found",
                "cut.raw");
    // Dimensions larger than the data.
    write(dir.path / "big.mhd",
          "NDims = 3\nDimSize = 48 62 43\nElementType = MET_UCHAR\nElementDataFile = " +
              (kData / "HeadMRVolume.raw").string() + "\n");
    expectError(dir.path / "big.mhd", "needs 127968 bytes, 124992 bytes found", "HeadMRVolume.raw");
    // A missing data file, named with the header's line.
    write(dir.path / "lost.mhd", kHeadHeader + "ElementDataFile = lost.raw\n");
    expectError(dir.path / "lost.mhd", "lost.mhd:5:");
    expectError(dir.path / "lost.mhd", "ElementDataFile 'lost.raw' not found");
    // A name with a space is a name, and a pattern's files must be there (MetaIO leaked its
    // stream on each it could not open).
    write(dir.path / "space.mhd", kHeadHeader + "ElementDataFile = lost head.raw\n");
    expectError(dir.path / "space.mhd", "ElementDataFile 'lost head.raw' not found");
    write(dir.path / "pattern.mhd", kHeadHeader + "ElementDataFile = slice%02d.raw 1 42 1\n");
    expectError(dir.path / "pattern.mhd", "ElementDataFile 'slice01.raw' not found");
    // MetaIO's own pattern forms read (its min and max by default, at most a file a slice);
    // three words, whose step MetaIO takes as 0, are refused; "local" is LOCAL.
    const std::ptrdiff_t slice = 48 * 62;
    for (int k = 1; k <= 3; ++k)
        write(dir.path / ("slice" + std::to_string(k) + ".raw"),
              std::vector<char>(raw.begin() + (k - 1) * slice, raw.begin() + k * slice));
    const std::string three = "NDims = 3\nDimSize = 48 62 3\nElementType = MET_UCHAR\n";
    for (const char* pattern : {"slice%d.raw", "slice%d.raw 1", "slice%d.raw 1 10 1"}) {
        write(dir.path / "slices.mhd", three + "ElementDataFile = " + pattern + "\n");
        const VolumeData v = readers::readVolume((dir.path / "slices.mhd").string());
        EXPECT_TRUE(std::equal(raw.begin(), raw.begin() + 3 * slice, v.voxels.begin(),
                               [](char a, std::uint8_t b) { return std::uint8_t(a) == b; }))
            << pattern;
    }
    write(dir.path / "slices.mhd", three + "ElementDataFile = slice%d.raw 1 3\n");
    expectError(dir.path / "slices.mhd", "a numbered list needs its step");
    std::string lowerLocal = three + "ElementDataFile = local\n";
    lowerLocal.append(raw.begin(), raw.begin() + 3 * slice);
    write(dir.path / "local.mha", lowerLocal);
    EXPECT_EQ(readers::readVolume((dir.path / "local.mha").string()).voxels.size(),
              std::size_t(3 * slice));
    // MetaIO ends a field's name at '=' or ':' and copies an unknown name into 255 bytes: a
    // longer name is refused naming its line (a fuzzed one overflowed), one of 254 bytes reads.
    for (const std::size_t length : {std::size_t(254), std::size_t(300)}) {
        std::string named = three + std::string(length, 'x') + ": y\nElementDataFile = LOCAL\n";
        named.append(raw.begin(), raw.begin() + 3 * slice);
        write(dir.path / "named.mha", named);
        if (length == 254)
            EXPECT_EQ(readers::readVolume((dir.path / "named.mha").string()).voxels.size(),
                      std::size_t(3 * slice));
        else
            expectError(dir.path / "named.mha", "named.mha:4: a MetaImage field name of 300 bytes");
    }
    // Compressed data (.zraw) with the right CompressedDataSize reads as the raw file.
    const std::vector<char> packed = deflated(raw);
    write(dir.path / "head.zraw", packed);
    const std::string compressed = kHeadHeader + "CompressedData = True\nCompressedDataSize = ";
    write(dir.path / "packed.mhd",
          compressed + std::to_string(packed.size()) + "\nElementDataFile = head.zraw\n");
    const VolumeData head = readers::readVolume((dir.path / "packed.mhd").string());
    EXPECT_TRUE(std::equal(raw.begin(), raw.end(), head.voxels.begin(),
                           [](char a, std::uint8_t b) { return std::uint8_t(a) == b; }));
    // A CompressedDataSize too small (VTK would leave the last slices unfilled), or too large.
    write(dir.path / "short.mhd",
          compressed + std::to_string(packed.size() / 2) + "\nElementDataFile = head.zraw\n");
    expectError(dir.path / "short.mhd", "the compressed data inflates to at least");
    expectError(dir.path / "short.mhd", "is CompressedDataSize right?");
    write(dir.path / "long.mhd",
          compressed + std::to_string(packed.size() + 10) + "\nElementDataFile = head.zraw\n");
    expectError(dir.path / "long.mhd",
                "CompressedDataSize " + std::to_string(packed.size() + 10) + " is larger than the");
    // Dimensions that do not match what the compressed data holds.
    write(dir.path / "wrongdims.mhd",
          "NDims = 3\nDimSize = 48 62 41\nElementType = MET_UCHAR\n"
          "CompressedData = True\nElementDataFile = head.zraw\n");
    expectError(dir.path / "wrongdims.mhd", "needs 122016 bytes");
    // Inline data (.mha, LOCAL) cut short.
    std::string mha = kHeadHeader + "ElementDataFile = LOCAL\n";
    std::vector<char> inline_(mha.begin(), mha.end());
    inline_.insert(inline_.end(), raw.begin(), raw.end() - 10);
    write(dir.path / "inline.mha", inline_);
    expectError(dir.path / "inline.mha", "124992 bytes, 124982 bytes found");
}

TEST(VolumeReader, NrrdDataThatDoesNotMatchItsHeaderIsAnErrorNamingTheFile) {
    gratin::testing::TempDir dir("volume-nrrd");
    const std::vector<char> raw = bytesOf(kData / "HeadMRVolume.raw");
    const std::string header = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 48 62 42\n";
    // Attached raw data, whole and cut.
    std::string attached = header + "encoding: raw\n\n";
    std::vector<char> whole(attached.begin(), attached.end());
    whole.insert(whole.end(), raw.begin(), raw.end());
    write(dir.path / "whole.nrrd", whole);
    // No left-handed space: the file's order, byte for byte.
    const VolumeData read = readers::readVolume((dir.path / "whole.nrrd").string());
    ASSERT_EQ(read.voxels.size(), raw.size());
    EXPECT_TRUE(std::equal(raw.begin(), raw.end(), read.voxels.begin(),
                           [](char a, std::uint8_t b) { return std::uint8_t(a) == b; }));
    write(dir.path / "cut.nrrd", std::vector<char>(whole.begin(), whole.end() - 500));
    expectError(dir.path / "cut.nrrd",
                "truncated volume data: sizes 48 62 42 of uchar needs "
                "124992 bytes, 124492 bytes found");
    // gzip encoding: an incomplete stream.
    std::vector<char> gz(raw.size() + 1000);
    z_stream z{};
    deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
    z.avail_in = uInt(raw.size());
    z.next_out = reinterpret_cast<Bytef*>(gz.data());
    z.avail_out = uInt(gz.size());
    deflate(&z, Z_FINISH);
    gz.resize(z.total_out);
    deflateEnd(&z);
    std::string zipped = header + "encoding: gzip\n\n";
    std::vector<char> good(zipped.begin(), zipped.end());
    good.insert(good.end(), gz.begin(), gz.end());
    write(dir.path / "zipped.nrrd", good);
    EXPECT_EQ(readers::readVolume((dir.path / "zipped.nrrd").string()).voxels.size(), raw.size());
    write(dir.path / "zipcut.nrrd", std::vector<char>(good.begin(), good.end() - gz.size() / 2));
    expectError(dir.path / "zipcut.nrrd", "truncated volume data");
    // A detached header whose slice list runs past the files there are.
    if (fs::exists(sharedVolumes() / "headsq")) {
        write(dir.path / "more.nhdr",
              "NRRD0004\ntype: short\ndimension: 3\nsizes: 64 64 94\nendian: little\n"
              "encoding: raw\ndata file: " +
                  (sharedVolumes() / "headsq").string() + "/quarter.%d 1 94 1\n");
        expectError(dir.path / "more.nhdr", "data file 'quarter.94' not found", "more.nhdr");
    }
    write(dir.path / "nofile.nhdr", header + "encoding: raw\ndata file: nothing.raw\n");
    expectError(dir.path / "nofile.nhdr", "data file 'nothing.raw' not found");
}

TEST(VolumeReader, MissingAndUnknownFilesAreErrors) {
    expectError(kData / "no-such-volume.vti", "no such file or folder");
    expectError(kData / "tetrahedron.obj", "unknown volume file type '.obj'");
    gratin::testing::TempDir dir("volume-empty-dicom");
    write(dir.path / "notes.txt", "not an image\n");
    try {
        readers::readVolume(dir.path.string());
        ADD_FAILURE() << "a folder without DICOM files read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(dir.path.string()), std::string::npos) << e.what();
    }
}

/** Every volume format cut at many lengths: an Error naming the file, or (where the cut left a
 *  whole volume) a volume of the full size — never a crash or a half-filled volume. */
TEST(VolumeReader, EveryFormatCutAtManyLengthsFailsCleanly) {
    GRATIN_REQUIRE_SHARED_DATA(sharedVolumes());
    gratin::testing::TempDir dir("volume-cuts");
    const char* files[] = {"ironProt.vtk", "hydrogen.vti", "neghip.slc",
                           "avg152T1_RL_nifti.nii.gz"};
    for (const char* name : files) {
        const std::vector<char> bytes = bytesOf(sharedVolumes() / name);
        const VolumeData whole = readers::readVolume((sharedVolumes() / name).string());
        std::vector<std::size_t> lengths = {0, 1, 10, 100, 255, 256, 300, 348, 352, 1000};
        for (int i = 1; i < 40; ++i) lengths.push_back(bytes.size() * std::size_t(i) / 40);
        for (std::size_t back : {1u, 2u, 7u, 64u}) lengths.push_back(bytes.size() - back);
        for (std::size_t length : lengths) {
            if (length >= bytes.size()) continue;
            const fs::path cut = dir.path / ("cut-" + std::to_string(length) + "-" + name);
            write(cut, std::vector<char>(bytes.begin(), bytes.begin() + std::ptrdiff_t(length)));
            try {
                const VolumeData v = readers::readVolume(cut.string());
                EXPECT_EQ(v.dims, whole.dims) << name << " cut at " << length;
                EXPECT_TRUE(v.voxels == whole.voxels)
                    << name << " cut at " << length << " read with other voxels";
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find(cut.filename().string()), std::string::npos)
                    << e.what();
            }
        }
    }
}

/** Headers written to hurt: a file-name pattern that is a printf format, sizes whose product
 *  overflows, fields VTK's readers get wrong. Each is an error naming the field, or a correct
 *  read; none crashes, hangs or reads garbage. */
TEST(VolumeReader, HostileAndUnusualHeadersAreRefusedOrReadRight) {
    gratin::testing::TempDir dir("volume-hostile");
    const std::vector<char> raw = bytesOf(kData / "HeadMRVolume.raw");
    const std::string nrrd = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 48 62 14\nencoding: ";
    // Slice patterns: only one %d (with an optional width) ever reaches a file name.
    for (const char* pattern : {"slice%s.raw 1 3 1", "slice%n.raw 1 3 1", "slice%d%d.raw 1 3 1",
                                "slice%ld.raw 1 3 1", "slice.raw 1 3 1"}) {
        write(dir.path / "p.nhdr", nrrd + "raw\ndata file: " + pattern + "\n");
        expectError(dir.path / "p.nhdr", "data file '" + std::string(pattern) + "'");
    }
    write(dir.path / "p.nhdr",
          nrrd + "raw\ndata file: x%d 9223372036854775806 9223372036854775807 1\n");
    expectError(dir.path / "p.nhdr", "min, max and step must be ints");
    write(dir.path / "p.nhdr", nrrd + "raw\ndata file: x%d 3 1 -1\n");
    expectError(dir.path / "p.nhdr", "the step must be positive");
    // Three slice files named with a zero-padded number, read in order; VTK reads one slice a
    // file, so a list of blocks is refused.
    const std::ptrdiff_t slice = 48 * 62;
    for (int k = 0; k < 3; ++k)
        write(dir.path / ("slice00" + std::to_string(k + 1) + ".raw"),
              std::vector<char>(raw.begin() + k * slice, raw.begin() + (k + 1) * slice));
    const std::string three =
        "NRRD0004\ntype: uchar\ndimension: 3\nencoding: raw\n"
        "data file: slice%03d.raw 1 3 1\nsizes: 48 62 ";
    write(dir.path / "three.nhdr", three + "3\n");
    const VolumeData slices = readers::readVolume((dir.path / "three.nhdr").string());
    ASSERT_EQ(slices.voxels.size(), std::size_t(3 * slice));
    EXPECT_TRUE(std::equal(raw.begin(), raw.begin() + 3 * slice, slices.voxels.begin(),
                           [](char a, std::uint8_t b) { return std::uint8_t(a) == b; }));
    write(dir.path / "blocks.nhdr", three + "1\n");
    expectError(dir.path / "blocks.nhdr",
                "3 files for 1 slices: VTK's NRRD reader reads one slice a file");
    // Encodings and skips VTK 9.1 reads wrong.
    write(dir.path / "ascii.nrrd", nrrd + "ascii\n\n1 2 3\n");
    expectError(dir.path / "ascii.nrrd", "NRRD encoding 'ascii' is not supported (raw or gzip)");
    write(dir.path / "skip.nhdr",
          nrrd + "raw\nbyte skip: 16\ndata file: " + (kData / "HeadMRVolume.raw").string() + "\n");
    expectError(dir.path / "skip.nhdr", "byte skip 16 is not supported");
    // Sizes whose product overflows 64 bits, or too large for VTK's ints.
    write(dir.path / "huge.mhd",
          "NDims = 3\nDimSize = 769546 494770 48448661\n"
          "ElementType = MET_UCHAR\nElementDataFile = LOCAL\nabcd");
    expectError(dir.path / "huge.mhd", "(or their product is too large)");
    write(dir.path / "wide.mhd",
          "NDims = 3\nDimSize = 2147483648 1 1\n"
          "ElementType = MET_UCHAR\nElementDataFile = LOCAL\nabcd");
    expectError(dir.path / "wide.mhd", "DimSize '2147483648 1 1' is not 1 to 3 sizes");
    write(dir.path / "dims.mhd",
          "NDims = 2\nDimSize = 4 4 4\nElementType = MET_UCHAR\n"
          "ElementDataFile = LOCAL\n" +
              std::string(64, 'x'));
    expectError(dir.path / "dims.mhd", "NDims = 2 but DimSize has 3 sizes");
    // Inline data: compressed without its size (MetaIO would read zeros), and short data with
    // HeaderSize = -1 (MetaIO would take header text for voxels).
    const std::vector<char> packed = deflated(raw);
    std::string header = kHeadHeader + "CompressedData = True\nElementDataFile = LOCAL\n";
    std::vector<char> inlined(header.begin(), header.end());
    inlined.insert(inlined.end(), packed.begin(), packed.end());
    write(dir.path / "nosize.mha", inlined);
    expectError(dir.path / "nosize.mha", "needs a CompressedDataSize");
    header = kHeadHeader + "HeaderSize = -1\nElementDataFile = LOCAL\n";
    std::vector<char> shortData(header.begin(), header.end());
    shortData.insert(shortData.end(), raw.begin(), raw.begin() + 10);
    write(dir.path / "short.mha", shortData);
    expectError(dir.path / "short.mha", "124992 bytes, 10 bytes found");
    // MetaIO's true is any value starting with T, t or 1.
    write(dir.path / "head.zraw", packed);
    write(dir.path / "upper.mhd", kHeadHeader + "CompressedData = TRUE\nCompressedDataSize = " +
                                      std::to_string(packed.size()) +
                                      "\nElementDataFile = head.zraw\n");
    EXPECT_EQ(readers::readVolume((dir.path / "upper.mhd").string()).voxels.size(), raw.size());
}

TEST(VolumeReader, GzipNrrdDataMayBeSeveralMembersOrFiles) {
    gratin::testing::TempDir dir("volume-gzip");
    const std::vector<char> raw = bytesOf(kData / "HeadMRVolume.raw");
    auto gzipped = [](const char* begin, const char* end) {
        std::vector<char> out(std::size_t(end - begin) + 1024);
        z_stream z{};
        deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
        z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(begin));
        z.avail_in = uInt(end - begin);
        z.next_out = reinterpret_cast<Bytef*>(out.data());
        z.avail_out = uInt(out.size());
        deflate(&z, Z_FINISH);
        out.resize(z.total_out);
        deflateEnd(&z);
        return out;
    };
    // One file holding two gzip members, one after the other.
    const char* half = raw.data() + raw.size() / 2;
    std::vector<char> members = gzipped(raw.data(), half);
    const std::vector<char> second = gzipped(half, raw.data() + raw.size());
    members.insert(members.end(), second.begin(), second.end());
    write(dir.path / "members.gz", members);
    write(dir.path / "members.nhdr",
          "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 48 62 42\n"
          "encoding: gzip\ndata file: members.gz\n");
    const VolumeData volume = readers::readVolume((dir.path / "members.nhdr").string());
    EXPECT_TRUE(std::equal(raw.begin(), raw.end(), volume.voxels.begin(),
                           [](char a, std::uint8_t b) { return std::uint8_t(a) == b; }));
}

/** A run-length encoded slice that decodes to more voxels than a slice has corrupted
 *  vtkSLCReader's heap (found by flipping bytes of neghip.slc): it is an error now. */
TEST(VolumeReader, AnSlcSliceThatDecodesWrongIsAnError) {
    gratin::testing::TempDir dir("volume-slc");
    const std::string header = std::string("11111\n2 2 1 8\n1 1 1\n0 0 0 1\n1 1 X") + "rgb";
    auto slc = [&](const std::string& name, const std::string& runs) {
        std::ofstream(dir.path / name, std::ios::binary)
            << header << std::to_string(runs.size()) << " X" << runs;
        return dir.path / name;
    };
    // 4 voxels of 7, then the end mark: a whole 2 x 2 slice.
    const VolumeData good =
        readers::readVolume(slc("good.slc", std::string("\x04\x07\x00", 3)).string());
    EXPECT_EQ(good.voxels, (std::vector<std::uint8_t>{7, 7, 7, 7}));
    expectError(slc("long.slc", std::string("\x7f\x05\x00", 3)),
                "slice 0 of 1 decodes to more than its 4 voxels");
    expectError(slc("short.slc", std::string("\x02\x05\x00", 3)), "decodes to 2 voxels, not 4");
    expectError(slc("open.slc", std::string("\x84\x01\x02", 3)),
                "a run reads past its compressed bytes");
}

namespace {

/** A single-file NIfTI-1 volume of 2 x 2 x 2 uint8 voxels 1..8, little-endian. */
std::vector<char> smallNifti() {
    std::vector<char> bytes(352 + 8, 0);
    auto put16 = [&](std::size_t at, std::int16_t v) { std::memcpy(&bytes[at], &v, 2); };
    const std::int32_t size = 348;
    std::memcpy(&bytes[0], &size, 4);
    put16(40, 3);
    for (int i = 1; i <= 7; ++i) put16(40 + 2 * std::size_t(i), i <= 3 ? 2 : 1);
    put16(70, 2);  // DT_UINT8
    put16(72, 8);  // bitpix
    for (int i = 0; i < 4; ++i) {
        const float one = 1.f;
        std::memcpy(&bytes[76 + 4 * std::size_t(i)], &one, 4);  // pixdim
    }
    const float offset = 352.f;
    std::memcpy(&bytes[108], &offset, 4);
    std::memcpy(&bytes[344], "n+1", 4);
    for (int i = 0; i < 8; ++i) bytes[352 + std::size_t(i)] = char(i + 1);
    return bytes;
}

}  // namespace

/** NIfTI headers that declare what the file does not hold: vtkNIFTIImageReader allocates what
 *  a header says before it reads (a fuzzed header with data type 2570 aborted the process). */
TEST(VolumeReader, NiftiHeadersThatDoNotMatchTheirDataAreErrorsNamingTheField) {
    gratin::testing::TempDir dir("volume-nifti");
    const std::vector<char> good = smallNifti();
    write(dir.path / "good.nii", good);
    const VolumeData v = readers::readVolume((dir.path / "good.nii").string());
    EXPECT_EQ(v.dims, (std::array<int, 3>{2, 2, 2}));
    EXPECT_EQ(v.voxels, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8}));
    gzFile gz = gzopen((dir.path / "good.nii.gz").string().c_str(), "wb");
    gzwrite(gz, good.data(), unsigned(good.size()));
    gzclose(gz);
    EXPECT_EQ(readers::readVolume((dir.path / "good.nii.gz").string()).voxels, v.voxels);

    auto changed = [&](const std::string& name, std::size_t at, const void* value,
                       std::size_t size) {
        std::vector<char> bytes = good;
        std::memcpy(&bytes[at], value, size);
        write(dir.path / name, bytes);
        return dir.path / name;
    };
    const std::int16_t unknownType = 2570, zero = 0, eight = 8, negative = -2, big = 3;
    expectError(changed("type.nii", 70, &unknownType, 2), "unsupported NIfTI datatype 2570");
    expectError(changed("dim0.nii", 40, &zero, 2), "dim[0] is 0, not 1 to 7");
    expectError(changed("dim8.nii", 40, &eight, 2), "dim[0] is 8, not 1 to 7");
    expectError(changed("dim2.nii", 44, &negative, 2), "dim[2] is -2");
    expectError(changed("more.nii", 46, &big, 2),
                "NIfTI sizes 2 2 3 need 12 bytes from byte 352, 8 bytes found");
    const float early = 100.f, nan = std::nanf(""), far = 1e30f;
    for (float offset : {early, nan, far})
        expectError(changed("offset.nii", 108, &offset, 4), "vox_offset");
    expectError(changed("magic.nii", 344, "ni1", 4), "not a single-file NIfTI volume");
    std::vector<char> cut(good.begin(), good.begin() + 356);
    write(dir.path / "cut.nii", cut);
    expectError(dir.path / "cut.nii", "8 bytes from byte 352, 4 bytes found");
    write(dir.path / "short.nii", std::vector<char>(good.begin(), good.begin() + 200));
    expectError(dir.path / "short.nii", "shorter than a NIfTI header");
}

/** The appended form of the check above (MeshReader's test has the inline one): a .vti whose
 *  first array declares 2^31 blocks over 46 KB (a fuzzed file asked VTK for 8 GB). */
TEST(VolumeReader, VtiBlockHeadersPastTheirDataAreErrorsNamingTheArray) {
    gratin::testing::TempDir dir("vti-blocks");
    std::vector<char> bytes = bytesOf(kData / "abc-flow.vti");
    const std::string text(bytes.begin(), bytes.end());
    const std::size_t data = text.find('_', text.find("<AppendedData")) + 1;
    const std::uint32_t blocks = 0x7fffffff;
    std::memcpy(&bytes[data], &blocks, 4);
    write(dir.path / "blocks.vti", bytes);
    expectError(dir.path / "blocks.vti", "its header declares 2147483647 compressed blocks");
    // Without its compressor the block header reads as a byte count: far too few bytes, on
    // which VTK fails and leaks the array (found by fuzzing).
    std::string uncompressed = text;
    const std::string compressor = R"( compressor="vtkZLibDataCompressor")";
    ASSERT_NE(uncompressed.find(compressor), std::string::npos);
    uncompressed.erase(uncompressed.find(compressor), compressor.size());
    write(dir.path / "count.vti", uncompressed);
    expectError(dir.path / "count.vti", "bytes, but the array needs 165888");
    EXPECT_NO_THROW(readers::readVolume((kData / "abc-flow.vti").string()));

    // Block headers VTK divides by, or reads past (found by a review): a block size of 0, a
    // last block larger than the others, no blocks but a last one.
    auto withWord = [&](const std::string& name, int index, std::uint32_t value) {
        std::vector<char> changed = bytesOf(kData / "abc-flow.vti");
        std::memcpy(&changed[data + 4 * std::size_t(index)], &value, 4);
        write(dir.path / name, changed);
        return dir.path / name;
    };
    std::uint32_t blockSize = 0;
    std::memcpy(&blockSize, &bytes[data + 4], 4);
    expectError(withWord("zero.vti", 1, 0), "do not make blocks");
    expectError(withWord("last.vti", 2, blockSize + 1), "do not make blocks");
    expectError(withWord("none.vti", 0, 0), "it has no blocks but a last block size");
    // The check reads attributes as VTK's parser does: a space before '=' is still the format.
    std::string spaced = text;
    spaced.replace(spaced.find("format=\"appended\""), 17, "format =\"appended\"");
    spaced.replace(spaced.find('_', spaced.find("<AppendedData")) + 1, 4,
                   std::string("\xff\xff\xff\x7f", 4));
    write(dir.path / "spaced.vti", spaced);
    expectError(dir.path / "spaced.vti", "compressed blocks, but");
    // A piece outside the whole extent: VTK reads part of it and leaks (found by fuzzing).
    std::string outside = text;
    outside.replace(outside.find("WholeExtent=\"0 23 0 23 0 23\""), 29,
                    "WholeExtent=\"0 23 0 23 0 0\" ");
    write(dir.path / "outside.vti", outside);
    expectError(dir.path / "outside.vti", "is not inside the WholeExtent '0 23 0 23 0 0'");
}

/** NRRD headers that VTK's reader reads otherwise than the check did (found by fuzzing: VTK
 *  was left with no axes, or one, and read from a file it never opened). The check now reads
 *  them as VTK does, field by field, and names the line. */
TEST(VolumeReader, NrrdHeadersThatVtkReadsOtherwiseAreRefusedNamingTheLine) {
    gratin::testing::TempDir dir("nrrd-as-vtk-reads");
    const std::vector<char> raw = bytesOf(kData / "HeadMRVolume.raw");
    auto attached = [&](const std::string& name, const std::string& fields) {
        const std::string header = "NRRD0004\ntype: uchar\n" + fields + "encoding: raw\n\n";
        std::vector<char> bytes(header.begin(), header.end());
        bytes.insert(bytes.end(), raw.begin(), raw.end());
        write(dir.path / name, bytes);
        return dir.path / name;
    };
    // VTK reads as many sizes as the dimension above them: none before it.
    const fs::path after = attached("after.nrrd", "sizes: 48 62 42\ndimension: 3\n");
    expectError(after, "after.nrrd:3:");
    expectError(after, "sizes '48 62 42': VTK reads as many sizes as the dimension above them, 0");
    expectError(attached("changed.nrrd", "dimension: 1\nsizes: 48 62 42\ndimension: 3\n"),
                "VTK reads as many sizes as the dimension above them, 1");
    expectError(attached("space.nrrd",
                         "dimension: 4\nspace: left-posterior-superior\n"
                         "sizes: 1 48 62 42\n"),
                "VTK reads as many sizes as the dimension above them, 3");
    // A field is "name: value": VTK skips "sizes:48 62 42", and " sizes" is another field.
    const fs::path tight = attached("tight.nrrd", "dimension: 3\nsizes:48 62 42\n");
    expectError(tight, "tight.nrrd:4:");
    expectError(tight, "not a NRRD field line (a field is 'name: value', a space after the colon");
    expectError(attached("indented.nrrd", "dimension: 3\n sizes: 48 62 42\n"),
                "field ' sizes': a space around a NRRD field name");
    // VTK reads 2D or 3D data from a file, after taking a first size of 9 or less for
    // components: 1D data (or 2D with components) left it reading an unopened file.
    expectError(attached("line.nrrd", "dimension: 1\nsizes: 124992\n"),
                "sizes '124992' make 1D data: VTK's NRRD reader reads 2D or 3D data");
    expectError(attached("pairs.nrrd", "dimension: 2\nsizes: 2 62496\n"),
                "sizes '2 62496' make 1D data (VTK takes the first size, 2, for components)");
    // Every 'data file' field adds its files to VTK's list.
    write(dir.path / "head.raw", raw);
    write(dir.path / "twice.nhdr",
          "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 48 62 42\n"
          "data file: head.raw\ndatafile: head.raw\n");
    expectError(dir.path / "twice.nhdr", "a second 'data file' field (the first is on line 5");
    // What VTK reads right is read: 2D data, key/value pairs and comments, a vector axis.
    const VolumeData flat = readers::readVolume(
        attached("flat.nrrd", "# a comment\ndimension: 2\nkey:=value\nsizes: 48 2604\n").string());
    EXPECT_EQ(flat.dims, (std::array<int, 3>{48, 2604, 1}));
    const VolumeData pairs =
        readers::readVolume(attached("vector.nrrd", "dimension: 3\nsizes: 2 48 1302\n").string());
    EXPECT_EQ(pairs.dims, (std::array<int, 3>{48, 1302, 1}));
    EXPECT_EQ(pairs.components, 2);
}

/** A MetaImage LIST of slice files, read as MetaIO reads it: MetaIO read before its buffer on
 *  an empty line (found by fuzzing), and leaves the slices of missing files unread. */
TEST(VolumeReader, MetaImageSliceListsAreCheckedLineByLine) {
    gratin::testing::TempDir dir("mha-list");
    write(dir.path / "one.raw", std::string(16, '\1'));
    write(dir.path / "two.raw", std::string(16, '\2'));
    write(dir.path / "cut.raw", std::string(10, '\3'));
    const std::string header =
        "NDims = 3\nDimSize = 4 4 2\nElementType = MET_UCHAR\nElementDataFile = LIST";
    write(dir.path / "list.mhd", header + "\none.raw\ntwo.raw\n");
    const VolumeData v = readers::readVolume((dir.path / "list.mhd").string());
    EXPECT_EQ(v.dims, (std::array<int, 3>{4, 4, 2}));
    EXPECT_EQ(v.value(0, 0), 1.0);
    EXPECT_EQ(v.value(31, 0), 2.0);
    write(dir.path / "list2d.mhd", header + " 2D\none.raw\ntwo.raw\n");
    EXPECT_NO_THROW(readers::readVolume((dir.path / "list2d.mhd").string()));
    write(dir.path / "empty.mhd", header + "\none.raw\n\ntwo.raw\n");
    expectError(dir.path / "empty.mhd", "empty.mhd:6:");
    expectError(dir.path / "empty.mhd", "an empty line in the LIST of slice files");
    write(dir.path / "lost.mhd", header + "\none.raw\nlost.raw\n");
    expectError(dir.path / "lost.mhd", "slice file 'lost.raw' not found");
    write(dir.path / "few.mhd", header + "\none.raw\n");
    expectError(dir.path / "few.mhd",
                "ElementDataFile LIST names 1 slice files, DimSize 4 4 2 needs 2");
    write(dir.path / "cut.mhd", header + "\none.raw\ncut.raw\n");
    expectError(dir.path / "cut.mhd", "needs 16 bytes a file, 10 bytes found", "cut.raw");
    write(dir.path / "negative.mhd", header + " -1\none.raw\ntwo.raw\n");
    expectError(dir.path / "negative.mhd", "files of -1 dimensions for DimSize 4 4 2 (0 to 2)");
}

/** VTK reads a DataArray with an offset from the appended data whatever its format says, and
 *  any other that is not "binary" as ASCII (found by fuzzing: a format="cppended" array's
 *  header asked VTK for 2^60 bytes; an ASCII one short of its values leaked). */
TEST(VolumeReader, VtiArraysAreReadAsAppendedOrAsciiAsVtkReadsThem) {
    gratin::testing::TempDir dir("vti-formats");
    const std::vector<char> bytes = bytesOf(kData / "abc-flow.vti");
    std::string text(bytes.begin(), bytes.end());
    ASSERT_NE(text.find("format=\"appended\""), std::string::npos);
    std::string other = text;
    other.replace(other.find("format=\"appended\""), 17, "format=\"cppended\"");
    other.replace(other.find('_', other.find("<AppendedData")) + 1, 4,
                  std::string("\xff\xff\xff\x7f", 4));
    write(dir.path / "other.vti", other);
    expectError(dir.path / "other.vti", "its header declares 2147483647 compressed blocks");
    std::string offset = text;
    const auto at = offset.find("offset=\"0\"");
    ASSERT_NE(at, std::string::npos);
    offset.replace(at, 10, "offset=\"x\"");
    write(dir.path / "offset.vti", offset);
    expectError(dir.path / "offset.vti", "its offset 'x' is not a byte offset");
    auto ascii = [&](const std::string& name, const std::string& array) {
        write(dir.path / name,
              "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
              "<ImageData WholeExtent=\"0 1 0 1 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
              "<Piece Extent=\"0 1 0 1 0 0\"><PointData Scalars=\"v\">\n" +
                  array + "\n</PointData></Piece></ImageData></VTKFile>\n");
        return dir.path / name;
    };
    const fs::path few = ascii(
        "few.vti", "<DataArray type=\"Float32\" Name=\"v\" format=\"ascii\">1 2 3</DataArray>");
    expectError(few, "few.vti:4:");
    expectError(few, "DataArray 'v': its ASCII data holds 3 values, but the array needs 4");
    expectError(ascii("word.vti",
                      "<DataArray type=\"Int16\" Name=\"v\" format=\"ascii\">1 2 x 4</DataArray>"),
                "its ASCII data holds 2 values");
    expectError(
        ascii("range.vti",
              "<DataArray type=\"Int16\" Name=\"v\" format=\"ascii\">1 2 3 40000</DataArray>"),
        "its ASCII data holds 3 values");
    expectError(
        ascii("nooffset.vti", "<DataArray type=\"Float32\" Name=\"v\" format=\"appended\"/>"),
        "its ASCII data holds 0 values, but the array needs 4");
    const VolumeData read =
        readers::readVolume(ascii("good.vti",
                                  "<DataArray type=\"Float32\" Name=\"v\" format=\"ascii\">\n"
                                  "  1e-3 -2.5\n +3 .5 </DataArray>")
                                .string());
    EXPECT_EQ(read.value(1, 0), -2.5);
    EXPECT_EQ(read.value(3, 0), 0.5);
}

/** Inline base64 in one stream, as a hand-written file may hold it (no white space, the byte
 *  count and the values encoded together): read, not refused. */
TEST(VolumeReader, CompactInlineBase64IsRead) {
    gratin::testing::TempDir dir("vti-compact");
    std::string raw(4, '\0');
    const std::uint32_t count = 8;
    std::memcpy(raw.data(), &count, 4);
    for (int i = 0; i < 8; ++i) raw.push_back(char(10 * i));
    static const char* const kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string encoded;
    for (std::size_t i = 0; i < raw.size(); i += 3) {
        std::uint32_t group = 0;
        for (std::size_t k = 0; k < 3; ++k)
            group = (group << 8) | (i + k < raw.size() ? std::uint8_t(raw[i + k]) : 0u);
        for (int k = 0; k < 4; ++k)
            encoded += i * 8 + std::size_t(k) * 6 < raw.size() * 8
                           ? kAlphabet[(group >> (18 - 6 * k)) & 63]
                           : '=';
    }
    write(dir.path / "compact.vti",
          R"(<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">)"
          R"(<ImageData WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1">)"
          R"(<Piece Extent="0 1 0 1 0 1"><PointData Scalars="v">)"
          R"(<DataArray type="UInt8" Name="v" format="binary">)" +
              encoded + "</DataArray></PointData></Piece></ImageData></VTKFile>\n");
    const VolumeData v = readers::readVolume((dir.path / "compact.vti").string());
    EXPECT_EQ(v.voxels, (std::vector<std::uint8_t>{0, 10, 20, 30, 40, 50, 60, 70}));
}

/** The checks of VTK XML files refuse no file VTK writes: every data mode, compressor, header
 *  type and a block size that makes many blocks, for an image with point and cell data, and
 *  for a poly data with point and cell arrays and field data. */
TEST(VolumeReader, EveryWayVtkWritesXmlFilesReadsBack) {
    gratin::testing::TempDir dir("vtk-xml-modes");
    const std::string image = (kData / "abc-flow.vti").string();
    vtkNew<vtkXMLImageDataReader> imageReader;
    imageReader->SetFileName(image.c_str());
    imageReader->Update();
    vtkImageData* flow = imageReader->GetOutput();
    vtkNew<vtkFloatArray> cellValues;
    cellValues->SetName("cellValues");
    cellValues->SetNumberOfValues(flow->GetNumberOfCells());
    for (vtkIdType i = 0; i < flow->GetNumberOfCells(); ++i) cellValues->SetValue(i, float(i));
    flow->GetCellData()->AddArray(cellValues);
    const VolumeData original = readers::readVolume(image);

    // A wavy sheet of 40 x 40 vertices, with a point array: a poly data of many blocks.
    vtkNew<vtkPolyData> sheet;
    vtkPolyData* angel = sheet;
    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> height;
    height->SetName("height");
    vtkNew<vtkCellArray> cells;
    const int n = 40;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float z = std::sin(0.3f * float(i)) * std::cos(0.2f * float(j));
            points->InsertNextPoint(i, j, z);
            height->InsertNextValue(z);
            if (i + 1 < n && j + 1 < n) {
                const vtkIdType a = j * n + i;
                const vtkIdType first[3] = {a, a + 1, a + n + 1}, second[3] = {a, a + n + 1, a + n};
                cells->InsertNextCell(3, first);
                cells->InsertNextCell(3, second);
            }
        }
    sheet->SetPoints(points);
    sheet->SetPolys(cells);
    sheet->GetPointData()->AddArray(height);
    vtkNew<vtkIntArray> faceIds;
    faceIds->SetName("faceIds");
    faceIds->SetNumberOfValues(angel->GetNumberOfCells());
    for (vtkIdType i = 0; i < angel->GetNumberOfCells(); ++i) faceIds->SetValue(i, int(i));
    angel->GetCellData()->AddArray(faceIds);
    vtkNew<vtkDoubleArray> note;
    note->SetName("scale");
    note->InsertNextValue(2.5);
    angel->GetFieldData()->AddArray(note);
    const std::size_t triangles = std::size_t(3 * 2 * (n - 1) * (n - 1));

    int written = 0;
    for (int mode : {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended})
        for (bool encoded : {false, true})
            for (int compressor :
                 {vtkXMLWriter::NONE, vtkXMLWriter::ZLIB, vtkXMLWriter::LZ4, vtkXMLWriter::LZMA})
                for (int header : {vtkXMLWriter::UInt32, vtkXMLWriter::UInt64}) {
                    if (mode != vtkXMLWriter::Appended && encoded) continue;
                    const std::string name =
                        "m" + std::to_string(mode) + "e" + std::to_string(encoded) + "c" +
                        std::to_string(compressor) + "h" + std::to_string(header);
                    auto configure = [&](vtkXMLWriter& w, const std::string& file) {
                        w.SetFileName(file.c_str());
                        w.SetDataMode(mode);
                        w.SetEncodeAppendedData(encoded);
                        w.SetCompressorType(compressor);
                        w.SetHeaderType(header);
                        w.SetBlockSize(4096);  // many blocks, and a short last one
                        ASSERT_EQ(w.Write(), 1) << file;
                    };
                    const std::string vti = (dir.path / (name + ".vti")).string();
                    vtkNew<vtkXMLImageDataWriter> imageWriter;
                    imageWriter->SetInputData(flow);
                    configure(*imageWriter, vti);
                    const std::string vtp = (dir.path / (name + ".vtp")).string();
                    vtkNew<vtkXMLPolyDataWriter> polyWriter;
                    polyWriter->SetInputData(angel);
                    configure(*polyWriter, vtp);
                    try {
                        const VolumeData v = readers::readVolume(vti);
                        EXPECT_EQ(v.dims, original.dims) << name;
                        // ASCII keeps six digits: the same floats only in the binary modes.
                        if (mode != vtkXMLWriter::Ascii) {
                            EXPECT_TRUE(v.voxels == original.voxels) << name;
                        }
                        EXPECT_EQ(readers::readMesh(vtp).indices.size(), triangles) << vtp;
                    } catch (const Error& e) {
                        ADD_FAILURE() << e.what();
                    }
                    ++written;
                }
    EXPECT_EQ(written, 32);
}

/** Numbers past an int in NRRD and MetaImage headers (found by fuzzing): a data file's number
 *  width overflowed the check's count; a dimension VTK's NRRD reader makes room for before
 *  reading the sizes (negative: thrown out of VTK; 10^12: 6 GB asked); MetaIO's LIST
 *  dimensions cast from a double past an int. */
TEST(VolumeReader, NrrdAndMetaImageNumbersPastAnIntAreRefusedNamingTheLine) {
    gratin::testing::TempDir dir("numbers-past-an-int");
    const std::string header = "NRRD0004\ntype: uchar\n";
    write(dir.path / "width.nrrd",
          header + "dimension: 3\nsizes: 4 4 2\ndata file: s%11111111111d.raw 1 2 1\n\n");
    expectError(dir.path / "width.nrrd", "width.nrrd:5:");
    expectError(dir.path / "width.nrrd", "the number's width is more than 32 characters");
    write(dir.path / "negative.nrrd",
          header + "dimension: -7\nsizes: 2 2 1\ndimension: 3\nsizes: 4 4 2\n\n" +
              std::string(32, '\0'));
    expectError(dir.path / "negative.nrrd", "negative.nrrd:4:");
    expectError(dir.path / "negative.nrrd",
                "'sizes' after a dimension of -7 (line 3): VTK makes room for that many values");
    write(dir.path / "huge.nrrd",
          header + "dimension: 555555555553\nspacings: 1 1 1\ndimension: 3\nsizes: 4 4 2\n\n" +
              std::string(32, '\0'));
    expectError(dir.path / "huge.nrrd", "'spacings' after a dimension of 1504774369 (line 3)");
    write(dir.path / "fine.nrrd",
          header + "dimension: 3\nspacings: 1 1 1\nsizes: 4 4 2\n\n" + std::string(32, '\0'));
    EXPECT_NO_THROW(readers::readVolume((dir.path / "fine.nrrd").string()));
    write(dir.path / "one.raw", std::string(6, '\1'));
    write(dir.path / "list.mhd",
          "NDims = 3\nDimSize = 3 2 2\nElementType = MET_UCHAR\n"
          "ElementDataFile = LIST 617993877991494\none.raw\none.raw\n");
    expectError(dir.path / "list.mhd", "list.mhd:4:");
    expectError(dir.path / "list.mhd", "files of 617993877991494 dimensions for DimSize 3 2 2");
}

/** VTK reads every element of a PointData or CellData as an array, and allocates them all
 *  before reading (found by fuzzing: a 'DataAzray' of 102017 components asked for 5.6 GB),
 *  and reads a piece running backwards on an axis, leaking its arrays (found by fuzzing). */
TEST(VolumeReader, VtiArraysOfAnyNameAndBackwardPiecesAreRefused) {
    gratin::testing::TempDir dir("vti-any-array");
    const std::vector<char> bytes = bytesOf(kData / "abc-flow.vti");
    const std::string text(bytes.begin(), bytes.end());
    const std::string array = R"(<DataArray type="Float32" Name="velocity" NumberOfComponents="3")";
    ASSERT_NE(text.find(array), std::string::npos);
    std::string renamed = text;
    renamed.replace(renamed.find(array), array.size(),
                    R"(<DataAzray type="Float32" Name="velocity" NumberOfComponents="102017")");
    write(dir.path / "renamed.vti", renamed);
    expectError(dir.path / "renamed.vti", "renamed.vti:5:");
    expectError(dir.path / "renamed.vti",
                "DataAzray 'velocity': its Float32 values of 102017 components make 5641132032 "
                "bytes, more than the 1 GiB an array may hold");
    std::string other = text;
    other.replace(other.find(array), array.size(),
                  R"(<Array type="Float32" Name="velocity" NumberOfComponents="4")");
    write(dir.path / "other.vti", other);
    expectError(dir.path / "other.vti",
                "Array 'velocity': its blocks hold 165888 bytes, but the "
                "array needs 221184");
    auto piece = [&](const std::string& name, const std::string& whole, const std::string& extent) {
        write(dir.path / name,
              "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
              "<ImageData WholeExtent=\"" +
                  whole + "\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"" + extent +
                  "\"><PointData Scalars=\"v\">\n"
                  "<DataArray type=\"Float32\" Name=\"v\" format=\"ascii\">1 2 3 4</DataArray>\n"
                  "</PointData></Piece></ImageData></VTKFile>\n");
        return dir.path / name;
    };
    expectError(piece("backwards.vti", "0 3 0 3 0 3", "0 3 3 0 2 3"),
                "Piece 1: its Extent '0 3 3 0 2 3' runs backwards on axis y (3 to 0)");
    EXPECT_NO_THROW(
        readers::readVolume(piece("forwards.vti", "0 1 0 1 0 0", "0 1 0 1 0 0").string()));
}
