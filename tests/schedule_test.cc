// The schedule parser on good and bad files: every error names the file, line and column.
#include <gtest/gtest.h>

#include "sim/schedule.h"

namespace glider::sim {
namespace {

std::string ErrorOf(const std::string& text) {
  std::string error;
  EXPECT_FALSE(Schedule::Parse(text, "m.csv", &error)) << "parsed: " << text;
  return error;
}

TEST(Schedule, InterpolatesAndHolds) {
  std::string error;
  const auto s = Schedule::Parse("# comment\nt,pitch_deg,mb_kg\n0,0,0\n\n100,-35,0.27\n200,-35,0.27\n",
                                 "m.csv", &error);
  ASSERT_TRUE(s) << error;
  EXPECT_TRUE(s->Has(Column::kPitchDeg));
  EXPECT_TRUE(s->Has(Column::kMbKg));
  EXPECT_FALSE(s->Has(Column::kRrxM));
  EXPECT_DOUBLE_EQ(s->At(Column::kPitchDeg, 50), -17.5);
  EXPECT_DOUBLE_EQ(s->At(Column::kMbKg, 25), 0.0675);
  EXPECT_DOUBLE_EQ(s->At(Column::kPitchDeg, 150), -35);
  EXPECT_DOUBLE_EQ(s->At(Column::kPitchDeg, 1e6), -35);  // held after the last row
  EXPECT_DOUBLE_EQ(s->At(Column::kPitchDeg, -1), 0);
  EXPECT_DOUBLE_EQ(s->end_time(), 200);
  const auto entries = s->Entries(Column::kMbKg);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[1].line, 5);
  EXPECT_EQ(entries[1].column, 3);
}

TEST(Schedule, AcceptsEveryContractColumn) {
  std::string error;
  const auto s = Schedule::Parse(
      "t,rrx_m,bladder_cc,gamma_deg,rudder_deg,current_mps,current_alpha_deg,current_beta_deg\n"
      "0, 0.40, 100, 10, -5, 0.1, 180, 0\n", "m.csv", &error);
  ASSERT_TRUE(s) << error;
  EXPECT_DOUBLE_EQ(s->At(Column::kCurrentAlphaDeg, 3), 180);
  EXPECT_DOUBLE_EQ(s->At(Column::kBladderCc, 0), 100);
}

TEST(Schedule, Errors) {
  EXPECT_EQ(ErrorOf(""), "m.csv:1: empty schedule: expected a header row 't,...'");
  EXPECT_EQ(ErrorOf("0,1\n1,2\n"),
            "m.csv:1:1: missing header: the first column must be 't', got '0'");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n"), "m.csv:1: schedule has a header but no rows");
  EXPECT_EQ(ErrorOf("t,pitch,mb_kg\n0,1,2\n").rfind("m.csv:1:2: unknown column 'pitch' (known: t, pitch_deg", 0), 0u);
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,1\n0,2\n"),
            "m.csv:3:1: t must increase from row to row (0 after 0.000000)");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,1\n5,nan\n"), "m.csv:3:2: 'nan' is not a finite number");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,inf\n"), "m.csv:2:2: 'inf' is not a finite number");
  EXPECT_EQ(ErrorOf("t,pitch_deg,mb_kg\n0,1,2\n5,1\n"),
            "m.csv:3: expected 3 columns as in the header, got 2");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,1,2\n"), "m.csv:2: expected 2 columns as in the header, got 3");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,abc\n"), "m.csv:2:2: 'abc' is not a number");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,\n"), "m.csv:2:2: '' is not a number");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n-1,0\n"), "m.csv:2:1: t cannot be negative");
  EXPECT_EQ(ErrorOf("t,mb_kg,mb_kg\n0,0,0\n"), "m.csv:1:3: column 'mb_kg' given twice");
  EXPECT_EQ(ErrorOf("t,pitch_deg,rrx_m\n0,0,0.4\n"),
            "m.csv:1:3: pitch_deg and rrx_m both drive the movable mass: give one");
  EXPECT_EQ(ErrorOf("t,mb_kg,bladder_cc\n0,0,0\n"),
            "m.csv:1:3: mb_kg and bladder_cc both drive the bladder: give one");
}

// a NUL byte would end the cell for strtod ("1\0abc" read as 1): it is an error at its line and
// CSV column wherever it is, also in a comment
TEST(Schedule, NulByteIsAnError) {
  using namespace std::string_literals;
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,1\0abc\n"s), "m.csv:2:2: NUL byte (not a text file?)");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,1\n5\0,2\n"s), "m.csv:3:1: NUL byte (not a text file?)");
  EXPECT_EQ(ErrorOf("t,pitch_deg\0\n0,1\n"s), "m.csv:1:2: NUL byte (not a text file?)");
  EXPECT_EQ(ErrorOf("# a, b\0\nt,pitch_deg\n0,1\n"s), "m.csv:1:2: NUL byte (not a text file?)");
  EXPECT_EQ(ErrorOf("t,pitch_deg\n0,1\n\0\n"s), "m.csv:3:1: NUL byte (not a text file?)");
}

TEST(Schedule, MissingFile) {
  std::string error;
  EXPECT_FALSE(Schedule::Load("/nonexistent/m.csv", &error));
  EXPECT_EQ(error, "/nonexistent/m.csv: cannot open schedule file");
}

}  // namespace
}  // namespace glider::sim
