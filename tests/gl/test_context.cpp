// SPDX-License-Identifier: MIT
#include "tests/support/gl_test.h"

using namespace relief;

class Context : public test::GlTest {};

TEST_F(Context, IsCore45OrNewer) {
    const renderer::GlInfo info = renderer::query_gl_info();
    EXPECT_TRUE(info.core_profile);
    EXPECT_GE(info.major * 10 + info.minor, 45) << info.version;
    EXPECT_TRUE(info.has_tessellation);
    EXPECT_TRUE(info.has_geometry_shaders);
    EXPECT_GE(info.max_tess_level, 64);  // GL 4.0 minimum
    if (info.renderer.find("llvmpipe") != std::string::npos) {
        EXPECT_FALSE(info.timer_queries_trustworthy) << "llvmpipe's timer queries measure only submission";
    }
}

// KHR_debug errors reach the counters the fixture checks, so a GL error in any test fails it.
TEST_F(Context, DebugOutputCountsGlErrors) {
    ASSERT_EQ(context()->debug_counters().errors, 0u);
    glBindBuffer(GL_ARRAY_BUFFER, 0xdeadbeef);  // not a buffer name: GL_INVALID_OPERATION
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(context()->debug_counters().errors, 1u);
    EXPECT_FALSE(context()->debug_counters().last_error.empty());
    context()->reset_debug_counters();  // this error was intended
}
