#include "studio/common/EngineBridge.hh"

#include "studio/common/Job.hh"

namespace studio {

EngineBridge::EngineBridge(QObject* parent) : QObject(parent) {
  qRegisterMetaType<zome::StartEvent>();
  qRegisterMetaType<zome::MergeEvent>();
  qRegisterMetaType<zome::SegmentEvent>();
  qRegisterMetaType<zome::CandidateEvent>();
  qRegisterMetaType<zome::FillEvent>();
  qRegisterMetaType<zome::DeadlockEvent>();
  qRegisterMetaType<zome::RepairEvent>();
  qRegisterMetaType<zome::FinishedEvent>();
  qRegisterMetaType<zome::ProgressEvent>();
  qRegisterMetaType<zome::CompletedFillEvent>();
  qRegisterMetaType<zome::SearchEvent>();
  qRegisterMetaType<zome::RepairRefusedEvent>();
  qRegisterMetaType<zome::SymmetryEvent>();
}

bool EngineBridge::cancelRequested() {
  if (cancel_) return true;
  const Job* job = job_;
  return job && job->cancelRequested();
}

}  // namespace studio
