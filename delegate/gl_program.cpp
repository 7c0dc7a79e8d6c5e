#include "delegate/gl_program.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <utility>

namespace hds {
namespace {

std::string StageName(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER:
      return "vertex shader";
    case GL_FRAGMENT_SHADER:
      return "fragment shader";
    case GL_GEOMETRY_SHADER:
      return "geometry shader";
    case GL_TESS_CONTROL_SHADER:
      return "tessellation control shader";
    case GL_TESS_EVALUATION_SHADER:
      return "tessellation evaluation shader";
    case GL_COMPUTE_SHADER:
      return "compute shader";
  }
  return "shader";
}

std::string ShaderInfoLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::max(length, 1), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  log.resize(std::strlen(log.c_str()));
  return log;
}

std::string ProgramInfoLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::max(length, 1), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  log.resize(std::strlen(log.c_str()));
  return log;
}

// Digits from a regex match; never throws (a 20-digit #line would make std::stoi throw).
int ToInt(const std::ssub_match& digits) {
  return int(std::min(std::strtol(digits.str().c_str(), nullptr, 10), long(1) << 30));
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// (source string, line) pairs named by an info log, in the spellings of the common drivers.
std::set<std::pair<int, int>> ErrorLines(const std::string& infoLog) {
  static const std::regex mesa(R"((\d+):(\d+)\(\d+\))");        // 0:12(5): error: ...
  static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:)");  // 0(12) : error C0000: ...
  static const std::regex generic(R"((?:ERROR|WARNING):\s*(\d+):(\d+):)");  // ERROR: 0:12: ...
  std::set<std::pair<int, int>> result;
  for (const std::string& line : SplitLines(infoLog)) {
    std::smatch m;
    if (std::regex_search(line, m, mesa) || std::regex_search(line, m, nvidia) ||
        std::regex_search(line, m, generic))
      result.insert({ToInt(m[1]), ToInt(m[2])});
  }
  return result;
}

}  // namespace

std::string NumberedSourceExcerpt(const std::string& source, const std::string& infoLog,
                                  int context) {
  const std::set<std::pair<int, int>> errors = ErrorLines(infoLog);
  if (errors.empty()) return "";
  const std::vector<std::string> lines = SplitLines(source);
  // The (source string, line) the compiler assigns each physical line (GLSL >= 3.30 #line rule).
  static const std::regex lineDirective(R"(^\s*#\s*line\s+(\d+)(?:\s+(\d+))?)");
  std::vector<std::pair<int, int>> logical(lines.size());
  int sourceString = 0, lineNumber = 1;
  for (size_t i = 0; i < lines.size(); ++i) {
    logical[i] = {sourceString, lineNumber++};
    std::smatch m;
    if (std::regex_search(lines[i], m, lineDirective)) {
      lineNumber = ToInt(m[1]);
      if (m[2].matched) sourceString = ToInt(m[2]);
    }
  }
  std::vector<bool> isError(lines.size(), false), shown(lines.size(), false);
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!errors.count(logical[i])) continue;
    isError[i] = true;
    const size_t first = i >= size_t(context) ? i - context : 0;
    const size_t last = std::min(lines.size() - 1, i + context);
    for (size_t j = first; j <= last; ++j) shown[j] = true;
  }
  std::ostringstream out;
  bool gap = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!shown[i]) {
      gap = true;
      continue;
    }
    if (gap && out.tellp() > 0) out << "  ...\n";
    gap = false;
    char number[16];
    std::snprintf(number, sizeof number, "%5d", logical[i].second);
    out << (isError[i] ? '>' : ' ') << number << " | " << lines[i] << "\n";
  }
  return out.str();
}

GlProgram::~GlProgram() { Release(); }

GlProgram::GlProgram(GlProgram&& other) noexcept
    : id_(std::exchange(other.id_, 0)), locations_(std::move(other.locations_)) {}

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    Release();
    id_ = std::exchange(other.id_, 0);
    locations_ = std::move(other.locations_);
  }
  return *this;
}

void GlProgram::Release() {
  if (id_) glDeleteProgram(id_);
  id_ = 0;
  locations_.clear();
}

bool GlProgram::Build(const std::vector<ShaderStage>& stages, std::string* error) {
  Release();
  std::vector<GLuint> shaders;
  auto deleteShaders = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (const ShaderStage& stage : stages) {
    const std::string label = stage.name.empty() ? StageName(stage.type)
                                                 : StageName(stage.type) + " '" + stage.name + "'";
    GLuint shader = glCreateShader(stage.type);
    if (!shader) {
      if (error) *error = "glCreateShader failed for the " + label;
      deleteShaders();
      return false;
    }
    shaders.push_back(shader);
    const char* text = stage.source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      const std::string log = ShaderInfoLog(shader);
      if (error) {
        *error = label + " failed to compile:\n" + log;
        if (!log.empty() && log.back() != '\n') *error += "\n";
        const std::string excerpt = NumberedSourceExcerpt(stage.source, log);
        if (!excerpt.empty()) *error += "source:\n" + excerpt;
      }
      deleteShaders();
      return false;
    }
  }
  GLuint program = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program, s);
  glLinkProgram(program);
  for (GLuint s : shaders) glDetachShader(program, s);
  deleteShaders();
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    if (error) {
      std::string names;
      for (const ShaderStage& stage : stages)
        names +=
            (names.empty() ? "" : ", ") + (stage.name.empty() ? StageName(stage.type) : stage.name);
      *error = "program (" + names + ") failed to link:\n" + ProgramInfoLog(program);
    }
    glDeleteProgram(program);
    return false;
  }
  id_ = program;
  return true;
}

bool GlProgram::BuildGraphics(const std::string& vertexSource, const std::string& fragmentSource,
                              std::string* error) {
  return Build({{GL_VERTEX_SHADER, vertexSource, ""}, {GL_FRAGMENT_SHADER, fragmentSource, ""}},
               error);
}

bool GlProgram::BuildCompute(const std::string& computeSource, std::string* error) {
  return Build({{GL_COMPUTE_SHADER, computeSource, ""}}, error);
}

GLint GlProgram::UniformLocation(const std::string& name) const {
  if (!id_) return -1;
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const GLint location = glGetUniformLocation(id_, name.c_str());
  locations_.emplace(name, location);
  return location;
}

// Each overload forwards to one glProgramUniform* call when the uniform exists.
#define HDS_SET_UNIFORM(Type, Call)                                       \
  void GlProgram::SetUniform(const std::string& name, Type value) const { \
    const GLint location = UniformLocation(name);                         \
    if (location >= 0) Call;                                              \
  }

HDS_SET_UNIFORM(int, glProgramUniform1i(id_, location, value))
HDS_SET_UNIFORM(unsigned, glProgramUniform1ui(id_, location, value))
HDS_SET_UNIFORM(bool, glProgramUniform1i(id_, location, value ? 1 : 0))
HDS_SET_UNIFORM(float, glProgramUniform1f(id_, location, value))
HDS_SET_UNIFORM(const glm::vec2&, glProgramUniform2fv(id_, location, 1, glm::value_ptr(value)))
HDS_SET_UNIFORM(const glm::vec3&, glProgramUniform3fv(id_, location, 1, glm::value_ptr(value)))
HDS_SET_UNIFORM(const glm::vec4&, glProgramUniform4fv(id_, location, 1, glm::value_ptr(value)))
HDS_SET_UNIFORM(const glm::ivec2&, glProgramUniform2iv(id_, location, 1, glm::value_ptr(value)))
HDS_SET_UNIFORM(const glm::ivec4&, glProgramUniform4iv(id_, location, 1, glm::value_ptr(value)))
HDS_SET_UNIFORM(const glm::mat3&,
                glProgramUniformMatrix3fv(id_, location, 1, GL_FALSE, glm::value_ptr(value)))
HDS_SET_UNIFORM(const glm::mat4&,
                glProgramUniformMatrix4fv(id_, location, 1, GL_FALSE, glm::value_ptr(value)))
HDS_SET_UNIFORM(const std::vector<int>&,
                glProgramUniform1iv(id_, location, GLsizei(value.size()), value.data()))
HDS_SET_UNIFORM(const std::vector<float>&,
                glProgramUniform1fv(id_, location, GLsizei(value.size()), value.data()))
HDS_SET_UNIFORM(const std::vector<glm::vec2>&,
                glProgramUniform2fv(id_, location, GLsizei(value.size()),
                                    value.empty() ? nullptr : glm::value_ptr(value[0])))
HDS_SET_UNIFORM(const std::vector<glm::vec3>&,
                glProgramUniform3fv(id_, location, GLsizei(value.size()),
                                    value.empty() ? nullptr : glm::value_ptr(value[0])))
HDS_SET_UNIFORM(const std::vector<glm::vec4>&,
                glProgramUniform4fv(id_, location, GLsizei(value.size()),
                                    value.empty() ? nullptr : glm::value_ptr(value[0])))
HDS_SET_UNIFORM(const std::vector<glm::mat4>&,
                glProgramUniformMatrix4fv(id_, location, GLsizei(value.size()), GL_FALSE,
                                          value.empty() ? nullptr : glm::value_ptr(value[0])))

#undef HDS_SET_UNIFORM

}  // namespace hds
