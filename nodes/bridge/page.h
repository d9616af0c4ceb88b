#pragma once
// The live page `rdh_topic bridge` serves at "/": nodes/bridge/page.html, compiled in
// (page_data.cc.in).
#include <string>

namespace rdh::nodes::bridge {

const std::string& LivePage();

}  // namespace rdh::nodes::bridge
