#include "render/ImpostorPass.hpp"

#include <string>
#include <vector>

#include "common/Error.hpp"
#include "render/Gl.hpp"
#include "render/ImpostorShaders.hpp"

namespace bedshear::render {

namespace {
GLuint compile(GLenum kind, const char* src) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw Error(std::string("render: GLSL compile error: ") + log);
  }
  return s;
}

GLuint link(const char* vs, const char* fs) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    throw Error(std::string("render: GLSL link error: ") + log);
  }
  return p;
}

// Instanced float attributes: sizes (in floats) of consecutive attributes of one record.
void instanced_layout(GLuint vao, GLuint vbo, std::initializer_list<int> sizes) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  int stride = 0;
  for (int s : sizes) stride += s;
  GLuint loc = 0;
  std::size_t offset = 0;
  for (int s : sizes) {
    glEnableVertexAttribArray(loc);
    // OpenGL takes the offset into the bound buffer as a pointer.
    glVertexAttribPointer(loc, s, GL_FLOAT, GL_FALSE, stride * static_cast<GLsizei>(sizeof(float)),
                          reinterpret_cast<const void*>(  // NOLINT(performance-no-int-to-ptr)
                              offset * sizeof(float)));
    glVertexAttribDivisor(loc, 1);
    offset += static_cast<std::size_t>(s);
    ++loc;
  }
  glBindVertexArray(0);
}

void set_uniforms(GLuint prog, const Mat4& view, const Mat4& proj, bool ortho, bool flat) {
  glUseProgram(prog);
  const auto v = view.to_float(), p = proj.to_float();
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view"), 1, GL_FALSE, v.data());
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_proj"), 1, GL_FALSE, p.data());
  glUniform1i(glGetUniformLocation(prog, "u_ortho"), ortho ? 1 : 0);
  glUniform1i(glGetUniformLocation(prog, "u_flat"), flat ? 1 : 0);
}

float f(double x) {
  return static_cast<float>(x);
}
}  // namespace

ImpostorPass::ImpostorPass() {
  sphere_prog_ = link(shaders::sphere_vertex, shaders::sphere_fragment.c_str());
  capsule_prog_ = link(shaders::capsule_vertex, shaders::capsule_fragment.c_str());
}

ImpostorPass::~ImpostorPass() {
  release();
  glDeleteProgram(sphere_prog_);
  glDeleteProgram(capsule_prog_);
}

void ImpostorPass::release() {
  for (const Buffers& b : buffers_) {
    const GLuint vao[2] = {b.sphere_vao, b.capsule_vao}, vbo[2] = {b.sphere_vbo, b.capsule_vbo};
    glDeleteVertexArrays(2, vao);
    glDeleteBuffers(2, vbo);
  }
  buffers_.clear();
}

void ImpostorPass::upload(const std::vector<DrawLayer>& layers, const Vec3& o) {
  release();
  for (const DrawLayer& layer : layers) {
    Buffers b;
    GLuint vao[2], vbo[2];
    glGenVertexArrays(2, vao);
    glGenBuffers(2, vbo);
    b.sphere_vao = vao[0];
    b.capsule_vao = vao[1];
    b.sphere_vbo = vbo[0];
    b.capsule_vbo = vbo[1];
    instanced_layout(b.sphere_vao, b.sphere_vbo, {4, 3, 4});
    instanced_layout(b.capsule_vao, b.capsule_vbo, {4, 3, 3});

    std::vector<float> s;
    s.reserve(layer.spheres.size() * 11);
    for (const auto& q : layer.spheres) {
      const Vec3 c = q.centre - o;
      s.insert(s.end(),
               {f(c.x), f(c.y), f(c.z), f(q.radius), q.colour[0], q.colour[1], q.colour[2],
                f(q.occlusion_dir.x), f(q.occlusion_dir.y), f(q.occlusion_dir.z), f(q.occlusion)});
    }
    std::vector<float> c;
    c.reserve(layer.capsules.size() * 10);
    for (const auto& q : layer.capsules) {
      const Vec3 a = q.a - o, e = q.b - o;
      c.insert(c.end(), {f(a.x), f(a.y), f(a.z), f(q.radius), f(e.x), f(e.y), f(e.z), q.colour[0],
                         q.colour[1], q.colour[2]});
    }
    glBindBuffer(GL_ARRAY_BUFFER, b.sphere_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(s.size() * sizeof(float)), s.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, b.capsule_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.size() * sizeof(float)), c.data(),
                 GL_STATIC_DRAW);
    b.n_spheres = static_cast<int>(layer.spheres.size());
    b.n_capsules = static_cast<int>(layer.capsules.size());
    buffers_.push_back(b);
  }
}

void ImpostorPass::draw(std::size_t layer, const Mat4& view, const Mat4& proj, bool ortho,
                        bool flat) const {
  const Buffers& b = buffers_.at(layer);
  if (b.n_spheres > 0) {
    set_uniforms(sphere_prog_, view, proj, ortho, flat);
    glBindVertexArray(b.sphere_vao);
    glDisable(GL_CULL_FACE);  // the billboards' winding depends on the view
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, b.n_spheres);
    glEnable(GL_CULL_FACE);
  }
  if (b.n_capsules > 0) {
    set_uniforms(capsule_prog_, view, proj, ortho, flat);
    glBindVertexArray(b.capsule_vao);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 36, b.n_capsules);
  }
  glBindVertexArray(0);
}

}  // namespace bedshear::render
