// Drawing into framebuffers and reading back: exact values, top-down rows, buffer uploads.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <vector>

#include "delegate/gl_buffer.h"
#include "delegate/gl_framebuffer.h"
#include "delegate/gl_program.h"
#include "tests/gl/gl_test_context.h"

namespace hds {
namespace {

const char* kVertex = R"(#version 450 core
layout(location = 0) in vec2 aPosition;
void main() { gl_Position = vec4(aPosition, 0.0, 1.0); }
)";

const char* kFragment = R"(#version 450 core
uniform vec4 uColor;
uniform uint uId;
layout(location = 0) out vec4 outColor;
layout(location = 1) out uint outId;
void main() {
  outColor = uColor;
  outId = uId;
}
)";

constexpr int kSize = 64;

using GlDraw = GlTest;

// Each read-back test runs with the driver's row inversion (MESA_pack_invert) and with the swap
// after reading that other drivers get.
class GlReadBack : public GlTest, public ::testing::WithParamInterface<bool> {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    GlFramebuffer::AllowDriverRowInversion(GetParam());
  }
  void TearDown() override {
    GlFramebuffer::AllowDriverRowInversion(true);
    GlTest::TearDown();
  }
};

INSTANTIATE_TEST_SUITE_P(RowOrder, GlReadBack, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "DriverInverts" : "RowsSwapped";
                         });

// A triangle only in the top half of clip space (y > 0) must land in the top rows of the
// buffer ReadPixels returns; the bottom half keeps the exact clear values.
TEST_P(GlReadBack, TriangleInTopHalfReadsBackTopDownWithExactValues) {
  GlFramebuffer fbo;
  std::string error;
  ASSERT_TRUE(fbo.Create(kSize, kSize, {GL_RGBA32F, GL_R32UI}, true, &error)) << error;
  GlProgram program;
  ASSERT_TRUE(program.BuildGraphics(kVertex, kFragment, &error)) << error;

  const std::vector<glm::vec2> triangle = {{-0.5f, 0.25f}, {0.5f, 0.25f}, {0.0f, 0.75f}};
  GlBuffer vertices;
  vertices.Upload(triangle);
  GlVertexArray vao;
  vao.SetFloatAttribute(0, vertices, 2, sizeof(glm::vec2));

  const glm::vec4 clear(0.1f, 0.2f, 0.3f, 0.4f);
  const glm::vec4 shade(0.7f, 0.123456f, 1e-3f, 1.0f);
  const unsigned id = 0xF00000A5u;  // above 2^24: exact only as an integer target
  fbo.Bind();
  fbo.ClearColor(0, clear);
  fbo.ClearColorUint(1, glm::uvec4(7));
  fbo.ClearDepth(1.0f);
  glEnable(GL_DEPTH_TEST);
  program.Use();
  program.SetUniform("uColor", shade);
  program.SetUniform("uId", id);
  vao.Bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_DEPTH_TEST);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  std::vector<float> color;
  std::vector<uint32_t> ids;
  std::vector<float> depth;
  ASSERT_TRUE(fbo.ReadPixels(0, GL_RGBA, GL_FLOAT, &color, &error)) << error;
  ASSERT_TRUE(fbo.ReadPixels(1, GL_RED_INTEGER, GL_UNSIGNED_INT, &ids, &error)) << error;
  ASSERT_TRUE(
      fbo.ReadPixels(GlFramebuffer::kDepthAttachment, GL_DEPTH_COMPONENT, GL_FLOAT, &depth, &error))
      << error;
  ASSERT_EQ(color.size(), size_t(kSize * kSize * 4));
  ASSERT_EQ(ids.size(), size_t(kSize * kSize));

  auto colorAt = [&](int x, int row) {
    const float* p = &color[(size_t(row) * kSize + x) * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]);
  };
  // Clip y = 0.5 is window row 48 from the bottom, row 16 from the top.
  EXPECT_EQ(colorAt(32, 16), shade);
  EXPECT_EQ(ids[16 * kSize + 32], id);
  EXPECT_EQ(depth[16 * kSize + 32], 0.5f);  // z = 0 maps to depth 0.5
  // Its mirror row (where an unflipped read would put it) is background.
  EXPECT_EQ(colorAt(32, kSize - 1 - 16), clear);
  EXPECT_EQ(ids[(kSize - 1 - 16) * kSize + 32], 7u);

  int shaded = 0;
  for (int row = 0; row < kSize; ++row) {
    for (int x = 0; x < kSize; ++x) {
      const glm::vec4 c = colorAt(x, row);
      const bool inside = c == shade;
      ASSERT_TRUE(inside || c == clear) << "pixel " << x << "," << row << " is neither";
      if (inside) {
        ++shaded;
        EXPECT_LT(row, kSize / 2) << "shaded pixel in the bottom half at " << x << "," << row;
        EXPECT_EQ(ids[row * kSize + x], id);
      } else {
        EXPECT_EQ(ids[row * kSize + x], 7u);
        EXPECT_EQ(depth[row * kSize + x], 1.0f);
      }
    }
  }
  // The triangle covers 1/16 of the clip square: 256 of 4096 pixels, give or take its edges.
  EXPECT_NEAR(shaded, 256, 24);
}

TEST_F(GlDraw, IncompleteFramebufferIsReportedByStatusName) {
  GlFramebuffer fbo;
  std::string error;
  // A depth format is not color-renderable.
  EXPECT_FALSE(fbo.Create(16, 16, {GL_RGBA8, GL_DEPTH_COMPONENT32F}, false, &error));
  EXPECT_FALSE(fbo.IsValid());
  EXPECT_NE(error.find("GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT"), std::string::npos) << error;
  EXPECT_NE(error.find("color 1 GL_DEPTH_COMPONENT32F"), std::string::npos) << error;
}

TEST_F(GlDraw, BadFramebufferRequestsAreRejected) {
  GlFramebuffer fbo;
  std::string error;
  EXPECT_FALSE(fbo.Create(0, 16, {GL_RGBA8}, true, &error));
  EXPECT_NE(error.find("size must be"), std::string::npos) << error;
  EXPECT_FALSE(fbo.Create(16, 16, std::vector<GLenum>(9, GL_RGBA8), false, &error));
  EXPECT_NE(error.find("9 color attachments"), std::string::npos) << error;
  EXPECT_FALSE(fbo.Create(16, 16, {GLenum(0x1234)}, false, &error));
  EXPECT_NE(error.find("GL_INVALID_ENUM"), std::string::npos) << error;
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlDraw, ReadPixelsRejectsWhatItCannotRead) {
  GlFramebuffer fbo;
  std::string error;
  ASSERT_TRUE(fbo.Create(8, 4, {GL_RGBA16F, GL_RG16F, GL_R32F, GL_R32I}, false, &error)) << error;
  std::vector<float> pixels;
  EXPECT_FALSE(fbo.ReadPixels(4, GL_RGBA, GL_FLOAT, &pixels, &error));
  EXPECT_NE(error.find("no attachment 4"), std::string::npos) << error;
  EXPECT_FALSE(fbo.ReadPixels(GlFramebuffer::kDepthAttachment, GL_DEPTH_COMPONENT, GL_FLOAT,
                              &pixels, &error));
  // Each format reads back its clear value.
  fbo.ClearColor(1, glm::vec4(0.5f, -2.0f, 0, 0));
  ASSERT_TRUE(fbo.ReadPixels(1, GL_RG, GL_FLOAT, &pixels, &error)) << error;
  ASSERT_EQ(pixels.size(), size_t(8 * 4 * 2));
  EXPECT_EQ(pixels[0], 0.5f);
  EXPECT_EQ(pixels[1], -2.0f);
  fbo.ClearColorInt(3, glm::ivec4(-42));
  std::vector<int32_t> ints;
  ASSERT_TRUE(fbo.ReadPixels(3, GL_RED_INTEGER, GL_INT, &ints, &error)) << error;
  EXPECT_EQ(ints.front(), -42);
  EXPECT_EQ(ints.back(), -42);
}

TEST_F(GlDraw, BufferUploadsReuseStorageAndCountBytes) {
  GlBuffer::ResetTotalUploadedBytes();
  GlBuffer buffer;
  std::vector<float> a(25, 1.0f), b(25, 2.0f), c(50, 3.0f);
  buffer.Upload(a);
  const GLuint id = buffer.Id();
  buffer.Upload(b);  // same size: sub-data into the same storage
  EXPECT_EQ(buffer.Id(), id);
  EXPECT_EQ(buffer.Reallocations(), 1u);
  EXPECT_EQ(buffer.UploadedBytes(), 200u);
  std::vector<float> back(25);
  glGetNamedBufferSubData(buffer.Id(), 0, 100, back.data());
  EXPECT_EQ(back, b);

  buffer.Upload(c);  // new size: reallocated
  EXPECT_EQ(buffer.Reallocations(), 2u);
  EXPECT_EQ(buffer.Size(), 200u);
  GLint64 storage = 0;
  glGetNamedBufferParameteri64v(buffer.Id(), GL_BUFFER_SIZE, &storage);
  EXPECT_EQ(storage, 200);

  const float patch[2] = {9.0f, 8.0f};
  EXPECT_TRUE(buffer.UploadRange(4 * sizeof(float), patch, sizeof patch));
  EXPECT_FALSE(buffer.UploadRange(49 * sizeof(float), patch, sizeof patch));
  glGetNamedBufferSubData(buffer.Id(), 4 * sizeof(float), sizeof patch, back.data());
  EXPECT_EQ(back[0], 9.0f);
  EXPECT_EQ(back[1], 8.0f);

  GlBuffer other;
  other.Upload(a);
  EXPECT_EQ(GlBuffer::TotalUploadedBytes(), 100u + 100u + 200u + 8u + 100u);
  GlBuffer::ResetTotalUploadedBytes();
  EXPECT_EQ(GlBuffer::TotalUploadedBytes(), 0u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlDraw, ComputeShaderWritesStorageBuffer) {
  const char* compute = R"(#version 450 core
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Data { float values[]; };
uniform float uScale;
void main() { values[gl_GlobalInvocationID.x] *= uScale; }
)";
  GlProgram program;
  std::string error;
  ASSERT_TRUE(program.BuildCompute(compute, &error)) << error;
  std::vector<float> values(128);
  for (size_t i = 0; i < values.size(); ++i) values[i] = float(i);
  GlBuffer storage;
  storage.Upload(values);
  storage.BindBase(GL_SHADER_STORAGE_BUFFER, 0);
  program.Use();
  program.SetUniform("uScale", 0.5f);
  glDispatchCompute(2, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> back(values.size());
  glGetNamedBufferSubData(storage.Id(), 0, GLsizeiptr(back.size() * sizeof(float)), back.data());
  for (size_t i = 0; i < back.size(); ++i) ASSERT_EQ(back[i], float(i) * 0.5f) << i;
}

}  // namespace
}  // namespace hds
