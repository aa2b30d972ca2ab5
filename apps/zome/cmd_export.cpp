// zome export: write a model as vZome, panel meshes, physical solids, parts list, build sheet.
#include <iostream>

#include "cli.hpp"
#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/io/exporters.hpp"
#include "zome/io/model_json.hpp"
#include "zome/io/physical.hpp"

namespace zome::cli {

int runExport(int argc, char** argv) {
  // One flag per format of the export table (zome/io/exporters.hpp), then the writers' options.
  std::vector<OptionSpec> specs;
  std::string flagList;
  for (const io::ExportFormat& f : io::exportFormats()) {
    specs.push_back({"--" + f.key, f.valueName, f.description});
    flagList += (flagList.empty() ? "--" : ", --") + f.key;
  }
  specs.insert(specs.end(),
               {
                   {"--color-by", "class|shape", "panel colours of OBJ/PLY/OFF: per panel class or tri/quad (default class)"},
                   {"--solid-units", "world|mm", "units of --struts-obj (default world)"},
                   {"--steps", "N", "struts per assembly step in the build sheet (default 6)"},
                   {"--title", "TEXT", "title of the build sheet (default: the model file name)"},
               });
  Args args(argc, argv, "zome export MODEL.zome.json [outputs...]  (at least one output)", specs, 1, 1);
  if (args.done()) return kOk;
  if (!args.ok()) return kUsage;
  bool any = false;
  for (const io::ExportFormat& f : io::exportFormats()) any |= args.has("--" + f.key);
  if (!any) {
    error("no output requested; give at least one of " + flagList + " (see 'zome export --help')");
    return kUsage;
  }

  io::ExportOptions options;
  if (auto c = args.value("--color-by")) {
    if (*c == "class") options.mesh.coloring = io::PanelColoring::ByClass;
    else if (*c == "shape") options.mesh.coloring = io::PanelColoring::ByShape;
    else throw OptionsError("--color-by expects 'class' or 'shape', got '" + *c + "'");
  }
  if (auto u = args.value("--solid-units")) {
    if (*u == "world") options.solid.units = io::SolidUnits::World;
    else if (*u == "mm") options.solid.units = io::SolidUnits::Millimetres;
    else throw OptionsError("--solid-units expects 'world' or 'mm', got '" + *u + "'");
  }
  const std::string modelPath = args.positional()[0];
  if (auto n = args.integer("--steps")) {
    if (*n < 1 || *n > 50) throw OptionsError("--steps expects 1..50, got " + std::to_string(*n));
    options.sheet.strutsPerStep = (int)*n;
  }
  if (auto t = args.value("--title")) options.sheet.title = *t;
  else {
    const size_t slash = modelPath.find_last_of('/');
    options.sheet.title = slash == std::string::npos ? modelPath : modelPath.substr(slash + 1);
  }
  options.validate();

  const ZomeModel model = io::readModel(modelPath);
  // The validator first, for a clear message and exit code (every writer also refuses invalid models).
  const CheckReport report = checkModel(model);
  if (!report.ok()) {
    const Violation& v = report.violations.front();
    error(modelPath + ": not exportable: " + v.message + " [" + v.kind + "; " + std::to_string(report.total()) +
          " violation(s), see 'zome check']");
    return kInvalid;
  }

  const io::PartsList parts = io::partsList(model);
  for (const io::ExportFormat& f : io::exportFormats()) {
    if (auto path = args.value("--" + f.key)) {
      f.write(model, *path, options);
      std::cout << io::writtenMessage(f, *path, parts, options) << "\n";
    }
  }
  std::cout << "real size: " << io::formatMillimetres(parts.size.widthMm()) << " wide x "
            << io::formatMillimetres(parts.size.heightMm()) << " high x " << io::formatMillimetres(parts.size.depthMm())
            << " deep (ball centres; b0 = " << io::formatMillimetres(parts.size.b0Mm) << ")\n";
  return kOk;
}

}  // namespace zome::cli
