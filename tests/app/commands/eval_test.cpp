// `dkgrasp eval` on the real binary (DKGRASP_BINARY): a tiny dataset runs to eval.json and a
// readable plot; every kind of bad dataset exits 3 with one line and writes nothing. Plus the
// dataset reader and the evaluation against the planner's own ranking, in process.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "app/commands/exit_codes.h"
#include "app/files/eval_dataset.h"
#include "app/pipeline/grasp_evaluation.h"
#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/normalization.h"
#include "core/quality/pair_epsilon.h"
#include "core/util/errors.h"
#include "tests/app/support/run_binary.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

const std::string kBox = std::string(DKGRASP_TEST_DATA) + "/box_25mm.stl";

// box_25mm.stl spans (1.7525, 4.8363, 0) to (26.7525, 29.8363, 25): its three face-centre pairs.
const char* kBoxPairs =
    "px,py,pz,qx,qy,qz\n"
    "1.7525,17.3363,12.5,26.7525,17.3363,12.5\n"
    "14.2525,4.8363,12.5,14.2525,29.8363,12.5\n"
    "14.2525,17.3363,0,14.2525,17.3363,25\n";

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class EvalCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dkgrasp_eval_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "capture");
    fs::create_directories(dir_ / "data");
    writeText(dir_ / "data" / "box.csv", kBoxPairs);
    writeManifest("{\"objects\": [{\"mesh\": \"" + kBox + "\", \"pairs\": \"box.csv\"}]}");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void writeManifest(const std::string& text) { writeText(dir_ / "data" / "dataset.json", text); }

  int run(const std::vector<std::string>& args) {
    std::vector<std::string> command = {DKGRASP_BINARY, "eval"};
    command.insert(command.end(), args.begin(), args.end());
    const int status = test::runUnderTimeout(command, "", (dir_ / "capture").string(), out_, err_);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // Exit 3, one line on stderr containing `expect`, nothing on stdout, no output folder.
  void expectRefused(const std::string& expect) {
    const fs::path out = dir_ / "out";
    EXPECT_EQ(
        run({(dir_ / "data").string(), "-o", out.string(), "--level", "2", "--grid-step", "5"}),
        kExitBadInput)
        << err_;
    EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_;
    EXPECT_NE(err_.find(expect), std::string::npos) << err_;
    EXPECT_TRUE(out_.empty()) << out_;
    EXPECT_FALSE(fs::exists(out)) << "partial output";
  }

  fs::path dir_;
  std::string out_, err_;
};

TEST_F(EvalCommand, TinyDatasetWritesEvalJsonAndAReadablePlot) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run({(dir_ / "data").string(), "-o", out.string(), "--level", "2", "--grid-step", "2.5",
                 "--top", "6"}),
            0)
      << err_;
  EXPECT_EQ(out_, (out / "eval.json").string() + "\n");
  const nlohmann::json j = nlohmann::json::parse(readText(out / "eval.json"));
  EXPECT_EQ(j["schema"], "dkgrasp.eval/1");
  EXPECT_EQ(j["parameters"]["top_k"], 6);
  EXPECT_EQ(j["parameters"]["grid"]["values"].size(), 5u);  // 0, 2.5, ..., 10
  ASSERT_EQ(j["settings"].size(), 125u);
  for (const auto& s : j["settings"]) {
    const long long counted =
        s["tp"].get<long long>() + s["fp"].get<long long>() + s["fn"].get<long long>();
    EXPECT_EQ(counted, s["c"].get<double>() > 0 ? 6 : 0) << s;
    EXPECT_GE(s["precision"].get<double>(), 0.0);
    EXPECT_LE(s["precision"].get<double>(), 1.0);
  }
  // The best has the highest F-measure of all settings.
  double top = 0;
  for (const auto& s : j["settings"]) top = std::max(top, s["f_measure"].get<double>());
  EXPECT_EQ(j["best"]["f_measure"].get<double>(), top);
  for (const char* k : {"a", "b", "c", "precision", "recall", "truth_found", "truth_total"})
    EXPECT_TRUE(j["best"].contains(k)) << k;
  EXPECT_EQ(j["best"]["truth_total"], 3);
  for (const char* k : {"a", "b", "c"}) EXPECT_EQ(j["curves"][k].size(), 5u) << k;
  // The paper's setting is reported at its own values.
  EXPECT_EQ(j["paper"]["a"], 3.9);
  // On a box, face-centre ground truth lands on six different kernels and is found.
  const auto& object = j["objects"][0];
  ASSERT_EQ(object["ground_truth"].size(), 3u);
  for (const auto& t : object["ground_truth"]) {
    EXPECT_GE(t["kernels"][0].get<int>(), 0);
    EXPECT_NE(t["kernels"][0], t["kernels"][1]);
    EXPECT_LT(t["surface_distance"][0].get<double>(), 1e-4);  // the corners are given to 1e-4
  }
  EXPECT_GT(object["candidate_pairs"].get<int>(), 0);
  EXPECT_GT(j["best"]["tp"].get<int>(), 0);

  const cv::Mat png = cv::imread((out / "pr_curves.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 1200);
  EXPECT_EQ(png.rows, 900);
  EXPECT_EQ(png.channels(), 3);
  // No temporary files left next to the outputs.
  int files = 0;
  for (const auto& e : fs::directory_iterator(out)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);

  // Same input and options, same JSON.
  const std::string first = readText(out / "eval.json");
  ASSERT_EQ(run({(dir_ / "data" / "dataset.json").string(), "-o", out.string(), "--level", "2",
                 "--grid-step", "2.5", "--top", "6"}),
            0)
      << err_;
  EXPECT_EQ(readText(out / "eval.json"), first);
}

TEST_F(EvalCommand, AxesSweepVisitsThreeCurves) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run({(dir_ / "data").string(), "-o", out.string(), "--level", "2", "--grid-step", "2",
                 "--sweep", "axes"}),
            0)
      << err_;
  const nlohmann::json j = nlohmann::json::parse(readText(out / "eval.json"));
  EXPECT_EQ(j["parameters"]["sweep"], "axes");
  EXPECT_EQ(j["settings"].size(), 18u);      // 3 curves of 0, 2, ..., 10
  EXPECT_EQ(j["curves"]["a"][0]["b"], 5.8);  // a first, with b and c at --b, --c
}

TEST_F(EvalCommand, MissingManifestIsRefused) {
  fs::remove(dir_ / "data" / "dataset.json");
  expectRefused("dataset.json: cannot open the dataset manifest");
}

TEST_F(EvalCommand, MalformedManifestIsRefused) {
  writeManifest("{\"objects\": [");
  expectRefused("dataset.json: not valid JSON");
}

TEST_F(EvalCommand, ManifestWithoutObjectsIsRefused) {
  writeManifest("{\"objects\": []}");
  expectRefused("expected {\"objects\"");
}

TEST_F(EvalCommand, ObjectWithoutPairsFieldIsRefused) {
  writeManifest("{\"objects\": [{\"mesh\": \"" + kBox + "\"}]}");
  expectRefused("objects[0]: needs string fields");
}

TEST_F(EvalCommand, MissingPairFileIsRefused) {
  fs::remove(dir_ / "data" / "box.csv");
  expectRefused("box.csv: cannot open the pairs file");
}

TEST_F(EvalCommand, MissingMeshIsRefused) {
  writeManifest("{\"objects\": [{\"mesh\": \"nowhere.stl\", \"pairs\": \"box.csv\"}]}");
  expectRefused("nowhere.stl: no such mesh file");
}

TEST_F(EvalCommand, MeshThatIsNotAMeshIsRefusedWithoutOutput) {
  writeText(dir_ / "data" / "junk.obj", "this is not a mesh\n");
  writeManifest("{\"objects\": [{\"mesh\": \"" + kBox +
                "\", \"pairs\": \"box.csv\"}, {\"mesh\": \"junk.obj\", \"pairs\": \"box.csv\"}]}");
  expectRefused("junk.obj");
}

TEST_F(EvalCommand, BadPairFilesAreRefusedNamingTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"x,y,z\n1,2,3\n", "line 1: the header must be px,py,pz,qx,qy,qz"},
      {"px,py,pz,qx,qy,qz\n1,2,3,4,5\n", "line 2: expected 6 numbers"},
      {"px,py,pz,qx,qy,qz\n1,2,3,4,five,6\n", "line 2: field 5 is not a number"},
      {"px,py,pz,qx,qy,qz\n1,2,nan,4,5,6\n", "line 2: field 3 is not finite"},
      {"px,py,pz,qx,qy,qz\n\n1,2,3,1,2,3\n", "line 3: the two contacts coincide"},
      {"px,py,pz,qx,qy,qz\n", "no contact pairs"},
      {"", "line 1: the header must be px,py,pz,qx,qy,qz"},
  };
  for (const auto& [text, expect] : cases) {
    SCOPED_TRACE(expect);
    writeText(dir_ / "data" / "box.csv", text);
    expectRefused(std::string("box.csv: ") + expect);
  }
}

TEST_F(EvalCommand, BadOptionsAreUsageErrors) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(run({(dir_ / "data").string(), "-o", out.string(), "--grid-step", "0"}), kExitUsage);
  EXPECT_EQ(run({(dir_ / "data").string(), "-o", out.string(), "--sweep", "spiral"}), kExitUsage);
  EXPECT_EQ(run({(dir_ / "data").string(), "-o", out.string(), "--top", "0"}), kExitUsage);
  EXPECT_FALSE(fs::exists(out));
}

TEST(EvalDataset, JsonPairFilesAndRelativePaths) {
  const fs::path dir =
      fs::temp_directory_path() / ("dkgrasp_eval_ds_" + std::to_string(::getpid()));
  fs::create_directories(dir / "gt");
  writeText(dir / "gt" / "box.json",
            "{\"pairs\": [{\"p\": [1.7525, 17.3363, 12.5], "
            "\"q\": [26.7525, 17.3363, 12.5]}]}");
  fs::copy_file(kBox, dir / "box.stl", fs::copy_options::overwrite_existing);
  writeText(
      dir / "gt" / "set.json",
      "{\"objects\": [{\"mesh\": \"../box.stl\", \"pairs\": \"box.json\", \"name\": \"b\"}]}");
  const EvalDataset d = readEvalDataset((dir / "gt" / "set.json").string());
  ASSERT_EQ(d.objects.size(), 1u);
  EXPECT_EQ(d.objects[0].name, "b");
  EXPECT_EQ(fs::path(d.objects[0].mesh_path), dir / "gt" / ".." / "box.stl");
  ASSERT_EQ(d.objects[0].truth.size(), 1u);
  EXPECT_EQ(d.objects[0].truth[0].q, Eigen::Vector3d(26.7525, 17.3363, 12.5));
  fs::remove_all(dir);
}

// The shipped ground truth reads as a dataset, lies on each mesh's surface, and carries the ε
// that the Ferrari–Canny code gives its pairs (samples/ground_truth/README.md).
TEST(EvalDataset, SampleGroundTruthIsOnTheSurfacesWithItsEpsilon) {
  const EvalDataset d = readEvalDataset(std::string(DKGRASP_SAMPLES) + "/ground_truth");
  ASSERT_EQ(d.objects.size(), 4u);
  for (const EvalObject& o : d.objects) {
    SCOPED_TRACE(o.name);
    LoadedMesh loaded = loadMesh(o.mesh_path, {});
    repairOrientation(loaded.mesh);
    const Normalization n =
        computeNormalization(loaded.mesh, analyzeTopology(loaded.mesh).watertight);
    const TriangleMesh unit = normalized(loaded.mesh, n);
    const SurfaceQuery surface(unit);
    const WrenchFrame frame = wrenchFrame(unit, Eigen::Vector3d::Zero());
    const nlohmann::json file = nlohmann::json::parse(readText(o.pairs_path));
    ASSERT_EQ(o.truth.size(), 5u);
    ASSERT_EQ(file["pairs"].size(), 5u);
    for (size_t k = 0; k < o.truth.size(); ++k) {
      const double recorded = file["pairs"][k]["epsilon"].get<double>();
      const Eigen::Vector3d p = n.toUnit(o.truth[k].p);
      const Eigen::Vector3d q = n.toUnit(o.truth[k].q);
      EXPECT_LT(surface.closestPoint(p).distance, 1e-9);
      EXPECT_LT(surface.closestPoint(q).distance, 1e-9);
      const double eps = pairEpsilon(surface, frame, p, q, EpsilonOptions{});
      EXPECT_GT(eps, 0.0);
      EXPECT_NEAR(eps, recorded, 1e-9 * recorded) << "pair " << k;
    }
  }
}

// The evaluation ranks candidates exactly as the planner does: at the paper's a, b, c its top K
// are analyze's top K.
TEST(GraspEvaluation, PaperSettingRanksAsTheAnalysis) {
  EvalObject object;
  object.name = "duck";
  object.mesh_path = std::string(DKGRASP_TEST_DATA) + "/duck.obj";
  object.pairs_path = "inline";
  ContactPair c;
  c.p = {0.0, 0.0, 0.0};
  c.q = {1.0, 0.0, 0.0};
  object.truth = {c};
  EvalOptions o;
  o.analysis.model.level = 2;
  o.analysis.grasp.search.top_k = 15;
  const EvaluatedObject e = evaluateObject(object, o);
  AnalysisOptions ao = o.analysis;
  ao.mesh_path = object.mesh_path;
  const Analysis a = analyze(ao);
  const ObjectFigures f = figuresAt(e, {}, 15);
  ASSERT_EQ(f.ranked.size(), a.grasps.search.top.size());
  for (size_t k = 0; k < f.ranked.size(); ++k) {
    EXPECT_EQ(e.sweep.candidates.pairs[f.ranked[k]].p, a.grasps.search.top[k].p);
    EXPECT_EQ(e.sweep.candidates.pairs[f.ranked[k]].q, a.grasps.search.top[k].q);
  }
  EXPECT_EQ(f.counts.tp + f.counts.fp + f.counts.fn, 15);
}

}  // namespace
}  // namespace dk
