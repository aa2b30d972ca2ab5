#pragma once
/// @file ProcessInterface.hh
/// Long-running work shown in the status bar with a progress bar and Cancel (OpenFlipper's
/// ProcessInterface). studio::Job (studio/common/Job.hh) runs the work on a worker thread and
/// relays its progress to these signals (Job::relayTo); Cancel reaches the plugin as
/// canceledJob(jobId), which should call Job::find(jobId)->cancel().
#include <QString>
#include <QtPlugin>

class ProcessInterface {
public:
  virtual ~ProcessInterface() {}

signals:
  /// A job starts; the range [min, max] of setJobState (min == max: busy indicator).
  virtual void startJob(QString /*jobId*/, QString /*description*/, int /*min*/, int /*max*/,
                        bool /*blocking*/ = false) {}
  virtual void setJobState(QString /*jobId*/, int /*value*/) {}
  virtual void setJobName(QString /*jobId*/, QString /*name*/) {}
  virtual void setJobDescription(QString /*jobId*/, QString /*text*/) {}
  /// The job was cancelled (by the plugin itself).
  virtual void cancelJob(QString /*jobId*/) {}
  /// The job ended (successfully or not).
  virtual void finishJob(QString /*jobId*/) {}

private slots:
  /// The user pressed Cancel for this job.
  virtual void canceledJob(QString /*jobId*/) {}
};

Q_DECLARE_INTERFACE(ProcessInterface, "OpenFlipper.ProcessInterface/1.0")
