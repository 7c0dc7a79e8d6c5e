#pragma once
// Field-by-field comparison of two Layers for the parser tests: "" when equal, else where
// and how they first differ.

#include <string>

#include "schemas/layer.h"

namespace hds::test {

std::string DiffLayers(const Layer& a, const Layer& b);
std::string DescribeValue(const Value& v);

}  // namespace hds::test
