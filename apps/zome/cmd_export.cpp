// zome export: write a model as vZome, panel meshes, physical solids, parts list, build sheet.
#include <iostream>

#include "cli.hpp"
#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/build_sheet.hpp"
#include "zome/io/mesh_export.hpp"
#include "zome/io/model_json.hpp"
#include "zome/io/physical.hpp"
#include "zome/io/render.hpp"
#include "zome/io/struts_export.hpp"
#include "zome/io/vzome.hpp"

namespace zome::cli {

int runExport(int argc, char** argv) {
  Args args(argc, argv, "zome export MODEL.zome.json [outputs...]  (at least one output)",
            {
                {"--vzome", "F.vZome", "vZome document (native lattice coordinates)"},
                {"--obj", "F.obj", "panel mesh as OBJ, with F.mtl beside it (world coordinates)"},
                {"--ply", "F.ply", "panel mesh as PLY with per-face colours"},
                {"--off", "F.off", "panel mesh as OFF with per-face colours"},
                {"--struts-obj", "F.obj", "balls and struts as solids, with F.mtl beside it"},
                {"--bom", "F.csv", "parts list; JSON if F ends in .json, CSV otherwise"},
                {"--bom-json", "F.json", "parts list as JSON"},
                {"--build-sheet", "F.html", "printable build sheet (pictures, parts, assembly steps)"},
                {"--svg", "F.svg", "a picture of the model (shaded panels, coloured struts)"},
                {"--color-by", "class|shape", "panel colours of OBJ/PLY/OFF: per panel class or tri/quad (default class)"},
                {"--solid-units", "world|mm", "units of --struts-obj (default world)"},
                {"--steps", "N", "struts per assembly step in the build sheet (default 6)"},
                {"--title", "TEXT", "title of the build sheet (default: the model file name)"},
            },
            1, 1);
  if (args.done()) return kOk;
  if (!args.ok()) return kUsage;
  static const char* outputs[] = {"--vzome", "--obj", "--ply", "--off", "--struts-obj", "--bom", "--bom-json", "--build-sheet", "--svg"};
  bool any = false;
  for (const char* o : outputs) any |= args.has(o);
  if (!any) {
    error("no output requested; give at least one of --vzome, --obj, --ply, --off, --struts-obj, --bom, --bom-json, "
          "--build-sheet, --svg (see 'zome export --help')");
    return kUsage;
  }

  io::MeshExportOptions mesh;
  if (auto c = args.value("--color-by")) {
    if (*c == "class") mesh.coloring = io::PanelColoring::ByClass;
    else if (*c == "shape") mesh.coloring = io::PanelColoring::ByShape;
    else throw OptionsError("--color-by expects 'class' or 'shape', got '" + *c + "'");
  }
  io::StrutSolidOptions solid;
  if (auto u = args.value("--solid-units")) {
    if (*u == "world") solid.units = io::SolidUnits::World;
    else if (*u == "mm") solid.units = io::SolidUnits::Millimetres;
    else throw OptionsError("--solid-units expects 'world' or 'mm', got '" + *u + "'");
  }
  const std::string modelPath = args.positional()[0];
  io::BuildSheetOptions sheet;
  if (auto n = args.integer("--steps")) {
    if (*n < 1 || *n > 50) throw OptionsError("--steps expects 1..50, got " + std::to_string(*n));
    sheet.strutsPerStep = (int)*n;
  }
  if (auto t = args.value("--title")) sheet.title = *t;
  else {
    const size_t slash = modelPath.find_last_of('/');
    sheet.title = slash == std::string::npos ? modelPath : modelPath.substr(slash + 1);
  }
  mesh.validate();
  solid.validate();
  sheet.validate();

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
  const std::string counts = std::to_string(parts.balls) + " balls, " + std::to_string(parts.strutTotal) + " struts, " +
                             std::to_string(parts.panelTotal()) + " panels";
  if (auto f = args.value("--vzome")) {
    io::writeVZome(model, *f);
    std::cout << "wrote " << *f << " (vZome: " << counts << ")\n";
  }
  if (auto f = args.value("--obj")) {
    io::writeObj(model, *f, mesh);
    std::cout << "wrote " << *f << " and " << io::mtlPathFor(*f) << " (panel mesh)\n";
  }
  if (auto f = args.value("--ply")) {
    io::writePly(model, *f, mesh);
    std::cout << "wrote " << *f << " (panel mesh)\n";
  }
  if (auto f = args.value("--off")) {
    io::writeOff(model, *f, mesh);
    std::cout << "wrote " << *f << " (panel mesh)\n";
  }
  if (auto f = args.value("--struts-obj")) {
    io::writeStrutsObj(model, *f, solid);
    std::cout << "wrote " << *f << " and " << io::mtlPathFor(*f) << " (balls and struts, "
              << (solid.units == io::SolidUnits::Millimetres ? "mm" : "world units") << ")\n";
  }
  if (auto f = args.value("--bom")) {
    io::writePartsList(model, *f);
    std::cout << "wrote " << *f << " (parts list: " << counts << ")\n";
  }
  if (auto f = args.value("--bom-json")) {
    io::writePartsListJson(model, *f);
    std::cout << "wrote " << *f << " (parts list: " << counts << ")\n";
  }
  if (auto f = args.value("--build-sheet")) {
    io::writeBuildSheet(model, *f, sheet);
    std::cout << "wrote " << *f << " (build sheet)\n";
  }
  if (auto f = args.value("--svg")) {
    io::writeFileAtomically(*f, io::renderModelSvg(model, {}));
    std::cout << "wrote " << *f << " (picture)\n";
  }
  std::cout << "real size: " << io::formatMillimetres(parts.size.widthMm()) << " wide x "
            << io::formatMillimetres(parts.size.heightMm()) << " high x " << io::formatMillimetres(parts.size.depthMm())
            << " deep (ball centres; b0 = " << io::formatMillimetres(parts.size.b0Mm) << ")\n";
  return kOk;
}

}  // namespace zome::cli
