#include "Logger.hh"

#include <cstdio>

namespace studio {

Logger& Logger::instance() {
  static Logger logger;
  return logger;
}

void Logger::log(Logtype type, const QString& source, const QString& message) {
  if (type == LOGERR) ++errors_;
  emit messageLogged(type, source, message);
  const QByteArray text = message.toLocal8Bit();
  switch (type) {
    case LOGERR:
      if (console_ || batch_) std::fprintf(stderr, "error: %s\n", text.constData());
      break;
    case LOGWARN:
      if (console_ || batch_) std::fprintf(stderr, "warning: %s\n", text.constData());
      break;
    case LOGOUT:
      if (console_ || batch_) std::fprintf(stdout, "%s\n", text.constData());
      break;
    case LOGINFO:
    case LOGSTATUS:
      if (console_) std::fprintf(stdout, "%s\n", text.constData());
      break;
  }
  std::fflush(type == LOGERR || type == LOGWARN ? stderr : stdout);
}

void Logger::scriptError(const QString& text) {
  ++errors_;
  emit messageLogged(LOGERR, QStringLiteral("Script"), text);
  std::fprintf(stderr, "%s\n", text.toLocal8Bit().constData());
  std::fflush(stderr);
}

void hostLog(Logtype type, const QString& message) { Logger::instance().log(type, QStringLiteral("Core"), message); }

}  // namespace studio
