#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <filesystem>
#include <tuple>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/ImageLoaderNode.h"
#include "gratin/nodes/ImageSaverNode.h"
#include "gratin/nodes/Provenance.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

class BuiltinNodesTest : public ::testing::Test {
protected:
    void SetUp() override {
        GRATIN_REQUIRE_CONTEXT();
        m_dir = fs::temp_directory_path() / ("gratin-builtin-" + std::to_string(::getpid()));
        fs::create_directories(m_dir);
    }
    void TearDown() override {
        if (!m_dir.empty()) fs::remove_all(m_dir);
    }

    /** A loader of @p image (written to an EXR), added to @p graph. */
    NodeId addImage(Graph& graph, const Image& image, const std::string& name) {
        const std::string file = (m_dir / (name + ".exr")).string();
        writeExr(file, {{"", image}});
        auto node = registry().create(nodes::ImageLoaderNode::kTypeId, 1);
        dynamic_cast<nodes::ImageLoaderNode&>(*node).setFile(file);
        return graph.addNode(std::move(node), name);
    }
    NodeId add(Graph& graph, const std::string& type, const std::string& name) {
        return graph.addNode(registry().create(type, 1), name);
    }
    static const NodeRegistry& registry() { return gratin::testing::builtinRegistry(); }
    /** A 4 x 3 ramp loaded by node "src" into @p graph (based in the scratch folder), and a
     *  saver "save" of it to @p file; returns their ids and the ramp. */
    std::tuple<NodeId, NodeId, Image> addSavedRamp(Graph& graph, const std::string& file) {
        Image image(4, 3);
        for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(i) * 0.25f;
        graph.setBaseDirectory(m_dir.string());
        const NodeId source = addImage(graph, image, "src");
        const NodeId saver = add(graph, nodes::ImageSaverNode::kTypeId, "save");
        dynamic_cast<nodes::ImageSaverNode&>(graph.node(saver)).setFile(file);
        graph.connect(source, 0, saver, 0);
        return {source, saver, image};
    }

    fs::path m_dir;
};

/** Separable Gaussian with clamped edges, on the CPU: the reference for the GPU blur. */
Image blurOnCpu(const Image& in, float sigma) {
    const int radius = int(std::ceil(3.f * sigma));
    std::vector<double> w(std::size_t(2 * radius + 1));
    double total = 0;
    for (int i = -radius; i <= radius; ++i)
        total += w[std::size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
    auto pass = [&](const Image& src, int dx, int dy) {
        Image out(src.width, src.height);
        for (int y = 0; y < src.height; ++y)
            for (int x = 0; x < src.width; ++x)
                for (int c = 0; c < 4; ++c) {
                    double sum = 0;
                    for (int i = -radius; i <= radius; ++i) {
                        const int sx = std::clamp(x + i * dx, 0, src.width - 1);
                        const int sy = std::clamp(y + i * dy, 0, src.height - 1);
                        sum += w[std::size_t(i + radius)] * src.pixel(sx, sy)[c];
                    }
                    out.pixel(x, y)[c] = float(sum / total);
                }
        return out;
    };
    return pass(pass(in, 1, 0), 0, 1);
}

}  // namespace

TEST_F(BuiltinNodesTest, GaussianBlurMatchesACpuReference) {
    Image image(23, 17);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = float((i * 7919) % 101) / 50.f - 0.5f;
    Graph graph;
    const NodeId source = addImage(graph, image, "noise");
    const NodeId blur = add(graph, "gratin.filter.gaussian-blur", "blur");
    graph.connect(source, 0, blur, 0);
    for (float sigma : {0.f, 0.7f, 2.5f}) {
        graph.node(blur).parameters().setValue("sigma", {sigma});
        ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(blur).error();
        const Image gpu = gl::readbackImage(*graph.node(blur).outputTexture(0));
        const Image cpu = sigma == 0.f ? image : blurOnCpu(image, sigma);
        ASSERT_EQ(gpu.width, 23);
        double worst = 0;
        for (std::size_t i = 0; i < gpu.pixels.size(); ++i)
            worst = std::max(worst, double(std::abs(gpu.pixels[i] - cpu.pixels[i])));
        EXPECT_LT(worst, 1e-5) << "sigma " << sigma;
    }
}

TEST_F(BuiltinNodesTest, GaussianBlurWithoutInputIsANodeError) {
    Graph graph;
    const NodeId blur = add(graph, "gratin.filter.gaussian-blur", "blur");
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_NE(graph.node(blur).error().find("not connected"), std::string::npos);
}

TEST_F(BuiltinNodesTest, SaverWritesEachFrameAndPassesItsInputOn) {
    Graph graph;
    const auto [source, saver, image] = addSavedRamp(graph, "out-##.exr");
    graph.setFrame(7);
    ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(saver).error();
    EXPECT_EQ(readImage((m_dir / "out-07.exr").string()).pixels, image.pixels);
    EXPECT_EQ(graph.node(saver).outputTexture(0), graph.node(source).outputTexture(0)) << "no copy";
}

namespace {

/** The 2D DFT on the CPU, in texture coordinates (row 0 = bottom), of the (R + iG) pairs. */
std::vector<std::complex<double>> dftOnCpu(const Image& image) {
    const int w = image.width, h = image.height;
    auto at = [&](int x, int y) {  // texture row y is image row h-1-y
        const float* p = image.pixel(x, h - 1 - y);
        return std::complex<double>(p[0], p[1]);
    };
    std::vector<std::complex<double>> out(std::size_t(w * h));
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            std::complex<double> sum = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    sum += at(x, y) *
                           std::polar(1.0, -2.0 * M_PI * (double(u * x) / w + double(v * y) / h));
            out[std::size_t(v * w + u)] = sum;
        }
    return out;
}

}  // namespace

TEST_F(BuiltinNodesTest, FftMatchesACpuDftAndForwardThenInverseIsTheIdentity) {
    Image image(16, 8);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = float((i * 2654435761u) % 1000) / 500.f - 1.f;
    Graph graph;
    const NodeId source = addImage(graph, image, "signal");
    const NodeId forward = add(graph, "gratin.filter.fft", "forward");
    const NodeId inverse = add(graph, "gratin.filter.fft", "inverse");
    graph.node(inverse).parameters().setValue("inverse", {1});
    graph.connect(source, 0, forward, 0);
    graph.connect(forward, 0, inverse, 0);
    ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(forward).error();

    const Image spectrum = gl::readbackImage(*graph.node(forward).outputTexture(0));
    const auto reference = dftOnCpu(image);
    double worst = 0;
    for (int v = 0; v < 8; ++v)
        for (int u = 0; u < 16; ++u) {
            const float* p = spectrum.pixel(u, 7 - v);
            worst = std::max(worst, std::abs(std::complex<double>(p[0], p[1]) -
                                             reference[std::size_t(v * 16 + u)]));
        }
    EXPECT_LT(worst, 1e-3) << "spectrum vs CPU DFT";

    const Image back = gl::readbackImage(*graph.node(inverse).outputTexture(0));
    double roundTrip = 0;
    for (std::size_t i = 0; i < back.pixels.size(); ++i)
        roundTrip = std::max(roundTrip, double(std::abs(back.pixels[i] - image.pixels[i])));
    EXPECT_LT(roundTrip, 1e-4) << "forward then inverse";
}

TEST_F(BuiltinNodesTest, FftOfASinePeaksAtItsFrequency) {
    const int w = 64, h = 16, cycles = 5;
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.pixel(x, y)[0] = float(std::cos(2.0 * M_PI * cycles * x / w));
    Graph graph;
    const NodeId source = addImage(graph, image, "sine");
    const NodeId fft = add(graph, "gratin.filter.fft", "fft");
    graph.connect(source, 0, fft, 0);
    ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(fft).error();
    const Image spectrum = gl::readbackImage(*graph.node(fft).outputTexture(0));
    auto magnitude = [&](int u, int v) {
        const float* p = spectrum.pixel(u, h - 1 - v);
        return std::hypot(double(p[0]), double(p[1]));
    };
    EXPECT_NEAR(magnitude(cycles, 0), w * h / 2.0, 1e-2);
    EXPECT_NEAR(magnitude(w - cycles, 0), w * h / 2.0, 1e-2) << "the negative frequency";
    double elsewhere = 0;
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u)
            if (!(v == 0 && (u == cycles || u == w - cycles)))
                elsewhere = std::max(elsewhere, magnitude(u, v));
    EXPECT_LT(elsewhere, 1e-2);
}

TEST_F(BuiltinNodesTest, FftRefusesSizesThatAreNotPowersOfTwo) {
    Graph graph;
    const NodeId source = addImage(graph, Image(12, 8), "odd");
    const NodeId fft = add(graph, "gratin.filter.fft", "fft");
    graph.connect(source, 0, fft, 0);
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_NE(graph.node(fft).error().find("power-of-two sizes, got 12x8"), std::string::npos)
        << graph.node(fft).error();
}

namespace {

/** max |f - lap(u)| over free pixels (alpha of @p constraints <= 0.5), 5-point, Neumann. */
double poissonResidual(const Image& u, const Image& f, const Image& constraints) {
    double worst = 0;
    for (int y = 0; y < u.height; ++y)
        for (int x = 0; x < u.width; ++x) {
            if (constraints.pixel(x, y)[3] > 0.5f) continue;
            for (int c = 0; c < 3; ++c) {
                double lap = 0;
                for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    const int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= u.width || qy >= u.height) continue;
                    lap += double(u.pixel(qx, qy)[c]) - u.pixel(x, y)[c];
                }
                worst = std::max(worst, std::abs(double(f.pixel(x, y)[c]) - lap));
            }
        }
    return worst;
}

}  // namespace

TEST_F(BuiltinNodesTest, PoissonSolvesAKnownProblemToTheStatedResidual) {
    // u* known; f = its discrete Laplacian; u* fixed on the border and on a sparse grid.
    for (Size size : {Size{64, 64}, Size{75, 41}}) {
        const int w = size.width, h = size.height;
        Image exact(w, h), f(w, h), constraints(w, h);
        auto value = [&](int x, int y, int c) {
            return float(std::sin(M_PI * (3.0 + c) * x / w) * std::cos(2.0 * M_PI * y / h) +
                         0.5 * x / w);
        };
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c) exact.pixel(x, y)[c] = value(x, y, c);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool fixedPixel =
                    x == 0 || y == 0 || x == w - 1 || y == h - 1 || (x % 20 == 10 && y % 20 == 10);
                for (int c = 0; c < 3; ++c) {
                    double lap = 0;
                    for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                        const int qx = std::clamp(x + dx, 0, w - 1),
                                  qy = std::clamp(y + dy, 0, h - 1);
                        lap += double(exact.pixel(qx, qy)[c]) - exact.pixel(x, y)[c];
                    }
                    f.pixel(x, y)[c] = float(lap);
                    constraints.pixel(x, y)[c] = fixedPixel ? exact.pixel(x, y)[c] : 0.f;
                }
                constraints.pixel(x, y)[3] = fixedPixel ? 1.f : 0.f;
            }
        Graph graph;
        const NodeId c = addImage(graph, constraints, "constraints" + size.toString());
        const NodeId rhs = addImage(graph, f, "rhs" + size.toString());
        const NodeId poisson = add(graph, "gratin.filter.poisson", "poisson");
        graph.connect(c, 0, poisson, 0);
        graph.connect(rhs, 0, poisson, 1);
        graph.node(poisson).parameters().setValue("cycles", {1});
        ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(poisson).error();
        const double afterOne = poissonResidual(
            gl::readbackImage(*graph.node(poisson).outputTexture(0)), f, constraints);
        graph.node(poisson).parameters().setValue("cycles", {20});
        graph.evaluate();
        const Image u = gl::readbackImage(*graph.node(poisson).outputTexture(0));
        const double residual = poissonResidual(u, f, constraints);
        double error = 0;
        for (std::size_t i = 0; i < u.pixels.size(); ++i)
            if (i % 4 != 3)
                error = std::max(error, double(std::abs(u.pixels[i] - exact.pixels[i])));
        EXPECT_LT(residual, 1e-5) << size.toString() << " (after one cycle: " << afterOne << ")";
        EXPECT_LT(residual, afterOne / 100) << "the V-cycles converge";
        EXPECT_LT(error, 1e-3) << size.toString();
        for (int y = 0; y < h; y += 7)
            EXPECT_EQ(u.pixel(0, y)[0], exact.pixel(0, y)[0]) << "fixed pixels keep their value";
    }
}

/** Textbook multigrid: each V-cycle cuts the residual at least fivefold, on a border with dots
 *  every 32 pixels (the benchmark problem) and on fixed shapes that do not line up with the coarse
 *  cells (a disc, a thin bar, an odd size), measured from the residuals after 1 and 3 cycles. */
TEST_F(BuiltinNodesTest, PoissonVCyclesCutTheResidualFivefoldWhateverIsFixed) {
    struct Problem {
        const char* name;
        Size size;
        bool (*fixedAt)(int x, int y, int w, int h);
    };
    const Problem problems[] = {
        {"dots",
         {256, 256},
         [](int x, int y, int w, int h) {
             return x == 0 || y == 0 || x == w - 1 || y == h - 1 || (x % 32 == 16 && y % 32 == 16);
         }},
        {"shapes", {203, 150}, [](int x, int y, int w, int h) {
             const bool disc = std::hypot(x - 0.4 * w, y - 0.5 * h) < 0.13 * w;
             const bool bar = x > 0.7 * w && x < 0.72 * w && y > 0.2 * h;
             return x == 0 || y == 0 || x == w - 1 || y == h - 1 || disc || bar;
         }}};
    for (const Problem& problem : problems) {
        const int w = problem.size.width, h = problem.size.height;
        Image f(w, h), constraints(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool fixedPixel = problem.fixedAt(x, y, w, h);
                const float v = float(std::sin(6.0 * x / w) * std::cos(4.0 * y / h));
                for (int c = 0; c < 3; ++c) {
                    constraints.pixel(x, y)[c] = fixedPixel ? v : 0.f;
                    f.pixel(x, y)[c] = fixedPixel ? 0.f : 0.05f;
                }
                constraints.pixel(x, y)[3] = fixedPixel ? 1.f : 0.f;
            }
        Graph graph;
        const NodeId c = addImage(graph, constraints, std::string("constraints-") + problem.name);
        const NodeId rhs = addImage(graph, f, std::string("rhs-") + problem.name);
        const NodeId poisson = add(graph, "gratin.filter.poisson", "poisson");
        graph.connect(c, 0, poisson, 0);
        graph.connect(rhs, 0, poisson, 1);
        auto residualAfter = [&](int cycles) {
            graph.node(poisson).parameters().setValue("cycles", {double(cycles)});
            EXPECT_EQ(graph.evaluate().failed, 0) << graph.node(poisson).error();
            return poissonResidual(gl::readbackImage(*graph.node(poisson).outputTexture(0)), f,
                                   constraints);
        };
        const double one = residualAfter(1), three = residualAfter(3);
        EXPECT_LT(std::sqrt(three / one), 0.2)
            << problem.name << ": residual " << one << " after 1 cycle, " << three << " after 3";
        EXPECT_LT(residualAfter(10), 1e-4) << problem.name;
    }
}

namespace {

std::array<std::pair<double, double>, 3> meanAndDeviation(const Image& image) {
    std::array<std::pair<double, double>, 3> out{};
    const double n = double(image.width) * image.height;
    for (int c = 0; c < 3; ++c) {
        double sum = 0, squares = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const double v = image.pixel(x, y)[c];
                sum += v;
                squares += v * v;
            }
        const double mean = sum / n;
        out[std::size_t(c)] = {mean, std::sqrt(std::max(0.0, squares / n - mean * mean))};
    }
    return out;
}

Image pattern(int w, int h, float offset, float spread) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c)
                image.pixel(x, y)[c] =
                    c == 3 ? 1.f
                           : offset + spread * float(((x * 73 + y * 151 + c * 37) % 97)) / 97.f;
    return image;
}

}  // namespace

TEST_F(BuiltinNodesTest, ColorTransferMatchesThePalettesMeanAndDeviation) {
    const Image image = pattern(37, 23, 0.1f, 0.5f);
    const Image palette = pattern(50, 31, 0.4f, 0.2f);
    Graph graph;
    const NodeId a = addImage(graph, image, "image");
    const NodeId b = addImage(graph, palette, "palette");
    const NodeId transfer = add(graph, "gratin.filter.color-transfer", "transfer");
    graph.connect(a, 0, transfer, 0);
    graph.connect(b, 0, transfer, 1);
    graph.node(transfer).parameters().setValueFromText("space", "rgb");
    ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(transfer).error();
    const auto expected = meanAndDeviation(palette);
    const auto actual = meanAndDeviation(gl::readbackImage(*graph.node(transfer).outputTexture(0)));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(actual[std::size_t(c)].first, expected[std::size_t(c)].first, 1e-4)
            << "mean " << c;
        EXPECT_NEAR(actual[std::size_t(c)].second, expected[std::size_t(c)].second, 1e-4)
            << "deviation " << c;
    }
    graph.node(transfer).parameters().setValue("amount", {0});
    graph.evaluate();
    EXPECT_EQ(gl::readbackImage(*graph.node(transfer).outputTexture(0)).pixels, image.pixels)
        << "amount 0";
}

TEST_F(BuiltinNodesTest, ColorTransferInLabSpaceOfAnImageOntoItselfChangesNothing) {
    const Image image = pattern(29, 19, 0.2f, 0.6f);
    Graph graph;
    const NodeId a = addImage(graph, image, "image");
    const NodeId transfer = add(graph, "gratin.filter.color-transfer", "transfer");
    graph.connect(a, 0, transfer, 0);
    graph.connect(a, 0, transfer, 1);
    ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(transfer).error();
    const Image out = gl::readbackImage(*graph.node(transfer).outputTexture(0));
    double worst = 0;
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
        worst = std::max(worst, double(std::abs(out.pixels[i] - image.pixels[i])));
    EXPECT_LT(worst, 1e-4) << "l-alpha-beta there and back";
}

TEST_F(BuiltinNodesTest, SaverWritesEveryFrameEvenOfAStillImage) {
    Graph graph;
    graph.setBaseDirectory(m_dir.string());
    const NodeId source = addImage(graph, Image(2, 2), "still");
    const NodeId saver = add(graph, nodes::ImageSaverNode::kTypeId, "save");
    dynamic_cast<nodes::ImageSaverNode&>(graph.node(saver)).setFile("still-#.png");
    graph.connect(source, 0, saver, 0);
    for (int frame = 0; frame < 3; ++frame) {
        graph.setFrame(frame);
        ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(saver).error();
    }
    for (int frame = 0; frame < 3; ++frame)
        EXPECT_TRUE(fs::exists(m_dir / ("still-" + std::to_string(frame) + ".png"))) << frame;
}

TEST_F(BuiltinNodesTest, FftOfOnePixelIsThePixel) {
    Image image(1, 1);
    image.pixels = {0.25f, -0.5f, 1.f, 2.f};
    Graph graph;
    const NodeId source = addImage(graph, image, "one");
    const NodeId fft = add(graph, "gratin.filter.fft", "fft");
    graph.connect(source, 0, fft, 0);
    ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(fft).error();
    EXPECT_EQ(gl::readbackImage(*graph.node(fft).outputTexture(0)).pixels, image.pixels);
}

/** A saver's image records how to make it again: its pipeline (the top graph's, from inside a
 *  group), the node feeding it by path, the frame, and the saver itself. */
TEST_F(BuiltinNodesTest, ASaverInsideAGroupRecordsThePipelineAndTheNodeFeedingIt) {
    Graph graph;
    const auto [source, saver, image] = addSavedRamp(graph, "grouped-##.png");
    groupNodes(graph, {source, saver}, "figure");
    graph.setFrame(4);
    ASSERT_EQ(graph.evaluate().failed, 0);
    const auto recorded =
        nodes::Provenance::fromText(readImageText((m_dir / "grouped-04.png").string()));
    ASSERT_TRUE(recorded);
    EXPECT_EQ(recorded->node, "figure/src");
    EXPECT_EQ(recorded->port, findNodeByPath(graph, "figure/src")->outputNames()[0]);
    EXPECT_EQ(recorded->writtenBy, "figure/save");
    EXPECT_EQ(recorded->frame, 4);
    EXPECT_EQ(recorded->pipeline, serializePipeline(graph));
    EXPECT_EQ(recorded->pipelineFile, "") << "a graph built in code has no file";
    EXPECT_NE(recorded->renderer.find("OpenGL"), std::string::npos);
}
