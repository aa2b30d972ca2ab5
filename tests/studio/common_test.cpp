// studio/common: the object store's ids, jobs on worker threads (progress, cancel, errors,
// waiting in a nested event loop) and the engine bridge's queued delivery to the GUI thread.
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <QCoreApplication>
#include <QEventLoop>
#include <QPoint>
#include <QSignalSpy>
#include <QThread>
#include <QTimer>

#include "studio/common/EngineBridge.hh"
#include "studio/common/Job.hh"
#include "studio/common/ObjectStore.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/error.hpp"

using namespace studio;

TEST(ObjectStore, IdsStartAtOneAndAreNeverReused) {
  ObjectStore store;
  QSignalSpy added(&store, &ObjectStore::objectAdded), removed(&store, &ObjectStore::objectRemoved),
      cleared(&store, &ObjectStore::allCleared), changed(&store, &ObjectStore::objectChanged);
  const int a = store.add(std::make_unique<SurfaceObject>());
  const int b = store.add(std::make_unique<ZomeModelObject>());
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(store.get(a)->id(), a);
  EXPECT_NE(store.get<SurfaceObject>(a), nullptr);
  EXPECT_EQ(store.get<ZomeModelObject>(a), nullptr);  // wrong type
  EXPECT_TRUE(store.remove(b));
  EXPECT_FALSE(store.remove(b));
  EXPECT_EQ(store.get(b), nullptr);
  EXPECT_EQ(store.add(std::make_unique<ZomeModelObject>()), 3);
  store.clear();
  EXPECT_EQ(store.size(), 0);
  EXPECT_EQ(store.add(std::make_unique<ZomeModelObject>()), 4);
  store.notifyChanged(4);
  store.notifyChanged(99);  // no such object: no signal
  EXPECT_EQ(added.count(), 4);
  EXPECT_EQ(removed.count(), 1);
  EXPECT_EQ(cleared.count(), 1);
  EXPECT_EQ(changed.count(), 1);
}

TEST(ObjectStore, FindsObjectsByFileNameAndPluginFunctionsSeeTheStore) {
  ObjectStore store;
  PluginFunctions::setObjectStore(&store);
  auto surface = std::make_unique<SurfaceObject>();
  surface->fileName = "/data/bunny.obj";
  surface->name = "bunny.obj";
  const int s = store.add(std::move(surface));
  const int m = PluginFunctions::addZomeModel(zome::ZomeModel{}, "grown", s);
  EXPECT_EQ(store.findByFileName("/data/bunny.obj"), s);
  EXPECT_EQ(store.findByFileName("bunny.obj"), s);
  EXPECT_EQ(store.findByFileName("grown"), m);  // created objects by name
  EXPECT_EQ(store.findByFileName("other.obj"), -1);
  EXPECT_EQ(PluginFunctions::surface(s), store.get(s));
  EXPECT_EQ(PluginFunctions::zomeModel(s), nullptr);
  ASSERT_NE(PluginFunctions::zomeModel(m), nullptr);
  EXPECT_EQ(PluginFunctions::zomeModel(m)->sourceSurfaceId, s);
  EXPECT_EQ(PluginFunctions::objectIds(), (std::vector<int>{s, m}));
  EXPECT_EQ(PluginFunctions::objectIds(DATA_ZOME_MODEL), (std::vector<int>{m}));
  BaseObject* o = nullptr;
  EXPECT_TRUE(PluginFunctions::getObject(m, o));
  EXPECT_FALSE(PluginFunctions::getObject(42, o));
  EXPECT_EQ(o, nullptr);
  EXPECT_TRUE(PluginFunctions::deleteObject(m));
  // Without a viewer the viewer functions are harmless defaults.
  EXPECT_EQ(PluginFunctions::actionMode(), ActionMode::Move);
  EXPECT_FALSE(PluginFunctions::pick(QPoint(1, 1)).hit());
  PluginFunctions::updateView();
  PluginFunctions::setObjectStore(nullptr);
}

TEST(Job, WaitForFinishedKeepsTheEventLoopRunning) {
  std::atomic<bool> release{false};
  Job job("wait", "waits for the GUI thread", [&](Job& j) {
    for (int i = 0; i <= 10 && !release; ++i) {
      j.setProgress(i, 10);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  QSignalSpy started(&job, &Job::startJob), progress(&job, &Job::progressChanged), finished(&job, &Job::finished);
  // Only a running event loop can release the worker: waitForFinished must spin one.
  QTimer::singleShot(50, [&] { release = true; });
  job.start();
  EXPECT_TRUE(job.running());
  EXPECT_TRUE(job.waitForFinished());
  EXPECT_TRUE(job.succeeded());
  EXPECT_EQ(finished.count(), 1);
  EXPECT_GE(started.count(), 1);
  EXPECT_GE(progress.count(), 1);
  EXPECT_EQ(started.last().at(3).toInt(), 10);  // the range the work announced
  EXPECT_TRUE(job.waitForFinished());            // returns at once when done
}

TEST(Job, ExceptionsAndCancelEndTheJob) {
  Job failing("fail", "throws", [](Job&) { throw std::runtime_error("surface.obj: face 3 is degenerate"); });
  EXPECT_FALSE(failing.waitForFinished());
  EXPECT_EQ(failing.state(), Job::State::Failed);
  EXPECT_EQ(failing.errorText(), "surface.obj: face 3 is degenerate");

  Job cancelled("cancel", "polls", [](Job& j) {
    while (!j.cancelRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    throw zome::Cancelled("cancelled at a consistent state");
  });
  EXPECT_EQ(Job::find("cancel"), &cancelled);  // how ProcessInterface::canceledJob finds it
  cancelled.start();
  QTimer::singleShot(10, &cancelled, &Job::cancel);
  EXPECT_FALSE(cancelled.waitForFinished());
  EXPECT_EQ(cancelled.state(), Job::State::Cancelled);
  EXPECT_EQ(cancelled.errorText(), "cancelled");
  EXPECT_EQ(Job::find("nope"), nullptr);
}

TEST(Job, DestroyingARunningJobCancelsAndJoinsIt) {
  std::atomic<bool> sawCancel{false};
  {
    Job job("destroy", "polls", [&](Job& j) {
      while (!j.cancelRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      sawCancel = true;
    });
    job.start();
  }
  EXPECT_TRUE(sawCancel);
  EXPECT_EQ(Job::find("destroy"), nullptr);
}

TEST(EngineBridge, EventsFromAWorkerArriveQueuedOnTheGuiThread) {
  EngineBridge bridge;
  QObject receiver;  // lives on the GUI thread, as a plugin does: its slots run there
  QThread* gui = QThread::currentThread();
  std::vector<long> steps;
  QString reason;
  long seed = 0;
  bool allOnGui = true;
  QObject::connect(&bridge, &EngineBridge::startedEvent, &receiver, [&](zome::StartEvent e) {
    allOnGui &= QThread::currentThread() == gui;
    seed = e.seedVertex;
  });
  QObject::connect(&bridge, &EngineBridge::fillCommittedEvent, &receiver, [&](zome::FillEvent e) {
    allOnGui &= QThread::currentThread() == gui;
    steps.push_back(e.step);
  });
  QObject::connect(&bridge, &EngineBridge::finishedEvent, &receiver, [&](zome::ProgressEvent, QString r) {
    allOnGui &= QThread::currentThread() == gui;
    reason = r;
  });
  Job job("engine", "fake engine", [&](Job&) {
    zome::Observer& observer = bridge;
    zome::StartEvent start;
    start.seedVertex = 17;
    observer.started(start);
    for (long i = 0; i < 5; ++i) {
      zome::FillEvent fill;
      fill.step = i;
      observer.fillCommitted(fill);
    }
    observer.finished(zome::ProgressEvent{}, "done");
  });
  EXPECT_TRUE(job.waitForFinished());
  QCoreApplication::processEvents();  // events queued just before the job's own end
  EXPECT_TRUE(allOnGui);
  EXPECT_EQ(steps, (std::vector<long>{0, 1, 2, 3, 4}));
  EXPECT_EQ(reason, "done");
  EXPECT_EQ(seed, 17);
}

TEST(EngineBridge, CancelComesFromTheFlagOrTheJob) {
  EngineBridge bridge;
  EXPECT_FALSE(bridge.cancelRequested());
  EXPECT_FALSE(bridge.wantsCandidates());
  bridge.setWantsCandidates(true);
  EXPECT_TRUE(bridge.wantsCandidates());
  bridge.requestCancel();
  EXPECT_TRUE(bridge.cancelRequested());
  bridge.resetCancel();
  Job job("bridge-cancel", "", [](Job&) {});
  bridge.setJob(&job);
  EXPECT_FALSE(bridge.cancelRequested());
  job.cancel();
  EXPECT_TRUE(bridge.cancelRequested());
  bridge.setJob(nullptr);
  EXPECT_FALSE(bridge.cancelRequested());
}
