// Parsing and validation of campaign files (no database involved).
#include <gtest/gtest.h>

#include "campaign_test_util.hpp"
#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

using test::campaign_toml;
using test::TempDir;
using test::write_file;

std::string error_of(const std::string& text) {
  const TempDir dir;
  write_file(dir / "c.toml", text);
  try {
    load_campaign(dir / "c.toml");
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CampaignSpec, ParsesGridAndDefaults) {
  const TempDir dir;
  write_file(dir / "grid.toml", campaign_toml("[4, 3]", "[0.1, 0.2]", 3, "kappa = 2000\n"));
  const CampaignSpec s = load_campaign(dir / "grid.toml");
  EXPECT_EQ(s.sizes, (std::vector<int>{4, 3}));
  EXPECT_EQ(s.sigmas, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(s.trials, 3);
  EXPECT_EQ(s.total_trials(), 12);
  EXPECT_EQ(s.name, "grid");
  EXPECT_EQ(s.db_path, dir / "grid.db");
  EXPECT_EQ(s.base.kappa, 2000.0);
  EXPECT_EQ(s.base.seed, 7u);
  const Params p = s.trial_params(4, 0.2, 2);
  EXPECT_EQ(p.L, 4);
  EXPECT_EQ(p.sigma, 0.2);
  EXPECT_EQ(p.trial, 2);
  EXPECT_FALSE(s.config().contains("L"));
  EXPECT_FALSE(s.config().contains("sigma"));
  EXPECT_TRUE(s.config().contains("seed"));
}

TEST(CampaignSpec, DbPathIsRelativeToTheFile) {
  const TempDir dir;
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1]", 1, "db = 'sub.db'\nname = 'x'\n"));
  const CampaignSpec s = load_campaign(dir / "c.toml");
  EXPECT_EQ(s.db_path, dir / "sub.db");
  EXPECT_EQ(s.name, "x");
}

TEST(CampaignSpec, BadFilesNameTheProblem) {
  EXPECT_NE(error_of(campaign_toml("[3]", "[0.1]", 2, "f_tols = 1e-5\n"))
                .find("unknown key 'f_tols' (did you mean 'f_tol'?)"),
            std::string::npos);
  EXPECT_NE(error_of("dim = 2\nL = [3]\nsigma = [0.1]\ntrails = 2\n").find("did you mean 'trials'"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[3]", "[0.1]", 2, "trial = 1\n")).find("did you mean 'trials'"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[]", "[0.1]", 2)).find("key 'L' is an empty list"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[3]", "[]", 2)).find("key 'sigma' is an empty list"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[3]", "[0.1]", -2)).find("key 'trials' = -2 is not allowed"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[3]", "[0.1]", 0)).find("key 'trials' = 0 is not allowed"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("3", "[0.1]", 2)).find("key 'L' must be a list"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[3, 3]", "[0.1]", 2)).find("lists the value 3 twice"),
            std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[1]", "[0.1]", 2)).find("key 'L'"), std::string::npos);
  EXPECT_NE(error_of(campaign_toml("[3]", "[-0.1]", 2)).find("key 'sigma' = -0.1 is not allowed"),
            std::string::npos);
  EXPECT_NE(error_of("L = [3\n").find("TOML syntax error"), std::string::npos);
  EXPECT_THROW(load_campaign("/nonexistent/c.toml"), io::ConfigError);
}

TEST(CampaignSpec, ConfigDifferenceNamesKeyOldAndNew) {
  nlohmann::json a{{"f_tol", 1e-4}, {"kappa", 1000.0}}, b = a;
  EXPECT_EQ(config_difference(a, b), "");
  b["f_tol"] = 1e-5;
  EXPECT_EQ(config_difference(a, b),
            "key 'f_tol': the database has 0.0001, the campaign file has 1e-05");
}

// A database made before a key existed ran with that key's default: the default matches it,
// any other value is a change of physics.
TEST(CampaignSpec, KeyAddedLaterMatchesOnlyItsDefault) {
  const nlohmann::json stored{{"f_tol", 1e-5}, {"kappa", 1000.0}};
  nlohmann::json b = stored;
  b["fluid_height"] = 5.0;
  b["bottom_wall"] = "rough";
  EXPECT_EQ(config_difference(stored, b), "");
  b["fluid_height"] = 7.5;
  EXPECT_EQ(config_difference(stored, b),
            "key 'fluid_height': the database predates the key (it ran with the default 5.0), the "
            "campaign file has 7.5");
  b["fluid_height"] = 5.0;
  b["bottom_wall"] = "no_slip";
  EXPECT_NE(config_difference(stored, b).find("key 'bottom_wall'"), std::string::npos);
  b.erase("bottom_wall");
  b["not_a_key"] = 1.0;  // unknown to the key table: never assumed to be a default
  EXPECT_NE(config_difference(stored, b).find("key 'not_a_key'"), std::string::npos);
}

}  // namespace
}  // namespace ys::campaign
