#include "RenderOptions.h"

#include <charconv>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin render PIPELINE [options]\n"
    "       gratin render IMAGE [options]\n"
    "\n"
    "Evaluates PIPELINE headless (EGL, no display needed) and writes one node's outputs. Every\n"
    "PNG and EXR written carries its provenance: the pipeline, the --set values, the frame, the\n"
    "node, Gratin's version, the renderer, and each input file with its SHA-256. Given such an\n"
    "IMAGE instead, renders it again (same node, port, frame and size unless told otherwise;\n"
    "default output IMAGE's name with -rerender) and names each input that moved or changed.\n"
    "\n"
    "options:\n"
    "  --node NAME          node to write (default: the pipeline's only node without outgoing\n"
    "                       connection)\n"
    "  --output FILE        .exr (32-bit float, every output of the node as a layer), .png\n"
    "                       (8-bit sRGB, one output) or .tif (GeoTIFF, one output); EXR and\n"
    "                       GeoTIFF keep a terrain's georeferencing; default: PIPELINE's name\n"
    "                       with .png\n"
    "  --tiff SAMPLES       GeoTIFF samples: float32, data, one band (R; nodata -9999 where\n"
    "                       A = 0; the default); uint8, colour, RGBA sRGB; uint8-gray, one byte\n"
    "                       band (R, sRGB; nodata 0), as gdaldem hillshade writes\n"
    "  --port NAME          output written to a PNG, GeoTIFF or video (default: the node's first\n"
    "                       output)\n"
    "  --size WxH           default output size of nodes without input (e.g. 1920x1080)\n"
    "  --frame N            render frame N (default: the frame saved in the pipeline)\n"
    "  --frames A-B         render frames A to B: an image sequence (a run of '#' in FILE is\n"
    "                       the frame number, else '-NNNN' goes before the extension), or a\n"
    "                       video when FILE ends in .mp4, .mkv, .webm, .mov or .gif (needs "
    "ffmpeg)\n"
    "  --fps F              frame rate (default: the pipeline's); time = frame / F seconds\n"
    "  --set NODE.PARAM=VALUE\n"
    "                       set a parameter before rendering (repeatable); VALUE as in the\n"
    "                       pipeline file, components separated by spaces: --set 'tint.c=1 0 0 "
    "1';\n"
    "                       a node inside a group is GROUP/NODE: --set 'blur/x.radius=3'\n"
    "  --set NODE:SETTING=VALUE\n"
    "                       change a setting (see gratin info): --set statue:mesh=other.ply;\n"
    "                       a relative file is relative to the current directory\n"
    "  --vary NODE.PARAM=A,B,C\n"
    "                       render every combination of the values of each --vary (also\n"
    "                       NODE:SETTING; START:STOP:COUNT for COUNT evenly spaced numbers, as\n"
    "                       0:1:5); each image's name carries its values: out-freq-2-gain-0.5.png\n"
    "  --sheet SHEET.png    also lay the sweep out in a labelled grid: the first --vary along\n"
    "                       the rows, the others down the columns (one sheet per frame)\n"
    "  --resume             skip images that already exist (they are written atomically, so an\n"
    "                       existing one is complete)\n"
    "  --timeout SECONDS    end the render when it runs longer, naming the node that was\n"
    "                       running (a shader that never ends); exit status 2. Each node's GPU\n"
    "                       work is then waited for at its end\n"
    "  --memory-budget SIZE the most texture memory the render may hold (512M, 2G...): a node\n"
    "                       whose outputs would pass it fails, naming the bytes asked for;\n"
    "                       default: half the machine's memory on a software renderer, the\n"
    "                       GPU's memory where the driver tells it\n"
    "  --keep-intermediates keep every node's outputs until the end; by default a node's\n"
    "                       outputs are released once the nodes reading them have run, so\n"
    "                       texture memory grows with the graph's width, not its length\n"
    "  --stats              print each node's GPU and CPU time and outputs' texture memory,\n"
    "                       and the most texture memory held at once\n"
    "  --allow-write DIR    let the pipeline's saver nodes write inside DIR too (repeatable);\n"
    "                       they write only inside the pipeline's folder and --output's\n"
    "                       otherwise, '..' and symbolic links resolved\n"
    "  --allow-writes       let the pipeline an IMAGE carries write files (a saver node);\n"
    "                       refused otherwise, since an image may come from anyone\n"
    "  --shard K/N          render only the images of index K modulo N (0 <= K < N; frames, then\n"
    "                       variants), for a job array; Slurm's SLURM_ARRAY_TASK_ID and\n"
    "                       SLURM_ARRAY_TASK_COUNT give it when set. Under mpirun the ranks\n"
    "                       share the images so, each on its own GPU (GRATIN_EGL_DEVICE=N\n"
    "                       chooses one), and rank 0 reports progress and writes the sheets\n"
    "  --help               this text\n"
    "\n"
    "A frame or variant that fails does not stop the others: they are listed at the end, and\n"
    "the exit status is 2.\n";

}  // namespace

const CommandSpec& renderCommandSpec() {
    static const CommandSpec spec{
        "render",
        kHelp,
        {"--node", "--output", "--port", "--size", "--set", "--frame", "--frames", "--fps",
         "--tiff", "--vary", "--sheet", "--shard", "--timeout", "--allow-write", "--memory-budget"},
        {"--resume", "--allow-writes", "--keep-intermediates", "--stats"},
        1,
        "one PIPELINE file"};
    return spec;
}

int parseInteger(const std::string& option, const std::string& text) {
    int value = 0;
    auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty())
        throw Error(option + " expects an integer, got '" + text + "'");
    return value;
}

FrameRange parseFrames(const std::string& text) {
    const auto dash = text.find('-', 1);
    if (dash == std::string::npos) {
        const int frame = parseInteger("--frames", text);
        return {frame, frame};
    }
    const FrameRange range{parseInteger("--frames", text.substr(0, dash)),
                           parseInteger("--frames", text.substr(dash + 1))};
    if (range.last < range.first)
        throw Error("--frames " + text + ": the last frame is before the first");
    return range;
}

double parseSeconds(const std::string& option, const std::string& text) {
    double seconds = 0.0;
    if (!parseDouble(text.c_str(), seconds) || !(seconds > 0))
        throw Error(option + " expects a number of seconds above 0, got '" + text + "'");
    return seconds;
}

}  // namespace gratin::cli
