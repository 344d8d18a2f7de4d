#include "sim/check_table.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace glider::sim {
namespace {

std::string Pad(const std::string& s, size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

std::string CheckTable(const CheckReport& report) {
  std::vector<std::vector<std::string>> cells = {{"#", "check", "measured", "limit", "result"}};
  for (const CheckRow& r : report.rows) {
    cells.push_back({std::to_string(r.check), r.name, r.measured, r.limit,
                     r.pass ? "PASS" : "FAIL"});
  }
  std::vector<size_t> width(5, 0);
  for (const auto& row : cells) {
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out = report.model + "\n";
  for (size_t k = 0; k < cells.size(); ++k) {
    std::string line;
    for (size_t i = 0; i < cells[k].size(); ++i) {
      line += i + 1 < cells[k].size() ? Pad(cells[k][i], width[i]) + "  " : cells[k][i];
    }
    out += line + "\n";
    if (k == 0) {
      size_t total = 0;
      for (size_t w : width) total += w + 2;
      out += std::string(total - 2, '-') + "\n";
    }
  }
  if (!report.derived.empty()) {
    out += "\nderived numbers (what the model should hold):\n";
    size_t w = 0;
    for (const DerivedNumber& n : report.derived) w = std::max(w, n.name.size());
    for (const DerivedNumber& n : report.derived) {
      out += "  " + Pad(n.name, w) + "  " + n.value + "\n";
    }
  }
  size_t failed = 0;
  for (const CheckRow& r : report.rows) failed += !r.pass;
  out += "\n" + (failed == 0 ? std::string("all ") + std::to_string(report.rows.size()) +
                                   " checks passed"
                             : std::to_string(failed) + " of " +
                                   std::to_string(report.rows.size()) + " checks FAILED") +
         "\n";
  return out;
}

std::string CheckJson(const CheckReport& report) {
  std::string out = "{\n  \"model\": " + JsonString(report.model) + ",\n  \"passed\": " +
                    (report.passed() ? "true" : "false") + ",\n  \"checks\": [";
  for (size_t i = 0; i < report.rows.size(); ++i) {
    const CheckRow& r = report.rows[i];
    out += std::string(i ? "," : "") + "\n    {\"check\": " + std::to_string(r.check) +
           ", \"name\": " + JsonString(r.name) + ", \"measured\": " + JsonString(r.measured) +
           ", \"limit\": " + JsonString(r.limit) + ", \"pass\": " + (r.pass ? "true" : "false") +
           "}";
  }
  out += "\n  ],\n  \"derived\": [";
  for (size_t i = 0; i < report.derived.size(); ++i) {
    out += std::string(i ? "," : "") + "\n    {\"name\": " + JsonString(report.derived[i].name) +
           ", \"value\": " + JsonString(report.derived[i].value) + "}";
  }
  return out + "\n  ]\n}\n";
}

}  // namespace glider::sim
