// SPDX-License-Identifier: MIT
#pragma once
// Fixture for tests that need GL: one headless EGL context per test binary, and a GL error (glGetError or
// a KHR_debug error message) during a test is a failure.
#include "renderer/gl/gl.h"
#include "renderer/gl_context.h"

#include <gtest/gtest.h>

#include <memory>

namespace relief::test {

class GlTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!context()) context() = renderer::create_headless_context({});
    }
    void SetUp() override {
        context()->reset_debug_counters();
        while (glGetError() != GL_NO_ERROR) {
        }
    }
    void TearDown() override {
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "glGetError reported an error during the test";
        EXPECT_EQ(context()->debug_counters().errors, 0u) << "KHR_debug: " << context()->debug_counters().last_error;
    }
    static std::unique_ptr<renderer::GlContext>& context() {
        static std::unique_ptr<renderer::GlContext> ctx;  // one per test binary; released at exit
        return ctx;
    }
};

}  // namespace relief::test
