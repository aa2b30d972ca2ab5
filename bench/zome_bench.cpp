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
#include "zome/rationalize.hpp"
#include "zome/symmetry.hpp"

namespace fs = std::filesystem;

namespace {

void usage() {
  std::cout << "usage: zome_bench --meshes DIR [--faces N,N,...] [--only NAME] [--threads T] [--symmetric] [--out FILE.md]\n"
               "  Rationalizes every disk surface (*.obj *.off *.ply *.stl whose name contains 'disk') in DIR\n"
               "  at each face count (default 500,1500) and prints a Markdown table; --out also writes it.\n"
               "  --symmetric: each run also in symmetry mode (fitted plane, docs/symmetry.md), as a row 'NAME S1'\n"
               "  beside the free row; its 'valid' cell says whether the model is also exactly mirror-symmetric.\n";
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
  int threads = 0;
  bool symmetric = false;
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
      else if (a == "--only") only = next();
      else if (a == "--threads") threads = std::stoi(next());
      else if (a == "--symmetric") symmetric = true;
      else if (a == "--help" || a == "-h") { usage(); return 0; }
      else { std::cerr << "zome_bench: unknown option " << a << "\n"; return 2; }
    } catch (const std::logic_error&) {  // stod/stoi on a malformed number
      std::cerr << "zome_bench: " << a << " expects a number (list), got '" << argv[i] << "'\n";
      return 2;
    }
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

  std::ostringstream table;
  table << "| model | target | faces | quad:tri | %r | %b | %y | time (s) | fixes | coverage | sheets | mean dist (b0) | max dist (b0) | valid |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << table.str() << std::flush;
  int failures = 0;
  // Goals of the engine issue, counted over the rows (generated, so the verdict never goes stale).
  struct Goal {
    const char* what;
    int met = 0, of = 0;
  };
  Goal gTime500{"~500 faces in <= 10 s"}, gTime1500{"~1500 faces in <= 30 s"}, gCoverage{"coverage >= 95 %"},
      gDistance{"mean distance <= 0.1 b0"}, gQuads{"quad:tri >= 1.5"}, gFixes{"no fixes"}, gValid{"valid"};
  auto count = [](Goal& g, bool ok) {
    ++g.of;
    g.met += ok ? 1 : 0;
  };
  for (const fs::path& file : files) {
    for (int run = 0; run < (symmetric ? 2 : 1) * (int)faces.size(); ++run) {
      const double target = faces[run / (symmetric ? 2 : 1)];
      const bool sym = symmetric && run % 2 == 1;
      std::ostringstream row;
      row << "| " << file.stem().string() << (sym ? " S1" : "") << " | " << target << " | ";
      try {
        const auto t0 = std::chrono::steady_clock::now();
        zome::ReadOptions ro;
        ro.requireDisk = true;
        const zome::TriMesh mesh = zome::readSurface(file.string(), ro);
        zome::RationalizeOptions opt;
        opt.faces = target;
        opt.grow.threads = threads;
        opt.tries = 2;  // as `zome rationalize` (two orientations on the two cores)
        opt.symmetry.enabled = sym;
        const zome::RationalizeResult r = zome::rationalize(mesh, opt);
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const zome::CheckReport check = zome::checkModel(r.model);
        const auto& s = check.stats;
        char buf[512];
        std::snprintf(buf, sizeof buf, "%zu | %.2f | %.0f | %.0f | %.0f | %.1f | %d | %.1f %% | %.2f | %.3f | %.3f | %s |",
                      s.faces, s.quadTriRatio, s.percentRed, s.percentBlue, s.percentYellow, secs, r.stats.repairs,
                      100 * r.metrics.coverage, r.metrics.sheets, r.metrics.meanDistance, r.metrics.maxDistance,
                      !check.ok() ? "NO" : !sym ? "yes" : zome::nodeSetIsMirrorSymmetric(r.model) ? "yes, symmetric" : "NOT symmetric");
        row << buf;
        if (!check.ok() || (sym && !zome::nodeSetIsMirrorSymmetric(r.model))) ++failures;
        if (target <= 700) count(gTime500, secs <= 10);
        if (target >= 1200 && target <= 1800) count(gTime1500, secs <= 30);
        count(gCoverage, r.metrics.coverage >= 0.95);
        count(gDistance, r.metrics.meanDistance <= 0.1);
        count(gQuads, s.quadTriRatio >= 1.5);
        count(gFixes, r.stats.repairs == 0);
        count(gValid, check.ok());
      } catch (const std::exception& e) {
        row << "error: " << e.what() << " | | | | | | | | | | | |";
        ++failures;
      }
      std::cout << row.str() << "\n" << std::flush;
      table << row.str() << "\n";
    }
  }
  if (!out.empty()) {
    std::ostringstream doc;
    doc << "# Benchmark (paper Table 1 on the bundled surfaces)\n\n"
        << "Reproduce: `cmake --build build/release --target bench` (runs `build/release/bench/zome_bench --meshes "
           "data --out docs/benchmark.md`).\n"
        << "Default options of `zome rationalize` (two tries in parallel). Wall-clock seconds of the whole pipeline "
           "per model on the 2-core development machine; `fixes` = deadlock repairs; coverage = share of the original surface within b0/2 of the model; sheets = panel area projected onto the surface "
           "/ covered surface area (1 = one sheet; more = the model lies over itself); `valid` = `zome check` verdict.\n\n"
        << table.str() << "\nGoals of the engine issue met (rows):\n\n";
    for (const Goal* g : {&gTime500, &gTime1500, &gCoverage, &gDistance, &gQuads, &gFixes, &gValid})
      if (g->of > 0) doc << "- " << g->what << ": " << g->met << " of " << g->of << "\n";
    zome::io::writeFileAtomically(out, doc.str());
  }
  return failures == 0 ? 0 : 1;
}
