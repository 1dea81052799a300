// Declared physical ranges (issue #15): a number outside its key's declared range is refused at load with the
// range in the message, and the model-level checks after building (rigid-body inertias, an upright initial pose).
//   ./build/tests/bioloco_tests --gtest_filter='DeclaredRanges*'
#include <gtest/gtest.h>

#include "../support/TestFiles.h"
#include "bioloco/control/ControllerComposition.h"
#include "bioloco/io/InputError.h"
#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

using test::readFile;
using test::sourcePath;

/** The walker model text with `from` replaced by `to`. */
std::string walkerWith(const std::string& from, const std::string& to) {
  std::string text = readFile(sourcePath("models/gh2010_walker.yaml"));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string modelError(const std::string& text) {
  try {
    parseModelDescription(text, "walker.yaml", sourcePath("models"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DeclaredRanges, ModelNumbersOutsideTheirRangeNameKeyAndRange) {
  std::string m = modelError(walkerWith("mass_kg: 53.5", "mass_kg: 53500"));  // grams for kilograms
  EXPECT_NE(m.find("walker.yaml:37:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'bodies[0].mass_kg': value 53500 outside the allowed range [0.01, 200]"), std::string::npos) << m;
  m = modelError(walkerWith("com_m: [0, 0.35, 0]", "com_m: [0, 350, 0]"));  // millimetres for metres
  EXPECT_NE(m.find("key 'bodies[0].com_m"), std::string::npos) << m;
  EXPECT_NE(m.find("[-5, 5]"), std::string::npos) << m;
  EXPECT_NE(modelError(walkerWith("stick_friction_coefficient: 0.9", "stick_friction_coefficient: 9")).find("[0, 5]"),
            std::string::npos);
  EXPECT_EQ(modelError(readFile(sourcePath("models/gh2010_walker.yaml"))), "");
}

TEST(DeclaredRanges, InertiasMustBeThoseOfARigidBody) {
  // Diagonal moments that satisfy the triangle inequality, but products that make the matrix indefinite.
  const std::string m = modelError(walkerWith("inertia_kgm2: [3, 3, 3]", "inertia_kgm2: [3, 3, 3, 2.9, 2.9, 2.9]"));
  EXPECT_NE(m.find("key 'bodies[0].inertia_kgm2': the principal moments"), std::string::npos) << m;
  EXPECT_NE(modelError(walkerWith("inertia_kgm2: [3, 3, 3]", "inertia_kgm2: [1, 1, 3]")).find("triangle inequality"),
            std::string::npos);
  EXPECT_EQ(modelError(walkerWith("inertia_kgm2: [3, 3, 3]", "inertia_kgm2: [3, 3, 3, 0.5, 0.2, 0.1]")), "");
}

TEST(DeclaredRanges, AnUpsideDownInitialPoseIsRefused) {
  const ModelDescription model =
      parseModelDescription(walkerWith("trunk_pitch: 0", "trunk_pitch: 180"), "walker.yaml", sourcePath("models"));
  const GaitSimulation sim(model, loadControllerDescription(sourcePath("models/controllers/walk_1.25_default.yaml")));
  try {
    sim.makeInitialState();
    FAIL() << "an upside-down pose was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("below the ground"), std::string::npos) << e.what();
  }
}

TEST(DeclaredRanges, MuscleSetNumbersOutsideTheirRangeNameKeyAndRange) {
  std::string text = readFile(sourcePath("models/muscles/gh2010.yaml"));
  const std::string from = "max_isometric_force_N: ";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + from.size(), "1000");  // e.g. 1200 → 10001200 N
  try {
    parseMuscleSet(text, "set.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".max_isometric_force_N': value"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, 100000]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bioloco
