// A 20-pass image pipeline through Gratin's graph, against a hand-written raw-OpenGL loop doing
// the same 20 full-screen draws with the same shaders into the same RGBA32F targets, in the same
// run. Both end with glFinish, so the GPU (or llvmpipe) work is inside the timing.
#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>

#include "BenchmarkContext.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/NodeRegistry.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/FullscreenTriangle.h"
#include "gratin/engine/library/EngineNodes.h"

using namespace gratin;

namespace {

constexpr int kPasses = 20;
const char* kFirstBody = "void main() { o = vec4(texcoord, 0.5, 1.0); }\n";
const char* kPassBody = "void main() { o = texture(src, texcoord) * 0.99 + vec4(0.01); }\n";

const NodeRegistry& registry() {
    static NodeRegistry r = [] {
        NodeRegistry out;
        registerEngineNodes(out);
        return out;
    }();
    return r;
}

GenericImageNode& addPass(Graph& graph, bool first) {
    auto node = registry().create(GenericImageNode::kTypeId, GenericImageNode::kVersion);
    auto& image = dynamic_cast<GenericImageNode&>(*node);
    image.setPortNames(first ? std::vector<std::string>{} : std::vector<std::string>{"src"}, {"o"});
    image.setSource(gl::ShaderStage::Fragment, first ? kFirstBody : kPassBody);
    graph.addNode(std::move(node));
    return image;
}

void BM_GratinGraph(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    Graph graph;
    graph.setDefaultOutputSize({int(state.range(0)), int(state.range(1))});
    GenericImageNode* previous = &addPass(graph, true);
    const NodeId first = previous->id();
    for (int i = 1; i < kPasses; ++i) {
        GenericImageNode& next = addPass(graph, false);
        graph.connect(previous->id(), 0, next.id(), 0);
        previous = &next;
    }
    graph.evaluate();
    glFinish();
    for (auto _ : state) {
        graph.markDirty(first);
        if (graph.evaluate().executed != kPasses) state.SkipWithError("not every pass ran");
        glFinish();
    }
    state.counters["passes"] = kPasses;
}

GLuint compile(GLenum stage, const std::string& code) {
    GLuint shader = glCreateShader(stage);
    const char* text = code.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) throw std::runtime_error("baseline shader failed to compile");
    return shader;
}

GLuint link(const std::string& fragment) {
    GLuint vs = compile(GL_VERTEX_SHADER, gl::FullscreenTriangle::vertexShader("450 core"));
    GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    return program;
}

void BM_RawOpenGL(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    const int w = int(state.range(0)), h = int(state.range(1));
    // The very sources the graph compiles: generated header + the same bodies.
    Graph scratch;
    const std::string firstSource =
        addPass(scratch, true).header(gl::ShaderStage::Fragment) + kFirstBody;
    const std::string passSource =
        addPass(scratch, false).header(gl::ShaderStage::Fragment) + kPassBody;
    const GLuint firstProgram = link(firstSource);
    const GLuint passProgram = link(passSource);
    const GLint srcLocation = glGetUniformLocation(passProgram, "src");
    glProgramUniform1i(passProgram, srcLocation, 0);

    GLuint textures[kPasses], framebuffers[kPasses], vao = 0;
    glCreateTextures(GL_TEXTURE_2D, kPasses, textures);
    glCreateFramebuffers(kPasses, framebuffers);
    for (int i = 0; i < kPasses; ++i) {
        glTextureStorage2D(textures[i], 1, GL_RGBA32F, w, h);
        glTextureParameteri(textures[i], GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(textures[i], GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(textures[i], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(textures[i], GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glNamedFramebufferTexture(framebuffers[i], GL_COLOR_ATTACHMENT0, textures[i], 0);
        glNamedFramebufferDrawBuffer(framebuffers[i], GL_COLOR_ATTACHMENT0);
    }
    glCreateVertexArrays(1, &vao);
    auto frame = [&] {
        glBindVertexArray(vao);
        glViewport(0, 0, w, h);
        for (int i = 0; i < kPasses; ++i) {
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffers[i]);
            glUseProgram(i == 0 ? firstProgram : passProgram);
            if (i > 0) glBindTextureUnit(0, textures[i - 1]);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        glFinish();
    };
    frame();
    for (auto _ : state) frame();
    state.counters["passes"] = kPasses;
    glDeleteVertexArrays(1, &vao);
    glDeleteFramebuffers(kPasses, framebuffers);
    glDeleteTextures(kPasses, textures);
    glDeleteProgram(firstProgram);
    glDeleteProgram(passProgram);
}

}  // namespace

/** 1080p and 64^2, then squares from 256^2 to 4096^2: the cost against pixels (plot_scaling.py). */
void sizes(benchmark::internal::Benchmark* b) {
    b->Args({1920, 1080})->Args({64, 64});
    for (int side = 256; side <= 4096; side *= 2) b->Args({side, side});
}

BENCHMARK(BM_GratinGraph)->Apply(sizes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RawOpenGL)->Apply(sizes)->Unit(benchmark::kMillisecond)->UseRealTime();
