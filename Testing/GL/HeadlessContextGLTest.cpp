#include <epoxy/egl.h>
#include <gtest/gtest.h>

#include "GlTestContext.h"
#include "gratin/engine/gl/Texture.h"

using namespace gratin;

// What a process that also renders with another API (VTK's GLX windows) relies on.
TEST(HeadlessContext, ReleasedThenCurrentAgainKeepsItsObjects) {
    GRATIN_REQUIRE_CONTEXT();
    gl::HeadlessContext& context = *gratin::testing::sharedContext();
    const EGLContext current = eglGetCurrentContext();
    ASSERT_NE(current, EGL_NO_CONTEXT);
    gl::Texture2D texture(2, 2);
    context.releaseCurrent();
    EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT) << "the thread is free for another API";
    context.makeCurrent();
    EXPECT_EQ(eglGetCurrentContext(), current);
    EXPECT_TRUE(glIsTexture(texture.id())) << "the same context, not a new one";
}
