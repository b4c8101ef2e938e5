// Natural ("human") ordering of names: digit runs compare by value, so
// "cam_2" < "cam_10". Text runs compare case-insensitively, ties broken by the
// raw text so the order is total. Argus and aniposelib sort camera names as
// plain text, which misaligns columns past 10 cameras; every ChiroTrack camera
// list uses this order.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace chiro::util {

bool NaturalLess(std::string_view a, std::string_view b);

// Sorts in place with NaturalLess (stable).
void NaturalSort(std::vector<std::string>& names);

}  // namespace chiro::util
