// The bad-input corpus (tests/data/bad/, README.md there) run on the real binary: every file
// has its documented outcome. A refused file exits 3 with exactly one line on stderr naming
// it, nothing on stdout and no output folder; a file that loads with repairs exits 0 with an
// analysis.json that passes tools/check_analysis.py and carries the expected warning. No run
// may crash or hang (each runs under `timeout`). Plus the cases made at test time: a
// directory, an unreadable file, a missing file and a 2-million-triangle STL.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands/exit_codes.h"
#include "core/io/mesh_loading.h"
#include "core/mesh/mesh_topology.h"
#include "core/util/errors.h"
#include "tests/app/support/run_binary.h"

namespace dk {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(DKGRASP_TEST_DATA) / "bad";
constexpr double kPi = 3.14159265358979323846;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A corpus file and its documented outcome.
struct CorpusCase {
  const char* file;
  int exit_code;  ///< kExitBadInput or kExitOk
  /// Refused: text of the one error line. Loaded: text of one input.warnings entry; "" for a
  /// file that must load without any loading or topology warning.
  const char* expect;
};

void PrintTo(const CorpusCase& c, std::ostream* os) { *os << c.file; }

const CorpusCase kCorpusCases[] = {
    // Refused: exit 3.
    {"empty.obj", kExitBadInput, "empty file"},
    {"empty.stl", kExitBadInput, "empty file"},
    {"truncated.stl", kExitBadInput, "binary STL header claims 12 triangles but the file holds 5"},
    {"stl_count_too_high.stl", kExitBadInput, "claims 100 triangles but the file holds 12"},
    {"stl_count_4_billion.stl", kExitBadInput, "claims 4294967295 triangles but the file holds 12"},
    {"stl_solid_named_bad_alloc.stl", kExitBadInput, "no triangles in the file"},
    {"stl_solid_header_count_lies.stl", kExitBadInput,
     "claims 100 triangles but the file holds 12"},
    {"stl_shorter_than_header.stl", kExitBadInput, "shorter than the 84-byte header"},
    {"stl_no_triangles.stl", kExitBadInput, "binary STL holds no triangles"},
    {"nan_vertex.obj", kExitBadInput, "NaN or Inf vertex coordinate (vertex 2)"},
    {"inf_vertex.obj", kExitBadInput, "NaN or Inf vertex coordinate (vertex 7)"},
    {"nan_vertex.stl", kExitBadInput, "NaN or Inf vertex coordinate (vertex 0)"},
    {"inf_vertex.off", kExitBadInput, "NaN or Inf vertex coordinate (vertex 2)"},
    {"obj_index_out_of_range.obj", kExitBadInput,
     "line 8: vertex index 9 out of range (the file has 4 vertices)"},
    {"obj_negative_index_out_of_range.obj", kExitBadInput,
     "line 8: relative vertex index -9 reaches before the first vertex"},
    {"obj_index_zero.obj", kExitBadInput, "line 8: vertex index 0"},
    {"obj_bad_index_token.obj", kExitBadInput, "line 8: bad vertex index 'four'"},
    {"obj_vertex_with_two_coordinates.obj", kExitBadInput,
     "line 1: a vertex needs three numeric coordinates"},
    {"zero_area_faces.obj", kExitBadInput, "no triangles left after cleaning"},
    {"all_vertices_coincide.obj", kExitBadInput, "zero extent: all vertices coincide"},
    {"extent_too_large.obj", kExitBadInput, "extent out of range"},
    {"thinner_than_weld_distance.obj", kExitBadInput, "the parts are thinner than that"},
    {"prose.obj", kExitBadInput, "not an OBJ file: no vertex or face statements"},
    {"prose.stl", kExitBadInput, "not an STL file"},
    {"prose.ply", kExitBadInput, "not a PLY file"},
    {"garbage.bin", kExitBadInput, "cannot be read as a mesh"},
    {"garbage.obj", kExitBadInput, "not an OBJ file: binary data"},
    {"garbage.stl", kExitBadInput, "binary STL header claims"},
    {"garbage.ply", kExitBadInput, "not a PLY file"},
    {"garbage.off", kExitBadInput, "not an OFF file"},
    {"bad_header.off", kExitBadInput, "not an OFF file: the first word is 'OFX'"},
    {"off_counts_lie.off", kExitBadInput, "OFF header claims 4 vertices and 6 faces"},
    {"off_index_out_of_range.off", kExitBadInput, "out-of-range vertex index"},
    {"ply_vertex_count_lies.ply", kExitBadInput, "PLY header claims 100 vertices"},
    {"ply_face_count_lies.ply", kExitBadInput,
     "PLY header claims 40 faces but the file ends after 4"},
    {"ply_binary_vertex_count_lies.ply", kExitBadInput, "misaligns the data"},
    {"ply_binary_truncated.ply", kExitBadInput, "truncated binary PLY"},
    {"only_points_and_lines.obj", kExitBadInput,
     "no triangles in the file (only points and lines)"},
    {"only_comments.obj", kExitBadInput, "no vertices or faces in the file"},
    {"vertices_only.obj", kExitBadInput, "no triangles in the file"},
    {"ascii_stl_truncated.stl", kExitBadInput,
     "ASCII STL line 12: expected a vertex coordinate, found the end of the file"},
    {"ascii_stl_four_vertices.stl", kExitBadInput,
     "ASCII STL line 14: facet 1 (line 9) has a fourth vertex: STL facets are triangles"},
    {"ascii_stl_misspelt_keyword.stl", kExitBadInput,
     "ASCII STL line 5: expected 'vertex' or 'endloop', found 'vertx'"},
    {"ascii_stl_stray_binary_byte.stl", kExitBadInput,
     "ASCII STL line 4: expected a vertex coordinate, found '0.0?'"},
    {"stl_executable_renamed.stl", kExitBadInput,
     "not an STL file: its binary header claims 64 triangles (3284 bytes) but 812 more bytes "
     "follow"},
    {"stl_count_too_low.stl", kExitBadInput,
     "not an STL file: its binary header claims 10 triangles (584 bytes) but 100 more bytes "
     "follow"},
    {"single_triangle.obj", kExitBadInput, "flat: all vertices lie in a slab 0 thick"},
    {"flat_grid.obj", kExitBadInput, "flat: all vertices lie in a slab 0 thick"},
    {"near_flat_slab.obj", kExitBadInput,
     "flat: all vertices lie in a slab 1e-05 thick, under 0.0001 of the bounding-box diagonal "
     "(1.41)"},
    // Loaded, with repairs or warnings: exit 0.
    {"coordinates_1e30.obj", kExitOk, ""},
    {"coordinates_1e-30.obj", kExitOk, ""},
    {"far_from_origin.obj", kExitOk, ""},
    {"non_manifold_fan.obj", kExitOk, "non-manifold: 1 edge"},
    {"non_manifold_vertex.obj", kExitOk, "non-manifold: 1 vertex"},
    {"flipped_faces.obj", kExitOk, "orientation: 4 faces flipped to agree with their neighbours"},
    {"inside_out.obj", kExitOk, "orientation: 12 faces flipped to agree with their neighbours"},
    {"several_components.obj", kExitOk, "3 components"},
    {"open_box.obj", kExitOk, "open surface: 4 boundary edges in 1 loop"},
    {"cube_vertex_pulled_far.obj", kExitOk,
     "orientation: 4 faces flipped to agree with their neighbours"},
    {"genus3_plate.obj", kExitOk, "genus 3 (not genus 0: the model may bridge holes)"},
    {"été cube 3.obj", kExitOk, ""},
    {"stl_trailing_bytes_under_one_facet.stl", kExitOk,
     "binary STL has 2 bytes after its last triangle (ignored)"},
    {"stl_zero_padding.stl", kExitOk,
     "binary STL has 340 zero bytes after its last triangle (ignored)"},
    {"ascii_stl_upper_case.stl", kExitOk, ""},
    {"ascii_stl_no_endsolid.stl", kExitOk,
     "ASCII STL ends without 'endsolid' (line 29): truncated after a facet?"},
    {"duplicate_face.obj", kExitOk, "dropped 1 duplicate face"},
    {"fin_both_windings.obj", kExitOk, "dropped 2 faces present with both windings"},
    {"degenerate_faces.obj", kExitOk, "dropped 2 degenerate faces (repeated vertex or zero area)"},
    {"unknown_statements.obj", kExitOk, "ignored 2 unrecognised lines"},
    {"nan_in_unused_vertex.obj", kExitOk, "1 unused vertex with NaN or Inf coordinates (removed)"},
    {"points_and_lines_mixed.obj", kExitOk, "dropped 2 points and lines"},
    {"crlf_bom.obj", kExitOk, ""},
    {"quads_and_ngon.obj", kExitOk, ""},
    {"moebius.obj", kExitOk, "orientation: no consistent orientation exists"},
    {"ply_binary_cube.ply", kExitOk, ""},
    {"off_with_comments.off", kExitOk, ""},
};

// What loading and topology warn about; a clean file shows none of these.
const char* const kLoadingWarnings[] = {
    "dropped",      "open surface", "non-manifold", "inconsistent orientation",
    "orientation:", "components",   "genus",        "ignored",
    "unused vert",  "binary STL",   "ASCII STL",    "split "};

using Outcome = test::BinaryRun;

// Each test gets an empty `parent_` in which `dir_` (the -o folder) does not exist yet.
class BadInputFixture {
 protected:
  void makeDirs(const std::string& name) {
    std::string clean = name;
    for (char& c : clean) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    root_ = fs::temp_directory_path() / ("dkgrasp_bad_" + std::to_string(::getpid()) + "_" + clean);
    fs::remove_all(root_);
    parent_ = root_ / "parent";
    capture_ = root_ / "capture";
    fs::create_directories(parent_);
    fs::create_directories(capture_);
    dir_ = parent_ / "out";
  }
  void removeDirs() {
    std::error_code ignored;
    for (const auto& entry : fs::recursive_directory_iterator(root_, ignored)) {
      fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, ignored);
    }
    fs::remove_all(root_, ignored);
  }

  Outcome run(const std::vector<std::string>& command, const fs::path& cwd = {}) const {
    return test::runUnderTimeout(command, cwd.empty() ? parent_.string() : cwd.string(),
                                 capture_.string());
  }

  Outcome analyze(const fs::path& mesh, std::vector<std::string> extra = {"--level", "2"}) const {
    std::vector<std::string> command{DKGRASP_BINARY, "analyze", mesh.string(), "-o", dir_.string()};
    command.insert(command.end(), extra.begin(), extra.end());
    return run(command);
  }

  // Neither crashed nor hung: a normal exit with a code of its own.
  static void expectNoCrash(const Outcome& r) {
    ASSERT_TRUE(r.exited()) << "killed by signal " << (r.status >= 0 ? WTERMSIG(r.status) : -1)
                            << "; stderr: " << r.err;
    EXPECT_NE(r.code(), 124) << "timed out: a hang";
    EXPECT_NE(r.code(), 134) << "abort";
    EXPECT_NE(r.code(), 139) << "segmentation fault";
  }

  // Refused: `code`, one line naming the file (its base name at least) and saying `expect`,
  // nothing on stdout, no folder, no file.
  void expectRefused(const Outcome& r, const fs::path& mesh, const std::string& expect,
                     int code = kExitBadInput) const {
    expectNoCrash(r);
    EXPECT_EQ(r.code(), code) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << r.err;
    EXPECT_NE(r.err.find(mesh.filename().string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(dir_)) << "the output folder was created";
    EXPECT_TRUE(fs::is_empty(parent_)) << "a file was written beside it";
  }

  // Loaded: exit 0, stdout names analysis.json, which passes the checker.
  nlohmann::json expectAnalysis(const Outcome& r) const {
    expectNoCrash(r);
    EXPECT_EQ(r.code(), 0) << r.err;
    const fs::path json = dir_ / "analysis.json";
    EXPECT_TRUE(fs::is_regular_file(json));
    EXPECT_TRUE(fs::is_regular_file(dir_ / "model.ply"));
    EXPECT_NE(r.out.find("analysis.json"), std::string::npos) << r.out;
    // Every stderr line of a successful run is a warning.
    std::size_t begin = 0;
    for (std::size_t end; (end = r.err.find('\n', begin)) != std::string::npos; begin = end + 1) {
      EXPECT_EQ(r.err.compare(begin, 9, "warning: "), 0) << r.err.substr(begin, end - begin);
    }
    if (!fs::is_regular_file(json)) return {};
    const Outcome check =
        run({"python3", DKGRASP_CHECK_ANALYSIS, json.string(), "--stage", "kernels"});
    EXPECT_TRUE(check.exited() && check.code() == 0) << check.out << check.err;
    try {
      return nlohmann::json::parse(readText(json));
    } catch (const std::exception& e) {
      ADD_FAILURE() << "analysis.json does not parse: " << e.what();
      return {};
    }
  }

  fs::path root_, parent_, capture_, dir_;
};

class BadInputCorpusTest : public ::testing::TestWithParam<CorpusCase>, public BadInputFixture {
 protected:
  void SetUp() override { makeDirs(GetParam().file); }
  void TearDown() override { removeDirs(); }
};

TEST_P(BadInputCorpusTest, HasItsDocumentedOutcome) {
  const CorpusCase& c = GetParam();
  const fs::path mesh = kCorpus / fs::path(c.file);
  ASSERT_TRUE(fs::is_regular_file(mesh)) << mesh;
  const Outcome r = analyze(mesh);
  if (c.exit_code != kExitOk) {
    expectRefused(r, mesh, c.expect, c.exit_code);
    return;
  }
  const nlohmann::json analysis = expectAnalysis(r);
  ASSERT_TRUE(analysis.contains("input")) << r.err;
  std::vector<std::string> warnings;
  for (const auto& w : analysis["input"]["warnings"]) warnings.push_back(w.get<std::string>());
  std::string all;
  for (const std::string& w : warnings) all += "\n  " + w;
  if (std::string(c.expect).empty()) {
    for (const std::string& w : warnings) {
      for (const char* loading : kLoadingWarnings) {
        EXPECT_EQ(w.find(loading), std::string::npos) << "unexpected warning: " << w;
      }
    }
  } else {
    EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(),
                            [&](const std::string& w) { return w.find(c.expect) != w.npos; }))
        << "no warning contains \"" << c.expect << "\"; the warnings are:" << all;
    // Warnings reach stderr too, naming the file.
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputCorpusTest, ::testing::ValuesIn(kCorpusCases),
                         [](const ::testing::TestParamInfo<CorpusCase>& param_info) {
                           std::string name;
                           for (const unsigned char c : std::string(param_info.param.file)) {
                             name += std::isalnum(c) ? static_cast<char>(c) : '_';
                           }
                           return name;
                         });

TEST(BadInputCorpus, EveryFileIsListedInTheTableAndTheReadme) {
  const std::string readme = readText(kCorpus / "README.md");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md" || name == "make_corpus.py") continue;
    ++files;
    EXPECT_TRUE(std::any_of(std::begin(kCorpusCases), std::end(kCorpusCases),
                            [&](const CorpusCase& c) { return name == c.file; }))
        << name << " has no case in kCorpusCases";
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name << " is not in README.md";
    EXPECT_LT(fs::file_size(entry.path()), 100u * 1024u) << name << " is too big to commit";
  }
  EXPECT_EQ(files, static_cast<int>(std::size(kCorpusCases)));
  EXPECT_GE(files, 25);
}

// ---------------------------------------------------------------------------------------------
// Cases made at test time.

class BadInputTest : public ::testing::Test, public BadInputFixture {
 protected:
  void SetUp() override {
    makeDirs(::testing::UnitTest::GetInstance()->current_test_info()->name());
    files_ = root_ / "files";
    fs::create_directories(files_);
  }
  void TearDown() override { removeDirs(); }

  fs::path copyOf(const char* corpus_file, const std::string& name) const {
    const fs::path to = files_ / fs::path(name);
    fs::copy_file(kCorpus / fs::path(corpus_file), to);
    return to;
  }

  fs::path files_;  // inputs made by the test, apart from parent_
};

TEST_F(BadInputTest, Directory) {
  fs::create_directory(files_ / "meshes.obj");
  expectRefused(analyze(files_ / "meshes.obj"), files_ / "meshes.obj", "is a directory");
}

TEST_F(BadInputTest, MissingFile) {
  expectRefused(analyze(files_ / "missing.stl"), files_ / "missing.stl", "file not found");
}

// Root reads a mode-000 file anyway, so as root the binary runs as nobody: setpriv drops the
// privileges in the child, before dkgrasp starts.
TEST_F(BadInputTest, NoReadPermission) {
  const fs::path mesh = copyOf("été cube 3.obj", "locked.obj");
  fs::permissions(mesh, fs::perms::none);
  std::vector<std::string> command{DKGRASP_BINARY, "analyze", mesh.string(), "-o", dir_.string(),
                                   "--level",      "2"};
  if (::geteuid() == 0) {
    command.insert(command.begin(),
                   {"setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups", "--"});
  }
  expectRefused(run(command), mesh, "cannot be opened for reading: permission denied");
}

// A write that fails half-way (a 1000-byte file-size limit stands in for a full disk; SIGXFSZ
// is ignored, so the write returns EFBIG): exit 5, one line naming the file, and no file in
// the output folder, not even the temporary one.
TEST_F(BadInputTest, WriteFailureLeavesNoPartialFile) {
  const fs::path mesh = kCorpus / "open_box.obj";
  const Outcome r =
      run({"sh", "-c", "trap '' XFSZ; exec prlimit --fsize=1000 -- \"$0\" \"$@\"", DKGRASP_BINARY,
           "analyze", mesh.string(), "-o", dir_.string(), "--level", "2"});
  expectNoCrash(r);
  EXPECT_EQ(r.code(), kExitOutput) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("analysis.json"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(!fs::exists(dir_) || fs::is_empty(dir_)) << "a partial file was left";
}

// A binary STL whose header claims 4294967295 triangles and whose size says the same (a
// sparse 214 GB file): refused from the header alone, with the default limit and with the
// largest. The binary runs with 1 GB of address space, so that allocating for the claimed
// triangles (48 GB of indices) would fail with exit 1 (except under ASan: see kSanitizedBuild).
TEST_F(BadInputTest, BinaryStlClaimingFourBillionTrianglesIsRefusedBeforeAllocating) {
  constexpr std::uint32_t kClaimed = 0xFFFFFFFFu;
  const fs::path mesh = files_ / "four_billion.stl";
  {
    std::ofstream out(mesh, std::ios::binary);
    const char header[80] = "dkgrasp test: a header that claims 4294967295 triangles";
    out.write(header, sizeof header);
    out.write(reinterpret_cast<const char*>(&kClaimed), sizeof kClaimed);
  }
  fs::resize_file(mesh, 84u + 50u * std::uintmax_t{kClaimed});  // a hole: no disk used
  for (const std::string limit : {"20000000", "2147483647"}) {
    std::vector<std::string> command{DKGRASP_BINARY, "analyze",         mesh.string(), "-o",
                                     dir_.string(),  "--max-triangles", limit};
    if (!test::kSanitizedBuild)
      command.insert(command.begin(), {"prlimit", "--as=1073741824", "--"});
    expectRefused(run(command), mesh, "too many triangles: 4294967295 (limit " + limit + ")");
  }
}

TEST_F(BadInputTest, ErrorWithoutOutputFolderWritesNothingInTheWorkingDirectory) {
  // Without -o the folder would be dkgrasp-out/<stem> in the working directory (parent_).
  const fs::path mesh = kCorpus / "truncated.stl";
  const Outcome r = run({DKGRASP_BINARY, "analyze", mesh.string(), "--level", "2"});
  expectRefused(r, mesh, "truncated");
}

TEST_F(BadInputTest, ErrorWithANestedOutputFolderCreatesNoParent) {
  const fs::path mesh = kCorpus / "prose.obj";
  const Outcome r =
      run({DKGRASP_BINARY, "analyze", mesh.string(), "-o", (parent_ / "a" / "b" / "out").string()});
  expectRefused(r, mesh, "not an OBJ file");
}

TEST_F(BadInputTest, UnicodeAndSpacesInTheNameOfARefusedFile) {
  const fs::path mesh = copyOf("garbage.obj", "déjà vu 2.obj");
  expectRefused(analyze(mesh), mesh, "not an OBJ file");
}

// Regression: app/commands/cli.cpp printed the InputError message verbatim, and the message carries
// the path as given, so a newline in a file name split the one error line in two (fixed in 88f3a01:
// control bytes are printed as \xNN).
TEST_F(BadInputTest, FileNameWithANewlineStillGivesOneErrorLine) {
  const fs::path mesh = copyOf("empty.obj", "two\nlines.obj");
  const Outcome r = analyze(mesh);
  expectNoCrash(r);
  EXPECT_EQ(r.code(), kExitBadInput) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("lines.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_));
}

// Regression: the same verbatim path let a file name send terminal escape sequences.
TEST_F(BadInputTest, FileNameWithAnEscapeSequenceIsPrintedSafely) {
  const fs::path mesh = copyOf("prose.obj", "red\x1b[31malert.obj");
  const Outcome r = analyze(mesh);
  expectNoCrash(r);
  EXPECT_EQ(r.code(), kExitBadInput) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "raw ESC on stderr";
}

// Regression: app/commands/analyze_command.cpp prints each warning as "warning: PATH: ..." with the
// path verbatim, so a newline in the name splits every warning line in two (and an ESC reaches the
// terminal). Errors were fixed in app/commands/cli.cpp; warnings are not.
TEST_F(BadInputTest, FileNameWithANewlineStillGivesOneLinePerWarning) {
  const fs::path mesh = copyOf("open_box.obj", "open\nbox\x1b[2J.obj");
  const Outcome r = analyze(mesh);
  expectNoCrash(r);
  EXPECT_EQ(r.code(), 0) << r.err;
  ASSERT_FALSE(r.err.empty());
  std::size_t begin = 0;
  int lines = 0;
  for (std::size_t end; (end = r.err.find('\n', begin)) != std::string::npos; begin = end + 1) {
    ++lines;
    EXPECT_EQ(r.err.compare(begin, 9, "warning: "), 0)
        << "line " << lines << ": " << r.err.substr(begin, end - begin);
  }
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "raw ESC on stderr";
  const nlohmann::json analysis = nlohmann::json::parse(readText(dir_ / "analysis.json"));
  EXPECT_EQ(lines, static_cast<int>(analysis["input"]["warnings"].size())) << r.err;
}

// A 2,000,000-triangle closed UV sphere as a 100 MB binary STL: refused below its count,
// loaded (quickly) at or above it.
class BadInputLargeTest : public BadInputTest {
 protected:
  static constexpr int kSlices = 1000;
  static constexpr int kStacks = 1001;
  static constexpr std::uint32_t kTriangles = 2u * kSlices * (kStacks - 1);

  fs::path writeSphere() const {
    const fs::path path = files_ / "sphere_2m.stl";
    std::ofstream out(path, std::ios::binary);
    char header[80] = "dkgrasp test: UV sphere, 2000000 triangles";
    out.write(header, sizeof header);
    const std::uint32_t count = kTriangles;
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
    auto point = [](int stack, int slice) {
      const double theta = kPi * stack / kStacks;
      const double phi = 2.0 * kPi * (slice % kSlices) / kSlices;
      return std::array<float, 3>{static_cast<float>(std::sin(theta) * std::cos(phi)),
                                  static_cast<float>(std::sin(theta) * std::sin(phi)),
                                  static_cast<float>(std::cos(theta))};
    };
    std::vector<char> buffer;
    buffer.reserve(50u * 2u * kSlices);
    auto facet = [&](const std::array<float, 3>& a, const std::array<float, 3>& b,
                     const std::array<float, 3>& c) {
      const float normal[3] = {0, 0, 0};
      const std::uint16_t attributes = 0;
      auto put = [&](const void* data, std::size_t size) {
        buffer.insert(buffer.end(), static_cast<const char*>(data),
                      static_cast<const char*>(data) + size);
      };
      put(normal, sizeof normal);
      put(a.data(), 12);
      put(b.data(), 12);
      put(c.data(), 12);
      put(&attributes, sizeof attributes);
    };
    // Poles are single points (sin 0 = 0): one triangle per quad there, two elsewhere.
    for (int i = 0; i < kStacks; ++i) {
      buffer.clear();
      for (int j = 0; j < kSlices; ++j) {
        const auto a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                   d = point(i, j + 1);
        if (i > 0) facet(a, b, d);
        if (i < kStacks - 1) facet(b, c, d);
      }
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    }
    return path;
  }
};

TEST_F(BadInputLargeTest, TwoMillionTrianglesAreRefusedAboveTheLimitAndLoadedBelowIt) {
  const fs::path mesh = writeSphere();
  ASSERT_EQ(fs::file_size(mesh), 84u + 50u * kTriangles);

  expectRefused(analyze(mesh, {"--max-triangles", std::to_string(kTriangles - 1)}), mesh,
                "too many triangles: 2000000 (limit 1999999)");

  LoadOptions options;
  options.max_triangles = kTriangles;
  const auto start = std::chrono::steady_clock::now();
  LoadedMesh loaded = loadMesh(mesh.string(), options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[          ] loadMesh of 2,000,000 triangles: " << seconds << " s\n";
  EXPECT_LT(seconds, test::kSanitizedBuild ? 60.0 : 10.0);  // ASan: some 5 times slower
  EXPECT_EQ(loaded.mesh.triangleCount(), static_cast<int>(kTriangles));
  EXPECT_EQ(loaded.mesh.vertexCount(), kSlices * (kStacks - 1) + 2);
  EXPECT_EQ(loaded.report.file_vertices, 3 * static_cast<int>(kTriangles));
  repairOrientation(loaded.mesh);
  const MeshTopology topology = analyzeTopology(loaded.mesh);
  EXPECT_TRUE(topology.watertight);
  ASSERT_TRUE(topology.genus.has_value());
  EXPECT_EQ(*topology.genus, 0);

  // And the whole analysis runs on it (level 2 keeps this test within its budget).
  const nlohmann::json analysis = expectAnalysis(
      analyze(mesh, {"--level", "2", "--max-triangles", std::to_string(kTriangles)}));
  ASSERT_TRUE(analysis.contains("input"));
  EXPECT_EQ(analysis["input"]["triangles"], static_cast<int>(kTriangles));
  EXPECT_EQ(analysis["input"]["watertight"], true);
}

// Out of memory is a fault, not bad input: exit 1 with one line, nothing written, no crash. The
// address space is limited to what the binary needs to start (found by trying `--version`)
// plus 64 MB, far less than the 2M-triangle analysis needs. (Where exactly it runs out depends
// on the machine; SurfaceQueryTest.OutOfMemoryIsBadAlloc pins the Embree case that crashed.)
TEST_F(BadInputLargeTest, OutOfMemoryIsExitOneWithOneLineAndNoFiles) {
  if (test::kSanitizedBuild)
    GTEST_SKIP() << "AddressSanitizer cannot run under an address-space limit";
  long start_mb = 0;
  for (long mb = 256; mb <= 4096 && start_mb == 0; mb += 64) {
    const Outcome r =
        run({"prlimit", "--as=" + std::to_string(mb << 20), "--", DKGRASP_BINARY, "--version"});
    if (r.code() == 0) start_mb = mb;
  }
  ASSERT_GT(start_mb, 0) << "dkgrasp --version does not start with 4 GB of address space";
  const fs::path mesh = writeSphere();
  const Outcome r =
      run({"prlimit", "--as=" + std::to_string((start_mb + 64) << 20), "--", DKGRASP_BINARY,
           "analyze", mesh.string(), "-o", dir_.string(), "--level", "2"});
  expectNoCrash(r);
  EXPECT_EQ(r.code(), kExitInternal) << r.err;
  EXPECT_EQ(r.err, "dkgrasp: out of memory\n");  // the stage that ran out is not the file's fault
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir_)) << "the output folder was created";
  EXPECT_TRUE(fs::is_empty(parent_)) << "a file was written beside it";
}

}  // namespace
}  // namespace dk
