// config/perturbation_set.hpp: the shipped seed 000 set (config/perturbations/seed000.toml)
// expands to the count its header states, inside seed 000 §II.G's ranges, in a fixed order;
// every refusal names the file, the key and the rule.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <string>

#include "config/perturbation_set.hpp"
#include "config_fixture.hpp"

namespace stance::config {
namespace {

using testing::replaced;
using testing::TempConfig;
namespace fs = std::filesystem;

const fs::path kShipped = fs::path(STANCE_SOURCE_DIR) / "config" / "perturbations" / "seed000.toml";

// The header's "# count: N = P pulses + S sinusoids" line, as written.
struct StatedCount {
  std::size_t total = 0, pulses = 0, sinusoids = 0;
};
StatedCount stated_count(const fs::path& file) {
  std::ifstream in(file);
  const std::regex line_re(R"(^# count: (\d+) = (\d+) pulses \+ (\d+) sinusoids$)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, line_re)) {
      return {std::stoul(m[1].str()), std::stoul(m[2].str()), std::stoul(m[3].str())};
    }
  }
  ADD_FAILURE() << file << " has no '# count: N = P pulses + S sinusoids' line";
  return {};
}

TEST(ShippedPerturbations, ExpandToTheCountTheHeaderStates) {
  const PerturbationSet set = load_perturbation_set(kShipped);
  const StatedCount stated = stated_count(kShipped);
  EXPECT_EQ(stated.total, stated.pulses + stated.sinusoids);
  EXPECT_EQ(set.perturbations.size(), stated.total);
  EXPECT_EQ(set.count(PerturbationKind::pulse), stated.pulses);
  EXPECT_EQ(set.count(PerturbationKind::sinusoid), stated.sinusoids);
  // The header's arithmetic: 7 application points x 4 directions x 5 magnitudes x 7 durations.
  EXPECT_EQ(stated.pulses, 7u * 4u * 5u * 7u);
  EXPECT_EQ(stated.sinusoids, 1u);
  EXPECT_EQ(set.format, 1);
  EXPECT_DOUBLE_EQ(set.recovery_s, 0.5);  // seed 000 §II.G
  EXPECT_EQ(set.source_file, kShipped.string());
}

TEST(ShippedPerturbations, IdsAreUnique) {
  const PerturbationSet set = load_perturbation_set(kShipped);
  std::set<std::string> ids;
  for (const Perturbation& p : set.perturbations) EXPECT_TRUE(ids.insert(p.id).second) << p.id;
}

TEST(ShippedPerturbations, EveryPulseIsInsideSeed000Ranges) {
  // §II.G: "5% to 15% BW in magnitude and 50 to 500 msec in duration", horizontal directions.
  const PerturbationSet set = load_perturbation_set(kShipped);
  std::set<double> magnitudes, durations;
  for (const Perturbation& p : set.perturbations) {
    if (p.kind != PerturbationKind::pulse) continue;
    EXPECT_GE(p.magnitude_fraction_bw, 0.05) << p.id;
    EXPECT_LE(p.magnitude_fraction_bw, 0.15) << p.id;
    EXPECT_GE(p.duration_s, 0.05) << p.id;
    EXPECT_LE(p.duration_s, 0.5) << p.id;
    EXPECT_DOUBLE_EQ(std::hypot(p.direction.x, p.direction.y, p.direction.z), 1.0) << p.id;
    EXPECT_EQ(p.direction.z, 0.0) << p.id;
    EXPECT_EQ(p.support, ArmSupport::as_run) << p.id;
    const bool limb = p.site == PerturbationSite::femur || p.site == PerturbationSite::shank;
    EXPECT_EQ(limb, p.side != BodySide::none) << p.id;  // Table V: "Thigh (Left or Right)"
    EXPECT_NE(p.site, PerturbationSite::shoulder) << p.id;
    magnitudes.insert(p.magnitude_fraction_bw);
    durations.insert(p.duration_s);
  }
  // The ends of both ranges are in the set.
  EXPECT_EQ(*magnitudes.begin(), 0.05);
  EXPECT_EQ(*magnitudes.rbegin(), 0.15);
  EXPECT_EQ(*durations.begin(), 0.05);
  EXPECT_EQ(*durations.rbegin(), 0.5);
}

TEST(ShippedPerturbations, EachSiteAndDirectionIsEquallyRepresented) {
  // A full grid: Table V's means over direction and location average over the same
  // magnitudes and durations everywhere.
  const PerturbationSet set = load_perturbation_set(kShipped);
  std::map<std::string, int> per_point, per_direction;
  for (const Perturbation& p : set.perturbations) {
    if (p.kind != PerturbationKind::pulse) continue;
    ++per_point[to_string(p.site) + "/" + to_string(p.side)];
    ++per_direction[p.direction_name];
  }
  EXPECT_EQ(per_point.size(), 7u);
  for (const auto& [point, n] : per_point) EXPECT_EQ(n, 4 * 5 * 7) << point;
  EXPECT_EQ(per_direction.size(), 4u);
  for (const auto& [dir, n] : per_direction) EXPECT_EQ(n, 7 * 5 * 7) << dir;
}

TEST(ShippedPerturbations, DirectionsAreInTheDesignFrame) {
  // design.md: x anterior, y left, z up.
  const PerturbationSet set = load_perturbation_set(kShipped);
  const Perturbation* right = set.find("segment-and-com/com/right/15pct/200ms");
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->direction.y, -1.0);
  const Perturbation* forward = set.find("segment-and-com/shank-left/forward/7.5pct/125ms");
  ASSERT_NE(forward, nullptr);
  EXPECT_EQ(forward->direction.x, 1.0);
  EXPECT_EQ(forward->site, PerturbationSite::shank);
  EXPECT_EQ(forward->side, BodySide::left);
  EXPECT_DOUBLE_EQ(forward->magnitude_fraction_bw, 0.075);
  EXPECT_DOUBLE_EQ(forward->duration_s, 0.125);
}

TEST(ShippedPerturbations, OrderIsFixed) {
  // sites, then limb sides, then directions, magnitudes, durations; the sinusoid last.
  const PerturbationSet set = load_perturbation_set(kShipped);
  ASSERT_EQ(set.perturbations.size(), 981u);
  EXPECT_EQ(set.perturbations[0].id, "segment-and-com/thorax/forward/5pct/50ms");
  EXPECT_EQ(set.perturbations[1].id, "segment-and-com/thorax/forward/5pct/125ms");
  EXPECT_EQ(set.perturbations[7].id, "segment-and-com/thorax/forward/7.5pct/50ms");
  EXPECT_EQ(set.perturbations[35].id, "segment-and-com/thorax/backward/5pct/50ms");
  EXPECT_EQ(set.perturbations[280].id, "segment-and-com/femur-left/forward/5pct/50ms");
  EXPECT_EQ(set.perturbations[420].id, "segment-and-com/femur-right/forward/5pct/50ms");
  EXPECT_EQ(set.perturbations[979].id, "segment-and-com/com/right/15pct/500ms");
  EXPECT_EQ(set.perturbations[980].id, "one-arm-task/shoulder-left");
  // Loading twice gives the same list, element by element.
  const PerturbationSet again = load_perturbation_set(kShipped);
  ASSERT_EQ(again.perturbations.size(), set.perturbations.size());
  for (std::size_t i = 0; i < set.perturbations.size(); ++i) {
    EXPECT_EQ(again.perturbations[i].id, set.perturbations[i].id) << i;
  }
}

TEST(ShippedPerturbations, TheOneArmTaskIsSeed000SectionIII) {
  // §II.I: left shoulder, right arm supporting; AP 1 Hz 10 N, ML 1 Hz 20 N, SI 0.5 Hz 20 N on
  // a -50 N offset.
  const PerturbationSet set = load_perturbation_set(kShipped);
  const Perturbation* task = set.find("one-arm-task/shoulder-left");
  ASSERT_NE(task, nullptr);
  EXPECT_EQ(task->kind, PerturbationKind::sinusoid);
  EXPECT_EQ(task->site, PerturbationSite::shoulder);
  EXPECT_EQ(task->side, BodySide::left);
  EXPECT_EQ(task->support, ArmSupport::right_arm);
  ASSERT_EQ(task->components.size(), 3u);
  EXPECT_EQ(task->components[2].direction.z, 1.0);
  EXPECT_DOUBLE_EQ(task->components[2].offset_n, -50.0);
  EXPECT_DOUBLE_EQ(task->components[2].frequency_hz, 0.5);
  // At t = 0 only the offset acts: 50 N down. A quarter period of the 1 Hz components later:
  // +10 N forward, +20 N left, and the vertical at -50 + 20 sin(pi / 4).
  const Vec3 f0 = perturbation_force_n(*task, 0.0, 765.0);
  EXPECT_DOUBLE_EQ(f0.x, 0.0);
  EXPECT_DOUBLE_EQ(f0.z, -50.0);
  const Vec3 f1 = perturbation_force_n(*task, 0.25, 765.0);
  EXPECT_NEAR(f1.x, 10.0, 1e-12);
  EXPECT_NEAR(f1.y, 20.0, 1e-12);
  EXPECT_NEAR(f1.z, -50.0 + 20.0 * std::sin(std::numbers::pi / 4.0), 1e-12);
  EXPECT_EQ(perturbation_force_n(*task, task->duration_s, 765.0).z, 0.0);  // over
}

TEST(ShippedPerturbations, APulseIsRectangularInBodyWeight) {
  const PerturbationSet set = load_perturbation_set(kShipped);
  const Perturbation* p = set.find("segment-and-com/pelvis/backward/10pct/275ms");
  ASSERT_NE(p, nullptr);
  EXPECT_DOUBLE_EQ(perturbation_force_n(*p, 0.0, 765.0).x, -76.5);
  EXPECT_DOUBLE_EQ(perturbation_force_n(*p, 0.27, 765.0).x, -76.5);
  EXPECT_EQ(perturbation_force_n(*p, 0.275, 765.0).x, 0.0);
  EXPECT_EQ(perturbation_force_n(*p, -0.001, 765.0).x, 0.0);
}

TEST(ShippedPerturbations, LoadByName) {
  const PerturbationSet set = load_perturbation_set_by_name("seed000");
  EXPECT_EQ(set.perturbations.size(), 981u);
  try {
    load_perturbation_set_by_name("seed999");
    ADD_FAILURE() << "an unknown set name loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("available in"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seed000"), std::string::npos) << e.what();
  }
}

// ---- Refusals: one key broken at a time in a small valid set.
const std::string kValidSet = R"(format = 1
recovery_s = 0.5
[[pulses]]
name = "grid"
sites = ["pelvis", "femur"]
limb_sides = ["left", "right"]
directions = ["forward", "left"]
magnitudes_fraction_bw = [0.05, 0.15]
durations_s = [0.05, 0.5]
[[sinusoids]]
name = "task"
site = "shoulder"
side = "left"
support = "right-arm"
duration_s = 4.0
[[sinusoids.components]]
direction = "up"
amplitude_n = 20.0
offset_n = -50.0
frequency_hz = 0.5
)";

std::vector<ConfigProblem> problems_loading_set(const std::string& text) {
  TempConfig dir("_set");
  const fs::path file = dir.write("perturbations/x.toml", text);
  try {
    load_perturbation_set(file);
  } catch (const ConfigError& e) {
    for (const auto& p : e.problems()) EXPECT_EQ(p.file, file.string()) << p.message();
    return e.problems();
  }
  ADD_FAILURE() << "the set loaded, but it should have been refused";
  return {};
}

// The one problem names `key`, its `value` and a rule containing `rule_part`.
void expect_one_problem(const std::string& text, const std::string& key, const std::string& value,
                        const std::string& rule_part) {
  const auto problems = problems_loading_set(text);
  ASSERT_EQ(problems.size(), 1u) << (problems.empty() ? "" : problems[0].message());
  EXPECT_EQ(problems[0].key, key) << problems[0].message();
  EXPECT_EQ(problems[0].value, value) << problems[0].message();
  EXPECT_NE(problems[0].rule.find(rule_part), std::string::npos) << problems[0].message();
}

TEST(PerturbationSetErrors, TheValidSetLoads) {
  TempConfig dir("_ok");
  const PerturbationSet set = load_perturbation_set(dir.write("perturbations/x.toml", kValidSet));
  // pelvis: 2 directions x 2 x 2 = 8; femur: 2 sides x 8 = 16; + 1 sinusoid.
  EXPECT_EQ(set.perturbations.size(), 25u);
}

TEST(PerturbationSetErrors, UnknownKey) {
  expect_one_problem(
      replaced(kValidSet, "durations_s = [0.05, 0.5]", "durations_s = [0.05, 0.5]\nrepeat = 2"),
      "pulses[grid].repeat", "2", "unknown key");
  expect_one_problem(replaced(kValidSet, "recovery_s = 0.5", "recovery_s = 0.5\nseed = 1"), "seed",
                     "1", "unknown key");
  expect_one_problem(replaced(kValidSet, "frequency_hz = 0.5", "frequency_hz = 0.5\nphase = 0.0"),
                     "sinusoids[task].components[0].phase", "0", "unknown key");
}

TEST(PerturbationSetErrors, MagnitudeOutsideHalfBodyWeight) {
  expect_one_problem(replaced(kValidSet, "[0.05, 0.15]", "[0.05, 15]"),
                     "pulses[grid].magnitudes_fraction_bw[1]", "15", "<= 0.5");
  expect_one_problem(replaced(kValidSet, "[0.05, 0.15]", "[0.0, 0.15]"),
                     "pulses[grid].magnitudes_fraction_bw[0]", "0", "must be > 0");
  expect_one_problem(replaced(kValidSet, "[0.05, 0.15]", "[-0.05, 0.15]"),
                     "pulses[grid].magnitudes_fraction_bw[0]", "-0.05", "must be > 0");
}

TEST(PerturbationSetErrors, DurationNotPositive) {
  expect_one_problem(replaced(kValidSet, "durations_s = [0.05, 0.5]", "durations_s = [0.0, 0.5]"),
                     "pulses[grid].durations_s[0]", "0", "must be > 0");
  expect_one_problem(replaced(kValidSet, "durations_s = [0.05, 0.5]", "durations_s = [50, 0.5]"),
                     "pulses[grid].durations_s[0]", "50", "not ms");
  expect_one_problem(replaced(kValidSet, "duration_s = 4.0", "duration_s = -1.0"),
                     "sinusoids[task].duration_s", "-1", "must be > 0");
}

TEST(PerturbationSetErrors, UnknownSiteOrDirection) {
  expect_one_problem(replaced(kValidSet, "\"pelvis\", \"femur\"", "\"knee\", \"femur\""),
                     "pulses[grid].sites[0]", "\"knee\"", "unknown pulse site");
  expect_one_problem(replaced(kValidSet, "directions = [\"forward\", \"left\"]",
                              "directions = [\"forward\", \"up\"]"),
                     "pulses[grid].directions[1]", "\"up\"", "horizontal");
  expect_one_problem(replaced(kValidSet, "direction = \"up\"", "direction = \"sideways\""),
                     "sinusoids[task].components[0].direction", "\"sideways\"",
                     "unknown direction");
  expect_one_problem(replaced(kValidSet, "site = \"shoulder\"", "site = \"elbow\""),
                     "sinusoids[task].site", "\"elbow\"", "unknown sinusoid site");
  expect_one_problem(replaced(kValidSet, "limb_sides = [\"left\", \"right\"]",
                              "limb_sides = [\"left\", \"both\"]"),
                     "pulses[grid].limb_sides[1]", "\"both\"", "one limb");
}

TEST(PerturbationSetErrors, WrongFormatVersion) {
  expect_one_problem(replaced(kValidSet, "format = 1", "format = 2"), "format", "2",
                     "format 1 only");
  expect_one_problem(replaced(kValidSet, "format = 1\n", ""), "format", "(missing)", "required");
}

TEST(PerturbationSetErrors, DuplicatesAreRefused) {
  expect_one_problem(replaced(kValidSet, "[0.05, 0.15]", "[0.05, 0.05]"),
                     "pulses[grid].magnitudes_fraction_bw[1]", "0.05", "listed twice");
  // Two values that differ but print alike in an id: every clash is named, the first one first.
  const auto clashes =
      problems_loading_set(replaced(kValidSet, "[0.05, 0.15]", "[0.05, 0.0500000001]"));
  ASSERT_EQ(clashes.size(), 12u);  // pelvis 2 x 2, femur 2 x 2 x 2
  EXPECT_EQ(clashes[0].key, "pulses[grid]");
  EXPECT_EQ(clashes[0].value, "\"grid/pelvis/forward/5pct/50ms\"");
  EXPECT_NE(clashes[0].rule.find("duplicate perturbation id"), std::string::npos)
      << clashes[0].message();
  expect_one_problem(replaced(kValidSet, "name = \"task\"", "name = \"grid\""),
                     "sinusoids[grid].name", "\"grid\"", "duplicate block name");
}

TEST(PerturbationSetErrors, LimbSidesAndSupportRules) {
  expect_one_problem(replaced(kValidSet, "limb_sides = [\"left\", \"right\"]\n", ""),
                     "pulses[grid].limb_sides", "(missing)", "required");
  expect_one_problem(replaced(kValidSet, "\"pelvis\", \"femur\"", "\"pelvis\", \"com\""),
                     "pulses[grid].limb_sides", "[\"left\", \"right\"]", "only femur and shank");
  expect_one_problem(replaced(kValidSet, "support = \"right-arm\"", "support = \"left-arm\""),
                     "sinusoids[task].support", "\"left-arm\"", "cannot be the loaded one");
  expect_one_problem(replaced(kValidSet, "frequency_hz = 0.5", "frequency_hz = 31.4"),
                     "sinusoids[task].components[0].frequency_hz", "31.4", "not rad/s");
  expect_one_problem(replaced(kValidSet, "offset_n = -50.0", "offset_n = -765.0"),
                     "sinusoids[task].components[0].offset_n", "-765", "hand-held load");
}

TEST(PerturbationSetErrors, EveryProblemIsReportedAtOnce) {
  std::string text = replaced(kValidSet, "[0.05, 0.15]", "[0.05, 15]");
  text = replaced(text, "durations_s = [0.05, 0.5]", "durations_s = [0.0, 0.5]");
  text = replaced(text, "direction = \"up\"", "direction = \"sideways\"");
  const auto problems = problems_loading_set(text);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].key, "pulses[grid].magnitudes_fraction_bw[1]");
  EXPECT_EQ(problems[1].key, "pulses[grid].durations_s[0]");
  EXPECT_EQ(problems[2].key, "sinusoids[task].components[0].direction");
}

}  // namespace
}  // namespace stance::config
