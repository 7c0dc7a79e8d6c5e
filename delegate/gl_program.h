#pragma once
// A linked GLSL program built from source strings. Compile and link errors come back as text
// with the GL info log and the failing source lines, numbered, so a shader author sees them.

#include <epoxy/gl.h>

#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace hds {

struct ShaderStage {
  GLenum type = GL_VERTEX_SHADER;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER...
  std::string source;
  std::string name;  // shown in errors, e.g. "cel.frag"; the stage name when empty
};

class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(GlProgram&& other) noexcept;
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  // Compiles and links; on failure returns false, keeps no program and fills `error`.
  bool Build(const std::vector<ShaderStage>& stages, std::string* error);
  bool BuildGraphics(const std::string& vertexSource, const std::string& fragmentSource,
                     std::string* error);
  bool BuildCompute(const std::string& computeSource, std::string* error);

  bool IsValid() const { return id_ != 0; }
  GLuint Id() const { return id_; }
  void Use() const { glUseProgram(id_); }

  // Cached; -1 (also cached) for a uniform the linker removed or that does not exist.
  GLint UniformLocation(const std::string& name) const;

  // Set through glProgramUniform*, so the program need not be bound. An unknown name is a no-op,
  // as in GL, so a uniform the compiler optimised away does not break a pass.
  void SetUniform(const std::string& name, int value) const;
  void SetUniform(const std::string& name, unsigned value) const;
  void SetUniform(const std::string& name, bool value) const;
  void SetUniform(const std::string& name, float value) const;
  void SetUniform(const std::string& name, const glm::vec2& value) const;
  void SetUniform(const std::string& name, const glm::vec3& value) const;
  void SetUniform(const std::string& name, const glm::vec4& value) const;
  void SetUniform(const std::string& name, const glm::ivec2& value) const;
  void SetUniform(const std::string& name, const glm::ivec4& value) const;
  void SetUniform(const std::string& name, const glm::mat3& value) const;
  void SetUniform(const std::string& name, const glm::mat4& value) const;
  // Arrays: `name` is the array's name ("uLights" or "uLights[0]").
  void SetUniform(const std::string& name, const std::vector<int>& values) const;
  void SetUniform(const std::string& name, const std::vector<float>& values) const;
  void SetUniform(const std::string& name, const std::vector<glm::vec2>& values) const;
  void SetUniform(const std::string& name, const std::vector<glm::vec3>& values) const;
  void SetUniform(const std::string& name, const std::vector<glm::vec4>& values) const;
  void SetUniform(const std::string& name, const std::vector<glm::mat4>& values) const;

 private:
  void Release();

  GLuint id_ = 0;
  mutable std::unordered_map<std::string, GLint> locations_;
};

// `source` with line numbers, `context` lines around each of the lines the info log names
// (Mesa "0:12(5): error", NVIDIA "0(12) : error"), marked with '>'. `#line N` directives are
// followed, so the numbers match the log. Empty when the log names no line.
std::string NumberedSourceExcerpt(const std::string& source, const std::string& infoLog,
                                  int context = 2);

}  // namespace hds
