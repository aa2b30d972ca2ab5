// The host in batch mode (zome-studio -b), headless: every core/viewcontrol/zomeexport slot via
// .ofs scripts, script errors as file:line with a non-zero exit, bad files as error lines, and
// the plugin's vZome file and parts list byte-identical to `zome export`'s.
#include <QImage>

#include <gtest/gtest.h>

#include "studio_fixtures.hpp"

using namespace studio_test;

namespace {
std::string str(const QString& s) { return s.toStdString(); }
}  // namespace

TEST(Batch, CoreAndViewControlSlots) {
  Scratch scratch;
  scratch.addSurface();
  const RunResult r = scratch.studio({"-b", scratch.addScript("core_slots.ofs")});
  EXPECT_FALSE(r.crashed);
  EXPECT_EQ(r.exitCode, 0) << str(r.err);
  EXPECT_TRUE(r.out.contains("core slots ok")) << str(r.out);
  EXPECT_FALSE(r.out.contains("not reached")) << "exitApplication() must end the script";
  EXPECT_FALSE(r.err.contains("error:")) << str(r.err);
  EXPECT_FALSE(slurp(scratch.path("copy.zome.json")).isEmpty());
  EXPECT_FALSE(slurp(scratch.path("copy.vZome")).isEmpty());
}

TEST(Batch, ExportSlotsMatchTheCliByteForByte) {
  Scratch scratch;
  const RunResult r = scratch.studio({"-b", scratch.addScript(ZOME_SOURCE_DIR "/Plugin-ZomeExport/tests/export.ofs")});
  EXPECT_FALSE(r.crashed);
  ASSERT_EQ(r.exitCode, 0) << str(r.err);
  EXPECT_TRUE(r.out.contains("zomeexport slots ok")) << str(r.out);
  const RunResult cli = runProgram(ZOME_CLI,
                             {"export", "grid3x2.zome.json", "--vzome", "cli.vZome", "--bom-json", "cli_parts.json",
                              "--bom", "cli_parts.csv", "--ply", "cli.ply", "--svg", "cli.svg"},
                             scratch.dir());
  ASSERT_EQ(cli.exitCode, 0) << str(cli.err);
  const QByteArray vzome = slurp(scratch.path("cli.vZome"));
  ASSERT_FALSE(vzome.isEmpty());
  EXPECT_EQ(slurp(scratch.path("plugin.vZome")), vzome);
  EXPECT_EQ(slurp(scratch.path("m.vZome")), vzome);
  EXPECT_EQ(slurp(scratch.path("plugin_parts.json")), slurp(scratch.path("cli_parts.json")));
  EXPECT_EQ(slurp(scratch.path("m.json")), slurp(scratch.path("cli_parts.json")));
  EXPECT_EQ(slurp(scratch.path("plugin_parts.csv")), slurp(scratch.path("cli_parts.csv")));
  EXPECT_EQ(slurp(scratch.path("o.ply")), slurp(scratch.path("cli.ply")));
  EXPECT_EQ(slurp(scratch.path("m.svg")), slurp(scratch.path("cli.svg")));
  for (const char* f : {"m.obj", "m.mtl", "m.off", "m.csv", "m.html"}) EXPECT_FALSE(slurp(scratch.path(f)).isEmpty()) << f;
  EXPECT_EQ(slurp(scratch.path("k.vZome")), vzome);

  // Balls and struts as solids: `zome export --struts-obj` under the same file names (the .obj
  // names its .mtl), in a folder of its own.
  ASSERT_TRUE(QDir(scratch.dir()).mkpath("cli"));
  const RunResult struts = runProgram(ZOME_CLI, {"export", "grid3x2.zome.json", "--struts-obj", "cli/s.struts.obj"},
                                      scratch.dir());
  ASSERT_EQ(struts.exitCode, 0) << str(struts.err);
  const RunResult strutsK = runProgram(ZOME_CLI, {"export", "grid3x2.zome.json", "--struts-obj", "cli/k.obj"}, scratch.dir());
  ASSERT_EQ(strutsK.exitCode, 0) << str(strutsK.err);
  for (const char* f : {"s.struts.obj", "s.struts.mtl", "k.obj", "k.mtl"}) {
    const QByteArray cliBytes = slurp(scratch.path(QString("cli/") + f));
    EXPECT_FALSE(cliBytes.isEmpty()) << f;
    EXPECT_EQ(slurp(scratch.path(f)), cliBytes) << f;
  }
  EXPECT_NE(slurp(scratch.path("k.obj")), slurp(scratch.path("m.obj"))) << "struts as solids are not the panel mesh";
}

TEST(Batch, ScriptErrorsNameFileAndLine) {
  Scratch scratch;
  const RunResult syntax = scratch.studio({"-b", scratch.addScript("syntax_error.ofs")});
  EXPECT_FALSE(syntax.crashed);
  EXPECT_EQ(syntax.exitCode, 1);
  EXPECT_TRUE(syntax.err.contains("syntax_error.ofs:2: SyntaxError")) << str(syntax.err);
  EXPECT_FALSE(syntax.out.contains("line 1 runs")) << "nothing runs when the file does not parse";

  const RunResult runtime = scratch.studio({"-b", scratch.addScript("runtime_error.ofs")});
  EXPECT_FALSE(runtime.crashed);
  EXPECT_EQ(runtime.exitCode, 1);
  EXPECT_TRUE(runtime.out.contains("before the error"));
  EXPECT_TRUE(runtime.err.contains("runtime_error.ofs:4: ReferenceError: noSuchFunction is not defined")) << str(runtime.err);
  EXPECT_FALSE(runtime.out.contains("not reached"));
}

TEST(Batch, BadFilesAreErrorLinesNotCrashes) {
  Scratch scratch;
  writeText(scratch.path("broken.zome.json"), "{\"format\": \"zome-model\", \"nodes\": [");
  writeText(scratch.path("garbage.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  const RunResult r = scratch.studio({"-b", scratch.addScript("bad_files.ofs")});
  EXPECT_FALSE(r.crashed);
  EXPECT_EQ(r.exitCode, 1) << "a batch run that logged errors exits non-zero";
  EXPECT_TRUE(r.out.contains("still running")) << str(r.out);
  EXPECT_EQ(r.out.count(QStringLiteral("-1\n")), 4) << str(r.out);
  EXPECT_TRUE(r.err.contains("missing.obj")) << str(r.err);
  EXPECT_TRUE(r.err.contains("grid3x2.txt: unknown file type")) << str(r.err);
  EXPECT_TRUE(r.err.contains("broken.zome.json")) << str(r.err);
  EXPECT_TRUE(r.err.contains("garbage.off")) << str(r.err);
  EXPECT_TRUE(r.err.contains("no Zome model with id 99")) << str(r.err);
  EXPECT_TRUE(r.err.contains("zomeexport.saveVZome: ")) << str(r.err);  // the invalid model is refused
  EXPECT_FALSE(QFile::exists(scratch.path("bad.vZome")));
  EXPECT_TRUE(r.err.contains("viewcontrol.setViewPreset: unknown view 'sideways'")) << str(r.err);
  EXPECT_TRUE(r.err.contains("viewcontrol.setObjectDrawMode: draw mode 'Points'")) << str(r.err);
  EXPECT_TRUE(r.err.contains("is not a surface")) << str(r.err);
  EXPECT_TRUE(r.err.contains("zomeexport.saveFormat: no export format 'nope'")) << str(r.err);
  EXPECT_EQ(r.out.count(QStringLiteral("false\n")), 2 + 4) << str(r.out);  // two saveVZome, four new refusals
  // Each problem is one line.
  for (const QString& line : r.err.split('\n', Qt::SkipEmptyParts))
    EXPECT_TRUE(line.startsWith("error: ") || line.startsWith("QStandardPaths")) << str(line);
}

TEST(Batch, CommandLine) {
  Scratch scratch;
  const RunResult noScript = scratch.studio({"-b", "grid3x2.zome.json"});
  EXPECT_EQ(noScript.exitCode, 2);
  EXPECT_TRUE(noScript.err.contains("needs a .ofs script")) << str(noScript.err);
  const RunResult help = scratch.studio({"-h"});
  EXPECT_EQ(help.exitCode, 0);
  for (const char* option : {"-b", "-c", "--no-splash", "files"}) EXPECT_TRUE(help.out.contains(option)) << option;
  // Files on the command line load before the scripts run, in order; -c logs to the console.
  writeText(scratch.path("ids.ofs"),
            "print('ids', core.getObjectId('grid3x2.zome.json'), core.getObjectId('example.zome.json'));\n");
  const RunResult files = scratch.studio({"-b", "-c", "--no-splash", "ids.ofs", "grid3x2.zome.json", "example.zome.json"});
  EXPECT_EQ(files.exitCode, 0) << str(files.err);
  EXPECT_TRUE(files.out.contains("ids 1 2")) << str(files.out);
  EXPECT_TRUE(files.out.contains("loaded plugin ZomeExport")) << str(files.out);
  // A script that cannot be read.
  const RunResult missing = scratch.studio({"-b", "missing.ofs"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(missing.err.contains("missing.ofs: cannot read script")) << str(missing.err);
}

// A tab picture asked smaller than the tab's minimum would draw its rows over each other: it comes
// out at the minimum, with a warning that says so; a large enough size is kept as asked.
TEST(Batch, ATabImageIsNeverSqueezedBelowTheTabsMinimum) {
  Scratch scratch;
  writeText(scratch.path("tab.ofs"),
            "zomerationalize.saveTabImage('Grow', 'small.png', 300, 200);\n"
            "zomerationalize.saveTabImage('Grow', 'large.png', 900, 2400);\n");
  const RunResult r = scratch.studio({"-b", "-c", "tab.ofs"});
  EXPECT_EQ(r.exitCode, 0) << str(r.err);
  const QImage small(scratch.path("small.png")), large(scratch.path("large.png"));
  ASSERT_FALSE(small.isNull());
  ASSERT_FALSE(large.isNull());
  EXPECT_GT(small.height(), 200);
  EXPECT_GE(small.width(), 300);
  EXPECT_EQ(large.size(), QSize(900, 2400));
  EXPECT_TRUE((r.out + r.err).contains("below the tab's minimum")) << str(r.out) << str(r.err);
}

TEST(Batch, HelpListsDescribedSlots) {
  Scratch scratch;
  writeText(scratch.path("help.ofs"), "help(); help('zomeexport'); help('core'); help('nothing');\n");
  const RunResult r = scratch.studio({"-b", "help.ofs"});
  EXPECT_EQ(r.exitCode, 0) << str(r.err);
  EXPECT_TRUE(r.out.contains("zomeexport - ")) << str(r.out);
  EXPECT_TRUE(r.out.contains("zomeexport.saveVZome(int,QString)\n    Write a Zome model as a vZome document")) << str(r.out);
  EXPECT_TRUE(r.out.contains("core.loadObject(QString)")) << str(r.out);
  EXPECT_TRUE(r.out.contains("core.snapshot(int,int,int)")) << str(r.out);
  EXPECT_TRUE(r.out.contains("help: no script object 'nothing'")) << str(r.out);
}
