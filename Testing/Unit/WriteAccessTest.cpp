#include <gtest/gtest.h>

#include <filesystem>

#include "BuiltinRegistry.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/engine/io/WriteAccess.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

const char* kPipeline = R"(<gratin format="1" width="8" height="8">
  <node type="gratin.image.save" version="1" name="save" x="0" y="0" />
</gratin>
)";

/** The refusal's message, or "" when @p path may be written. */
std::string refusal(const Node& node, const std::string& path) {
    try {
        checkWriteAllowed(node, path);
        return "";
    } catch (const Error& e) {
        EXPECT_EQ(e.context().node, "save");
        return e.message();
    }
}

}  // namespace

TEST(WriteAccess, APipelineFromAFileWritesInsideItsFolderAndTheAllowedOnes) {
    const fs::path root = fs::path(::testing::TempDir()) / "write-access";
    fs::remove_all(root);
    fs::create_directories(root / "work" / "sub");
    fs::create_directories(root / "outside");
    fs::create_directory_symlink(root / "outside", root / "work" / "link");
    const auto graph = parsePipeline(kPipeline, gratin::testing::builtinRegistry(),
                                     (root / "work" / "p.gratin").string());
    const Node& saver = *graph->findNode("save");
    const std::string work = (root / "work").string();

    EXPECT_EQ(refusal(saver, work + "/a.png"), "");
    EXPECT_EQ(refusal(saver, work + "/sub/b.png"), "");
    EXPECT_EQ(refusal(saver, work + "/new/folder/c.png"), "");  // need not exist yet
    EXPECT_EQ(refusal(saver, work + "/sub/../d.png"), "");
    EXPECT_NE(refusal(saver, work + "/../e.png").find("refusing to write " + work + "/../e.png"),
              std::string::npos);
    EXPECT_NE(refusal(saver, "/etc/f.png").find("a pipeline writes only inside"),
              std::string::npos);
    const std::string linked = refusal(saver, work + "/link/g.png");
    EXPECT_NE(linked.find("which is " + (root / "outside" / "g.png").string() +
                          " once links are followed"),
              std::string::npos)
        << linked;
    // A folder whose name starts like the allowed one is not inside it.
    fs::create_directories(root / "work2");
    EXPECT_NE(refusal(saver, (root / "work2" / "h.png").string()), "");

    allowWritesInside((root / "outside").string());
    EXPECT_EQ(refusal(saver, work + "/link/g.png"), "");
    EXPECT_EQ(refusal(saver, (root / "outside" / "i.png").string()), "");
    EXPECT_NE(refusal(saver, "/etc/f.png"), "");
}

TEST(WriteAccess, AGraphBuiltInCodeWritesAnywhere) {
    const auto graph = parsePipeline(kPipeline, gratin::testing::builtinRegistry());
    EXPECT_EQ(refusal(*graph->findNode("save"), "/tmp/anywhere.png"), "");
}
