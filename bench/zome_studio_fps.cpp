// Frame rate of Zome Studio's viewer (studio::GLViewer) on a model and its surface: shows the
// viewer at a fixed size, orbits the camera a little every frame and reports the frames per
// second (wall clock, window updates included) and the GL time per frame (frameRendered).
// Not a unit test; run under `xvfb-run -a` on a machine without a display (docs/benchmark.md).
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>

#include "studio/common/ObjectStore.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
#include "studio/viewer/GLViewer.hh"
#include "zome/io/bom.hpp"
#include "zome/io/model_json.hpp"
#include "zome/mesh_io.hpp"

namespace {

int usage(const char* error) {
  if (error) std::fprintf(stderr, "zome_studio_fps: %s\n", error);
  std::fprintf(error ? stderr : stdout,
               "usage: zome_studio_fps --model M.zome.json [--surface S.obj] [--frames N] [--size WxH] [--snapshot F.png]\n"
               "  --model M     the Zome model to draw (required)\n"
               "  --surface S   also draw this surface under the model\n"
               "  --frames N    frames to time after 10 warm-up frames (default 200)\n"
               "  --size WxH    viewer size in pixels (default 800x600)\n"
               "  --snapshot F  afterwards, write the front view (viewcontrol's home view) as PNG F\n");
  return error ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string modelPath, surfacePath, snapshotPath;
  int frames = 200, width = 800, height = 600;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "-h" || a == "--help") return usage(nullptr);
    const char* v = value();
    if (!v) return usage(("missing value after " + a).c_str());
    if (a == "--model") modelPath = v;
    else if (a == "--surface") surfacePath = v;
    else if (a == "--frames") frames = std::atoi(v);
    else if (a == "--snapshot") snapshotPath = v;
    else if (a == "--size") {
      if (std::sscanf(v, "%dx%d", &width, &height) != 2) return usage("--size takes WxH, e.g. 800x600");
    } else return usage(("unknown option " + a).c_str());
  }
  if (modelPath.empty()) return usage("--model is required");
  if (frames < 1 || frames > 100000) return usage("--frames must be in 1..100000");
  if (width < 16 || height < 16 || width > 8192 || height > 8192) return usage("--size must be within 16..8192");

  QApplication app(argc, argv);
  studio::ObjectStore store;
  try {
    if (!surfacePath.empty()) {
      auto s = std::make_unique<studio::SurfaceObject>();
      s->mesh = zome::readSurface(surfacePath);
      store.add(std::move(s));
    }
    auto m = std::make_unique<studio::ZomeModelObject>();
    m->model = zome::io::readModel(modelPath);
    store.add(std::move(m));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "zome_studio_fps: %s\n", e.what());
    return 1;
  }
  const auto* model = store.get<studio::ZomeModelObject>(store.ids().back());

  studio::GLViewer viewer;
  viewer.setObjectStore(&store);
  viewer.resize(width, height);
  viewer.show();
  std::vector<double> glMs;
  QObject::connect(&viewer, &studio::GLViewer::frameRendered, [&](double ms) { glMs.push_back(ms); });
  viewer.viewAll();
  for (int i = 0; i < 10; ++i) {  // warm-up: context, upload, shader compilation
    viewer.repaint();
    app.processEvents();
  }
  if (!viewer.lastError().isEmpty() || glMs.empty()) {
    std::fprintf(stderr, "zome_studio_fps: the viewer did not draw: %s\n",
                 viewer.lastError().isEmpty() ? "no frame (is there a display? use xvfb-run -a)"
                                              : viewer.lastError().toUtf8().constData());
    return 1;
  }
  glMs.clear();
  QElapsedTimer timer;
  timer.start();
  const std::clock_t cpu0 = std::clock();  // process CPU time: llvmpipe's threads run in this process
  for (int i = 0; i < frames; ++i) {
    viewer.camera().orbit(3.f, 1.f, height);
    viewer.repaint();
    app.processEvents();
  }
  const double wallMs = timer.nsecsElapsed() / 1e6;
  const double cpuMs = 1000.0 * double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::sort(glMs.begin(), glMs.end());
  const double median = glMs.empty() ? 0 : glMs[glMs.size() / 2];
  std::printf("%s\n", viewer.glInfo().toUtf8().constData());
  std::printf("model: %zu panels, %zu balls, %zu struts%s; viewer %dx%d\n", model->model.panels.size(),
              model->model.nodes.size(), zome::io::modelStruts(model->model).size(),
              surfacePath.empty() ? "" : " + its surface", width, height);
  std::printf("frames: %d in %.0f ms: %.1f frames/s (wall clock); GL time per frame median %.1f ms; "
              "CPU time per frame %.1f ms (all threads)\n",
              frames, wallMs, frames * 1000.0 / wallMs, median, cpuMs / frames);
  if (!snapshotPath.empty()) {
    viewer.viewHome();
    const QImage image = viewer.snapshot(width, height);
    if (image.isNull() || !image.save(QString::fromStdString(snapshotPath))) {
      std::fprintf(stderr, "zome_studio_fps: cannot write the snapshot %s\n", snapshotPath.c_str());
      return 1;
    }
  }
  return viewer.lastGlErrors() == 0 ? 0 : 1;
}
