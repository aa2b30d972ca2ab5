#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/run_zome.hpp"

namespace {

using clitest::CliRun;

CliRun runZomeInfo(const std::string& args) { return clitest::runZome(args); }

}  // namespace

TEST(InfoCli, JsonFacts) {
  const CliRun r = runZomeInfo("info --json");
  ASSERT_EQ(r.exitCode, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["directions"]["total"], 62);
  EXPECT_EQ(j["directions"]["blue"], 30);
  EXPECT_EQ(j["directions"]["yellow"], 20);
  EXPECT_EQ(j["directions"]["red"], 12);
  EXPECT_EQ(j["planes"]["total"], 121);
  EXPECT_EQ(j["planes"]["per_type"], nlohmann::json::parse("[15,6,10,30,30,30]"));
  ASSERT_EQ(j["planes"]["types"].size(), 6u);
  EXPECT_EQ(j["planes"]["types"][0]["normal"], "blue");
  EXPECT_EQ(j["planes"]["types"][1]["normal"], "red");
  EXPECT_EQ(j["planes"]["types"][2]["normal"], "yellow");
  EXPECT_EQ(j["planes"]["types"][3]["normal"], "none");
  EXPECT_EQ(j["triangles"], 29);
  EXPECT_EQ(j["quads"], 118);
  EXPECT_EQ(j["parallelograms"], 45);
  EXPECT_EQ(j["non_parallelograms"], 73);
  EXPECT_EQ(j["shapes"], 225);
  EXPECT_EQ(j["struts"]["directed"], 186);
  EXPECT_EQ(j["struts"]["lengths"].size(), 9u);
  EXPECT_NEAR(j["struts"]["lengths"]["B0"].get<double>(), 5.236068, 1e-5);
  EXPECT_DOUBLE_EQ(j["table_average"]["triangles"].get<double>(), 8100.0 / 186);
  EXPECT_DOUBLE_EQ(j["table_average"]["quads"].get<double>(), 68520.0 / 186);
  EXPECT_NEAR(j["table_average"]["triangles"].get<double>(), 43.5, 0.1);
  EXPECT_NEAR(j["table_average"]["quads"].get<double>(), 368, 0.5);
  EXPECT_EQ(j["table_total"]["triangles"], 8100);
  EXPECT_EQ(j["table_total"]["quads"], 68520);
  EXPECT_GT(j["table_build_seconds"].get<double>(), 0.0);
  EXPECT_FALSE(j.contains("classes"));
}

TEST(InfoCli, JsonClassList) {
  const CliRun r = runZomeInfo("info --json --classes");
  ASSERT_EQ(r.exitCode, 0);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["classes"].size(), 147u);
  EXPECT_EQ(j["classes"][0]["name"], "T01");
  EXPECT_EQ(j["classes"][0]["edges"], "B0B0B0");
  EXPECT_EQ(j["classes"][29]["name"], "Q001");
  EXPECT_EQ(j["classes"][29]["edges"], "B0B0B0B0");
  EXPECT_EQ(j["classes"][29]["shapes"], 4);
  EXPECT_EQ(j["classes"][146]["name"], "Q118");
  long placements = 0;
  for (const auto& c : j["classes"]) placements += c["placements"].get<long>();
  EXPECT_EQ(placements, 8100 + 68520);
}

TEST(InfoCli, TextAndUsage) {
  const CliRun text = runZomeInfo("info");
  ASSERT_EQ(text.exitCode, 0);
  EXPECT_NE(text.out.find("62 slots: 30 blue, 20 yellow, 12 red"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("121 in 6 types"), std::string::npos);
  EXPECT_NE(text.out.find("29 triangles, 118 quads"), std::string::npos);
  EXPECT_NE(text.out.find("43.55 triangles and 368.39 quads"), std::string::npos);
  const CliRun help = runZomeInfo("info --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos);
  EXPECT_EQ(runZomeInfo("info --no-such-flag").exitCode, 2);
  EXPECT_EQ(runZomeInfo("info extra-argument").exitCode, 2);
}
