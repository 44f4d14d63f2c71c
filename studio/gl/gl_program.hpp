#pragma once
// A linked GLSL program; compile and link failures become vfd::Error with the
// driver's log.
#include <string>

#include "gl/gl_api.hpp"

namespace vfd::studio {

class GlProgram {
 public:
  GlProgram(const char* vertex, const char* fragment, const std::string& name);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

/// A texture's storage and filtering in one call (clamped to the edge).
GLuint makeTexture(GLint internal_format, int width, int height, GLenum format, GLenum type,
                   const void* pixels, GLint filter);

}  // namespace vfd::studio
