#pragma once
/// @file build_sheet.hpp
/// A printable build sheet: one self-contained HTML page (inline SVG, no scripts, no external
/// files) with a picture of the model, its parts list, and an assembly order in numbered steps
/// of a few struts each. Every step lists the struts to add (part, ball number to ball number),
/// the new balls and the panels it closes, next to a close-up picture in which the step's struts
/// are highlighted and its balls numbered, so that a person can build the model without a computer.
#include <string>
#include <vector>

#include "zome/io/bom.hpp"
#include "zome/io/palette.hpp"
#include "zome/model.hpp"

namespace zome::io {

/// One assembly step.
struct AssemblyStep {
  std::vector<int> struts;           ///< indices into AssemblyPlan::struts, in the order to add them
  std::vector<int> newBalls;         ///< nodes whose ball is first used in this step
  std::vector<int> completedPanels;  ///< panels whose last strut is added in this step
};

/// The order in which to build a model.
struct AssemblyPlan {
  std::vector<ModelStrut> struts;  ///< modelStruts(model)
  std::vector<int> ballNumber;     ///< node → ball number (1-based, in order of first use)
  std::vector<AssemblyStep> steps;
  /// How panels were ordered: "node_arrival" (model.extra["node_arrival"], the time each node
  /// was reached while growing, a panel coming when its last corner arrived) or
  /// "distance from panel 0" (breadth-first over panels sharing an edge).
  std::string order;
};

struct BuildSheetOptions {
  int strutsPerStep = 6;         ///< struts per step, default 6, range 1..50 (a step may end up to 2
                                 ///< struts early to finish with a closed panel)
  int pictureWidth = 900;        ///< overview picture, pixels, default 900, range 100..4000
  int pictureHeight = 640;       ///< default 640, range 100..4000
  int stepPicture = 240;         ///< side of each step's square close-up, pixels, default 240, range 60..1000
  int maxStepPictures = 1000;    ///< steps after this one are listed without a picture, default 1000, range 0..100000
  PanelColoring coloring = PanelColoring::ByShape;  ///< overview panel colours, default triangles vs quads
  std::string title = "Zome model";                 ///< page title, default "Zome model"
  /// @throws zome::OptionsError naming the field that is out of range.
  void validate() const;
};

/// Plans the assembly of a valid model (calls requireExportable first): panels in order (see
/// AssemblyPlan::order), each panel's missing struts added starting next to a ball already
/// placed, struts grouped into steps.
AssemblyPlan planAssembly(const ZomeModel& model, int strutsPerStep = 6);

/// The build sheet as an HTML document.
/// @throws zome::InputError (model not exportable), zome::OptionsError.
std::string buildSheetHtml(const ZomeModel& model, const BuildSheetOptions& options = {});

/// Writes buildSheetHtml to `path` atomically.
void writeBuildSheet(const ZomeModel& model, const std::string& path, const BuildSheetOptions& options = {});

}  // namespace zome::io
