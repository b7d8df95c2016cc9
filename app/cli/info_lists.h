// The name lists of `spinesim info --muscles | --ligaments | --coordinates`.
#pragma once

#include <string>

#include "app/model/model.h"

namespace spine::cli {

// what: "muscles", "ligaments" or "coordinates". Prints to stdout; returns the exit code.
int printInfoList(const Model& model, const std::string& what, bool json);

}  // namespace spine::cli
