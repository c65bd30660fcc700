#include "render/gl/gl_context.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl/gl_functions.h"
#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

// Sets an environment variable for one scope and restores the old value after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      had_ = true;
      old_ = old;
    }
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_) {
      setenv(name_, old_.c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

void expectUsable(const GlContext& context, Backend backend) {
  EXPECT_EQ(context.backend(), backend);
  EXPECT_FALSE(context.vendor().empty());
  EXPECT_FALSE(context.renderer().empty());
  EXPECT_FALSE(context.version().empty());
  EXPECT_NE(context.description().find(context.renderer()), std::string::npos);
  context.makeCurrent();
  GLint major = 0;
  context.gl().GetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_GE(major, 3);
}

TEST(GlContext, OsMesaCoreProfileWorks) {
  if (!isBackendBuilt(Backend::kOsMesa)) GTEST_SKIP() << "built without OSMesa";
  GlContext context = GlContext::create(Backend::kOsMesa);
  expectUsable(context, Backend::kOsMesa);
  std::cout << "[ info ] " << context.description() << "\n";
}

// OSMesa is gone from Mesa 25.1, so EGL must work wherever the renderer is expected to run.
TEST(GlContext, EglSurfacelessWorks) {
  GlContext context = GlContext::create(Backend::kEgl);
  expectUsable(context, Backend::kEgl);
  std::cout << "[ info ] " << context.description() << "\n";
}

TEST(GlContext, EnvironmentSelectsBackendForAuto) {
  {
    ScopedEnv env("DKGRASP_GL", "egl");
    EXPECT_EQ(GlContext::create().backend(), Backend::kEgl);
  }
  if (isBackendBuilt(Backend::kOsMesa)) {
    ScopedEnv env("DKGRASP_GL", "osmesa");
    EXPECT_EQ(GlContext::create().backend(), Backend::kOsMesa);
  }
  {
    ScopedEnv env("DKGRASP_GL", "vulkan");
    EXPECT_THROW(GlContext::create(), std::runtime_error);
  }
  {
    // An explicit backend wins over the environment.
    ScopedEnv env("DKGRASP_GL", "osmesa");
    EXPECT_EQ(GlContext::create(Backend::kEgl).backend(), Backend::kEgl);
  }
}

TEST(GlContext, AutoPrefersOsMesaWhenBuilt) {
  ScopedEnv env("DKGRASP_GL", "");
  const GlContext context = GlContext::create();
  EXPECT_EQ(context.backend(), isBackendBuilt(Backend::kOsMesa) ? Backend::kOsMesa : Backend::kEgl);
}

TEST(GlContext, ParsesBackendNames) {
  EXPECT_EQ(parseBackend("auto"), Backend::kAuto);
  EXPECT_EQ(parseBackend("osmesa"), Backend::kOsMesa);
  EXPECT_EQ(parseBackend("egl"), Backend::kEgl);
  EXPECT_THROW(parseBackend("EGL "), std::invalid_argument);
  EXPECT_EQ(backendName(Backend::kEgl), "egl");
}

TEST(GlContext, MovesKeepTheContext) {
  GlContext a = GlContext::create(Backend::kEgl);
  const std::string renderer = a.renderer();
  GlContext b = std::move(a);
  EXPECT_EQ(b.renderer(), renderer);
  GlContext c = GlContext::create(Backend::kEgl);
  c = std::move(b);
  c.makeCurrent();
  EXPECT_EQ(c.gl().GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// OSMesa and Mesa's EGL share one GL dispatch; each context's state must still be its own
// after the other one was made current in between.
TEST(GlContext, InterleavedBackendsKeepTheirOwnState) {
  std::vector<GlContext> contexts;
  for (Backend backend : testing::builtBackends()) contexts.push_back(GlContext::create(backend));
  contexts.push_back(GlContext::create(Backend::kEgl));
  for (size_t i = 0; i < contexts.size(); ++i) {
    contexts[i].makeCurrent();
    contexts[i].gl().ClearColor(0.1f * static_cast<float>(i + 1), 0.0f, 0.0f, 1.0f);
  }
  for (int round = 0; round < 2; ++round) {
    for (size_t i = 0; i < contexts.size(); ++i) {
      contexts[i].makeCurrent();
      GLfloat clear[4] = {};
      contexts[i].gl().GetFloatv(GL_COLOR_CLEAR_VALUE, clear);
      EXPECT_FLOAT_EQ(clear[0], 0.1f * static_cast<float>(i + 1))
          << "context " << i << " (" << backendName(contexts[i].backend()) << ")";
    }
  }
}

}  // namespace
}  // namespace dk::render
