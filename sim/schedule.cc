#include "sim/schedule.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace glider::sim {
namespace {

constexpr const char* kNames[] = {"pitch_deg",   "rrx_m",       "mb_kg",
                                  "bladder_cc",  "gamma_deg",   "rudder_deg",
                                  "current_mps", "current_alpha_deg", "current_beta_deg"};

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

const char* ColumnName(Column c) { return kNames[static_cast<int>(c)]; }

std::optional<Schedule> Schedule::Load(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open schedule file";
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return Parse(ss.str(), path, error);
}

std::optional<Schedule> Schedule::Parse(const std::string& text, const std::string& origin,
                                        std::string* error) {
  Schedule s;
  s.origin_ = origin;
  std::fill(std::begin(s.column_), std::end(s.column_), -1);
  auto fail = [&](int line, int col, const std::string& what) {
    *error = origin + ":" + std::to_string(line) + (col > 0 ? ":" + std::to_string(col) : "") +
             ": " + what;
    return std::nullopt;
  };

  std::stringstream in(text);
  std::string raw;
  int line = 0;
  std::vector<int> known;  // known column of each CSV column (-1 for t)
  int ncols = 0;
  bool header = false;
  while (std::getline(in, raw)) {
    ++line;
    // strtod would stop at a NUL and read "1\0abc" as 1: refuse it, naming its CSV column
    if (const size_t nul = raw.find('\0'); nul != std::string::npos) {
      const int col = 1 + static_cast<int>(std::count(raw.begin(), raw.begin() + nul, ','));
      return fail(line, col, "NUL byte (not a text file?)");
    }
    const std::string trimmed = Trim(raw);
    if (trimmed.empty() || trimmed[0] == '#') continue;  // blank lines and comments
    const std::vector<std::string> cells = SplitCsv(trimmed);
    if (!header) {
      header = true;
      ncols = static_cast<int>(cells.size());
      for (int c = 0; c < ncols; ++c) {
        const std::string& name = cells[c];
        if (c == 0) {
          if (name != "t") {
            return fail(line, 1, "missing header: the first column must be 't', got '" + name +
                                     "'");
          }
          known.push_back(-1);
          continue;
        }
        const auto* it = std::find_if(std::begin(kNames), std::end(kNames),
                                      [&](const char* n) { return name == n; });
        if (it == std::end(kNames)) {
          std::string all;
          for (const char* n : kNames) all += std::string(all.empty() ? "" : ", ") + n;
          return fail(line, c + 1, "unknown column '" + name + "' (known: t, " + all + ")");
        }
        const int k = static_cast<int>(it - std::begin(kNames));
        if (s.column_[k] >= 0) return fail(line, c + 1, "column '" + name + "' given twice");
        s.column_[k] = c + 1;
        known.push_back(k);
      }
      if (s.Has(Column::kPitchDeg) && s.Has(Column::kRrxM)) {
        return fail(line, s.column_[static_cast<int>(Column::kRrxM)],
                    "pitch_deg and rrx_m both drive the movable mass: give one");
      }
      if (s.Has(Column::kMbKg) && s.Has(Column::kBladderCc)) {
        return fail(line, s.column_[static_cast<int>(Column::kBladderCc)],
                    "mb_kg and bladder_cc both drive the bladder: give one");
      }
      s.values_.assign(static_cast<int>(Column::kCount), {});
      continue;
    }
    if (static_cast<int>(cells.size()) != ncols) {
      return fail(line, 0, "expected " + std::to_string(ncols) + " columns as in the header, got " +
                               std::to_string(cells.size()));
    }
    for (int c = 0; c < ncols; ++c) {
      const std::string& cell = cells[c];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') {
        return fail(line, c + 1, "'" + cell + "' is not a number");
      }
      if (!std::isfinite(v) || errno == ERANGE) {
        return fail(line, c + 1, "'" + cell + "' is not a finite number");
      }
      if (known[c] < 0) {
        if (!s.times_.empty() && !(v > s.times_.back())) {
          return fail(line, c + 1, "t must increase from row to row (" + cell + " after " +
                                       std::to_string(s.times_.back()) + ")");
        }
        if (v < 0) return fail(line, c + 1, "t cannot be negative");
        s.times_.push_back(v);
        s.lines_.push_back(line);
      } else {
        s.values_[known[c]].push_back(v);
      }
    }
  }
  if (!header) return fail(std::max(line, 1), 0, "empty schedule: expected a header row 't,...'");
  if (s.times_.empty()) return fail(line, 0, "schedule has a header but no rows");
  return s;
}

double Schedule::At(Column c, double t) const {
  const std::vector<double>& v = values_[static_cast<int>(c)];
  if (t <= times_.front()) return v.front();
  if (t >= times_.back()) return v.back();
  const size_t i = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
  const double s = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
  return v[i - 1] + s * (v[i] - v[i - 1]);
}

std::vector<Schedule::Entry> Schedule::Entries(Column c) const {
  std::vector<Entry> out;
  if (!Has(c)) return out;
  const std::vector<double>& v = values_[static_cast<int>(c)];
  for (size_t i = 0; i < v.size(); ++i) {
    out.push_back({v[i], lines_[i], column_[static_cast<int>(c)]});
  }
  return out;
}

}  // namespace glider::sim
