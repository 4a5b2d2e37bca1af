#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  EXPECT_DOUBLE_EQ(r[0].strain, 0.5);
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
  // A misspelt required column: ignored as unknown, so the required one is missing, with a hint.
  EXPECT_NE(error_of(write("ys_csv_b7.csv", "dim,L,sigma,gama_ms,censored\n2,10,0.1,0.5,0\n"))
                .find("lacks column 'gamma_ms' (required: dim, L, sigma, gamma_ms, censored); did "
                      "you mean 'gamma_ms' for 'gama_ms'?"),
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

// Issue 35/36: the project's own export, a LAMMPS table with extra columns, and a BOM are read;
// the columns not used are listed once.
TEST(CsvInput, UnknownColumnsAreIgnoredWithOneNote) {
  const std::string p = write("ys_csv_extra.csv",
                              "\xEF\xBB\xBF"
                              "dim,L,sigma,gamma_ms,censored,steps_shear,wall_s\n"
                              "2,10,0.1,0.5,0,1200,3.5\n"
                              "2,10,0.1,0.7,0,1500,4.0\n");
  std::ostringstream notes;
  const auto r = read_trials_csv(p, notes);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].dim, 2) << "the BOM is not part of the first column's name";
  EXPECT_DOUBLE_EQ(r[1].strain, 0.7);
  const std::string n = notes.str();
  EXPECT_NE(n.find("ignoring 2 columns that the analysis does not use: steps_shear, wall_s"),
            std::string::npos)
      << n;
  EXPECT_EQ(std::count(n.begin(), n.end(), '\n'), 1) << "one note, not one per row: " << n;
  // Nothing ignored, nothing said.
  std::ostringstream quiet;
  read_trials_csv(write("ys_csv_plain.csv", "dim,L,sigma,gamma_ms,censored\n2,10,0.1,0.5,0\n"),
                  quiet);
  EXPECT_EQ(quiet.str(), "");
}

TEST(CsvInput, ReadsTheExportsStatusAndQuotedFields) {
  const std::string p = write("ys_csv_export.csv",
                              "L,sigma,trial,dim,status,reason,gamma_ms,censored,geometry\n"
                              "4,0.1,0,2,ms,mechanically stable,0.25,0,shear\n"
                              "4,0.1,1,2,censored,\"gamma_max = 1 reached, stopped\",1,1,shear\n"
                              "4,0.1,2,2,failed,\"non-finite \"\"force\"\"\",,0,shear\n");
  std::ostringstream notes;
  const auto r = read_trials_csv(p, notes);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].status, TrialStatus::ms);
  EXPECT_EQ(r[1].status, TrialStatus::censored);
  EXPECT_EQ(r[2].status, TrialStatus::failed);
  EXPECT_EQ(r[2].trial, 2);
  EXPECT_NE(notes.str().find("reason"), std::string::npos);
  // status and censored must agree.
  EXPECT_NE(error_of(write("ys_csv_export_bad.csv",
                           "dim,L,sigma,gamma_ms,censored,status\n2,4,0.1,0.5,1,ms\n"))
                .find(":2: column 'status' = 'ms' is not allowed (allowed: 'censored', as column "
                      "'censored' = '1' says)"),
            std::string::npos);
  EXPECT_NE(error_of(write("ys_csv_export_bogus.csv",
                           "dim,L,sigma,gamma_ms,censored,status\n2,4,0.1,0.5,0,bogus\n"))
                .find(":2: column 'status' = 'bogus' is not allowed (allowed: ms, censored or "
                      "failed)"),
            std::string::npos);
}

TEST(CsvInput, ATrialGivenTwiceNamesBothLines) {
  const std::string head = "dim,L,sigma,trial,gamma_ms,censored\n";
  for (const std::string second : {"2,10,0.1,3,0.5,0\n", "2,10,0.10,3,0.9,0\n"}) {
    const std::string e =
        error_of(write("ys_csv_dup.csv", head + "2,10,0.1,3,0.5,0\n2,10,0.2,3,0.5,0\n" + second));
    EXPECT_NE(e.find("ys_csv_dup.csv: trial (shear, dim 2, L 10, sigma "), std::string::npos) << e;
    EXPECT_NE(e.find("trial 3) is given twice: on line 2 and on line 4"), std::string::npos) << e;
  }
  // The same trial index in another point, size or geometry is another trial.
  EXPECT_EQ(error_of(write("ys_csv_nodup.csv", head + "2,10,0.1,3,0.5,0\n3,10,0.1,3,0.5,0\n"
                                                      "2,12,0.1,3,0.5,0\n")),
            "no error");
}

TEST(CsvInput, AHugeFieldIsNotEchoedWhole) {
  const std::string huge(1000000, 'x');
  const std::string e = error_of(
      write("ys_csv_huge.csv", "dim,L,sigma,gamma_ms,censored\n2," + huge + ",0.1,0.5,0\n"));
  EXPECT_NE(e.find(":2: column 'L' = 'xxxx"), std::string::npos) << e.substr(0, 200);
  EXPECT_NE(e.find("... (1000000 characters)"), std::string::npos) << e.substr(0, 200);
  EXPECT_LT(e.size(), 300u);
  const std::string h =
      error_of(write("ys_csv_hugehead.csv", "dim,L,sigma,censored," + huge + "\n2,10,0.1,0\n"));
  EXPECT_LT(h.size(), 400u) << h.substr(0, 200);
}

// 1e5 rows well within a second (issue 35 measured 59 s for 1e6 rows through `analyze`).
TEST(CsvInput, ManyRowsAreReadQuickly) {
  std::string text = "dim,L,sigma,trial,gamma_ms,censored,steps_shear\n";
  for (int i = 0; i < 100000; ++i)
    text += "2," + std::to_string(6 + 2 * (i % 5)) + ",0.1" + std::to_string(i % 7) + "," +
            std::to_string(i / 35) + ",0.0" + std::to_string(1 + i % 9) + ",0,123\n";
  const std::string p = write("ys_csv_many.csv", text);
  std::ostringstream notes;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = read_trials_csv(p, notes);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.size(), 100000u);
  EXPECT_LT(s, 2.0);
}

}  // namespace
}  // namespace ys::analysis
