#pragma once
// A linked GLSL program (vertex + fragment) and its uniform setters. Needs a current context; the
// GL types stay in the .cpp (ids are plain unsigned ints here).
#include <string>

namespace chutesim::render {

class ShaderProgram {
 public:
  // Compiles and links; a compile or link error is a std::runtime_error carrying `name` and the log.
  ShaderProgram(const std::string& name, const char* vertex_source, const char* fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  // Uniform setters by name (a name the linker optimised away is ignored). Matrices are column-major.
  void setFloat(const char* name, float v) const;
  void setInt(const char* name, int v) const;
  void setVec2(const char* name, float x, float y) const;
  void setVec3(const char* name, const float* xyz) const;
  void setVec3(const char* name, float x, float y, float z) const;
  void setVec4(const char* name, float x, float y, float z, float w) const;
  void setMat3(const char* name, const float* m) const;
  void setMat4(const char* name, const float* m) const;

 private:
  int location(const char* name) const;
  unsigned m_program = 0;
};

}  // namespace chutesim::render
