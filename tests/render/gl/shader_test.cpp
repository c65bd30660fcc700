#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "render/gl/gl_context.h"
#include "render/gl/shader_program.h"
#include "render/gl/shader_sources.h"
#include "tests/render/support/render_test_helpers.h"

namespace dk::render {
namespace {

TEST(ShaderSources, EveryFileIsEmbedded) {
  const std::vector<std::string_view> names = shaderNames();
  for (const char* expected : {"mesh.vert", "glyph.vert", "screen.vert", "lit.frag", "flat.frag"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (std::string_view name : names) {
    const std::string_view source = shaderSource(name);
    EXPECT_EQ(source.substr(0, 9), "#version ") << name;
    // The embedded text is the file's, not a C string cut short.
    EXPECT_EQ(source.find('\0'), std::string_view::npos) << name;
  }
  EXPECT_THROW(shaderSource("missing.frag"), std::invalid_argument);
}

TEST(ShaderSources, EveryFileBelongsToAProgram) {
  std::set<std::string_view> used;
  for (const ProgramSources& program : programSources()) {
    used.insert(program.vertex_shader);
    used.insert(program.fragment_shader);
  }
  for (std::string_view name : shaderNames()) EXPECT_TRUE(used.count(name)) << name;
}

class ShaderCompileTest : public ::testing::TestWithParam<Backend> {};

TEST_P(ShaderCompileTest, EveryShaderCompilesAndEveryProgramLinks) {
  GlContext& context = testing::sharedContext(GetParam());
  context.makeCurrent();
  for (std::string_view name : shaderNames()) {
    EXPECT_NO_THROW(compileShaderFile(context, name)) << name;
  }
  for (const ProgramSources& sources : programSources()) {
    try {
      ShaderProgram program(context, sources);
      EXPECT_NE(program.id(), 0u) << sources.name;
      EXPECT_GE(program.uniform("uView"), 0) << sources.name;
    } catch (const std::exception& error) {
      ADD_FAILURE() << error.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, ShaderCompileTest, ::testing::ValuesIn(testing::builtBackends()),
                         [](const ::testing::TestParamInfo<Backend>& param) {
                           return std::string(backendName(param.param));
                         });

}  // namespace
}  // namespace dk::render
