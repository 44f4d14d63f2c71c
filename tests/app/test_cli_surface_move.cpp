// `vfd design` on a mesh document with move edits (singularity movement on a
// curved surface, end to end): the report says which moves were made, the
// moved singularities sit at their snapped targets, every other singularity
// keeps its position, and a move that cannot be made says why.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace vfd::test {
namespace {

using json = nlohmann::json;

double distance(const json& p, const std::vector<double>& q) {
  double s = 0;
  for (int i = 0; i < 3; ++i) s += std::pow(p[i].get<double>() - q[i], 2);
  return std::sqrt(s);
}

TEST(CliSurfaceMove, MoveEditsOnTheSubdividedBunny) {
  const TempDir dir("surface_move");
  const std::string mesh = (sourceDir() / "meshes/bunny_small.obj").string();
  const json elements = json::parse(R"([
    {"type": "source", "at": [-0.2, 8.6, -0.6]},
    {"type": "sink", "at": [-3.1, 2.1, -0.3]},
    {"type": "ccw_center", "at": [3.5, 3.0, -0.75]},
    {"type": "saddle", "at": [0.7, 3.6, 3.7]}])");
  json doc = {{"version", 1},
              {"domain", {{"kind", "mesh"}, {"path", mesh}, {"subdivide", 1}}},
              {"elements", elements}};
  writeFile(dir / "plain.json", doc.dump());
  // A saddle and an attracting focus each move about 3 edges (0.19 each);
  // the repelling focus on the tail cannot reach the far side of the bunny.
  const std::vector<double> saddle_from{0.96, 2.97, 3.8}, saddle_to{0.5, 3.3, 3.7};
  const std::vector<double> focus_from{3.34, 3.4, -0.97}, focus_to{3.3, 2.9, -0.9};
  doc["edits"] = {{{"op", "move"}, {"singularity", saddle_from}, {"to", saddle_to}},
                  {{"op", "move"}, {"singularity", focus_from}, {"to", focus_to}},
                  {{"op", "move"}, {"singularity", {2.26, 0.13, 1.99}}, {"to", {-3.3, 9.0, -3.5}}}};
  writeFile(dir / "moved.json", doc.dump());

  const CliResult plain =
      runVfd({"design", "plain.json", "--quiet", "--report", "p.json"}, dir.path());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CliResult moved = runVfd({"design", "moved.json", "--quiet", "--report", "m.json",
                                  "--picture", "m.png", "--show-regions"},
                                 dir.path());
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  EXPECT_EQ(readFile(dir / "m.png").substr(1, 3), "PNG");
  const json before = json::parse(readFile(dir / "p.json"));
  const json after = json::parse(readFile(dir / "m.json"));

  const json& edits = after["edits"];
  ASSERT_EQ(edits.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(edits[i]["ok"].get<bool>()) << edits[i];
    EXPECT_GT(edits[i]["changed_vertices"].get<int>(), 10) << edits[i];
    EXPECT_GT(edits[i]["region_faces"].get<int>(), 20) << edits[i];
  }
  EXPECT_FALSE(edits[2]["ok"].get<bool>());
  EXPECT_EQ(edits[2]["changed_vertices"], 0);
  const std::string why = edits[2]["message"].get<std::string>();
  EXPECT_EQ(why.rfind("edits[2] (move): cannot move the repelling_focus", 0), 0u) << why;
  EXPECT_NE(why.find("no connecting orbit"), std::string::npos) << why;

  // Same count and index sum (chi = 2); the moved ones are at their targets
  // (within the snapping distance of the given points, 0.1), nothing is left
  // where they were, and every other singularity is exactly where it was.
  ASSERT_EQ(after["singularities"].size(), before["singularities"].size());
  EXPECT_EQ(after["index_sum"], 2);
  auto nearest = [](const json& list, const std::vector<double>& p) {
    const json* best = nullptr;
    for (const json& s : list)
      if (!best || distance(s["position"], p) < distance((*best)["position"], p)) best = &s;
    return *best;
  };
  const json old_saddle = nearest(before["singularities"], saddle_from);
  const json old_focus = nearest(before["singularities"], focus_from);
  EXPECT_EQ(old_saddle["type"], "saddle");
  EXPECT_EQ(old_focus["type"], "attracting_focus");
  const json new_saddle = nearest(after["singularities"], saddle_to);
  const json new_focus = nearest(after["singularities"], focus_to);
  EXPECT_EQ(new_saddle["type"], "saddle");
  EXPECT_EQ(new_focus["type"], "attracting_focus");
  EXPECT_LT(distance(new_saddle["position"], saddle_to), 0.1) << new_saddle;
  EXPECT_LT(distance(new_focus["position"], focus_to), 0.1) << new_focus;
  int kept = 0;
  for (const json& s : before["singularities"]) {
    if (s == old_saddle || s == old_focus) continue;
    const std::vector<double> p = s["position"].get<std::vector<double>>();
    const json t = nearest(after["singularities"], p);
    EXPECT_EQ(t["type"], s["type"]);
    EXPECT_LT(distance(t["position"], p), 1e-12) << s;
    ++kept;
  }
  EXPECT_EQ(kept + 2, static_cast<int>(before["singularities"].size()));
  for (const auto& [old_s, p] :
       {std::pair{old_saddle, saddle_from}, std::pair{old_focus, focus_from}}) {
    const json t = nearest(after["singularities"], old_s["position"].get<std::vector<double>>());
    EXPECT_GT(distance(t["position"], old_s["position"].get<std::vector<double>>()), 0.2) << t;
  }
}

}  // namespace
}  // namespace vfd::test
