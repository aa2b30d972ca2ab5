#pragma once
/// @file Job.hh
/// Long work on a worker thread with ProcessInterface-style progress and Cancel.
///
///   auto* job = new studio::Job("grow", "Growing the model", [=](studio::Job& j) { ...; j.setProgress(i, n); });
///   job->relayTo(this);        // the plugin's ProcessInterface signals show it in the status bar
///   job->start();
///   job->waitForFinished();    // nested event loop: the window repaints, queued events arrive
///
/// The function runs on a QThread; it must not touch objects or widgets (report through
/// EngineBridge or progress instead) and should poll cancelRequested(). An exception thrown by it
/// ends the job with its what() as errorText(); zome::Cancelled (or a cancel request) ends it as
/// cancelled. Signals are emitted on the thread the Job lives on (the GUI thread).
#include <atomic>
#include <functional>

#include <QObject>
#include <QString>

class QThread;

namespace studio {

class Job : public QObject {
  Q_OBJECT
public:
  using Work = std::function<void(Job&)>;
  enum class State { Waiting, Running, Succeeded, Failed, Cancelled };

  Job(QString id, QString description, Work work, QObject* parent = nullptr);
  /// Requests cancel and waits for the worker (the function should poll cancelRequested()).
  ~Job() override;

  /// The running or waiting job with this id (nullptr if none): for ProcessInterface::canceledJob.
  static Job* find(const QString& id);

  /// Connects this job's signals to `plugin`'s ProcessInterface signals (startJob, setJobState,
  /// finishJob), by name, where the plugin declares them.
  void relayTo(QObject* plugin);

  /// Starts the worker thread (once).
  void start();
  /// Spins a nested event loop until the job ends (returns at once if it already ended); true on success.
  bool waitForFinished();

  QString id() const { return id_; }
  QString description() const { return description_; }
  State state() const { return state_; }
  bool running() const { return state_ == State::Running; }
  bool succeeded() const { return state_ == State::Succeeded; }
  /// The exception text of a failed job ("" otherwise).
  QString errorText() const { return error_; }

  // ---- worker thread
  /// Thread-safe; emits progressChanged and setJobState on the job's thread (only when the value
  /// changes). A new `maximum` re-emits startJob with the new range (the host updates the bar).
  void setProgress(int value, int maximum);
  bool cancelRequested() const { return cancel_; }

public slots:
  /// Asks the work to stop (it ends as Cancelled when it returns or throws zome::Cancelled).
  void cancel();

signals:
  /// Emitted by start() with [0, 0] (a busy indicator) and again when setProgress brings a new maximum.
  void startJob(QString jobId, QString description, int min, int max, bool blocking);
  void setJobState(QString jobId, int value);
  void progressChanged(QString jobId, int value, int maximum);
  /// Emitted when the job ends, whatever the outcome.
  void finishJob(QString jobId);
  /// The same with the outcome: ok, and the error text ("" or "cancelled").
  void finished(QString jobId, bool ok, QString errorText);

private:
  void workerDone(State state, QString error);

  QString id_, description_;
  Work work_;
  QThread* thread_ = nullptr;
  State state_ = State::Waiting;
  QString error_;
  std::atomic<bool> cancel_{false};
  std::atomic<int> lastValue_{-1};
  int maximum_ = 0;  // GUI thread
};

}  // namespace studio
