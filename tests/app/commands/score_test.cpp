// `dkgrasp score` through the real binary (DKGRASP_BINARY), ε in analysis.json, and the pairs
// file reader.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands/exit_codes.h"
#include "app/files/contact_pairs_file.h"
#include "core/io/mesh_loading.h"
#include "core/util/errors.h"
#include "tests/app/support/run_binary.h"

namespace dk {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kBox = fs::path(DKGRASP_TEST_DATA) / "box_25mm.stl";

struct Outcome {
  int code = -1;
  std::string out, err;
  long errLines() const { return std::count(err.begin(), err.end(), '\n'); }
};

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Each test works in its own empty folder; `out_` (the -o folder) does not exist yet.
class ScoreCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ =
        fs::temp_directory_path() / ("dkgrasp_score_" + std::to_string(::getpid()) + "_" + test);
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
    fs::create_directories(root_ / "capture");
    out_ = root_ / "work" / "out";
  }
  void TearDown() override { fs::remove_all(root_); }

  Outcome run(std::vector<std::string> args) const {
    args.insert(args.begin(), DKGRASP_BINARY);
    Outcome r;
    const int status = test::runUnderTimeout(args, (root_ / "work").string(),
                                             (root_ / "capture").string(), r.out, r.err);
    r.code = status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
  }

  json scoreJson(const fs::path& pairs, const fs::path& dir) const {
    const Outcome r = run({"score", kBox.string(), "--pairs", pairs.string(), "-o", dir.string()});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, (dir / "score.json").string() + "\n");
    return json::parse(readText(dir / "score.json"));
  }

  fs::path root_, out_;
};

std::string csvLine(const json& p, const json& q) {
  std::ostringstream s;
  s.precision(17);
  s << p[0].get<double>() << "," << p[1].get<double>() << "," << p[2].get<double>() << ","
    << q[0].get<double>() << "," << q[1].get<double>() << "," << q[2].get<double>() << "\n";
  return s.str();
}

// ε of the cube held at opposite face centres with the default model (μ 0.5, γ 0.05, m 8):
// 1/sqrt(1/γ² + 3/C²), C = μ cos(π/m), derived in docs/grasp-quality.md and
// tests/core/quality/ferrari_canny_test.cpp.
double cubeEpsilon() {
  const double c = 0.5 * std::cos(std::numbers::pi / 8);
  return 1.0 / std::sqrt(1.0 / (0.05 * 0.05) + 3.0 / (c * c));
}

TEST_F(ScoreCommand, AgreesWithAnalyzeAndTheCubeClosedForm) {
  // analysis.json carries ε on every grasp, and passes the checker's epsilon stage.
  const Outcome a = run({"analyze", kBox.string(), "-o", (root_ / "work" / "analysis").string()});
  ASSERT_EQ(a.code, 0) << a.err;
  const fs::path analysis_path = root_ / "work" / "analysis" / "analysis.json";
  std::string check_out, check_err;
  const int check = test::runUnderTimeout(
      {"python3", DKGRASP_CHECK_ANALYSIS, analysis_path.string(), "--stage", "epsilon"},
      (root_ / "work").string(), (root_ / "capture").string(), check_out, check_err);
  EXPECT_TRUE(WIFEXITED(check) && WEXITSTATUS(check) == 0) << check_out << check_err;
  const json analysis = json::parse(readText(analysis_path));
  const json& eps = analysis["parameters"]["epsilon"];
  EXPECT_EQ(eps["mu"], analysis["parameters"]["mu"]);  // one friction coefficient by default
  EXPECT_EQ(eps["torsion"], 0.05);
  EXPECT_EQ(eps["cone_edges"], 8);
  ASSERT_FALSE(analysis["grasps"].empty());
  for (const json& kp : analysis["kernel_pairs"])
    for (const json& g : kp["grasps"]) EXPECT_TRUE(g["epsilon"].is_number());
  for (const json& g : analysis["grasps"]) {
    EXPECT_GE(g["epsilon"].get<double>(), 0.0);
    EXPECT_LE(g["epsilon"].get<double>(), 0.05 * (1 + 1e-12));  // torsion bounds ε
  }

  // The cube's face centres, a same-face pair and the best grasp of analyze.
  const TriangleMesh box = loadMesh(kBox.string()).mesh;
  const Eigen::Vector3d lo = box.vertices.colwise().minCoeff(),
                        hi = box.vertices.colwise().maxCoeff();
  const Eigen::Vector3d mid = (lo + hi) / 2;
  // A cube in float precision (binary STL): ε moves by ~1e-8 relative, well inside 1e-6.
  ASSERT_NEAR((hi - lo).maxCoeff(), (hi - lo).minCoeff(), 1e-6) << "box_25mm.stl is a cube";
  const json best = analysis["grasps"][0];
  const json pairs = {{{"p", {hi.x(), mid.y(), mid.z()}}, {"q", {lo.x(), mid.y(), mid.z()}}},
                      {{"p", {hi.x(), mid.y(), mid.z()}}, {"q", {hi.x(), hi.y() - 1, mid.z()}}},
                      {{"p", best["p"]}, {"q", best["q"]}}};
  std::string csv = "px,py,pz,qx,qy,qz\n";
  for (const json& pair : pairs) csv += csvLine(pair["p"], pair["q"]);
  writeText(root_ / "work" / "pairs.csv", csv);
  // The same pairs as JSON, one value per line, with a key the format does not know.
  writeText(root_ / "work" / "pairs.json",
            json{{"planner", {{"name", "test"}, {"ids", {1, 2}}}}, {"pairs", pairs}}.dump(1));

  const json from_csv = scoreJson(root_ / "work" / "pairs.csv", out_);
  const json from_json = scoreJson(root_ / "work" / "pairs.json", root_ / "work" / "out_json");
  ASSERT_EQ(from_csv["pairs"].size(), 3u);
  ASSERT_EQ(from_json["pairs"].size(), 3u);
  EXPECT_EQ(from_csv["schema"], "dkgrasp.score/1");
  for (int i = 0; i < 3; ++i) {
    json c = from_csv["pairs"][i], j = from_json["pairs"][i];
    EXPECT_EQ(c["line"], i + 2);  // after the header
    c.erase("line");
    j.erase("line");
    EXPECT_EQ(c, j) << i;
    for (const char* key : {"p", "q", "nodes", "quality", "features", "factors", "epsilon"})
      EXPECT_TRUE(c.contains(key)) << key;
  }
  const json& centres = from_csv["pairs"][0];
  EXPECT_NEAR(centres["epsilon"].get<double>(), cubeEpsilon(), 1e-6 * cubeEpsilon());
  EXPECT_GT(centres["quality"].get<double>(), 0.0);
  EXPECT_TRUE(centres["rejected"].is_null());
  const json& same_face = from_csv["pairs"][1];
  EXPECT_EQ(same_face["epsilon"].get<double>(), 0.0);
  EXPECT_EQ(same_face["quality"].get<double>(), 0.0);
  EXPECT_EQ(same_face["rejected"], "sigma");  // one face, one kernel
  // The best grasp's own points map back to its nodes and get its F and ε.
  const json& again = from_csv["pairs"][2];
  EXPECT_EQ(again["nodes"], best["nodes"]);
  EXPECT_NEAR(again["quality"].get<double>(), best["quality"].get<double>(), 1e-12);
  EXPECT_NEAR(again["epsilon"].get<double>(), best["epsilon"].get<double>(), 1e-12);
  EXPECT_EQ(from_csv["parameters"], analysis["parameters"]);
}

// `score` rejects what the search rejects: a pair wider than --max-opening, and a pair the
// finger boxes cannot reach (fingers wider than the spool's 0.289 gap between its flanges,
// as in Analysis.FingersTooWideForTheSpoolCoreAreRejected), each with F = 0 and the reason.
TEST_F(ScoreCommand, AppliesTheSearchsOpeningAndFingerChecks) {
  writeText(root_ / "work" / "pairs.csv", "px,py,pz,qx,qy,qz\n26.75,17.34,12.5,1.75,17.34,12.5\n");
  const auto scorePair = [&](const fs::path& mesh, std::vector<std::string> flags) {
    std::vector<std::string> args = {"score",     mesh.string(), "--pairs",
                                     "pairs.csv", "-o",          out_.string()};
    args.insert(args.end(), flags.begin(), flags.end());
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return json::parse(readText(out_ / "score.json"))["pairs"][0];
  };
  const json wide_enough = scorePair(kBox, {"--max-opening", "26"});
  EXPECT_TRUE(wide_enough["rejected"].is_null());
  EXPECT_GT(wide_enough["quality"].get<double>(), 0.0);
  const json too_wide = scorePair(kBox, {"--max-opening", "24"});  // the pair is 25 apart
  EXPECT_EQ(too_wide["rejected"], "width");
  EXPECT_EQ(too_wide["quality"].get<double>(), 0.0);
  EXPECT_EQ(too_wide["factors"], wide_enough["factors"]);  // the factors stay as measured
  // The panda's 80 mm opening holds the 25 mm cube, not a 25 m one.
  EXPECT_TRUE(scorePair(kBox, {"--gripper", "panda", "--units", "mm"})["rejected"].is_null());
  EXPECT_EQ(scorePair(kBox, {"--gripper", "panda", "--units", "m"})["rejected"], "width");

  // A grasp across the spool's core that thin fingers reach.
  const fs::path spool = fs::path(DKGRASP_TEST_DATA) / "spool.off";
  const std::vector<std::string> thin = {"--finger-width", "0.02", "--finger-depth", "0.1"};
  std::vector<std::string> args = {"analyze", spool.string(), "-o", (root_ / "a").string()};
  args.insert(args.end(), thin.begin(), thin.end());
  ASSERT_EQ(run(args).code, 0);
  const json analysis = json::parse(readText(root_ / "a" / "analysis.json"));
  const auto onCore = [](const json& x) {
    return x[0].get<double>() > -0.164 && x[0].get<double>() < 0.125 &&
           std::hypot(x[1].get<double>(), x[2].get<double>()) < 0.25;
  };
  const auto core = std::find_if(analysis["grasps"].begin(), analysis["grasps"].end(),
                                 [&](const json& g) { return onCore(g["p"]) && onCore(g["q"]); });
  ASSERT_NE(core, analysis["grasps"].end()) << "no grasp across the spool's core";
  writeText(root_ / "work" / "pairs.csv",
            "px,py,pz,qx,qy,qz\n" + csvLine((*core)["p"], (*core)["q"]));
  const json reached = scorePair(spool, thin);
  EXPECT_TRUE(reached["rejected"].is_null());
  EXPECT_NEAR(reached["quality"].get<double>(), (*core)["quality"].get<double>(), 1e-12);
  const json blocked = scorePair(spool, {"--finger-width", "0.35", "--finger-depth", "0.3"});
  EXPECT_EQ(blocked["rejected"], "fingers");
  EXPECT_EQ(blocked["quality"].get<double>(), 0.0);
}

TEST_F(ScoreCommand, TorsionZeroGivesZeroAndIsEchoed) {
  writeText(root_ / "work" / "pairs.csv", "px,py,pz,qx,qy,qz\n26.75,17.34,12.5,1.75,17.34,12.5\n");
  const Outcome r = run({"score", kBox.string(), "--pairs", "pairs.csv", "-o", out_.string(),
                         "--torsion", "0", "--mu", "0.7"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json score = json::parse(readText(out_ / "score.json"));
  EXPECT_EQ(score["pairs"][0]["epsilon"], 0.0);  // two hard fingers never close
  EXPECT_EQ(score["parameters"]["epsilon"]["torsion"], 0.0);
  EXPECT_EQ(score["parameters"]["epsilon"]["mu"], 0.7);  // follows --mu
}

// With --rho surface, ρ of an external pair is ρ_s at the given points with S's own normal as
// the reference: on a face of the cube, exactly the distance to the face's nearest edge (flat
// faces are swept exactly), not the nearest nodes' value (a node spacing is ~1.7 mm here).
TEST_F(ScoreCommand, SurfaceRhoIsMeasuredAtTheGivenContacts) {
  const TriangleMesh box = loadMesh(kBox.string()).mesh;
  const Eigen::Vector3d lo = box.vertices.colwise().minCoeff(),
                        hi = box.vertices.colwise().maxCoeff();
  // Off the face centres: 5 mm towards +y and 3 mm towards +z, so the nearest edge is y's.
  const Eigen::Vector3d mid = (lo + hi) / 2 + Eigen::Vector3d(0, 5, 3);
  const json pairs = {{{"p", {hi.x(), mid.y(), mid.z()}}, {"q", {lo.x(), mid.y(), mid.z()}}}};
  writeText(root_ / "work" / "pairs.csv",
            "px,py,pz,qx,qy,qz\n" + csvLine(pairs[0]["p"], pairs[0]["q"]));
  const Outcome r = run(
      {"score", kBox.string(), "--pairs", "pairs.csv", "-o", out_.string(), "--rho", "surface"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json score = json::parse(readText(out_ / "score.json"));
  const double scale = score["normalization"]["scale"].get<double>();
  const double rho = score["pairs"][0]["features"]["rho"].get<double>();
  const double expected = (hi.y() - mid.y()) * scale;
  EXPECT_NEAR(rho, expected, 1e-6 * expected);
  EXPECT_EQ(score["parameters"]["rho"], "surface");
}

TEST_F(ScoreCommand, BadUsageExits2BeforeReadingAnything) {
  writeText(root_ / "work" / "pairs.csv", "px,py,pz,qx,qy,qz\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"score", kBox.string(), "-o", out_.string()},
        std::vector<std::string>{"score", kBox.string(), "--pairs", "pairs.csv", "-o",
                                 out_.string(), "--cone-edges", "2"},
        std::vector<std::string>{"score", kBox.string(), "--pairs", "missing.csv", "-o",
                                 out_.string(), "--torsion", "-1"},
        std::vector<std::string>{"analyze", kBox.string(), "-o", out_.string(), "--epsilon-mu",
                                 "11"}}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, kExitUsage) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_FALSE(fs::exists(out_));
  }
}

struct BadPairs {
  const char* name;
  const char* text;  // nullptr: no such file; "/": a directory
  const char* expect;
};

// Names the case in test listings (ctest shows GetParam()).
void PrintTo(const BadPairs& c, std::ostream* os) { *os << c.name; }

class BadPairsFile : public ScoreCommand, public ::testing::WithParamInterface<BadPairs> {};

TEST_P(BadPairsFile, Exits3WithOneLineNamingTheFileAndLine) {
  const BadPairs& c = GetParam();
  const fs::path file = root_ / "work" / c.name;
  if (c.text && std::string(c.text) == "/")
    fs::create_directories(file);
  else if (c.text)
    writeText(file, c.text);
  const Outcome r = run({"score", kBox.string(), "--pairs", file.string(), "-o", out_.string()});
  EXPECT_EQ(r.code, kExitBadInput) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find(c.name), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out_));
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadPairsFile,
    ::testing::Values(
        BadPairs{"missing.csv", nullptr, "cannot open"},
        BadPairs{"folder.csv", "/", "is a directory"},
        BadPairs{"empty.csv", "", "line 1: the header must be px,py,pz,qx,qy,qz"},
        BadPairs{"header.csv", "x,y,z,qx,qy,qz\n1,2,3,4,5,6\n", "line 1: the header"},
        BadPairs{"short.csv", "px,py,pz,qx,qy,qz\n1,2,3,4,5,6\n\n1,2,3,4,5\n",
                 "line 4: expected 6 numbers"},
        BadPairs{"long.csv", "px,py,pz,qx,qy,qz\n1,2,3,4,5,6,7\n", "line 2: more than 6"},
        BadPairs{"nan.csv", "px,py,pz,qx,qy,qz\n1,2,3,4,5,6\n1,nan,3,4,5,6\n",
                 "line 3: field 2 is not finite"},
        BadPairs{"inf.csv", "px,py,pz,qx,qy,qz\r\n1,2,3,4,5,1e999\r\n", "line 2: field 6"},
        BadPairs{"word.csv", "px,py,pz,qx,qy,qz\n1,2,3,4,five,6\n",
                 "line 2: field 5 is not a number"},
        BadPairs{"syntax.json",
                 "{\"pairs\": [\n  {\"p\": [1, 2, 3], \"q\": [4, 5, 6]},\n  {\"p\": [1, 2, 3] "
                 "\"q\": [4, 5, 6]}\n]}\n",
                 "line 3: not valid JSON"},
        BadPairs{"nan.json", "{\"pairs\": [\n{\"p\": [1, 2, 3],\n\"q\": [NaN, 5, 6]}]}\n",
                 "line 3: not valid JSON"},
        BadPairs{"noq.json", "[\n {\"p\": [1, 2, 3], \"q\": [4, 5, 6]},\n {\"p\": [1, 2, 3]}\n]\n",
                 "line 3: pair 2 needs \"p\" and \"q\""},
        BadPairs{"two.json", "[\n {\"p\": [1, 2, 3],\n  \"q\": [4, 5]}\n]\n",
                 "line 3: pair 1: \"q\" needs 3 numbers"},
        BadPairs{"huge.json", "[{\"p\": [1, 2, 3], \"q\": [4, 5, 1e999]}]",
                 "line 1: not valid JSON (at '1e999')"},
        BadPairs{"scalar.json", "{\"pairs\": [\n 7\n]}", "line 2: pair 1 must be an object"},
        BadPairs{"nopairs.json", "{\"p\": [1, 2, 3]}", "no \"pairs\" array"}),
    [](const auto& test_info) {
      std::string n = test_info.param.name;
      std::replace(n.begin(), n.end(), '.', '_');
      return n;
    });

TEST(ContactPairsFile, ReadsCsvVariantsAndJsonShapes) {
  // Blank lines, CRLF, a byte-order mark, spaces and a '+' sign are all fine.
  const auto csv = parseContactPairs(
      "\xEF\xBB\xBFpx, py, pz, qx, qy, qz\r\n\r\n 1, 2, 3, 4, 5, 6\r\n+1.5,-2e-3,0,7,8,9\r\n",
      "a.csv");
  ASSERT_EQ(csv.size(), 2u);
  EXPECT_EQ(csv[0].line, 3);
  EXPECT_EQ(csv[1].line, 4);
  EXPECT_EQ(csv[1].p, Eigen::Vector3d(1.5, -2e-3, 0));
  EXPECT_EQ(csv[1].q, Eigen::Vector3d(7, 8, 9));
  // A bare array in a file not named .json, with extra keys nested anywhere.
  const auto bare = parseContactPairs(
      "[\n {\"id\": {\"a\": [1, {\"b\": 2}]}, \"p\": [1, 2, 3], \"q\": [4, 5, 6]},\n"
      " {\"q\": [0, 0, 1], \"p\": [0, 0, -1], \"note\": \"x\"}\n]",
      "pairs.txt");
  ASSERT_EQ(bare.size(), 2u);
  EXPECT_EQ(bare[0].line, 2);
  EXPECT_EQ(bare[1].line, 3);
  EXPECT_EQ(bare[1].p, Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(bare[1].q, Eigen::Vector3d(0, 0, 1));
  EXPECT_TRUE(parseContactPairs("{\"pairs\": []}", "x.json").empty());
  EXPECT_TRUE(parseContactPairs("px,py,pz,qx,qy,qz\n", "x.csv").empty());
  EXPECT_THROW(parseContactPairs("[1, 2]", "x.json"), InputError);
}

}  // namespace
}  // namespace dk
