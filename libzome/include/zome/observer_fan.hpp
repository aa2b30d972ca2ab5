#pragma once
/// @file observer_fan.hpp
/// One Observer that forwards every event to several (e.g. the CLI's progress line and a trace
/// recorder). Candidate events go only to the observers that want them.
#include <vector>

#include "zome/events.hpp"

namespace zome {

class ObserverFan : public Observer {
public:
  /// Null pointers are skipped; the observers must outlive the fan.
  explicit ObserverFan(std::vector<Observer*> observers) {
    for (Observer* o : observers)
      if (o) list_.push_back(o);
  }
  bool wantsCandidates() const override {
    for (Observer* o : list_)
      if (o->wantsCandidates()) return true;
    return false;
  }
  bool cancelRequested() override {
    bool cancel = false;
    for (Observer* o : list_) cancel = o->cancelRequested() || cancel;  // poll every one
    return cancel;
  }
  void started(const StartEvent& e) override { each(&Observer::started, e); }
  void segmentChosen(const SegmentEvent& e) override { each(&Observer::segmentChosen, e); }
  void candidateTried(const CandidateEvent& e) override {
    for (Observer* o : list_)
      if (o->wantsCandidates()) o->candidateTried(e);
  }
  void fillCompleted(const CompletedFillEvent& e) override {
    for (Observer* o : list_)
      if (o->wantsCandidates()) o->fillCompleted(e);
  }
  void fillSearched(const SearchEvent& e) override { each(&Observer::fillSearched, e); }
  void fillCommitted(const FillEvent& e) override { each(&Observer::fillCommitted, e); }
  void deadlock(const DeadlockEvent& e) override { each(&Observer::deadlock, e); }
  void repaired(const RepairEvent& e) override { each(&Observer::repaired, e); }
  void repairRefused(const RepairRefusedEvent& e) override { each(&Observer::repairRefused, e); }
  void trianglesMerged(const MergeEvent& e) override { each(&Observer::trianglesMerged, e); }
  void nodeFinished(const FinishedEvent& e) override { each(&Observer::nodeFinished, e); }
  void symmetryChain(const SymmetryEvent& e) override { each(&Observer::symmetryChain, e); }
  void progress(const ProgressEvent& e) override { each(&Observer::progress, e); }
  void finished(const ProgressEvent& e, const std::string& reason) override {
    for (Observer* o : list_) o->finished(e, reason);
  }

private:
  template <class E>
  void each(void (Observer::*f)(const E&), const E& e) {
    for (Observer* o : list_) (o->*f)(e);
  }
  std::vector<Observer*> list_;
};

}  // namespace zome
