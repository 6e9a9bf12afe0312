// Files of other units and up axes: the unit and up axis are guessed from the skeleton, or taken
// as given; the name table is applied.
#include "bvh/bvh_import.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "support/layout_fixtures.h"
#include "support/scratch_dir.h"

namespace kw {
namespace {

std::string fixture_text(const test::FixtureLayout& layout) {
  Motion m;
  m.frames = {Pose::rest(test::fixture_character(), Vec3(0, 0, 0.924)),
              Pose::rest(test::fixture_character(), Vec3(0.01, 0, 0.924))};
  return format_bvh(test::fixture_clip(layout, m), layout.units);
}

TEST(BvhImport, GuessesEachFixturesUnitAndUpAxis) {
  for (const test::FixtureLayout& layout : test::fixture_layouts()) {
    const BvhImport in = import_bvh(fixture_text(layout), layout.name);
    EXPECT_TRUE(in.length_guessed);
    EXPECT_TRUE(in.up_axis_guessed);
    EXPECT_EQ(in.units.length_scale, layout.units.length_scale) << layout.name;
    EXPECT_EQ(in.units.up_axis, layout.units.up_axis) << layout.name;
    // read in metres: the pelvis stands at the character's height
    EXPECT_NEAR(in.clip.local_translation(0, in.map.pelvis).z(), 0.924, 1e-6) << layout.name;
  }
}

TEST(BvhImport, GivenUnitsAndAxesAreUsedAsGiven) {
  const test::FixtureLayout layout = test::inch_a_pose_layout();
  BvhImportOptions o;
  o.length_scale = 0.01;  // wrong on purpose: centimetres
  o.up_axis = 'y';
  const BvhImport in = import_bvh(fixture_text(layout), "inch.bvh", o);
  EXPECT_FALSE(in.length_guessed);
  EXPECT_FALSE(in.up_axis_guessed);
  EXPECT_EQ(in.units.length_scale, 0.01);
  EXPECT_NEAR(in.clip.local_translation(0, 0).z(), 0.924 * 0.01 / 0.0254, 1e-6);
}

// A file lying on its side (the head along file +x) is refused unless the axis is given.
TEST(BvhImport, AnUpAxisThatIsNeitherYNorZIsRefused) {
  test::FixtureLayout layout = test::sfu_like_layout();
  layout.rest.rotations[0] = Quat(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()));  // head along -y
  try {
    import_bvh(fixture_text(layout), "side.bvh");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("cannot tell the up axis"), std::string::npos) << e.problem();
    EXPECT_NE(e.problem().find("--up"), std::string::npos) << e.problem();
  }
}

TEST(BvhImport, ANameTableFileIsRead) {
  test::FixtureLayout layout = test::renamed(test::sfu_like_layout(), "LeftHand", "paw_a");
  const std::string text = fixture_text(layout);
  const auto dir = test::scratch_dir("bvh_import", "table");
  const std::string table = (dir / "map.json").string();
  std::ofstream(table) << R"({"format": "kinectwalker-bvh-map", "version": 1,
                              "joints": {"hand_l": "paw_a"}})";
  BvhImportOptions o;
  o.map_path = table;
  const BvhImport in = import_bvh(text, "paw.bvh", o);
  EXPECT_EQ(in.map.layout, "map");
  EXPECT_EQ(in.clip.joints[in.map.arms[0].end].name, "paw_a");
}

TEST(BvhImport, UnitsAndAxesFromTheCommandLine) {
  EXPECT_EQ(parse_bvh_unit("m"), 1.0);
  EXPECT_EQ(parse_bvh_unit("cm"), 0.01);
  EXPECT_EQ(parse_bvh_unit("mm"), 0.001);
  EXPECT_EQ(parse_bvh_unit("inch"), 0.0254);
  EXPECT_EQ(parse_bvh_unit("in"), 0.0254);
  EXPECT_EQ(parse_bvh_unit("cmu"), 0.056444);
  EXPECT_EQ(parse_bvh_unit("0.5"), 0.5);
  for (const char* bad : {"", "feet", "-1", "0", "1e999", "2x", "nan"})
    EXPECT_THROW(parse_bvh_unit(bad), InputError) << bad;
  EXPECT_EQ(bvh_unit_name(0.0254), "inch");
  EXPECT_EQ(bvh_unit_name(0.056444), "cmu");
  EXPECT_EQ(bvh_unit_name(0.5), "0.5");
  EXPECT_EQ(parse_bvh_up_axis("Z"), 'z');
  EXPECT_EQ(parse_bvh_up_axis("y"), 'y');
  EXPECT_THROW(parse_bvh_up_axis("x"), InputError);
}

}  // namespace
}  // namespace kw
