#pragma once
// Every verification case, registered in Catalogue.cpp with one line each.
#include <string>
#include <vector>

#include "verification/Report.hpp"

namespace bedshear::verify {

struct CaseEntry {
  std::string name;   // used by `bedshear verify --case NAME` and as the ctest name
  std::string title;  // one line
  CaseResult (*run)(const Options&);
};

std::vector<CaseEntry> catalogue();

}  // namespace bedshear::verify
