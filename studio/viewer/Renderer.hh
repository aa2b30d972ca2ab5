#pragma once
/// @file Renderer.hh
/// The GL side of the viewer, one instance per GL context: uploads draw::ObjectData (refreshed
/// when an object's generation changes), draws a frame into a framebuffer, and answers picks
/// with an ID pass into an offscreen integer framebuffer. Every call needs the context current.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <QVector3D>

#include "Camera.hh"
#include "DrawData.hh"

namespace studio {

class Renderer {
public:
  /// What is under a pixel, straight from the ID pass.
  struct Hit {
    enum class Part { None, SurfaceTriangle, ModelBall, ModelStrut, ModelPanel };
    int objectId = 0;
    Part part = Part::None;
    int primitive = -1;   ///< triangle index (surfaces), node, strut or panel index (models)
    QVector3D worldPoint; ///< the depth-buffer point under the pixel
  };

  struct Style {
    QVector3D backgroundTop{0.80f, 0.85f, 0.92f};
    QVector3D backgroundBottom{0.98f, 0.98f, 0.99f};
    bool overlaysOnTop = false;  ///< overlays ignore depth (default: depth-tested, pulled towards the eye)
  };

  Renderer();
  ~Renderer();  ///< frees GL objects: the context must be current
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// glewInit (after the context exists), shaders, shared meshes. False with `error` set on failure.
  bool initialize(std::string* error);
  bool initialized() const { return initialized_; }
  /// "OpenGL <version>, <renderer>" of the current context.
  static std::string glDescription();

  /// Draws `objects` into framebuffer `fbo` (0 or the widget's default FBO) of size w × h pixels.
  /// `coarse`: every ball and strut coarse (a live animation on software GL, whose frames are bound
  /// by the balls' vertices); otherwise by their size on screen.
  void render(const std::vector<const draw::ObjectData*>& objects, const Camera& camera, int w, int h,
              unsigned fbo, const Style& style, bool coarse = false);
  /// ID pass at pixel (x, y) (origin top left) of a w × h viewport; the nearest hit within
  /// `radius` pixels wins (thin struts are easier to hit).
  Hit pick(const std::vector<const draw::ObjectData*>& objects, const Camera& camera, int w, int h, int x, int y,
           int radius = 0);
  /// Drops the GPU copies of objects not in `objects`.
  void forgetOthers(const std::vector<const draw::ObjectData*>& objects);
  /// GL errors seen since the last call (0 = none); clears the record.
  unsigned takeGlErrors();

private:
  struct Gpu;
  struct Programs;
  struct GpuObject;
  GpuObject& upload(const draw::ObjectData& d);
  void drawOpaque(const std::vector<const draw::ObjectData*>& objects, bool pickPass,
                  std::vector<std::pair<int, Hit::Part>>* pickSlots);
  void checkErrors();
  /// Eye and screen scale of the frame being drawn (for the level of detail).
  void setDetail(const Camera& camera, int viewportHeight);
  /// Below this radius in pixels, balls and struts are drawn coarse.
  static constexpr float kCoarseBallPixels = 5.f;

  bool initialized_ = false;
  std::unique_ptr<Programs> programs_;
  std::unique_ptr<Gpu> gpu_;
  std::map<int, std::unique_ptr<GpuObject>> objects_;
  unsigned errors_ = 0;
  float view_[16], proj_[16];
  QVector3D eye_;
  float pixelsPerRadian_ = 1.f;
  bool alwaysCoarse_ = false;  // of the frame being drawn (render's `coarse`)
};

}  // namespace studio
