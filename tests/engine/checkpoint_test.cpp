// Checkpoints (zome/checkpoint.hpp): a grower replaying the step log of another is where that one
// was, repairs included, and grows on to the same model; the log survives the file format; a
// damaged file or a log of another run is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "analytic_surfaces.hpp"
#include "zome/checkpoint.hpp"
#include "zome/error.hpp"
#include "zome/grower.hpp"
#include "zome/io/model_json.hpp"

using namespace zome;

namespace {

// The model file's text, without the stop reason (run() sets it; a replay is no run).
std::string modelText(const Grower& g) {
  nlohmann::json j = io::modelToJson(g.model());
  j["engine"]["stats"].erase("stopReason");
  return j.dump();
}

}  // namespace

TEST(Checkpoint, ReplayedGrowerEqualsTheOriginalAtTheStopAndAtTheEnd) {
  // The first setting of repairing_growth.hpp's list: a narrow search that deadlocks and repairs.
  test::PlaneDisk disk{4.0};
  GrowOptions o;
  o.b0World = 1.0;
  o.maxDepth = 4;
  o.maxBranching = 2;
  o.maxNodeDistance = 100;
  o.rimOverhang = 100;
  o.maxRepairs = 12;
  // Stop between the first and the last repair of an uninterrupted reference growth.
  const long end = 300;
  Grower ref(disk, o);
  RunLimits all;
  all.maxSteps = end;
  ref.run(all);
  ASSERT_GE(ref.repairs().size(), 2u) << "this setting no longer repairs twice: choose another";
  const long firstRepair = ref.repairs().front().step, lastRepair = ref.repairs().back().step;
  ASSERT_LT(firstRepair + 1, lastRepair);
  const long stop = (firstRepair + lastRepair) / 2;

  StepLog log;
  Grower first(disk, o);
  first.recordSteps(&log);
  RunLimits limits;
  limits.maxSteps = stop;
  first.run(limits);
  EXPECT_EQ(first.stats().stopReason, StopReason::StepLimit);
  ASSERT_GE(first.stats().repairs, 1) << "the replayed part should hold a repair";

  // Through the file format, then replayed.
  Checkpoint c;
  c.tries.push_back(log.copy());
  const Checkpoint back = Checkpoint::parse(c.serialize(), "test");
  ASSERT_EQ(back.tries.size(), 1u);
  ASSERT_EQ(back.tries[0].size(), log.size());
  StepLog relog;
  Grower resumed(disk, o);
  resumed.recordSteps(&relog);
  resumed.replay(back.tries[0]);
  EXPECT_EQ(modelText(resumed), modelText(first));
  EXPECT_EQ(resumed.stats().steps, first.stats().steps);
  EXPECT_EQ(resumed.stats().candidates, first.stats().candidates);
  EXPECT_EQ(resumed.state().frontLoop(), first.state().frontLoop());
  EXPECT_EQ(relog.size(), log.size());  // the replay is recorded again, for the next checkpoint
  Checkpoint again;
  again.tries.push_back(relog.copy());
  EXPECT_EQ(again.serialize(), c.serialize());

  // Both grow on: the same model, with the repairs after the stop.
  limits.maxSteps = end;
  first.run(limits);
  resumed.run(limits);
  const long replayedRepairs = std::count_if(back.tries[0].begin(), back.tries[0].end(),
                                             [](const StepRecord& r) { return r.kind == StepKind::Repair; });
  ASSERT_GE(replayedRepairs, 1);  // the replay repaired (through Grower::repair, not from the log)
  EXPECT_GT(resumed.stats().repairs, replayedRepairs);  // more repairs after the stop
  EXPECT_EQ(modelText(resumed), modelText(first));
  EXPECT_EQ(modelText(resumed), modelText(ref));
  EXPECT_EQ(resumed.stats().stopReason, ref.stats().stopReason);
}

TEST(Checkpoint, ALogOfAnotherRunIsRefused) {
  test::PlaneDisk disk{4.0};
  GrowOptions o;
  o.b0World = 1.0;
  StepLog log;
  Grower g(disk, o);
  g.recordSteps(&log);
  RunLimits limits;
  limits.maxSteps = 10;
  g.run(limits);
  ASSERT_GT(log.size(), 5u);
  // A record naming another popped node (a log of another growth) is refused at that record.
  std::vector<StepRecord> tampered = log.copy();
  tampered[4].node += 1;
  Grower h(disk, o);
  EXPECT_THROW(h.replay(tampered), InputError);
  // A log that claims more steps than the growth has: refused, not looped on.
  std::vector<StepRecord> steps = log.copy();
  for (int i = 0; i < 3; ++i) steps.push_back(steps.back());
  Grower k(disk, o);
  EXPECT_THROW(k.replay(steps), InputError);
}

TEST(Checkpoint, DamagedOrForeignTextIsRefusedWithItsReason) {
  Checkpoint c;
  c.inputIdentity = "fnv1a64:0123456789abcdef:10";
  c.surface = "fnv1a64:fedcba9876543210";
  c.options = {{"faces", 40}};
  StepRecord initial;
  StepRecord fill;
  fill.kind = StepKind::Fill;
  fill.node = 3;
  fill.candidates = 17;
  fill.panels.push_back({{GVec3{}, GVec3{{1, 2}, {0, 0}, {0, 0}}, GVec3{{0, 0}, {-3, 5}, {0, 0}}}, 4});
  c.tries = {{initial, fill}};
  const std::string text = c.serialize();
  const Checkpoint back = Checkpoint::parse(text, "c");
  ASSERT_EQ(back.tries[0].size(), 2u);
  EXPECT_EQ(back.tries[0][1].panels[0].corners[2], (GVec3{{0, 0}, {-3, 5}, {0, 0}}));  // golden integers exactly
  EXPECT_EQ(back.tries[0][1].panels[0].panelClass, 4);
  EXPECT_EQ(back.tries[0][1].candidates, 17);
  auto message = [](const std::string& t) {
    try {
      Checkpoint::parse(t, "c");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string changed = text;
  changed[changed.find("-3") + 1] = '4';
  EXPECT_NE(message(changed).find("checksum mismatch"), std::string::npos) << message(changed);
  EXPECT_NE(message(text.substr(0, 40)).find("not JSON"), std::string::npos);
  EXPECT_NE(message("{\"format\": \"zome-model\"}").find("not a zome checkpoint"), std::string::npos);
  // Identity: the caller's input, then the options (by name), then the surface.
  EXPECT_NO_THROW(back.requireSameRun(c.inputIdentity, c.surface, c.options, "c"));
  EXPECT_THROW(back.requireSameRun("other", c.surface, c.options, "c"), InputError);
  EXPECT_THROW(back.requireSameRun(c.inputIdentity, "other", c.options, "c"), InputError);
  try {
    back.requireSameRun(c.inputIdentity, c.surface, {{"faces", 50}}, "c");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("faces 40 there, 50 now"), std::string::npos) << e.what();
  }
}
