#include "Renderer.hh"

#include <GL/glew.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "Shaders.hh"

namespace studio {

namespace {

GLuint compile(GLenum type, const char* src, std::string* error) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof log - 1, nullptr, log);
    if (error) *error = std::string("shader compile error: ") + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

GLuint link(const char* vs, const char* fs, std::string* error) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs, error);
  if (!v) return 0;
  const GLuint f = compile(GL_FRAGMENT_SHADER, fs, error);
  if (!f) {
    glDeleteShader(v);
    return 0;
  }
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(p, sizeof log - 1, nullptr, log);
    if (error) *error = std::string("shader link error: ") + log;
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

GLuint makeBuffer(GLenum target, const void* data, size_t bytes) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(target, b);
  glBufferData(target, GLsizeiptr(bytes), bytes ? data : nullptr, GL_STATIC_DRAW);
  return b;
}

template <class T>
GLuint makeBuffer(GLenum target, const std::vector<T>& v) {
  return makeBuffer(target, v.data(), v.size() * sizeof(T));
}

void floatAttrib(GLuint index, GLint size, GLsizei stride, size_t offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
}

void setMatrix(GLuint program, const char* name, const float* m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, m);
}

void deleteBuffers(std::initializer_list<GLuint*> list) {
  for (GLuint* b : list)
    if (*b) {
      glDeleteBuffers(1, b);
      *b = 0;
    }
}

void deleteArrays(std::initializer_list<GLuint*> list) {
  for (GLuint* a : list)
    if (*a) {
      glDeleteVertexArrays(1, a);
      *a = 0;
    }
}

}  // namespace

struct Renderer::Programs {
  GLuint mesh = 0, meshPick = 0, instance = 0, instancePick = 0, flat = 0, segment = 0, background = 0;
  ~Programs() {
    for (GLuint p : {mesh, meshPick, instance, instancePick, flat, segment, background})
      if (p) glDeleteProgram(p);
  }
};

// Shared meshes and the pick framebuffer.
struct Renderer::Gpu {
  // Each mesh buffer holds two levels of detail: the full one first, then the coarse one.
  GLuint ballVbo = 0, ballEbo = 0, cylVbo = 0, cylEbo = 0, emptyVao = 0;
  GLsizei ballIndices = 0, cylIndices = 0, coarseBallIndices = 0, coarseCylIndices = 0;
  size_t coarseBallOffset = 0, coarseCylOffset = 0;  // in indices
  GLuint pickFbo = 0, pickColor = 0, pickDepth = 0;
  int pickW = 0, pickH = 0;
  ~Gpu() {
    deleteBuffers({&ballVbo, &ballEbo, &cylVbo, &cylEbo});
    deleteArrays({&emptyVao});
    if (pickFbo) glDeleteFramebuffers(1, &pickFbo);
    if (pickColor) glDeleteTextures(1, &pickColor);
    if (pickDepth) glDeleteRenderbuffers(1, &pickDepth);
  }
};

struct Renderer::GpuObject {
  uint64_t generation = ~uint64_t(0);
  // surface
  GLuint sVao = 0, sPos = 0, sNrm = 0, sCol = 0, sTri = 0, eVao = 0, sEdge = 0;
  GLsizei triIndices = 0, edgeIndices = 0;
  bool hasColors = false, wireframe = false;
  // model
  GLuint bVao = 0, bInst = 0, tVao = 0, tInst = 0, pVao = 0, pVbo = 0, pIds = 0;
  GLsizei balls = 0, struts = 0, panelVertices = 0;
  // overlay
  GLuint oPtVao = 0, oPt = 0, oLnVao = 0, oLn = 0, oTrVao = 0, oTr = 0;
  GLsizei points = 0, lineVertices = 0, triVertices = 0;
  void release() {
    deleteArrays({&sVao, &eVao, &bVao, &tVao, &pVao, &oPtVao, &oLnVao, &oTrVao});
    deleteBuffers({&sPos, &sNrm, &sCol, &sTri, &sEdge, &bInst, &tInst, &pVbo, &pIds, &oPt, &oLn, &oTr});
  }
  ~GpuObject() { release(); }
};

Renderer::Renderer() = default;

Renderer::~Renderer() {
  objects_.clear();
  gpu_.reset();
  programs_.reset();
}

std::string Renderer::glDescription() {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string("OpenGL ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
}

bool Renderer::initialize(std::string* error) {
  if (initialized_) return true;
  glewExperimental = GL_TRUE;  // core profiles need it: GLEW otherwise skips entry points it cannot list
  const GLenum status = glewInit();
  if (status != GLEW_OK) {
    if (error) *error = std::string("glewInit failed: ") + reinterpret_cast<const char*>(glewGetErrorString(status));
    return false;
  }
  while (glGetError() != GL_NO_ERROR) {
  }  // glewInit's glGetString(GL_EXTENSIONS) is an error in core profiles
  if (!GLEW_VERSION_3_3) {
    if (error) *error = "OpenGL 3.3 is needed; the context has " + glDescription();
    return false;
  }
  programs_ = std::make_unique<Programs>();
  Programs& p = *programs_;
  if (!(p.mesh = link(shaders::meshVertex, shaders::shadeFragment, error))) return false;
  if (!(p.meshPick = link(shaders::meshVertex, shaders::pickFragment, error))) return false;
  if (!(p.instance = link(shaders::instanceVertex, shaders::shadeFragment, error))) return false;
  if (!(p.instancePick = link(shaders::instanceVertex, shaders::pickFragment, error))) return false;
  if (!(p.flat = link(shaders::flatVertex, shaders::flatFragment, error))) return false;
  if (!(p.segment = link(shaders::segmentVertex, shaders::flatFragment, error))) return false;
  if (!(p.background = link(shaders::backgroundVertex, shaders::backgroundFragment, error))) return false;

  gpu_ = std::make_unique<Gpu>();
  draw::Mesh ball = draw::ballMesh(), cyl = draw::cylinderMesh(16);
  const draw::Mesh coarseBall = draw::coarseBallMesh(), coarseCyl = draw::cylinderMesh(6);
  gpu_->ballIndices = GLsizei(ball.indices.size());
  gpu_->cylIndices = GLsizei(cyl.indices.size());
  gpu_->coarseBallIndices = GLsizei(coarseBall.indices.size());
  gpu_->coarseCylIndices = GLsizei(coarseCyl.indices.size());
  gpu_->coarseBallOffset = draw::appendMesh(ball, coarseBall);
  gpu_->coarseCylOffset = draw::appendMesh(cyl, coarseCyl);
  gpu_->ballVbo = makeBuffer(GL_ARRAY_BUFFER, ball.vertices);
  gpu_->ballEbo = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, ball.indices);
  gpu_->cylVbo = makeBuffer(GL_ARRAY_BUFFER, cyl.vertices);
  gpu_->cylEbo = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, cyl.indices);
  glGenVertexArrays(1, &gpu_->emptyVao);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkErrors();
  initialized_ = true;
  return true;
}

void Renderer::setDetail(const Camera& camera, int h) {
  eye_ = camera.eye();
  pixelsPerRadian_ = 0.5f * h / std::tan(0.5f * camera.fovY * 3.14159265f / 180.f);
}

unsigned Renderer::takeGlErrors() {
  checkErrors();
  const unsigned e = errors_;
  errors_ = 0;
  return e;
}

void Renderer::checkErrors() {
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) errors_ = e;
}

Renderer::GpuObject& Renderer::upload(const draw::ObjectData& d) {
  std::unique_ptr<GpuObject>& slot = objects_[d.id];
  if (slot && slot->generation == d.generation) return *slot;
  if (slot) slot->release();
  else slot = std::make_unique<GpuObject>();
  GpuObject& g = *slot;
  g.generation = d.generation;

  const draw::SurfaceData& s = d.surface;
  if (!s.triangles.empty()) {
    glGenVertexArrays(1, &g.sVao);
    glBindVertexArray(g.sVao);
    g.sPos = makeBuffer(GL_ARRAY_BUFFER, s.positions);
    floatAttrib(0, 3, 0, 0);
    g.sNrm = makeBuffer(GL_ARRAY_BUFFER, s.normals);
    floatAttrib(1, 3, 0, 0);
    g.hasColors = !s.colors.empty();
    if (g.hasColors) {
      g.sCol = makeBuffer(GL_ARRAY_BUFFER, s.colors);
      floatAttrib(2, 4, 0, 0);
    }
    g.sTri = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, s.triangles);
    g.triIndices = GLsizei(s.triangles.size());
    glBindVertexArray(0);
    g.wireframe = s.wireframe;
    if (!s.edges.empty()) {
      glGenVertexArrays(1, &g.eVao);
      glBindVertexArray(g.eVao);
      glBindBuffer(GL_ARRAY_BUFFER, g.sPos);
      floatAttrib(0, 3, 0, 0);
      g.sEdge = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, s.edges);
      g.edgeIndices = GLsizei(s.edges.size());
      glBindVertexArray(0);
    }
  }

  const draw::ModelData& m = d.model;
  auto instanced = [&](GLuint& vao, GLuint& inst, GLuint meshVbo, GLuint meshEbo, const std::vector<draw::Instance>& v) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, meshVbo);
    floatAttrib(0, 3, 24, 0);
    floatAttrib(1, 3, 24, 12);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, meshEbo);
    inst = makeBuffer(GL_ARRAY_BUFFER, v);
    static_assert(sizeof(draw::Instance) == 80, "instance layout: 16 + 4 floats");
    for (GLuint i = 0; i < 5; ++i) {
      floatAttrib(2 + i, 4, sizeof(draw::Instance), 16 * i);
      glVertexAttribDivisor(2 + i, 1);
    }
    glBindVertexArray(0);
  };
  if (!m.balls.empty()) {
    instanced(g.bVao, g.bInst, gpu_->ballVbo, gpu_->ballEbo, m.balls);
    g.balls = GLsizei(m.balls.size());
  }
  if (!m.struts.empty()) {
    instanced(g.tVao, g.tInst, gpu_->cylVbo, gpu_->cylEbo, m.struts);
    g.struts = GLsizei(m.struts.size());
  }
  if (!m.panelVertices.empty()) {
    glGenVertexArrays(1, &g.pVao);
    glBindVertexArray(g.pVao);
    g.pVbo = makeBuffer(GL_ARRAY_BUFFER, m.panelVertices);
    floatAttrib(0, 3, 40, 0);
    floatAttrib(1, 3, 40, 12);
    floatAttrib(2, 4, 40, 24);
    g.pIds = makeBuffer(GL_ARRAY_BUFFER, m.panelOfVertex);
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, 0, nullptr);
    g.panelVertices = GLsizei(m.panelVertices.size() / 10);
    glBindVertexArray(0);
  }

  const draw::OverlayData& o = d.overlay;
  auto flat = [&](GLuint& vao, GLuint& vbo, const std::vector<float>& v, int stride) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    vbo = makeBuffer(GL_ARRAY_BUFFER, v);
    floatAttrib(0, 3, stride * 4, 0);
    floatAttrib(1, 4, stride * 4, 12);
    if (stride == 8) floatAttrib(2, 1, 32, 28);
    glBindVertexArray(0);
  };
  if (!o.points.empty()) {
    flat(g.oPtVao, g.oPt, o.points, 8);
    g.points = GLsizei(o.points.size() / 8);
  }
  if (!o.lines.empty()) {
    glGenVertexArrays(1, &g.oLnVao);
    glBindVertexArray(g.oLnVao);
    g.oLn = makeBuffer(GL_ARRAY_BUFFER, o.lines);
    floatAttrib(0, 3, 52, 0);
    floatAttrib(1, 3, 52, 12);
    floatAttrib(2, 4, 52, 24);
    floatAttrib(3, 3, 52, 40);
    glBindVertexArray(0);
    g.lineVertices = GLsizei(o.lines.size() / 13);
  }
  if (!o.triangles.empty()) {
    flat(g.oTrVao, g.oTr, o.triangles, 7);
    g.triVertices = GLsizei(o.triangles.size() / 7);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return g;
}

void Renderer::forgetOthers(const std::vector<const draw::ObjectData*>& objects) {
  std::set<int> keep;
  for (const draw::ObjectData* d : objects) keep.insert(d->id);
  for (auto it = objects_.begin(); it != objects_.end();)
    it = keep.count(it->first) ? std::next(it) : objects_.erase(it);
}

// Surfaces, balls and struts (and, in the pick pass, panels: they are pickable but translucent).
void Renderer::drawOpaque(const std::vector<const draw::ObjectData*>& objects, bool pickPass,
                          std::vector<std::pair<int, Hit::Part>>* pickSlots) {
  const Programs& p = *programs_;
  auto addSlot = [&](GLuint program, int id, Hit::Part part, bool primitiveId) {
    pickSlots->push_back({id, part});
    glUniform1ui(glGetUniformLocation(program, "uSlot"), GLuint(pickSlots->size()));
    glUniform1i(glGetUniformLocation(program, "uUsePrimitiveId"), primitiveId ? 1 : 0);
  };
  const GLuint meshProgram = pickPass ? p.meshPick : p.mesh;
  glUseProgram(meshProgram);
  setMatrix(meshProgram, "uView", view_);
  setMatrix(meshProgram, "uProj", proj_);
  for (const draw::ObjectData* d : objects) {
    GpuObject& g = upload(*d);
    if (!g.sVao) continue;
    glUseProgram(meshProgram);
    if (pickPass) addSlot(meshProgram, d->id, Hit::Part::SurfaceTriangle, true);
    const draw::Rgba c = draw::defaultSurfaceColor();
    glVertexAttrib4f(2, c[0], c[1], c[2], c[3]);  // used when the surface has no colour map
    glVertexAttribI4ui(3, 0, 0, 0, 0);
    if (g.wireframe) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.f, 1.f);
    }
    glBindVertexArray(g.sVao);
    glDrawElements(GL_TRIANGLES, g.triIndices, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (g.wireframe && g.eVao && !pickPass) {
      glUseProgram(p.flat);
      setMatrix(p.flat, "uView", view_);
      setMatrix(p.flat, "uProj", proj_);
      glUniform1f(glGetUniformLocation(p.flat, "uDepthOffset"), 0.f);
      glUniform1i(glGetUniformLocation(p.flat, "uRoundPoints"), 0);
      glVertexAttrib4f(1, 0.15f, 0.2f, 0.15f, 1.f);
      glVertexAttrib1f(2, 1.f);
      glBindVertexArray(g.eVao);
      glDrawElements(GL_LINES, g.edgeIndices, GL_UNSIGNED_INT, nullptr);
    }
  }
  const GLuint instProgram = pickPass ? p.instancePick : p.instance;
  glUseProgram(instProgram);
  setMatrix(instProgram, "uView", view_);
  setMatrix(instProgram, "uProj", proj_);
  for (const draw::ObjectData* d : objects) {
    GpuObject& g = upload(*d);
    // Level of detail: a model whose nearest ball is only a few pixels wide on screen gets the
    // coarse ball and six-sided struts (many tiny triangles are what a software rasteriser pays for).
    bool coarse = alwaysCoarse_ && !pickPass;
    if (!coarse && !d->model.balls.empty() && !d->bounds.empty()) {
      const float unit = QVector3D(d->model.balls[0].matrix[0], d->model.balls[0].matrix[1],
                                   d->model.balls[0].matrix[2]).length();  // world length of a lattice unit
      const float nearest = std::max((d->bounds.centre() - eye_).length() - d->bounds.radius(), 1e-6f);
      coarse = 1.2f * unit / nearest * pixelsPerRadian_ < kCoarseBallPixels;
    }
    if (g.bVao) {
      if (pickPass) addSlot(instProgram, d->id, Hit::Part::ModelBall, false);
      glBindVertexArray(g.bVao);
      if (coarse)
        glDrawElementsInstanced(GL_TRIANGLES, gpu_->coarseBallIndices, GL_UNSIGNED_INT,
                                reinterpret_cast<const void*>(gpu_->coarseBallOffset * sizeof(GLuint)), g.balls);
      else
        glDrawElementsInstanced(GL_TRIANGLES, gpu_->ballIndices, GL_UNSIGNED_INT, nullptr, g.balls);
    }
    if (g.tVao) {
      if (pickPass) addSlot(instProgram, d->id, Hit::Part::ModelStrut, false);
      glBindVertexArray(g.tVao);
      if (coarse)
        glDrawElementsInstanced(GL_TRIANGLES, gpu_->coarseCylIndices, GL_UNSIGNED_INT,
                                reinterpret_cast<const void*>(gpu_->coarseCylOffset * sizeof(GLuint)), g.struts);
      else
        glDrawElementsInstanced(GL_TRIANGLES, gpu_->cylIndices, GL_UNSIGNED_INT, nullptr, g.struts);
    }
  }
  if (pickPass) {
    glUseProgram(p.meshPick);
    for (const draw::ObjectData* d : objects) {
      GpuObject& g = upload(*d);
      if (!g.pVao) continue;
      addSlot(p.meshPick, d->id, Hit::Part::ModelPanel, false);
      glBindVertexArray(g.pVao);
      glDrawArrays(GL_TRIANGLES, 0, g.panelVertices);
    }
  }
  glBindVertexArray(0);
}

void Renderer::render(const std::vector<const draw::ObjectData*>& objects, const Camera& camera, int w, int h,
                      unsigned fbo, const Style& style, bool coarse) {
  if (!initialized_) return;
  alwaysCoarse_ = coarse;
  checkErrors();  // errors of whoever used the context before are not ours
  errors_ = 0;
  std::memcpy(view_, camera.viewMatrix().constData(), sizeof view_);
  std::memcpy(proj_, camera.projectionMatrix(float(w) / std::max(h, 1)).constData(), sizeof proj_);
  setDetail(camera, h);
  const Programs& p = *programs_;

  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, w, h);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(style.backgroundBottom.x(), style.backgroundBottom.y(), style.backgroundBottom.z(), 1.f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Background gradient, behind everything.
  glDisable(GL_DEPTH_TEST);
  glUseProgram(p.background);
  glUniform3f(glGetUniformLocation(p.background, "uTop"), style.backgroundTop.x(), style.backgroundTop.y(),
              style.backgroundTop.z());
  glUniform3f(glGetUniformLocation(p.background, "uBottom"), style.backgroundBottom.x(), style.backgroundBottom.y(),
              style.backgroundBottom.z());
  glBindVertexArray(gpu_->emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  drawOpaque(objects, false, nullptr);

  // Translucent panels: depth-tested against the opaque parts, not writing depth.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glUseProgram(p.mesh);
  setMatrix(p.mesh, "uView", view_);
  setMatrix(p.mesh, "uProj", proj_);
  for (const draw::ObjectData* d : objects) {
    GpuObject& g = upload(*d);
    if (!g.pVao) continue;
    glBindVertexArray(g.pVao);
    glDrawArrays(GL_TRIANGLES, 0, g.panelVertices);
  }

  // Overlays: translucent polygons, then segments and points; pulled towards the eye so they
  // win against the surface they lie on, or drawn on top.
  glUseProgram(p.flat);
  setMatrix(p.flat, "uView", view_);
  setMatrix(p.flat, "uProj", proj_);
  glUniform1f(glGetUniformLocation(p.flat, "uDepthOffset"), 0.002f);
  glUseProgram(p.segment);
  setMatrix(p.segment, "uView", view_);
  setMatrix(p.segment, "uProj", proj_);
  glUniform1f(glGetUniformLocation(p.segment, "uDepthOffset"), 0.002f);
  glUniform2f(glGetUniformLocation(p.segment, "uViewport"), float(w), float(h));
  glUseProgram(p.flat);
  if (style.overlaysOnTop) glDisable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  for (const draw::ObjectData* d : objects) {
    GpuObject& g = upload(*d);
    glVertexAttrib1f(2, 1.f);
    glUniform1i(glGetUniformLocation(p.flat, "uRoundPoints"), 0);
    if (g.oTrVao) {
      glBindVertexArray(g.oTrVao);
      glDrawArrays(GL_TRIANGLES, 0, g.triVertices);
    }
    if (g.oLnVao) {
      glUseProgram(p.segment);
      glBindVertexArray(g.oLnVao);
      glDrawArrays(GL_TRIANGLES, 0, g.lineVertices);
      glUseProgram(p.flat);
    }
    if (g.oPtVao) {
      glUniform1i(glGetUniformLocation(p.flat, "uRoundPoints"), 1);
      glBindVertexArray(g.oPtVao);
      glDrawArrays(GL_POINTS, 0, g.points);
    }
  }
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(0);
  checkErrors();
}

Renderer::Hit Renderer::pick(const std::vector<const draw::ObjectData*>& objects, const Camera& camera, int w, int h,
                             int x, int y, int radius) {
  Hit hit;
  if (!initialized_ || w <= 0 || h <= 0 || x < 0 || y < 0 || x >= w || y >= h) return hit;
  GLint previousFbo = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFbo);
  Gpu& g = *gpu_;
  if (!g.pickFbo || g.pickW != w || g.pickH != h) {
    if (!g.pickFbo) {
      glGenFramebuffers(1, &g.pickFbo);
      glGenTextures(1, &g.pickColor);
      glGenRenderbuffers(1, &g.pickDepth);
    }
    glBindTexture(GL_TEXTURE_2D, g.pickColor);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32UI, w, h, 0, GL_RG_INTEGER, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, g.pickDepth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, g.pickFbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.pickColor, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.pickDepth);
    g.pickW = w;
    g.pickH = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, g.pickFbo);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFbo));
    errors_ = GL_INVALID_FRAMEBUFFER_OPERATION;
    return hit;
  }
  const QMatrix4x4 view = camera.viewMatrix(), proj = camera.projectionMatrix(float(w) / h);
  std::memcpy(view_, view.constData(), sizeof view_);
  std::memcpy(proj_, proj.constData(), sizeof proj_);
  setDetail(camera, h);
  glViewport(0, 0, w, h);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  const GLuint zero[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, zero);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  std::vector<std::pair<int, Hit::Part>> pickSlots;
  drawOpaque(objects, true, &pickSlots);

  // Read a window around the pixel (GL rows count from the bottom) and take the nearest hit.
  const int glY = h - 1 - y;
  const int x0 = std::max(0, x - radius), x1 = std::min(w - 1, x + radius);
  const int y0 = std::max(0, glY - radius), y1 = std::min(h - 1, glY + radius);
  const int ww = x1 - x0 + 1, hh = y1 - y0 + 1;
  std::vector<GLuint> ids(size_t(2 * ww * hh));
  std::vector<float> depth(size_t(ww * hh));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x0, y0, ww, hh, GL_RG_INTEGER, GL_UNSIGNED_INT, ids.data());
  glReadPixels(x0, y0, ww, hh, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFbo));
  checkErrors();

  int best = -1, bestD2 = 0;
  for (int j = 0; j < hh; ++j)
    for (int i = 0; i < ww; ++i) {
      const int k = j * ww + i;
      if (ids[2 * k] == 0 || ids[2 * k] > pickSlots.size()) continue;
      const int dx = x0 + i - x, dy = y0 + j - glY, d2 = dx * dx + dy * dy;
      if (d2 > radius * radius) continue;
      if (best < 0 || d2 < bestD2) best = k, bestD2 = d2;
    }
  if (best < 0) return hit;
  const auto& s = pickSlots[ids[2 * best] - 1];
  hit.objectId = s.first;
  hit.part = s.second;
  hit.primitive = int(ids[2 * best + 1]);
  const int px = x0 + best % ww, py = y0 + best / ww;
  const QVector4D ndc(2.f * (px + 0.5f) / w - 1.f, 2.f * (py + 0.5f) / h - 1.f, 2.f * depth[size_t(best)] - 1.f, 1.f);
  const QVector4D world = (proj * view).inverted() * ndc;
  hit.worldPoint = world.toVector3DAffine();
  return hit;
}

}  // namespace studio
