// Shader build errors a shader author can act on, and uniforms that reach the program.
#include "delegate/gl_program.h"

#include <gtest/gtest.h>

#include <glm/gtc/type_ptr.hpp>

#include "tests/gl/contains.h"
#include "tests/gl/gl_test_context.h"

namespace hds {
namespace {

const char* kVertex = R"(#version 450 core
void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
)";

using GlProgramBuild = GlTest;

TEST_F(GlProgramBuild, SyntaxErrorShowsInfoLogAndNumberedSourceLines) {
  const std::string fragment =
      "#version 450 core\n"        // 1
      "out vec4 outColor;\n"       // 2
      "uniform float uGain;\n"     // 3
      "void main() {\n"            // 4
      "  float k = uGain * 2.0\n"  // 5: missing ';'
      "  outColor = vec4(k);\n"    // 6
      "}\n";                       // 7
  GlProgram program;
  std::string error;
  EXPECT_FALSE(program.Build(
      {{GL_VERTEX_SHADER, kVertex, "quad.vert"}, {GL_FRAGMENT_SHADER, fragment, "gain.frag"}},
      &error));
  EXPECT_FALSE(program.IsValid());
  EXPECT_TRUE(Contains(error, "fragment shader 'gain.frag' failed to compile"));
  EXPECT_TRUE(Contains(error, "error"));
  // The driver reports the error on line 5 or 6 (where it sees the missing ';'); that line is
  // marked and shown with its neighbours.
  const bool marked5 = error.find(">    5 |   float k = uGain * 2.0") != std::string::npos;
  const bool marked6 = error.find(">    6 |   outColor = vec4(k);") != std::string::npos;
  EXPECT_TRUE(marked5 || marked6) << error;
  EXPECT_TRUE(Contains(error, "     4 | void main() {"));
}

TEST_F(GlProgramBuild, LinkErrorNamesTheStages) {
  const char* fragment = R"(#version 450 core
in vec3 vNormalNeverWritten;
out vec4 outColor;
void main() { outColor = vec4(vNormalNeverWritten, 1.0); }
)";
  GlProgram program;
  std::string error;
  EXPECT_FALSE(program.Build(
      {{GL_VERTEX_SHADER, kVertex, "a.vert"}, {GL_FRAGMENT_SHADER, fragment, "b.frag"}}, &error));
  EXPECT_TRUE(Contains(error, "program (a.vert, b.frag) failed to link"));
  EXPECT_TRUE(Contains(error, "vNormalNeverWritten"));
}

TEST_F(GlProgramBuild, UniformsReachTheProgram) {
  const char* fragment = R"(#version 450 core
uniform mat4 uMatrix;
uniform mat3 uNormalMatrix;
uniform vec3 uLights[3];
uniform int uCount;
out vec4 outColor;
void main() {
  outColor = uMatrix * vec4(uNormalMatrix * uLights[uCount - 1], 1.0);
}
)";
  GlProgram program;
  std::string error;
  ASSERT_TRUE(program.BuildGraphics(kVertex, fragment, &error)) << error;
  glm::mat4 matrix(1.0f);
  matrix[3] = glm::vec4(1, 2, 3, 1);
  const glm::mat3 normalMatrix(2.0f);
  const std::vector<glm::vec3> lights = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  program.SetUniform("uMatrix", matrix);
  program.SetUniform("uNormalMatrix", normalMatrix);
  program.SetUniform("uLights", lights);
  program.SetUniform("uCount", 3);
  program.SetUniform("uRemovedByCompiler", 1.0f);  // unknown: a no-op, no GL error

  glm::mat4 readMatrix;
  glGetUniformfv(program.Id(), program.UniformLocation("uMatrix"), glm::value_ptr(readMatrix));
  EXPECT_EQ(readMatrix, matrix);
  glm::mat3 readNormal;
  glGetUniformfv(program.Id(), program.UniformLocation("uNormalMatrix"),
                 glm::value_ptr(readNormal));
  EXPECT_EQ(readNormal, normalMatrix);
  glm::vec3 third;
  glGetUniformfv(program.Id(), program.UniformLocation("uLights[2]"), glm::value_ptr(third));
  EXPECT_EQ(third, lights[2]);
  GLint count = 0;
  glGetUniformiv(program.Id(), program.UniformLocation("uCount"), &count);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(program.UniformLocation("uRemovedByCompiler"), -1);
  EXPECT_EQ(program.UniformLocation("uMatrix"), program.UniformLocation("uMatrix"));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// The excerpt logic does not need GL: logs in the other drivers' spellings, and #line.
TEST(NumberedSourceExcerpt, NvidiaStyleLogAndContext) {
  const std::string source = "a\nb\nc\nd\ne\nf\ng\nh\n";
  const std::string excerpt = NumberedSourceExcerpt(source, "0(4) : error C0000: syntax", 1);
  EXPECT_EQ(excerpt, "     3 | c\n>    4 | d\n     5 | e\n");
}

TEST(NumberedSourceExcerpt, SeparateErrorsAreSeparatedAndLineDirectivesFollowed) {
  const std::string source =
      "#version 450\n"  // 1
      "#line 100\n"     // 2
      "x\n"             // logical 100
      "y\n"             // 101
      "z\n"             // 102
      "w\n"             // 103
      "v\n";            // 104
  const std::string log = "0:100(3): error: one\n0:104(1): error: two\n";
  const std::string excerpt = NumberedSourceExcerpt(source, log, 0);
  EXPECT_EQ(excerpt, ">  100 | x\n  ...\n>  104 | v\n");
  EXPECT_EQ(NumberedSourceExcerpt(source, "error: no line here"), "");
}

}  // namespace
}  // namespace hds
