#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "display_fixture.hpp"
#include "telemetry/display/display_state_json.hpp"

namespace stance::display {
namespace {

std::string error_of(const nlohmann::json& j) {
  try {
    display_state_from_json(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(DisplayStateJson, RoundTripKeepsEveryField) {
  const DisplayState in = test::s1_standing_erect();
  const DisplayState out = display_state_from_json(nlohmann::json::parse(to_json(in).dump()));
  ASSERT_EQ(out.base_of_support_mm.size(), in.base_of_support_mm.size());
  for (std::size_t i = 0; i < in.base_of_support_mm.size(); ++i) {
    EXPECT_EQ(out.base_of_support_mm[i].x, in.base_of_support_mm[i].x);
    EXPECT_EQ(out.base_of_support_mm[i].y, in.base_of_support_mm[i].y);
  }
  ASSERT_EQ(out.postures.size(), in.postures.size());
  for (std::size_t i = 0; i < in.postures.size(); ++i) {
    EXPECT_EQ(out.postures[i].name, in.postures[i].name);
    EXPECT_EQ(out.postures[i].target_mm.x, in.postures[i].target_mm.x);
    EXPECT_EQ(out.postures[i].target_mm.y, in.postures[i].target_mm.y);
    EXPECT_EQ(out.postures[i].tolerance_mm, in.postures[i].tolerance_mm);
  }
  EXPECT_EQ(out.current_target_mm.x, in.current_target_mm.x);
  EXPECT_EQ(out.current_target_mm.y, in.current_target_mm.y);
  EXPECT_TRUE(out.cop_valid);
  EXPECT_EQ(out.cop_mm.x, in.cop_mm.x);
  EXPECT_EQ(out.cop_mm.y, in.cop_mm.y);
  EXPECT_EQ(out.state, "stand");
}

TEST(DisplayStateJson, AnInvalidNanCopIsWrittenAsNullAndReadBack) {
  DisplayState in = test::s1_standing_erect();
  in.cop_valid = false;
  in.cop_mm = {std::nan(""), std::nan("")};
  const nlohmann::json j = to_json(in);
  EXPECT_TRUE(j.at("cop_mm").is_null());
  const DisplayState out = display_state_from_json(j);
  EXPECT_FALSE(out.cop_valid);
  EXPECT_TRUE(std::isnan(out.cop_mm.x));
}

TEST(DisplayStateJson, ErrorsNameTheKey) {
  nlohmann::json j = to_json(test::s1_standing_erect());
  j.erase("current_target_mm");
  EXPECT_NE(error_of(j).find("current_target_mm is missing"), std::string::npos) << error_of(j);

  j = to_json(test::s1_standing_erect());
  j["postures"][1]["target_mm"] = {1, 2, 3};
  EXPECT_NE(error_of(j).find("postures[1].target_mm must be an [x, y] array"), std::string::npos)
      << error_of(j);

  j = to_json(test::s1_standing_erect());
  j["cop_mm"] = nullptr;
  EXPECT_NE(error_of(j).find("cop_valid is true"), std::string::npos) << error_of(j);

  j = to_json(test::s1_standing_erect());
  j["cop_valid"] = "yes";
  EXPECT_NE(error_of(j).find("cop_valid must be true or false"), std::string::npos)
      << error_of(j);

  j = to_json(test::s1_standing_erect());
  j["postures"][0]["tolerance_mm"] = 0;
  EXPECT_NE(error_of(j).find("postures[0] (erect).tolerance_mm = 0"), std::string::npos)
      << error_of(j);

  EXPECT_NE(error_of(nlohmann::json::array()).find("must be a JSON object"), std::string::npos);
}

TEST(DisplayStateJson, OptionalKeysDefault) {
  const nlohmann::json j = {{"base_of_support_mm", {{0, 0}, {10, 0}, {10, 10}}},
                            {"current_target_mm", {5, 5}},
                            {"cop_valid", false}};
  const DisplayState s = display_state_from_json(j);
  EXPECT_TRUE(s.postures.empty());
  EXPECT_EQ(s.state, "");
  EXPECT_FALSE(s.cop_valid);
}

}  // namespace
}  // namespace stance::display
