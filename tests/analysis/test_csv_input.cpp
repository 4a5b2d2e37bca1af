#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "yieldscale/analysis/csv_input.hpp"

namespace ys::analysis {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    read_trials_csv(path);
  } catch (const CsvError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CsvInput, ReadsColumnsInAnyOrder) {
  const std::string p = write("ys_csv_ok.csv",
                              "# comment\n"
                              "gamma_ms, censored, L, sigma, dim, geometry\n"
                              "0.5,0,10,0.1,2,shear\n"
                              "\n"
                              "3.0,true,10,0.1,2,shear\n"
                              "12.5,1,20,0.41,2,riverbed\n");
  const auto r = read_trials_csv(p);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].L, 10);
  EXPECT_DOUBLE_EQ(r[0].sigma, 0.1);
  EXPECT_DOUBLE_EQ(r[0].gamma, 0.5);
  EXPECT_EQ(r[0].status, TrialStatus::ms);
  EXPECT_EQ(r[0].trial, 0);
  EXPECT_EQ(r[1].status, TrialStatus::censored);
  EXPECT_EQ(r[1].trial, 1);  // second trial of the same point
  EXPECT_EQ(r[2].geometry, "riverbed");
  EXPECT_EQ(r[2].trial, 0);
}

TEST(CsvInput, BadRowsNameFileLineColumnAndValue) {
  const std::string head = "dim,L,sigma,gamma_ms,censored\n";
  EXPECT_EQ(error_of(write("ys_csv_b1.csv", head + "2,10,0.1,0.5,0\n2,ten,0.1,0.5,0\n")),
            std::filesystem::temp_directory_path().string() +
                "/ys_csv_b1.csv:3: column 'L' = 'ten' is not allowed (allowed: integer, 2 <= L <= "
                "1000000)");
  // A censored trial stopped at a negative strain is impossible; an MS trial's strain may be
  // negative (a plate that settled backwards: results/repro-2d has one at -0.0047).
  EXPECT_NE(error_of(write("ys_csv_b2.csv", head + "2,10,0.1,-1,1\n"))
                .find(":2: column 'gamma_ms' = '-1'"),
            std::string::npos);
  EXPECT_EQ(error_of(write("ys_csv_b2n.csv", head + "2,10,0.1,-0.0047,0\n")), "no error");
  EXPECT_NE(
      error_of(write("ys_csv_b3.csv", head + "2,10,0.1,nan,0\n")).find("column 'gamma_ms' = 'nan'"),
      std::string::npos);
  EXPECT_NE(error_of(write("ys_csv_b4.csv", head + "2,10,0.1,0.5,maybe\n"))
                .find("column 'censored' = 'maybe'"),
            std::string::npos);
  EXPECT_NE(error_of(write("ys_csv_b5.csv", head + "4,10,0.1,0.5,0\n")).find("column 'dim' = '4'"),
            std::string::npos);
  EXPECT_NE(error_of(write("ys_csv_b6.csv", head + "2,10,0.1,0.5\n"))
                .find(":2: 4 fields, the header has 5"),
            std::string::npos);
  EXPECT_NE(error_of(write("ys_csv_b7.csv", "dim,L,sigma,gama_ms,censored\n"))
                .find("unknown column 'gama_ms'"),
            std::string::npos);
  EXPECT_NE(
      error_of(write("ys_csv_b8.csv", "dim,L,sigma,censored\n")).find("lacks column 'gamma_ms'"),
      std::string::npos);
  EXPECT_NE(error_of(write("ys_csv_b9.csv", head)).find("holds no trials"), std::string::npos);
  EXPECT_NE(error_of(write("ys_csv_b10.csv",
                           "dim,L,sigma,gamma_ms,censored,geometry\n2,10,0.1,0.5,0,bed\n"))
                .find("column 'geometry' = 'bed'"),
            std::string::npos);
}

}  // namespace
}  // namespace ys::analysis
