#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "CommandLine.h"
#include "ContactSheet.h"
#include "Distribution.h"
#include "FrameOutput.h"
#include "RenderOptions.h"
#include "Sweep.h"
#include "Watchdog.h"
#include "gratin/engine/core/Assignment.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/gl/HeadlessContext.h"
#include "gratin/engine/gl/NodeTimer.h"
#include "gratin/engine/gl/TextureMemory.h"
#include "gratin/engine/io/FileSettings.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/engine/io/WriteAccess.h"
#include "gratin/nodes/ImageSaverNode.h"
#include "gratin/nodes/OutputFile.h"
#include "gratin/nodes/Provenance.h"

namespace gratin::cli {
namespace {

/** NODE.PARAM=VALUE sets a parameter, NODE:SETTING=VALUE a setting. */
void applyAssignment(Graph& graph, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
        throw Error("--set expects NODE.PARAM=VALUE or NODE:SETTING=VALUE, got '" + assignment +
                    "'");
    const std::string target = assignment.substr(0, eq);
    try {
        if (assign(graph, target, assignment.substr(eq + 1)))
            std::cerr << "gratin render: note: --set " << target << " replaces its keyframes\n";
    } catch (const Error& e) {
        // What the node refused names the node; what names no node names the option.
        if (!e.context().node.empty()) throw;
        throw Error("--set " + assignment + ": " + e.message());
    }
}

Node& chooseNode(Graph& graph, const std::optional<std::string>& requested) {
    if (requested) {
        if (Node* node = findNodeByPath(graph, *requested)) return *node;
        throw Error("--node: no node named '" + *requested + "'");
    }
    return graph.node(graph.onlySink("choose one with --node"));
}

/** Writes one output of @p node (PNG, GeoTIFF, and EXR when @p onePort), or every output as EXR
 *  layers. */
void writeNodeImage(const Node& node, const std::string& path, int port,
                    readers::TiffSamples samples, const ImageText& provenance, bool onePort) {
    std::vector<ImageLayer> layers;
    if (lowercaseExtension(path) == ".exr" && !onePort) {
        for (int p = 0; p < node.outputCount(); ++p)
            layers.push_back({node.outputCount() == 1 ? "" : node.outputNames()[std::size_t(p)],
                              gl::readbackImage(*node.outputTexture(p))});
    } else {
        layers.push_back({"", gl::readbackImage(*node.outputTexture(port))});
    }
    nodes::writeOutputFile(path, layers, node.outputMetadata(port), samples, provenance);
}

/** --stats: each node's last run (GPU and CPU time, its outputs' texture memory), and the
 *  render's peak texture memory. */
void printStats(Graph& graph, gl::NodeTimer& timer, bool transient) {
    glFinish();
    timer.collect();
    std::cerr << "node                             GPU ms    CPU ms   outputs\n";
    std::size_t outputs = 0;
    for (NodeId id : graph.topologicalOrder()) {
        const auto timing = timer.timing(id);
        if (!timing) continue;
        outputs += timing->outputBytes;
        char line[160];
        std::snprintf(line, sizeof line, "%-30.30s %8.2f  %8.2f   %s\n",
                      graph.node(id).name().c_str(), timing->gpuMilliseconds,
                      timing->cpuMilliseconds, formatBytes(timing->outputBytes).c_str());
        std::cerr << line;
    }
    std::cerr << "textures: peak " << formatBytes(gl::peakTextureBytes()) << " held at once, "
              << formatBytes(outputs) << " of outputs in all, "
              << formatBytes(gl::liveTextureBytes()) << " held at the end"
              << (transient ? " (intermediates released once read; --keep-intermediates keeps "
                              "them)"
                            : "")
              << '\n';
}

/** The provenance an image carries; an error naming the image when it has none. */
nodes::Provenance provenanceOf(const std::string& image) {
    auto provenance = nodes::Provenance::fromText(readImageText(image));
    if (!provenance)
        throw Error(image +
                    " carries no pipeline (only images written by gratin render or a saver node "
                    "do)");
    if (!provenance->sweep.empty()) {
        std::string again = " --node " + provenance->node + " --size " + provenance->size +
                            " --frame " + std::to_string(provenance->frame);
        for (const std::string& set : provenance->assignments) again += " --set '" + set + "'";
        for (const std::string& vary : provenance->sweep) again += " --vary '" + vary + "'";
        throw Error(image + " is a contact sheet: run its sweep again with gratin render " +
                    provenance->pipelineFile + again +
                    " --sheet SHEET.png (or render one of its images)");
    }
    return *provenance;
}

/** Takes the saver node at @p path out of @p graph, its readers fed by what fed it: an image a
 *  saver wrote is made again without being written again. */
void removeSaver(Graph& graph, const std::string& path) {
    Node* saver = findNodeByPath(graph, path);
    if (!saver || !saver->graph() || saver->typeInfo().id != nodes::ImageSaverNode::kTypeId)
        throw Error("the image names a saver node '" + path + "' that its pipeline does not have");
    Graph& inner = *saver->graph();
    const NodeId id = saver->id();
    const std::optional<Endpoint> source = inner.source(id, 0);
    const std::vector<Endpoint> readers = inner.targets(id, 0);
    inner.removeNode(id);
    if (source)
        for (const Endpoint& reader : readers) inner.connect(*source, reader);
}

/** Whether the existing image @p path is the one about to be rendered, by its provenance. */
bool sameImage(const std::string& path, const nodes::Provenance& render,
               const std::vector<std::string>& assignments, int frame) {
    try {
        const auto recorded = nodes::Provenance::fromText(readImageText(path));
        return recorded && recorded->pipelineFile == render.pipelineFile &&
               recorded->assignments == assignments && recorded->node == render.node &&
               recorded->port == render.port && recorded->size == render.size &&
               recorded->frame == frame;
    } catch (const Error&) {
        return false;  // unreadable, or a format without provenance: rendered again
    }
}

}  // namespace

int runRender(const std::vector<std::string>& rawArgs) {
    return runCommand(renderCommandSpec(), rawArgs, [](const Arguments& args) {
        if (args.has("--frame") && args.has("--frames"))
            throw Error("use --frame or --frames, not both");
        const std::string pipelinePath = args.positionals().front();
        // An image written by gratin render stands for its pipeline and how it was rendered.
        const std::optional<nodes::Provenance> from =
            nodes::holdsProvenance(pipelinePath) ? std::optional(provenanceOf(pipelinePath))
                                                 : std::nullopt;
        const bool sequence = args.has("--frames");
        const std::string stem = std::filesystem::path(pipelinePath).stem().string();
        const std::string defaultOutput =
            from ? stem + "-rerender" + (sequence ? "-####" : "") + lowercaseExtension(pipelinePath)
                 : stem + (sequence ? "-####.png" : ".png");
        const std::string output = args.value("--output").value_or(defaultOutput);
        namespace fs = std::filesystem;
        if (from && fs::absolute(output).lexically_normal() ==
                        fs::absolute(pipelinePath).lexically_normal())
            throw Error("--output " + output + " would overwrite the image it renders again");
        // Saver nodes write beside the pipeline, beside the output, and where the user allows.
        allowWritesInside(fs::absolute(output).parent_path().string());
        for (const std::string& folder : args.values("--allow-write")) {
            if (!fs::is_directory(folder))
                throw Error("--allow-write " + folder + ": no such folder");
            allowWritesInside(folder);
        }
        const bool video = isVideoPath(output);
        const std::string ext = lowercaseExtension(output);
        const bool tiff = ext == ".tif" || ext == ".tiff";
        const auto& writable = nodes::outputFileExtensions();
        if (!video && std::find(writable.begin(), writable.end(), ext.substr(1)) == writable.end())
            throw Error("--output must end in ." + join(writable, ", .") +
                        " (or a video extension with --frames), got '" + output + "'");
        auto samples = readers::TiffSamples::Float32;
        if (auto text = args.value("--tiff")) {
            const auto parsed = readers::kTiffSampleNames.parse(*text);
            if (!parsed)
                throw Error("--tiff expects " + readers::kTiffSampleNames.list() + ", got '" +
                            *text + "'");
            if (!tiff) throw Error("--tiff applies to a .tif output only");
            samples = *parsed;
        }

        // Which images are this process's (mpirun, a job array), and its GPU.
        const Distribution distribution(args.value("--shard"));
        try {
            if (distribution.distributed() && video)
                throw Error(
                    "a video is encoded by one process: to split the work, render images "
                    "(--output out-####.png) and encode them after");
            if (distribution.distributed() && !distribution.usesMpi() && args.has("--sheet"))
                throw Error(
                    "--sheet with a shard: once every shard is done, make the sheet with the "
                    "same command, --resume and no shard (it renders nothing that exists)");
            // The context first: it must outlive every GL object of the graph.
            gl::HeadlessContext::Options contextOptions;
            contextOptions.gpu = distribution.localRank();
            auto context = gl::HeadlessContext::create(contextOptions);
            if (auto text = args.value("--memory-budget")) {
                const auto bytes = gl::parseByteSize(*text);
                if (!bytes)
                    throw Error("--memory-budget expects a size such as 512M or 2G, got '" + *text +
                                "'");
                gl::setTextureBudget(bytes);
            }
            const auto registry = loadNodeTypes();
            // Relative paths are the pipeline file's: the one the image was rendered from.
            const std::string pipelineFile =
                from ? (from->pipelineFile.empty() ? pipelinePath : from->pipelineFile)
                     : fs::absolute(pipelinePath).lexically_normal().string();
            std::unique_ptr<Graph> graph =
                from ? parsePipeline(from->pipeline, *registry, pipelineFile)
                     : loadPipeline(pipelinePath, *registry);
            if (from && !from->writtenBy.empty()) removeSaver(*graph, from->writtenBy);
            if (from) {
                // An image may come from anyone: its pipeline writes no file unless allowed,
                // and never into the folder the image names as its pipeline's.
                trustPipelineFolders(false);
                std::string writes;
                forEachFileSetting(*graph, [&](const std::string& path, Node&, const Setting& s) {
                    if (s.fileMode() == FileMode::Write)
                        writes += (writes.empty() ? "" : ", ") +
                                  ("node '" + path + "' " + s.name() + " " + s.text());
                });
                if (!writes.empty() && !args.has("--allow-writes"))
                    throw Error("the pipeline " + pipelinePath + " writes files (" + writes +
                                "): render it with --allow-writes if you trust it");
                for (const std::string& change : nodes::changedInputs(from->inputs, *graph))
                    std::cerr << "gratin render: " << pipelinePath << ": input " << change << '\n';
            }
            std::optional<std::string> sizeText = args.value("--size");
            if (!sizeText && from && !from->size.empty()) sizeText = from->size;
            if (sizeText) {
                const auto size = parseSize(*sizeText);
                if (!size)
                    throw Error("--size expects WxH, each between 1 and " +
                                std::to_string(kMaxTextureSize) + ", got '" + *sizeText + "'");
                graph->setDefaultOutputSize(*size);
            }
            if (auto fpsText = args.value("--fps")) {
                Timeline timeline = graph->timeline();
                timeline.fps = std::strtod(fpsText->c_str(), nullptr);
                if (!(timeline.fps > 0))
                    throw Error("--fps expects a positive number, got '" + *fpsText + "'");
                graph->setTimeline(timeline);
            }
            for (const std::string& assignment : args.values("--set"))
                applyAssignment(*graph, assignment);
            std::optional<std::string> nodeName = args.value("--node");
            if (!nodeName && from && !from->node.empty()) nodeName = from->node;
            Node& target = chooseNode(*graph, nodeName);
            int port = 0;
            // An EXR that records one output (a saver's, a script's, a re-render of either) is
            // made again with that output alone; gratin render's own EXRs record none.
            const bool onePort = from && !from->port.empty();
            if (args.has("--port") && ext == ".exr" && !onePort)
                throw Error(
                    "--port chooses the output of a PNG or video; an EXR holds every output as a "
                    "layer");
            std::optional<std::string> portName = args.value("--port");
            if (!portName && onePort) portName = from->port;
            if (portName) {
                port = target.outputIndex(*portName);
                if (port < 0)
                    throw Error("--port: node '" + target.name() + "' has no output '" + *portName +
                                "'");
            }

            FrameRange frames{graph->frame(), graph->frame()};
            if (from) frames = {from->frame, from->frame};
            if (auto f = args.value("--frame"))
                frames = {parseInteger("--frame", *f), parseInteger("--frame", *f)};
            if (auto f = args.value("--frames")) frames = parseFrames(*f);

            // Node errors reach the log from the graph; say where they happened.
            int frame = frames.first;
            const LogSink previousSink =
                setLogSink([&](LogLevel level, const std::string& message) {
                    if (level >= LogLevel::Warning)
                        std::cerr << "gratin render: " << pipelinePath << ": frame " << frame
                                  << ": " << message << '\n';
                });
            struct RestoreSink {
                LogSink sink;
                ~RestoreSink() { setLogSink(std::move(sink)); }
            } restore{previousSink};

            nodes::Provenance provenance;
            provenance.pipelineFile = pipelineFile;
            if (from) provenance.assignments = from->assignments;
            for (const std::string& assignment : args.values("--set"))
                provenance.assignments.push_back(assignment);
            provenance.node = nodes::nodePath(target);
            if (ext != ".exr" || onePort) provenance.port = target.outputNames()[std::size_t(port)];
            provenance.size = graph->defaultOutputSize().toString();
            provenance.renderer = context->description();
            std::map<std::string, std::string> hashes;  // the inputs', by file, for every image
            provenance.inputs = nodes::recordInputs(*graph, &hashes);
            // Intermediate outputs are released once read: memory grows with the graph's width.
            const bool transient = !args.has("--keep-intermediates");
            graph->setTransientOutputs(transient, {outermostNode(target).id()});
            gl::resetPeakTextureBytes();
            // --timeout: the whole render's time, the node running when it ends named.
            std::unique_ptr<Watchdog> watchdog;
            if (auto text = args.value("--timeout"))
                watchdog =
                    std::make_unique<Watchdog>(parseSeconds("--timeout", *text), pipelinePath);
            std::unique_ptr<gl::NodeTimer> timer;  // --stats
            if (args.has("--stats")) timer = std::make_unique<gl::NodeTimer>();
            std::vector<ApplyObserver*> observing;
            if (watchdog) observing.push_back(watchdog.get());
            if (timer) observing.push_back(timer.get());
            ApplyObservers observers(observing);
            if (!observing.empty()) graph->setApplyObserver(&observers);
            struct ObserverOff {
                Graph& graph;
                ~ObserverOff() { graph.setApplyObserver(nullptr); }
            } observerOff{*graph};
            // The pipeline before the sweep: what a contact sheet records.
            const std::string basePipeline = serializePipeline(*graph);

            // A sweep: every combination of the --vary values, each written under its own name.
            std::vector<Variation> variations;
            for (const std::string& text : args.values("--vary")) {
                variations.push_back(parseVariation(text));
                for (std::size_t i = 0; i + 1 < variations.size(); ++i)
                    if (variations[i].target == variations.back().target)
                        throw Error("--vary " + variations.back().target + " is given twice");
            }
            const std::optional<std::string> sheetPath = args.value("--sheet");
            if (!variations.empty() && video)
                throw Error("a sweep (--vary) writes images, not a video");
            if (sheetPath && variations.empty())
                throw Error("--sheet lays out the images of --vary");
            if (sheetPath && lowercaseExtension(*sheetPath) != ".png")
                throw Error("--sheet writes a .png, got '" + *sheetPath + "'");
            // What the sheet needs, checked before the batch rather than after it.
            if (sheetPath && tiff)
                throw Error("--sheet reads the images back: write .png or .exr, not GeoTIFF");
            if (sheetPath) {
                checkLabelFont();
                const auto folder = fs::absolute(*sheetPath).parent_path();
                if (!fs::is_directory(folder))
                    throw Error("--sheet " + *sheetPath + ": no folder " + folder.string());
            }
            const bool resume = args.has("--resume");
            const auto choices = combinations(variations);
            std::vector<bool> noted(variations.size(), false);
            auto imagePath = [&](int f, const std::vector<std::size_t>& choice) {
                return variantPath(sequence ? framePath(output, f) : output, variations, choice);
            };
            // Every image's own file: two variants whose values read the same in a name, or an
            // image over the one rendered again, are refused before anything is written.
            {
                std::map<std::string, std::string> seen;
                for (int f = frames.first; f <= frames.last; ++f)
                    for (const auto& choice : choices) {
                        const std::string path = imagePath(f, choice);
                        const std::string key = fs::absolute(path).lexically_normal().string();
                        if (from && fs::absolute(pipelinePath).lexically_normal() == key)
                            throw Error(path + " would overwrite the image it renders again");
                        if (auto it = seen.find(key); it != seen.end())
                            throw Error("--vary: '" + it->second + "' and '" +
                                        label(variations, choice) + "' would both be written to " +
                                        path + ": give values that differ in a file name");
                        seen[key] = label(variations, choice);
                    }
            }
            auto describe = [&](int f, const std::vector<std::size_t>& choice) {
                const std::string what = label(variations, choice);
                return sequence ? "frame " + std::to_string(f) + (what.empty() ? "" : ", " + what)
                                : what;
            };

            int executed = 0;
            std::vector<std::string> failures;
            std::unique_ptr<VideoEncoder> encoder;
            // One image: the variant's values set, the frame evaluated, the file written.
            auto renderImage = [&](int f, const std::vector<std::size_t>& choice) {
                const std::string path = imagePath(f, choice);
                const std::vector<std::string> set = assignments(variations, choice);
                std::vector<std::string> expected = provenance.assignments;
                expected.insert(expected.end(), set.begin(), set.end());
                // Written atomically: an existing file is a complete one; it is kept when its
                // provenance says it is this image (pipeline file, values, node, size, frame).
                if (resume && !video && fs::exists(path)) {
                    if (sameImage(path, provenance, expected, f))
                        return std::string(" (already there)");
                    std::cerr << "gratin render: " << path
                              << " was made otherwise: rendered again\n";
                }
                for (std::size_t i = 0; i < set.size(); ++i) {
                    const auto eq = set[i].find('=');
                    if (assign(*graph, set[i].substr(0, eq), set[i].substr(eq + 1)) && !noted[i])
                        std::cerr << "gratin render: note: --vary " << variations[i].target
                                  << " replaces its keyframes\n";
                    noted[i] = true;
                }
                frame = f;
                if (watchdog) watchdog->doing("frame " + std::to_string(f) + " was being prepared");
                graph->setFrame(f);
                const EvaluationStats stats = graph->evaluate();
                executed += stats.executed;
                // A batch render must not pass a broken image off as a result.
                if (stats.failed > 0)
                    throw Error(std::to_string(stats.failed) +
                                " node(s) failed; nothing written for this frame");
                for (int p = 0; p < target.outputCount(); ++p)
                    if (!target.outputTexture(p))
                        throw Error("node '" + target.name() + "' produced no image");
                if (watchdog)
                    watchdog->doing("frame " + std::to_string(f) + ": node '" + target.name() +
                                    "' was being read back and written");
                if (video) {
                    const Image image = gl::readbackImage(*target.outputTexture(port));
                    if (!encoder)
                        encoder = std::make_unique<VideoEncoder>(output, image.width, image.height,
                                                                 graph->timeline().fps);
                    encoder->addFrame(image);
                    return std::string();
                }
                // The pipeline as evaluated: a camera framed at this run is part of it.
                nodes::Provenance variant = provenance;
                variant.frame = f;
                variant.pipeline = serializePipeline(*graph);
                variant.assignments = expected;
                variant.inputs =
                    nodes::recordInputs(*graph, &hashes);  // a --vary may change a file
                writeNodeImage(target, path, port, samples, variant.toText(), onePort);
                std::cout << std::filesystem::absolute(path).lexically_normal().string() << '\n';
                return std::string();
            };

            // Every image has an index (frame, then variant); this process renders its share, in
            // rounds that every MPI rank goes through together, so that rank 0 can count them all.
            const std::size_t frameCount = std::size_t(frames.last - frames.first + 1);
            const std::size_t total = frameCount * choices.size();
            std::size_t mine = 0;
            for (std::size_t n = 0; n < total; ++n) mine += distribution.mine(n) ? 1 : 0;
            const bool reports = distribution.rank() == 0 || !distribution.usesMpi();
            const bool showProgress = reports && total > 1;
            Progress progress(int(distribution.usesMpi() ? total : mine));
            const std::size_t size = std::size_t(distribution.size());
            for (std::size_t round = 0; round * size < total; ++round) {
                const std::size_t n = round * size + std::size_t(distribution.rank());
                std::string what;
                long done = 0;
                if (n < total) {
                    const int f = frames.first + int(n / choices.size());
                    const auto& choice = choices[n % choices.size()];
                    what = describe(f, choice);
                    try {
                        what += renderImage(f, choice);
                    } catch (const std::exception& e) {
                        // A video cannot skip a frame; images go on with the next one.
                        const Error* error = dynamic_cast<const Error*>(&e);
                        const std::string why = error ? error->message() : e.what();
                        if (video) throw Error("frame " + std::to_string(f) + ": " + why);
                        failures.push_back((what.empty() ? "frame " + std::to_string(f) : what) +
                                           ": " + why);
                    }
                    done = 1;
                }
                done = distribution.sumOnRoot(done);
                if (showProgress && done > 0)
                    progress.done(what + (distribution.usesMpi() ? " (all ranks)" : ""), int(done));
            }
            if (showProgress) progress.finish();
            if (encoder) {
                encoder->finish();
                std::cout << std::filesystem::absolute(output).lexically_normal().string() << '\n';
            }
            // Sheets from the files, once every process has written its images.
            distribution.barrier();
            if (sheetPath && reports)
                for (int f = frames.first; f <= frames.last; ++f) {
                    std::vector<Image> cells;
                    std::vector<std::string> labels;
                    for (const auto& choice : choices) {
                        const std::string path = imagePath(f, choice);
                        cells.push_back(std::filesystem::exists(path) ? readImage(path)
                                                                      : Image(1, 1));
                        labels.push_back(label(variations, choice, "\n"));
                    }
                    const std::string sheet = sequence ? framePath(*sheetPath, f) : *sheetPath;
                    // The sheet records the pipeline before the sweep and the sweep itself.
                    nodes::Provenance whole = provenance;
                    whole.frame = f;
                    whole.pipeline = basePipeline;
                    whole.sweep = args.values("--vary");
                    writePng(sheet,
                             contactSheet(cells, labels, int(variations.front().values.size())),
                             whole.toText());
                    std::cout << std::filesystem::absolute(sheet).lexically_normal().string()
                              << '\n';
                }
            if (reports)
                std::cerr << "rendered node '" << target.name() << "' ("
                          << target.outputSize().toString() << ", " << frameCount << " frame(s)"
                          << (choices.size() > 1
                                  ? ", " + std::to_string(choices.size()) + " variants"
                                  : "")
                          << (distribution.distributed()
                                  ? ", " + std::to_string(mine) + " image(s) here, " +
                                        distribution.describe()
                                  : "")
                          << ", " << executed << " node runs) with " << context->description()
                          << '\n';
            if (timer) printStats(*graph, *timer, transient);
            if (!failures.empty()) {
                std::cerr << "gratin render: "
                          << (distribution.distributed() ? distribution.describe() + ": " : "")
                          << failures.size() << " of " << mine << " image(s) failed:\n";
                for (const std::string& failure : failures) std::cerr << "  " << failure << '\n';
            }
            if (distribution.anyOf(!failures.empty())) return kError;
            return kSuccess;
        } catch (const std::exception& e) {
            // The other ranks may wait in a collective call this one will never make.
            if (distribution.usesMpi()) distribution.abort(e.what());
            throw;
        }
    });
}

}  // namespace gratin::cli
