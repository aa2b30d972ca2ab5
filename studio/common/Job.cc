#include "studio/common/Job.hh"

#include <exception>

#include <QEventLoop>
#include <QHash>
#include <QThread>

#include "zome/error.hpp"

namespace studio {

namespace {
// GUI-thread registry for Job::find (jobs are created and destroyed on the GUI thread).
QHash<QString, Job*>& registry() {
  static QHash<QString, Job*> jobs;
  return jobs;
}
}  // namespace

Job::Job(QString id, QString description, Work work, QObject* parent)
    : QObject(parent), id_(std::move(id)), description_(std::move(description)), work_(std::move(work)) {
  registry().insert(id_, this);
}

Job::~Job() {
  if (registry().value(id_) == this) registry().remove(id_);
  if (thread_) {
    cancel_ = true;
    thread_->wait();
    delete thread_;
  }
}

Job* Job::find(const QString& id) { return registry().value(id, nullptr); }

void Job::relayTo(QObject* plugin) {
  const QMetaObject* meta = plugin->metaObject();
  auto has = [meta](const char* signature) {
    return meta->indexOfSignal(QMetaObject::normalizedSignature(signature).constData()) >= 0;
  };
  if (has("startJob(QString,QString,int,int,bool)"))
    connect(this, SIGNAL(startJob(QString, QString, int, int, bool)), plugin,
            SIGNAL(startJob(QString, QString, int, int, bool)));
  if (has("setJobState(QString,int)"))
    connect(this, SIGNAL(setJobState(QString, int)), plugin, SIGNAL(setJobState(QString, int)));
  if (has("finishJob(QString)")) connect(this, SIGNAL(finishJob(QString)), plugin, SIGNAL(finishJob(QString)));
}

void Job::start() {
  if (state_ != State::Waiting) return;
  state_ = State::Running;
  emit startJob(id_, description_, 0, maximum_, false);
  thread_ = QThread::create([this] {
    State result = State::Succeeded;
    QString error;
    try {
      work_(*this);
      if (cancel_) result = State::Cancelled;
    } catch (const zome::Cancelled&) {
      result = State::Cancelled;
    } catch (const std::exception& e) {
      result = cancel_ ? State::Cancelled : State::Failed;
      error = QString::fromUtf8(e.what());
    } catch (...) {
      result = State::Failed;
      error = QStringLiteral("unknown exception");
    }
    // The job outlives its thread (~Job waits for it), so queuing onto it is safe.
    QMetaObject::invokeMethod(this, [this, result, error] { workerDone(result, error); }, Qt::QueuedConnection);
  });
  thread_->start();
}

void Job::workerDone(State state, QString error) {
  if (state == State::Cancelled && error.isEmpty()) error = QStringLiteral("cancelled");
  state_ = state;
  error_ = error;
  if (thread_) thread_->wait();  // the lambda has returned or is returning
  emit setJobState(id_, lastValue_ < 0 ? 0 : int(lastValue_));
  emit finishJob(id_);
  emit finished(id_, state_ == State::Succeeded, error_);
}

bool Job::waitForFinished() {
  if (state_ == State::Waiting) start();
  if (state_ == State::Running) {
    QEventLoop loop;
    connect(this, &Job::finished, &loop, &QEventLoop::quit);
    if (state_ == State::Running) loop.exec();
  }
  return state_ == State::Succeeded;
}

void Job::setProgress(int value, int maximum) {
  if (lastValue_.exchange(value) == value) return;
  QMetaObject::invokeMethod(this, [this, value, maximum] {
    if (maximum != maximum_) {  // a new range: announce it again (the host updates the job's bar)
      maximum_ = maximum;
      emit startJob(id_, description_, 0, maximum_, false);
    }
    emit progressChanged(id_, value, maximum);
    emit setJobState(id_, value);
  }, Qt::QueuedConnection);
}

void Job::cancel() { cancel_ = true; }

}  // namespace studio
