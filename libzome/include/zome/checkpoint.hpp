#pragma once
/// @file checkpoint.hpp
/// Resumable runs (`zome rationalize --checkpoint FILE`, `--resume FILE`; docs/robustness.md).
///
/// A checkpoint is a decision log, not a memory dump: for every step() of every try it records
/// what the step decided (the segment's popped node, and for a segment fill the search's outcome
/// as the grower used it: the committed panels as exact lattice corners, or that there was none,
/// with the counts the stop rules read). Resuming builds the same Session, then feeds each try's
/// grower its records through the grower's own step(): pop, segment, commit, finish and repair run
/// exactly as they did, only the search (optFill) is skipped and its logged outcome used instead.
/// Every replayed step is checked against its record (same popped node, same outcome); a
/// difference means the checkpoint belongs to another input, options or engine version and is
/// refused. After the log the growth simply continues, so a resumed run ends in the same model as
/// an uninterrupted one. The file also holds the run's identity (input fingerprint, surface
/// fingerprint, the options that change the model) and a checksum over everything.
#include <array>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "zome/events.hpp"
#include "zome/optfill.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct RationalizeOptions;

/// What a run saves and resumes from (RationalizeOptions::checkpoint). Defaults: neither.
struct CheckpointOptions {
  /// Where the growth state is saved (atomically, io::writeFileAtomically): every
  /// `intervalSeconds` while growing and when the run stops (done, time limit, step limit or
  /// cancel). Empty: no checkpoint.
  std::string path;
  /// Seconds between two saves while growing, > 0. Default 30.
  double intervalSeconds = 30.0;
  /// A checkpoint to continue from (written by a run of the same input and options). Empty: start
  /// afresh.
  std::string resumeFrom;
  /// The caller's identity of the input, compared verbatim on resume (the CLI: fileFingerprint of
  /// the input file). Empty: only the surface fingerprint is compared.
  std::string inputIdentity;
  void validate() const;  ///< throws OptionsError naming the field
};

/// What one step() decided (see the file comment).
enum class StepKind : int {
  Initial = 0,   ///< the first panel (recomputed on resume: one small search)
  ChainEnd = 1,  ///< symmetry mode: a chain end grown (recomputed on resume, searched again)
  Fill = 2,      ///< a segment filled with `panels`
  Boundary = 3,  ///< no fill: the segment's inner nodes finished at the boundary
  Repair = 4,    ///< no fill away from the rim: a deletion repair was made
  GiveUp = 5,    ///< no fill, repair refused: the inner nodes were given up
};

struct StepRecord {
  StepKind kind = StepKind::Initial;
  int node = -1;  ///< the popped front node (segment and chain-end steps), checked on replay
  /// The search outcome (segment steps): committed panels (corners + panelClass), candidates,
  /// pruned counts (the boundary rule reads them), whether the budget was exhausted and whether
  /// maxBranching cut a level (both counted in GrowStats).
  std::vector<PlannedPanel> panels;
  long candidates = 0;
  std::array<long, kNumPruneReasons> pruned{};
  bool budgetExhausted = false;
  bool branchingCut = false;
  bool noFirstPanel = false;
  bool isSegment() const { return kind != StepKind::Initial && kind != StepKind::ChainEnd; }
};

/// An append-only, thread-safe log of a grower's steps (a background try appends while the
/// driving thread copies it into a checkpoint).
class StepLog {
public:
  void append(StepRecord r);
  std::vector<StepRecord> copy() const;
  size_t size() const;

private:
  mutable std::mutex mutex_;
  std::vector<StepRecord> steps_;
};

/// FNV-1a 64-bit fingerprint of a file's bytes, as "fnv1a64:<16 hex digits>:<bytes>".
/// @throws InputError if the file cannot be read.
std::string fileFingerprint(const std::string& path);
/// Fingerprint of a triangle mesh: its vertex coordinates (bit patterns) and face corners.
std::string meshFingerprint(const TriMesh& mesh);
/// The options that decide the model, as compared on resume: the run parameters and engine
/// parameters that change the result (not threads, time or step limits, progress, checkpoint
/// settings), seeds, real size, symmetry request, remeshing, the node orientation.
nlohmann::json checkpointOptionsJson(const RationalizeOptions& options);

/// A whole checkpoint: the identity of the run and every try's step log.
struct Checkpoint {
  std::string inputIdentity;    ///< CheckpointOptions::inputIdentity of the run that wrote it
  std::string surface;          ///< meshFingerprint of the surface given to the Session
  nlohmann::json options;       ///< checkpointOptionsJson of that run
  std::vector<std::vector<StepRecord>> tries;  ///< one log per try, in try order

  /// The file's text: JSON, golden coordinates as integers, with a checksum over the rest.
  std::string serialize() const;
  /// @throws InputError "checkpoint FILE is damaged (...)" for text that is not a checkpoint or
  ///         whose checksum does not match. `name` is used in the message.
  static Checkpoint parse(const std::string& text, const std::string& name);
  /// Reads and parses `path`. @throws InputError naming the path.
  static Checkpoint read(const std::string& path);
  /// Throws InputError (one line, naming the file) unless this checkpoint was written by a run of
  /// the same input identity, surface and options.
  void requireSameRun(const std::string& inputIdentity, const std::string& surface, const nlohmann::json& options,
                      const std::string& name) const;
};

}  // namespace zome
