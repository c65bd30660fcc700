// Gripper files and --units auto's guess.
#include "app/pipeline/gripper_choice.h"

#include <gtest/gtest.h>

#include "core/util/errors.h"

namespace dk {
namespace {

// The example of docs/gripper.md: the panda's own numbers.
const char* kPandaFile = R"({
  "schema": "dkgrasp.gripper/1",
  "name": "my-panda",
  "units": "m",
  "opening": {"min": 0.0, "max": 0.08},
  "pad": {"width": 0.0175, "depth": 0.0185},
  "finger": {"width": 0.022, "thickness": 0.0152, "length": 0.05425},
  "palm": {"size": [0.204, 0.063, 0.0584]},
  "margin": 0.005,
  "frame": {"tcp": [0, 0, 0.1034], "closing": [0, 1, 0], "approach": [0, 0, 1]}
})";

TEST(GripperChoice, TheDocumentedExampleReadsAsThePanda) {
  const ParallelGripper g = parseGripperJson(kPandaFile, "my.json");
  const ParallelGripper panda = *builtinGripper("panda");
  EXPECT_EQ(g.name, "my-panda");
  EXPECT_DOUBLE_EQ(g.max_opening, panda.max_opening);
  EXPECT_DOUBLE_EQ(g.pad_width, panda.pad_width);
  EXPECT_DOUBLE_EQ(g.finger_thickness, panda.finger_thickness);
  EXPECT_NEAR(g.finger_length, panda.finger_length, 1e-15);
  EXPECT_TRUE(g.palm.isApprox(panda.palm));
  EXPECT_TRUE(g.closing_B.isApprox(panda.closing_B));
}

TEST(GripperChoice, BadFilesNameTheFieldAndTheFile) {
  auto problem = [](const std::string& text) {
    try {
      parseGripperJson(text, "g.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(problem("[1]"), "g.json: not a JSON object");
  EXPECT_EQ(problem(R"({"schema": "x"})"), "g.json: schema must be \"dkgrasp.gripper/1\"");
  std::string mm = kPandaFile;
  mm.replace(mm.find("\"m\""), 3, "\"mm\"");
  EXPECT_EQ(problem(mm), "g.json: units must be \"m\"");
  std::string wide = kPandaFile;
  wide.replace(wide.find("0.08}"), 4, "20.0");
  EXPECT_EQ(problem(wide), "g.json: opening.max must be in (0, 10) m, got 20");
  std::string mesh = kPandaFile;
  mesh.replace(mesh.find("\"margin\""), 0, "\"collision_mesh\": \"hand.stl\", ");
  EXPECT_NE(problem(mesh).find("collision_mesh is not supported"), std::string::npos);
  EXPECT_THROW(resolveGripper("no-such-gripper"), OptionError);
  EXPECT_FALSE(resolveGripper("none"));
}

TEST(GripperChoice, AutoReadsSmallObjectsAsMetresAndLargeOnesAsMillimetres) {
  EXPECT_EQ(guessUnits(0.22), LengthUnits::kMetres);  // the YCB mustard bottle
  EXPECT_EQ(guessUnits(5.0), LengthUnits::kMetres);
  EXPECT_EQ(guessUnits(43.3), LengthUnits::kMillimetres);  // tests/data/box_25mm.stl
  EXPECT_DOUBLE_EQ(metresPer(LengthUnits::kInches), 0.0254);
}

}  // namespace
}  // namespace dk
