#pragma once
/// @file EngineBridge.hh
/// The Qt side of the engine's zome::Observer: the engine calls the Observer on its worker
/// thread; the bridge re-emits each event as a Qt signal carrying a copy of the event struct, which
/// reaches receivers living on the GUI thread as a queued call (AutoConnection across threads),
/// so plugins draw events on the GUI thread without locks. Connect with a receiver (or context
/// object) that lives on the GUI thread: a lambda connected without one runs on the worker. Cancellation goes the other way:
/// requestCancel() (GUI thread) sets an atomic flag that cancelRequested() (worker) reads.
#include <atomic>

#include <QMetaType>
#include <QObject>
#include <QString>

#include "zome/events.hpp"

Q_DECLARE_METATYPE(zome::StartEvent)
Q_DECLARE_METATYPE(zome::SegmentEvent)
Q_DECLARE_METATYPE(zome::CandidateEvent)
Q_DECLARE_METATYPE(zome::FillEvent)
Q_DECLARE_METATYPE(zome::DeadlockEvent)
Q_DECLARE_METATYPE(zome::RepairEvent)
Q_DECLARE_METATYPE(zome::FinishedEvent)
Q_DECLARE_METATYPE(zome::ProgressEvent)
Q_DECLARE_METATYPE(zome::CompletedFillEvent)
Q_DECLARE_METATYPE(zome::SearchEvent)
Q_DECLARE_METATYPE(zome::RepairRefusedEvent)
Q_DECLARE_METATYPE(zome::SymmetryEvent)
Q_DECLARE_METATYPE(zome::MergeEvent)

namespace studio {

class Job;

class EngineBridge : public QObject, public zome::Observer {
  Q_OBJECT
public:
  /// Registers the event meta-types (needed for queued connections).
  explicit EngineBridge(QObject* parent = nullptr);

  // ---- GUI thread
  /// Deliver candidateTried events (expensive: millions per run). Default false.
  void setWantsCandidates(bool wants) { wantsCandidates_ = wants; }
  /// Ask the engine to stop at its next consistent state.
  void requestCancel() { cancel_ = true; }
  /// Clear the flag before the next run.
  void resetCancel() { cancel_ = false; }
  /// Also stop when this job is cancelled (nullptr = only requestCancel()). The job must outlive the run.
  void setJob(const Job* job) { job_ = job; }

  // ---- zome::Observer (worker thread)
  bool wantsCandidates() const override { return wantsCandidates_; }
  bool cancelRequested() override;
  void started(const zome::StartEvent& e) override { emit startedEvent(e); }
  void segmentChosen(const zome::SegmentEvent& e) override { emit segmentChosenEvent(e); }
  void candidateTried(const zome::CandidateEvent& e) override { emit candidateTriedEvent(e); }
  void fillCommitted(const zome::FillEvent& e) override { emit fillCommittedEvent(e); }
  void deadlock(const zome::DeadlockEvent& e) override { emit deadlockEvent(e); }
  void repaired(const zome::RepairEvent& e) override { emit repairedEvent(e); }
  void nodeFinished(const zome::FinishedEvent& e) override { emit nodeFinishedEvent(e); }
  void progress(const zome::ProgressEvent& e) override { emit progressEvent(e); }
  void fillCompleted(const zome::CompletedFillEvent& e) override { emit fillCompletedEvent(e); }
  void fillSearched(const zome::SearchEvent& e) override { emit fillSearchedEvent(e); }
  void repairRefused(const zome::RepairRefusedEvent& e) override { emit repairRefusedEvent(e); }
  void trianglesMerged(const zome::MergeEvent& e) override { emit trianglesMergedEvent(e); }
  void symmetryChain(const zome::SymmetryEvent& e) override { emit symmetryChainEvent(e); }
  void finished(const zome::ProgressEvent& e, const std::string& reason) override {
    emit finishedEvent(e, QString::fromStdString(reason));
  }

signals:
  /// The growth is about to place its first panel (b0, transform, start point, seed vertex).
  void startedEvent(zome::StartEvent event);
  void segmentChosenEvent(zome::SegmentEvent event);
  void candidateTriedEvent(zome::CandidateEvent event);
  void fillCommittedEvent(zome::FillEvent event);
  void deadlockEvent(zome::DeadlockEvent event);
  void repairedEvent(zome::RepairEvent event);
  void nodeFinishedEvent(zome::FinishedEvent event);
  void progressEvent(zome::ProgressEvent event);
  void fillCompletedEvent(zome::CompletedFillEvent event);
  void fillSearchedEvent(zome::SearchEvent event);
  void repairRefusedEvent(zome::RepairRefusedEvent event);
  void trianglesMergedEvent(zome::MergeEvent event);
  void symmetryChainEvent(zome::SymmetryEvent event);
  /// The run ended: "done", "time limit", "step limit" or "cancelled".
  void finishedEvent(zome::ProgressEvent event, QString reason);

private:
  std::atomic<bool> wantsCandidates_{false};
  std::atomic<bool> cancel_{false};
  std::atomic<const Job*> job_{nullptr};
};

}  // namespace studio
