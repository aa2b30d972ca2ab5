// zome_bench: the paper's Table 1 on our inputs. Rationalizes every disk surface of a folder at
// the requested face counts and prints one Markdown table row per run (faces, quad:tri, colour
// shares, time, fixes, coverage, distances, validator verdict). Times are wall clock of the whole
// pipeline (surface preparation, field, growing, measuring) in this process.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/mesh_io.hpp"
#include "zome/parameters.hpp"
#include "zome/rationalize.hpp"
#include "zome/symmetry.hpp"

namespace fs = std::filesystem;

namespace {

void usage() {
  std::cout << "usage: zome_bench --meshes DIR [--faces N,N,...] [--tries K,K,...] [--only NAME] [--threads T] [--symmetric]\n"
               "                  [--orientations M] [--set NAME=VALUE,...] [--out FILE.md]\n"
               "  Rationalizes every disk surface (*.obj *.off *.ply *.stl whose name contains 'disk') in DIR\n"
               "  at each face count (default 500,1500), once per number of tries (default 1,2: one try, and the\n"
               "  default of `zome rationalize`), and prints one Markdown table per number of tries; --out also writes them.\n"
               "  --symmetric: each run also in symmetry mode (fitted plane, docs/symmetry.md), as a row 'NAME S1'\n"
               "  beside the free row; its 'valid' cell says whether the model is also exactly mirror-symmetric.\n"
               "  --orientations M: each run under node orientations 0..M-1 (`zome rationalize --orientation K`), as rows\n"
               "  'NAME oK': the growth is chaotic, so a change is judged over several (docs/engine.md, \"How the defaults\n"
               "  were chosen\"). --set: engine or run parameters by name, as `zome rationalize --set` (e.g. alpha=0.5).\n";
}

std::vector<double> parseList(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string meshes, out, only;
  std::vector<double> faces = {500, 1500};
  std::vector<double> triesList = {1, 2};
  int threads = 0, orientations = 1;
  bool symmetric = false;
  std::vector<std::pair<std::string, double>> settings;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "zome_bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    try {
      if (a == "--meshes") meshes = next();
      else if (a == "--faces") faces = parseList(next());
      else if (a == "--out") out = next();
      else if (a == "--tries") triesList = parseList(next());
      else if (a == "--only") only = next();
      else if (a == "--threads") threads = std::stoi(next());
      else if (a == "--symmetric") symmetric = true;
      else if (a == "--orientations") orientations = std::stoi(next());
      else if (a == "--set") {
        const auto items = zome::parseSettings(next());
        settings.insert(settings.end(), items.begin(), items.end());
      }
      else if (a == "--help" || a == "-h") { usage(); return 0; }
      else { std::cerr << "zome_bench: unknown option " << a << "\n"; return 2; }
    } catch (const zome::OptionsError& e) {  // a malformed --set list
      std::cerr << "zome_bench: " << e.what() << "\n";
      return 2;
    } catch (const std::logic_error&) {  // stod/stoi on a malformed number
      std::cerr << "zome_bench: " << a << " expects a number (list), got '" << argv[i] << "'\n";
      return 2;
    }
  }
  if (orientations < 1 || orientations > 1000) {
    std::cerr << "zome_bench: --orientations expects 1..1000, got " << orientations << "\n";
    return 2;
  }
  try {  // unknown names and values out of range, before any growth
    zome::RationalizeOptions probe;
    for (const auto& [name, value] : settings) zome::setParameter(probe, name, value);
  } catch (const std::exception& e) {
    std::cerr << "zome_bench: --set: " << e.what() << "\n";
    return 2;
  }
  if (meshes.empty() || !fs::is_directory(meshes)) {
    std::cerr << "zome_bench: --meshes DIR is required and must be a folder\n";
    return 2;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(meshes)) {
    const std::string name = e.path().filename().string(), ext = e.path().extension().string();
    if (name.find("disk") == std::string::npos) continue;
    if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl") continue;
    if (!only.empty() && name.find(only) == std::string::npos) continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());

  // Goals of issue 11, counted over the rows of each table (generated, so the verdict never goes stale).
  struct Goal {
    const char* what;
    int met = 0, of = 0;
  };
  int failures = 0;
  std::ostringstream doc;
  for (const double triesD : triesList) {
    const int tries = (int)triesD;
    std::ostringstream table;
    table << "\n### " << (tries == 1 ? "One try (`--tries 1`)" : ("`--tries " + std::to_string(tries) + "`" + (tries == 2 ? " (the default)" : "")))
          << "\n\n| model | target | faces | faces error | quad:tri | %r | %b | %y | time (s) | growths | fixes | panels removed | deadlocks (no first panel / exhausted / budget) | holes | open holes | coverage | sheets | mean dist (b0) | max dist (b0) | budget hits | valid |\n"
          << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::cout << table.str() << std::flush;
    Goal gHoles{"no holes (no front node finished farther than 2 b0 from the rim)"}, gCoverage{"coverage >= 98 %"},
        gMax{"max distance <= 0.75 b0"}, gMean{"mean distance <= 0.10 b0"}, gQuads{"quad:tri >= 1.5"},
        gTime500{"~500 faces in <= 3 s"}, gTime1500{"~1500 faces in <= 10 s"}, gFaces{"faces within +-10 % of --faces"},
        gValid{"valid"};
    // Sums over the rows: what a change moves when the goal counts are too coarse to tell.
    long sumHoles = 0, sumOpen = 0;
    double sumMean = 0, sumQuads = 0, sumSeconds = 0;
    int measured = 0;
    for (const fs::path& file : files) {
      for (int run = 0; run < (symmetric ? 2 : 1) * (int)faces.size() * orientations; ++run) {
        const int orientation = run % orientations;
        const int variant = run / orientations;
        const double target = faces[variant / (symmetric ? 2 : 1)];
        const bool sym = symmetric && variant % 2 == 1;
        std::ostringstream row;
        row << "| " << file.stem().string() << (sym ? " S1" : "")
            << (orientations > 1 ? " o" + std::to_string(orientation) : std::string()) << " | " << target << " | ";
        try {
          const auto t0 = std::chrono::steady_clock::now();
          zome::ReadOptions ro;
          ro.requireDisk = true;
          const zome::TriMesh mesh = zome::readSurface(file.string(), ro);
          zome::RationalizeOptions opt;
          for (const auto& [name, value] : settings) zome::setParameter(opt, name, value);
          opt.orientation = orientation;
          opt.faces = target;
          opt.grow.threads = threads;
          opt.tries = tries;
          opt.symmetry.enabled = sym;
          const zome::RationalizeResult r = zome::rationalize(mesh, opt);
          const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const zome::CheckReport check = zome::checkModel(r.model);
          const auto& s = check.stats;
          const double facesError = 100.0 * ((double)s.faces - target) / target;
          char buf[640];
          std::snprintf(buf, sizeof buf,
                        "%zu | %+.1f %% | %.2f | %.0f | %.0f | %.0f | %.1f | %zu | %d | %d | %d: %d / %d / %d | %d | %d | %.1f %% | %.2f | %.3f | %.3f | %ld | %s |",
                        s.faces, facesError, s.quadTriRatio, s.percentRed, s.percentBlue, s.percentYellow, secs,
                        r.facesCorrection ? r.facesCorrection->growths.size() : (size_t)1,
                        r.stats.repairs, r.stats.panelsRemoved, r.stats.deadlocks,
                        r.stats.deadlockKinds[(int)zome::DeadlockKind::NoFirstPanel],
                        r.stats.deadlockKinds[(int)zome::DeadlockKind::Exhausted],
                        r.stats.deadlockKinds[(int)zome::DeadlockKind::Budget], r.stats.finishedInterior, r.stats.openHoles,
                        100 * r.metrics.coverage,
                        r.metrics.sheets, r.metrics.meanDistance, r.metrics.maxDistance, r.stats.budgetExhausted,
                        !check.ok() ? "NO" : !sym ? "yes" : zome::nodeSetIsMirrorSymmetric(r.model) ? "yes, symmetric" : "NOT symmetric");
          row << buf;
          if (!check.ok() || (sym && !zome::nodeSetIsMirrorSymmetric(r.model))) ++failures;
          auto count = [](Goal& g, bool ok) {
            ++g.of;
            g.met += ok ? 1 : 0;
          };
          count(gHoles, r.stats.finishedInterior == 0);
          count(gCoverage, r.metrics.coverage >= 0.98);
          count(gMax, r.metrics.maxDistance <= 0.75);
          count(gMean, r.metrics.meanDistance <= 0.10);
          count(gQuads, s.quadTriRatio >= 1.5);
          if (target <= 700) count(gTime500, secs <= 3);
          if (target >= 1200 && target <= 1800) count(gTime1500, secs <= 10);
          count(gFaces, std::abs(facesError) <= 10);
          count(gValid, check.ok());
          ++measured;
          sumHoles += r.stats.finishedInterior;
          sumOpen += r.stats.openHoles;
          sumMean += r.metrics.meanDistance;
          sumQuads += s.quadTriRatio;
          sumSeconds += secs;
        } catch (const std::exception& e) {
          row << "error: " << e.what() << " | | | | | | | | | | | | | | | | | | |";
          ++failures;
        }
        std::cout << row.str() << "\n" << std::flush;
        table << row.str() << "\n";
      }
    }
    std::ostringstream goals;
    goals << "\nGoals of issue 11 met (rows of this table):\n\n";
    for (const Goal* g : {&gHoles, &gCoverage, &gMax, &gMean, &gQuads, &gTime500, &gTime1500, &gFaces, &gValid})
      if (g->of > 0) goals << "- " << g->what << ": " << g->met << " of " << g->of << "\n";
    if (measured > 0) {
      char sums[240];
      std::snprintf(sums, sizeof sums,
                    "\nOver the %d rows: holes %ld (open %ld), mean distance %.4f b0 on average, quad:tri %.2f on "
                    "average, %.1f s in all.\n",
                    measured, sumHoles, sumOpen, sumMean / measured, sumQuads / measured, sumSeconds);
      goals << sums;
    }
    std::cout << goals.str() << std::flush;
    doc << table.str() << goals.str();
  }
  if (!out.empty()) {
    // The sections after the generated tables (e.g. the viewer's frame rate) are kept.
    std::string kept;
    {
      std::ifstream in(out);
      std::stringstream old;
      old << in.rdbuf();
      const std::string text = old.str();
      const size_t at = text.find("\n## ");
      if (at != std::string::npos) kept = text.substr(at);
    }
    std::ostringstream head;
    head << "# Benchmark (paper Table 1 on the bundled surfaces)\n\n"
         << "Reproduce: `cmake --build build/release --target bench` (runs `build/release/bench/zome_bench --meshes "
            "data --out docs/benchmark.md`).\n"
         << "Default options of `zome rationalize` but the number of tries, once with one try and once with the "
            "default. Wall-clock seconds of the whole pipeline per model on the 2-core development machine; `faces "
            "error` = faces against `--faces`; `growths` = models grown for it (a count more than 10 % off is grown "
            "again, at most 3 in all; the time is all of them; docs/engine.md, \"Panel count\"); `fixes` = deadlock repairs (the paper's Table 1), `panels removed` by "
            "them; `deadlocks` = failed fills away from the rim, by kind (nothing could start the fill / the "
            "whole depth-5 search found none / it reached the budget first; docs/engine.md, \"What the failed "
            "fills are\"); `holes` = front nodes finished farther than 2 b0 from the rim (a failed fill that is not where "
            "the model ends; docs/engine.md; a node finished again after a later fill counts again); `open holes` = "
            "front nodes of the final model farther than 2 b0 from the rim, each once (the holes the model has); coverage = share of the original surface within b0/2 of the model; "
            "sheets = panel area projected onto the surface / covered surface area (1 = one sheet); `budget hits` = "
            "fills whose search reached its safety budget; `valid` = `zome check` verdict.\n";
    zome::io::writeFileAtomically(out, head.str() + doc.str() + kept);
  }
  return failures == 0 ? 0 : 1;
}
