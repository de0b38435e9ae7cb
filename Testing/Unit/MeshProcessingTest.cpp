// Geometry processing through OpenMesh: curvature against exact and VTK references, decimation.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCurvatures.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <numbers>
#include <tuple>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/readers/MeshCurvature.h"
#include "gratin/readers/MeshDecimation.h"
#include "gratin/readers/MeshReader.h"
#include "gratin/readers/MeshSmoothing.h"
#include "gratin/readers/MeshSubdivision.h"

using namespace gratin;

namespace {

/** An icosahedron subdivided @p levels times onto the sphere of radius @p r (10242 vertices at
 *  5 levels), triangles facing outwards. */
MeshData icosphere(int levels, float r) {
    const float t = (1.f + std::sqrt(5.f)) / 2.f;
    MeshData m;
    m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    m.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                 6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middles;
        auto middle = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            if (auto it = middles.find(key); it != middles.end()) return it->second;
            m.positions.push_back((m.positions[a] + m.positions[b]) * 0.5f);
            return middles[key] = std::uint32_t(m.positions.size() - 1);
        };
        std::vector<std::uint32_t> finer;
        for (std::size_t i = 0; i < m.indices.size(); i += 3) {
            const std::uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
            const std::uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        m.indices = std::move(finer);
    }
    for (glm::vec3& p : m.positions) p = glm::normalize(p) * r;
    return m;
}

/** An open cylinder of radius @p r around the z axis, 64 vertices around and 41 rings along its
 *  length 8 r,
 *  triangles facing outwards. */
MeshData cylinder(float r) {
    const int around = 64, along = 40;
    MeshData m;
    for (int j = 0; j <= along; ++j)
        for (int i = 0; i < around; ++i) {
            const float a = 2.f * float(std::numbers::pi) * float(i) / float(around);
            m.positions.push_back({r * std::cos(a), r * std::sin(a), 8.f * r * float(j) / along});
        }
    auto at = [&](int i, int j) { return std::uint32_t(j * around + i % around); };
    for (int j = 0; j < along; ++j)
        for (int i = 0; i < around; ++i)
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                               at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

glm::vec3 vec3At(const VertexAttribute& a, std::size_t i) {
    return {a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]};
}

const VertexAttribute& named(const MeshData& mesh, const std::string& name) {
    for (const VertexAttribute& a : mesh.attributes)
        if (a.name == name) return a;
    throw Error("no attribute " + name);
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

}  // namespace

TEST(MeshCurvature, ASphereOfRadiusRHasMeanCurvatureOneOverRWithinOnePercent) {
    const float r = 2.f;
    MeshData sphere = icosphere(5, r);
    ASSERT_EQ(sphere.positions.size(), 10242u);
    readers::addCurvature(sphere);
    const auto& h = named(sphere, "meanCurvature").values;
    const auto& k = named(sphere, "gaussianCurvature").values;
    const auto& k1 = named(sphere, "k1").values;
    const auto& k2 = named(sphere, "k2").values;
    double worstH = 0, worstK = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        worstH = std::max(worstH, std::abs(h[i] * r - 1.0));
        worstK = std::max(worstK, std::abs(k[i] * r * r - 1.0));
        EXPECT_GE(k1[i], k2[i]);
    }
    EXPECT_LT(worstH, 0.01) << "every vertex, not only on average";
    EXPECT_LT(worstK, 0.01);
    // Turned inside out (triangles facing inwards), the mean curvature changes sign.
    MeshData inside = icosphere(3, r);
    for (std::size_t i = 0; i < inside.indices.size(); i += 3)
        std::swap(inside.indices[i + 1], inside.indices[i + 2]);
    readers::addCurvature(inside);
    EXPECT_LT(named(inside, "meanCurvature").values[0], 0.f);
}

TEST(MeshCurvature, ACylindersPrincipalDirectionsGoAroundItAndAlongIt) {
    // Upright, and turned so that no tangent frame lines up with its axis (the fit's mixed
    // term then matters).
    const float r = 1.5f;
    const glm::mat3 turns[] = {
        glm::mat3(1.f),
        glm::mat3(glm::rotate(glm::mat4(1.f), 0.7f, glm::normalize(glm::vec3(1.f, 2.f, 0.5f))))};
    for (const glm::mat3& turn : turns) {
        MeshData tube = cylinder(r);
        for (glm::vec3& p : tube.positions) p = turn * p;
        readers::addCurvature(tube);
        const auto& k1 = named(tube, "k1").values;
        const auto& k2 = named(tube, "k2").values;
        const VertexAttribute& d1 = named(tube, "k1Direction");
        const VertexAttribute& d2 = named(tube, "k2Direction");
        ASSERT_EQ(d1.components, 3);
        const glm::vec3 axis = turn * glm::vec3(0.f, 0.f, 1.f);
        std::size_t interior = 0;
        for (std::size_t i = 0; i < tube.positions.size(); ++i) {
            if (k1[i] == 0.f) continue;  // the two boundary rings
            ++interior;
            const glm::vec3 local = glm::transpose(turn) * tube.positions[i];
            const glm::vec3 around = turn * glm::normalize(glm::vec3(-local.y, local.x, 0.f));
            EXPECT_NEAR(k1[i] * r, 1.f, 0.01f) << "vertex " << i;
            EXPECT_NEAR(k2[i] * r, 0.f, 0.01f) << "vertex " << i;
            EXPECT_GT(std::abs(glm::dot(vec3At(d1, i), around)), 0.999f) << "vertex " << i;
            EXPECT_GT(std::abs(glm::dot(vec3At(d2, i), axis)), 0.999f) << "vertex " << i;
            EXPECT_NEAR(glm::length(vec3At(d1, i)), 1.f, 1e-4f);
        }
        EXPECT_EQ(interior, std::size_t(64 * 39)) << "41 rings of 64, less the two boundaries";
    }
}

TEST(MeshSmoothing, EachScaleTakesABumpySpheresNormalsCloserToTheSpheres) {
    // A sphere whose radius wobbles over about seven edges: the finer scales keep some of the
    // wobble, the coarser ones come ever closer to the radial normals of the smooth sphere, down
    // to about 0.3 degrees, the bias of uniform weights on the icosphere's uneven one-rings.
    MeshData bumpy = icosphere(4, 1.f);
    for (glm::vec3& p : bumpy.positions)
        p *= 1.f + 0.02f * std::sin(15.f * p.x) * std::sin(15.f * p.y) * std::sin(15.f * p.z);
    computeNormals(bumpy);
    readers::addSmoothedNormals(bumpy, readers::kMaxNormalScales);
    auto meanAngleToRadial = [&](auto normalAt) {
        double sum = 0.0;
        for (std::size_t i = 0; i < bumpy.positions.size(); ++i)
            sum += std::acos(std::clamp(
                double(glm::dot(normalAt(i), glm::normalize(bumpy.positions[i]))), -1.0, 1.0));
        return sum / double(bumpy.positions.size());
    };
    const double unsmoothed = meanAngleToRadial([&](std::size_t i) { return bumpy.normals[i]; });
    double previous = unsmoothed;
    for (int scale = 1; scale <= readers::kMaxNormalScales; ++scale) {
        const VertexAttribute& smoothed = named(bumpy, "normal" + std::to_string(scale));
        ASSERT_EQ(smoothed.components, 3);
        const double angle = meanAngleToRadial([&](std::size_t i) { return vec3At(smoothed, i); });
        std::printf("scale %d: mean angle to the radial normal %.5f (unsmoothed %.5f)\n", scale,
                    angle, unsmoothed);
        EXPECT_LT(angle, previous) << "scale " << scale;
        previous = angle;
    }
    EXPECT_LT(previous, 0.1 * unsmoothed);
    EXPECT_LT(previous, 0.006) << "the coarsest scale is the sphere's, within a third of a degree";
    EXPECT_THROW(readers::addSmoothedNormals(bumpy, readers::kMaxNormalScales + 1), Error);
}

/** Poly data handed over by a script is checked as a file's is: a cell naming a point that is
 *  not there is an error, not a read past the points. */
TEST(MeshFromPolyData, ACellNamingAMissingPointIsAnError) {
    vtkNew<vtkPoints> points;
    for (int i = 0; i < 3; ++i) points->InsertNextPoint(i, i % 2, 0);
    vtkNew<vtkCellArray> cells;
    const vtkIdType ids[4] = {0, 1, 2, 7};
    cells->InsertNextCell(4, ids);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetPolys(cells);
    try {
        readers::meshFromPolyData(poly);
        ADD_FAILURE() << "a quad naming point 7 of 3 was converted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "face 1 refers to vertex 7, but the mesh has 3 vertices");
    }
}

/** Against vtkCurvatures on a real scan: the same quantities by other discretizations. */
TEST(MeshCurvature, AgreesWithVtkCurvaturesOnTheScannedStatue) {
    MeshData angel = readers::readMesh(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    readers::addCurvature(angel);
    vtkNew<vtkPoints> points;
    for (const glm::vec3& p : angel.positions) points->InsertNextPoint(p.x, p.y, p.z);
    vtkNew<vtkCellArray> cells;
    for (std::size_t t = 0; t < angel.indices.size(); t += 3) {
        const vtkIdType ids[3] = {angel.indices[t], angel.indices[t + 1], angel.indices[t + 2]};
        cells->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetPolys(cells);
    for (const char* kind : {"meanCurvature", "gaussianCurvature"}) {
        vtkNew<vtkCurvatures> curvatures;
        curvatures->SetInputData(poly);
        if (std::string(kind) == "meanCurvature")
            curvatures->SetCurvatureTypeToMean();
        else
            curvatures->SetCurvatureTypeToGaussian();
        curvatures->Update();
        vtkDataArray* theirs = curvatures->GetOutput()->GetPointData()->GetScalars();
        const auto& ours = named(angel, kind).values;
        // Pearson correlation over the interior vertices, and the median relative difference.
        double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
        std::vector<double> relative;
        std::size_t count = 0;
        for (vtkIdType i = 0; i < theirs->GetNumberOfTuples(); ++i) {
            const double a = ours[std::size_t(i)], b = theirs->GetTuple1(i);
            if (a == 0.0) continue;  // a boundary vertex
            sa += a;
            sb += b;
            saa += a * a;
            sbb += b * b;
            sab += a * b;
            relative.push_back(std::abs(a - b) / std::max(std::abs(b), 1e-12));
            ++count;
        }
        const double n = double(count);
        const double correlation =
            (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
        std::printf(
            "%s: correlation with vtkCurvatures %.4f, median relative difference %.4f "
            "over %zu vertices\n",
            kind, correlation, median(relative), count);
        EXPECT_GT(correlation, 0.9) << kind;
    }
}

TEST(MeshSubdivision, EachLoopStepQuadruplesTheTrianglesAndKeepsTheShape) {
    const MeshData coarse = icosphere(1, 1.f);  // 80 triangles on the unit sphere
    const MeshData fine = readers::subdivide(coarse, 3);
    EXPECT_EQ(fine.indices.size() / 3, 80u * 64u);
    EXPECT_EQ(fine.normals.size(), fine.positions.size());
    EXPECT_NO_THROW(checkMesh(fine));
    // Loop's limit surface lies inside the control mesh's vertices, near them: a sphere stays one.
    for (const glm::vec3& p : fine.positions) {
        EXPECT_LT(glm::length(p), 1.f + 1e-5f);
        EXPECT_GT(glm::length(p), 0.85f);
    }
    EXPECT_EQ(readers::subdivide(coarse, 0).indices, coarse.indices);
    EXPECT_THROW(readers::subdivide(coarse, 7), Error);
}

TEST(MeshSubdivision, AFanOfSixtyFourAndAnUnusedVertexStayFinite) {
    // A closed cone of 64 sides: its apex and the base's centre have valence 64, more than the
    // weights OpenMesh tabulates by default; one vertex no triangle uses.
    MeshData cone;
    const int sides = 64;
    for (int i = 0; i < sides; ++i) {
        const float a = 2.f * float(std::numbers::pi) * float(i) / float(sides);
        cone.positions.push_back({std::cos(a), std::sin(a), 0.f});
    }
    cone.positions.push_back({0.f, 0.f, 1.f});  // apex
    cone.positions.push_back({0.f, 0.f, 0.f});  // base centre
    cone.positions.push_back({9.f, 9.f, 9.f});  // unused
    const auto apex = std::uint32_t(sides), centre = std::uint32_t(sides + 1);
    for (int i = 0; i < sides; ++i) {
        const auto a = std::uint32_t(i), b = std::uint32_t((i + 1) % sides);
        cone.indices.insert(cone.indices.end(), {a, b, apex, b, a, centre});
    }
    const MeshData fine = readers::subdivide(cone, 2);
    EXPECT_EQ(fine.indices.size() / 3, std::size_t(2 * sides * 16));
    // Each step adds a vertex per edge: 66 + 192, then 258 + 768; the unused vertex is dropped.
    EXPECT_EQ(fine.positions.size(), 1026u);
    for (const glm::vec3& p : fine.positions)
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    // The old vertices keep their numbers: Loop's rule pulls the apex down towards its ring, on
    // the axis, but not to the base.
    const glm::vec3 top = fine.positions[apex];
    EXPECT_NEAR(top.x, 0.f, 1e-5f);
    EXPECT_NEAR(top.y, 0.f, 1e-5f);
    EXPECT_GT(top.z, 0.5f);
    EXPECT_LT(top.z, 1.f);
}

TEST(MeshDecimation, TheStatueDecimatedKeepsItsShapeAndItsVerticesData) {
    const MeshData angel =
        readers::readMesh(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    const MeshData small = readers::decimate(angel, 5000);
    EXPECT_LE(small.indices.size() / 3, 5000u);
    EXPECT_GE(small.indices.size() / 3, 4800u);
    EXPECT_NO_THROW(checkMesh(small));
    // The same shape: the bounds within 1 % of the diagonal.
    const auto [lo, hi] = bounds(angel);
    const auto [slo, shi] = bounds(small);
    const float diagonal = glm::length(hi - lo);
    EXPECT_LT(glm::length(slo - lo), 0.01f * diagonal);
    EXPECT_LT(glm::length(shi - hi), 0.01f * diagonal);
    // A target above the count changes nothing.
    EXPECT_EQ(readers::decimate(angel, 1000000).indices, angel.indices);
}

TEST(MeshDecimation, EveryVertexLeftKeepsItsAttributeValues) {
    // The committed molecular surface: the charge of each vertex left is its charge in the
    // file, found by its position.
    const MeshData surface =
        readers::readMesh(std::string(GRATIN_TEST_DATA_DIR) + "/masif_2V9T_B.ply");
    const MeshData small = readers::decimate(surface, 2000);
    EXPECT_LE(small.indices.size() / 3, 2000u);
    std::map<std::tuple<float, float, float>, float> chargeAt;
    const auto& charges = named(surface, "charge").values;
    for (std::size_t i = 0; i < surface.positions.size(); ++i)
        chargeAt[{surface.positions[i].x, surface.positions[i].y, surface.positions[i].z}] =
            charges[i];
    const auto& kept = named(small, "charge").values;
    ASSERT_EQ(kept.size(), small.positions.size());
    for (std::size_t i = 0; i < small.positions.size(); ++i) {
        const glm::vec3 p = small.positions[i];
        ASSERT_TRUE(chargeAt.count({p.x, p.y, p.z}))
            << "vertex " << i << " is not one of the file's";
        EXPECT_EQ(kept[i], (chargeAt[{p.x, p.y, p.z}]));
    }
}
