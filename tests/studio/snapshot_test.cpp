// Snapshots in batch mode under xvfb-run -a (Mesa's software OpenGL): the Zome model shows Zome
// blue and yellow struts and white balls where it is drawn; a surface fills the middle of the view.
#include <gtest/gtest.h>

#include <QImage>
#include <QStandardPaths>

#include "studio_fixtures.hpp"

using namespace studio_test;

namespace {

struct ColourCounts {
  int blue = 0, yellow = 0, white = 0, background = 0;
};

// Classifies by hue, not exact values: the viewer shades the palette colours.
ColourCounts countColours(const QImage& image) {
  ColourCounts n;
  for (int y = 0; y < image.height(); ++y) {
    const QColor edge = image.pixelColor(0, y);  // the background is a vertical gradient
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      const int r = c.red(), g = c.green(), b = c.blue();
      if (b - r > 100 && b - g > 30) ++n.blue;
      else if (r - b > 100 && g - b > 60) ++n.yellow;
      else if (r > 200 && g > 200 && b > 200 && std::abs(r - b) < 12 && std::abs(r - g) < 12) ++n.white;
      if (std::abs(r - edge.red()) < 6 && std::abs(g - edge.green()) < 6 && std::abs(b - edge.blue()) < 6) ++n.background;
    }
  }
  return n;
}

}  // namespace

TEST(Snapshot, ModelAndSurfaceUnderXvfb) {
#ifndef ZOME_STUDIO_HAVE_VIEWER
  GTEST_SKIP() << "built without the viewer (ZOME_STUDIO_VIEWER=OFF)";
#else
  const QString xvfb = QStandardPaths::findExecutable("xvfb-run");
  if (xvfb.isEmpty()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs it)";
  Scratch scratch;
  scratch.addSurface();
  const RunResult r = runProgram(xvfb, {"-a", ZOME_STUDIO, "-b", scratch.addScript("snapshot.ofs")}, scratch.dir(), false);
  ASSERT_FALSE(r.crashed);
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();

  const QImage model(scratch.path("model.000.png"));
  ASSERT_FALSE(model.isNull()) << "model.000.png";
  EXPECT_EQ(model.size(), QSize(400, 300));
  const ColourCounts m = countColours(model);
  const int total = 400 * 300;
  EXPECT_GT(m.blue, total / 200) << "blue struts";
  EXPECT_GT(m.yellow, total / 400) << "yellow struts";
  EXPECT_GT(m.white, total / 400) << "white balls";
  EXPECT_GT(m.background, total / 4) << "the model does not fill the view";

  const QImage surface(scratch.path("surface.000.png"));
  ASSERT_FALSE(surface.isNull()) << "surface.000.png";
  EXPECT_EQ(surface.size(), QSize(320, 240));  // resizeViewers sets the default size
  const QColor corner = surface.pixelColor(0, 0), centre = surface.pixelColor(160, 120);
  EXPECT_GT(std::abs(centre.red() - corner.red()) + std::abs(centre.green() - corner.green()) +
                std::abs(centre.blue() - corner.blue()),
            30)
      << "the surface covers the centre of the view";
  const ColourCounts s = countColours(surface);
  EXPECT_EQ(s.blue + s.yellow, 0) << "no Zome struts without a model";
  EXPECT_EQ(QImage(scratch.path("surface.001.png")).size(), QSize(160, 120));
#endif
}
