#include "render/shader_program.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <vector>

namespace chutesim::render {
namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

GLuint compile(const std::string& name, GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = shaderLog(shader);
    glDeleteShader(shader);
    throw std::runtime_error("shader '" + name + "' (" + (kind == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             ") does not compile: " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  m_program = glCreateProgram();
  glAttachShader(m_program, vs);
  glAttachShader(m_program, fs);
  glLinkProgram(m_program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(m_program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(m_program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
    glGetProgramInfoLog(m_program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(m_program);
    throw std::runtime_error("shader '" + name + "' does not link: " + std::string(log.data()));
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(m_program); }

void ShaderProgram::use() const { glUseProgram(m_program); }

int ShaderProgram::location(const char* name) const { return glGetUniformLocation(m_program, name); }

void ShaderProgram::setFloat(const char* name, float v) const { glUniform1f(location(name), v); }
void ShaderProgram::setInt(const char* name, int v) const { glUniform1i(location(name), v); }
void ShaderProgram::setVec2(const char* name, float x, float y) const { glUniform2f(location(name), x, y); }
void ShaderProgram::setVec3(const char* name, const float* xyz) const { glUniform3fv(location(name), 1, xyz); }
void ShaderProgram::setVec3(const char* name, float x, float y, float z) const {
  glUniform3f(location(name), x, y, z);
}
void ShaderProgram::setVec4(const char* name, float x, float y, float z, float w) const {
  glUniform4f(location(name), x, y, z, w);
}
void ShaderProgram::setMat3(const char* name, const float* m) const {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, m);
}
void ShaderProgram::setMat4(const char* name, const float* m) const {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, m);
}

}  // namespace chutesim::render
