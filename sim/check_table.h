// A model check's report as text: the table glider-check prints and its JSON form.
#ifndef GLIDER_SIM_CHECK_TABLE_H_
#define GLIDER_SIM_CHECK_TABLE_H_

#include <string>

#include "sim/model_check.h"

namespace glider::sim {

// the rows as an aligned table (check, name, measured, limit, PASS/FAIL), the derived numbers
// below it and a last line with the verdict
std::string CheckTable(const CheckReport& report);

// the same as one JSON object: {"model", "passed", "checks": [...], "derived": [...]}
std::string CheckJson(const CheckReport& report);

}  // namespace glider::sim

#endif  // GLIDER_SIM_CHECK_TABLE_H_
