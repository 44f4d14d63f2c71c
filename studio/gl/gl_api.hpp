#pragma once
// The one place that declares OpenGL: the core profile's entry points come
// from libglvnd's libOpenGL (OpenGL::OpenGL), which dispatches to the current
// context, so no loader library is needed. GLFW must not include GL itself.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE 1
#include <GLFW/glfw3.h>
