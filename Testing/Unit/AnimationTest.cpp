#include <gtest/gtest.h>

#include <set>

#include "BuiltinRegistry.h"
#include "TestNodes.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;
using namespace gratin::testing;

namespace {

Curve ramp(double fromTime, double fromValue, double toTime, double toValue) {
    Keyframe a, b;
    a.time = fromTime;
    a.value = fromValue;
    b.time = toTime;
    b.value = toValue;
    return Curve({a, b});
}

/** A CPU node that reads the time itself, like a generic node using `time`. */
class ClockNode final : public Node {
public:
    using Node::Node;
    bool readsTime() const override { return true; }
    void apply() override { ++runs; }
    int runs = 0;
};

}  // namespace

TEST(Animation, ParameterComponentsFollowTheirCurves) {
    Parameter p("c", ParameterType::Color);
    p.setValue({0.1, 0.2, 0.3, 1.0});
    p.setCurve(1, ramp(0, 0, 1, 1));
    EXPECT_TRUE(p.isAnimated());
    EXPECT_EQ(p.animatedComponents(), std::vector<int>{1});
    const auto v = p.valueAt(0.25);
    EXPECT_FLOAT_EQ(float(v[0]), 0.1f) << "not animated: the current value";
    EXPECT_FLOAT_EQ(float(v[1]), 0.25f);
    EXPECT_THROW(p.setCurve(4, ramp(0, 0, 1, 1)), Error);
    p.setCurve(1, Curve());
    EXPECT_FALSE(p.isAnimated());
    Parameter n("n", ParameterType::Int);
    n.setCurve(0, ramp(0, 0, 1, 10));
    EXPECT_EQ(n.valueAt(0.26)[0], 3.0) << "rounded for the type";
}

TEST(Animation, GoingToAFrameRunsOnlyTimeDependentNodesAndTheirDownstream) {
    //  animated -> after      clock -> afterClock      still -> afterStill
    Graph graph;
    graph.setTimeline({0, 100, 10.0});
    const NodeId animated = addCounting(graph, 0, "animated");
    const NodeId after = addCounting(graph, 1, "after");
    BasicNodeHandle clockHandle({"test.clock", 1, "Clock", "", "", "", {}, {"out"}, ""},
                                [](const NodeHandle& h) { return std::make_unique<ClockNode>(h); });
    const NodeId clock = graph.addNode(clockHandle.createInstance(), "clock");
    const NodeId afterClock = addCounting(graph, 1, "afterClock");
    const NodeId still = addCounting(graph, 0, "still");
    const NodeId afterStill = addCounting(graph, 1, "afterStill");
    graph.connect(animated, 0, after, 0);
    graph.connect(clock, 0, afterClock, 0);
    graph.connect(still, 0, afterStill, 0);
    graph.node(animated).parameters().setCurve("k", 0, ramp(0, 0, 10, 100));
    graph.evaluate();

    auto runsOf = [&](NodeId id) {
        return id == clock ? dynamic_cast<ClockNode&>(graph.node(id)).runs
                           : counting(graph, id).runs;
    };
    const std::vector<NodeId> all{animated, after, clock, afterClock, still, afterStill};
    std::vector<int> before;
    for (NodeId id : all) before.push_back(runsOf(id));
    graph.setFrame(25);
    EXPECT_DOUBLE_EQ(graph.time(), 2.5);
    const EvaluationStats stats = graph.evaluate();
    EXPECT_EQ(stats.executed, 4);
    const std::vector<int> expectedDelta{1, 1, 1, 1, 0, 0};
    for (std::size_t i = 0; i < all.size(); ++i)
        EXPECT_EQ(runsOf(all[i]) - before[i], expectedDelta[i]) << graph.node(all[i]).name();
    EXPECT_FLOAT_EQ(float(graph.node(animated).parameters().at("k").component(0)), 25.f);
    EXPECT_LT(counting(graph, animated).lastRunSequence, counting(graph, after).lastRunSequence);
}

TEST(Animation, AConstantStretchOfACurveRunsNothing) {
    Graph graph;
    const NodeId n = addCounting(graph, 0, "n");
    Keyframe a, b;
    a.time = 0;
    a.value = 3;
    a.interpolation = Interpolation::Step;
    b.time = 100;
    b.value = 4;
    graph.node(n).parameters().setCurve("k", 0, Curve({a, b}));
    graph.setFrame(1);
    graph.evaluate();
    graph.setFrame(2);
    EXPECT_EQ(graph.evaluate().executed, 0) << "same value at frames 1 and 2";
}

TEST(Animation, TimelineIsValidated) {
    Graph graph;
    EXPECT_THROW(graph.setTimeline({10, 5, 25}), Error);
    EXPECT_THROW(graph.setTimeline({0, 5, 0}), Error);
    graph.setFrame(50);
    graph.setTimeline({0, 100, 50});
    EXPECT_DOUBLE_EQ(graph.time(), 1.0) << "frame 50 at 50 fps";
}

TEST(Animation, CurvesAndTimelineRoundTripThroughFiles) {
    const NodeRegistry& registry = builtinRegistry();
    const std::string text = R"(<?xml version="1.0" encoding="UTF-8"?>
<gratin format="1" width="64" height="64">
  <timeline first="10" last="120" fps="24" frame="12" />
  <node type="gratin.generic.image" version="1" name="flame" x="0" y="0">
    <parameter name="speed" type="float" value="0.71875" default="1" min="0" max="4">
      <curve component="0" before="constant" after="repeat-offset">
        <key time="0" value="0" interpolation="hermite" right-tangent="1.5" />
        <key time="1" value="1" interpolation="bezier" left-tangent="-0.25" left-handle="-0.5 0.125" right-handle="0.25 0" />
        <key time="2" value="0.5" interpolation="step" />
      </curve>
    </parameter>
    <parameter name="tint" type="color" value="1 0.5 0.25 1" default="1 1 1 1" min="0" max="1">
      <curve component="2" before="mirror" after="linear">
        <key time="0" value="0.25" interpolation="linear" />
      </curve>
    </parameter>
    <settings glsl="450 core">
      <output name="o" />
      <shader stage="fragment"><![CDATA[void main() { o = tint * speed * time; }
]]></shader>
    </settings>
  </node>
</gratin>
)";
    auto graph = parsePipeline(text, registry);
    EXPECT_EQ(graph->timeline(), (Timeline{10, 120, 24.0}));
    EXPECT_EQ(graph->frame(), 12);
    const Parameter& speed = graph->findNode("flame")->parameters().at("speed");
    ASSERT_NE(speed.curve(0), nullptr);
    EXPECT_EQ(speed.curve(0)->keys().size(), 3u);
    EXPECT_EQ(speed.curve(0)->after(), Extrapolation::RepeatWithOffset);
    EXPECT_EQ(speed.curve(0)->keys()[1].leftHandle, (Handle{-0.5, 0.125}));
    EXPECT_FLOAT_EQ(float(speed.component(0)), float(speed.curve(0)->evaluate(0.5)))
        << "value at frame 12";
    EXPECT_EQ(serializePipeline(*graph), text);
}

TEST(Animation, BadCurvesInFilesNameTheLine) {
    const NodeRegistry& registry = builtinRegistry();
    auto expectError = [&](const std::string& curve, const std::string& fragment) {
        const std::string text =
            "<gratin format=\"1\">\n"
            "  <node type=\"gratin.generic.image\" version=\"1\" name=\"n\">\n"
            "    <parameter name=\"a\" type=\"vec2\" value=\"0 0\">\n" +
            curve + "    </parameter>\n  </node>\n</gratin>\n";
        try {
            parsePipeline(text, registry, "anim.gratin");
            ADD_FAILURE() << fragment;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("anim.gratin:"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    expectError("<curve component=\"2\"><key time=\"0\" value=\"1\" /></curve>\n",
                "has no component 2");
    expectError("<curve component=\"0\" after=\"bounce\"><key time=\"0\" value=\"1\" /></curve>\n",
                "unknown extrapolation 'bounce'");
    expectError(
        "<curve component=\"0\"><key time=\"0\" value=\"1\" interpolation=\"cubic\" /></curve>\n",
        "unknown interpolation 'cubic'");
    expectError("<curve component=\"0\"><key time=\"zero\" value=\"1\" /></curve>\n",
                "attribute 'time' must be a number");
    expectError(
        "<curve component=\"0\"><key time=\"0\" value=\"1\" /><key time=\"0\" value=\"2\" "
        "/></curve>\n",
        "two keys at time 0");
    expectError("<curve component=\"0\" />\n", "a curve needs at least one <key>");
    expectError(
        "<curve component=\"0\"><key time=\"0\" value=\"1\" right-handle=\"1\" /></curve>\n",
        "must be two numbers 'dt dv'");
}
