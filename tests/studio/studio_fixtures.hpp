#pragma once
// Helpers of the studio tests: run zome-studio in batch mode in a scratch folder, read files.
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

namespace studio_test {

struct RunResult {
  int exitCode = -1;
  bool crashed = false;
  QString out, err;
};

inline QByteArray slurp(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline void writeText(const QString& path, const QString& text) {
  QFile f(path);
  f.open(QIODevice::WriteOnly | QIODevice::Truncate);
  f.write(text.toUtf8());
}

/// Runs `program args` in `dir` (headless unless `display`), waiting at most 120 s.
inline RunResult runProgram(const QString& program, const QStringList& args, const QString& dir, bool headless = true) {
  QProcess p;
  p.setWorkingDirectory(dir);
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  if (headless) {
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.remove("DISPLAY");
  }
  env.insert("ZOME_STUDIO_PLUGIN_PATH", ZOME_STUDIO_PLUGINS);
  p.setProcessEnvironment(env);
  p.start(program, args);
  RunResult r;
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    r.err = "timeout";
    return r;
  }
  r.crashed = p.exitStatus() != QProcess::NormalExit;
  r.exitCode = p.exitCode();
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

/// A scratch folder holding copies of the test models and the given scripts (scripts use
/// relative paths: grid3x2.zome.json, example.zome.json, surface.obj).
class Scratch {
public:
  Scratch() {
    QFile::copy(ZOME_TEST_DATA "/export/grid3x2.zome.json", path("grid3x2.zome.json"));
    QFile::copy(ZOME_TEST_DATA "/export/bad_edge.zome.json", path("bad_edge.zome.json"));
    QFile::copy(ZOME_TEST_DATA "/models/example.zome.json", path("example.zome.json"));
  }
  /// Also copies a bundled surface as surface.off.
  void addSurface() { QFile::copy(ZOME_MESHES "/nefertiti_disk.off", path("surface.off")); }
  QString path(const QString& name) const { return QDir(dir_.path()).filePath(name); }
  QString dir() const { return dir_.path(); }
  /// Copies a script from tests/studio/scripts (or an absolute path) into the folder; returns its name.
  QString addScript(const QString& source) {
    const QString from = QDir::isAbsolutePath(source) ? source : QString(ZOME_STUDIO_SCRIPTS "/") + source;
    const QString name = QFileInfo(from).fileName();
    QFile::copy(from, path(name));
    return name;
  }
  RunResult studio(const QStringList& args, bool headless = true) const { return runProgram(ZOME_STUDIO, args, dir(), headless); }

private:
  QTemporaryDir dir_;
};

}  // namespace studio_test
