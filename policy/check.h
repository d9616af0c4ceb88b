#pragma once
// Input validation with the project's one error grammar: "<Struct>.<field> <rule>, got <value>".
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace rdh::policy {

template <typename T>
void Require(bool ok, std::string_view what, const T& got) {
  if (ok) return;
  std::ostringstream msg;
  msg << what << ", got " << got;
  throw std::invalid_argument(msg.str());
}

}  // namespace rdh::policy
