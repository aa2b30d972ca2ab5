#pragma once
/// @file window_fixture.hpp
/// What the tests of Zome Studio's real window share (tests/studio/gui, Plugin-ZomeSymmetry's
/// window test): one studio::Host with its window shown, plugin slots called by their script
/// names, where the viewer's camera puts a world point, and the viewer's frame. Header-only: each
/// window test is one translation unit linked with gui_test_main.cpp.
#include <memory>

#include <QImage>
#include <QPainter>
#include <QMetaObject>
#include <QPointF>
#include <QTest>
#include <QVector3D>
#include <QVector4D>
#include <QWidget>
#include <Eigen/Core>
#include <gtest/gtest.h>

#include "Host.hh"
#include "PluginManager.hh"
#include "studio/viewer/GLViewer.hh"

extern bool guiHaveDisplay;  // gui_test_main.cpp

#define REQUIRE_DISPLAY() \
  if (!guiHaveDisplay) GTEST_SKIP() << "no X display (run under xvfb-run -a)"

namespace window_test {

// One host for the whole process: plugin instances are process-wide (QPluginLoader). It goes
// before the QApplication does (a gtest environment's TearDown).
inline std::unique_ptr<studio::Host> hostInstance;
struct HostEnvironment : ::testing::Environment {
  void TearDown() override { hostInstance.reset(); }
};
inline const ::testing::Environment* const kHostEnvironment =
    ::testing::AddGlobalTestEnvironment(new HostEnvironment);

inline studio::Host& host() {
  if (!hostInstance) {
    hostInstance = std::make_unique<studio::Host>(/*batch=*/false);
    QWidget* window = hostInstance->window();
    window->resize(1280, 800);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window));
    window->activateWindow();
    EXPECT_TRUE(QTest::qWaitForWindowActive(window));
  }
  return *hostInstance;
}

inline QObject* plugin(const char* rpcName) {
  const studio::PluginInfo* p = host().plugins().find(rpcName);
  return p ? p->plugin : nullptr;
}

/// A plugin's slot called as a script would (rpcName.slot(args...)), returning its value.
template <class R, class... A>
R call(const char* rpcName, const char* slot, A... args) {
  R r{};
  EXPECT_TRUE(QMetaObject::invokeMethod(plugin(rpcName), slot, Qt::DirectConnection,
                                        QReturnArgument<R>(QMetaType::typeName(qMetaTypeId<R>()), r), args...))
      << slot;
  return r;
}

inline studio::GLViewer* viewer() { return qobject_cast<studio::GLViewer*>(host().viewerWidget()); }

/// Where the viewer's camera puts a world point, in widget pixels (origin top left): the camera's
/// own matrices, so the expectation does not go through the ID pass that picking renders.
inline QPointF project(const QVector3D& p) {
  studio::GLViewer* v = viewer();
  const studio::Camera& c = v->camera();
  const QVector4D clip = c.projectionMatrix(float(v->width()) / float(v->height())) * c.viewMatrix() * QVector4D(p, 1);
  return {(clip.x() / clip.w() + 1) * 0.5 * v->width(), (1 - clip.y() / clip.w()) * 0.5 * v->height()};
}
inline QPointF project(const Eigen::Vector3d& p) { return project(QVector3D(float(p.x()), float(p.y()), float(p.z()))); }

/// The viewer's frame once the store's change signals have reached it and it has repainted.
inline QImage frame() {
  QTest::qWait(60);
  return viewer()->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

/// The whole window as a person sees it: the widgets, with the viewer's frame where it is (the
/// viewer is a native GL window, which QWidget::grab does not see).
inline QImage windowImage(QWidget& window) {
  QImage image = window.grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  painter.drawImage(viewer()->mapTo(&window, QPoint(0, 0)), viewer()->grabFramebuffer());
  return image;
}

}  // namespace window_test
