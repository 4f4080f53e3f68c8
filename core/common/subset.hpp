#pragma once
// The elements of a vector at given indices, in the order of the indices.

#include <vector>

namespace gv2r::core {

template <typename T>
std::vector<T> subset(const std::vector<T>& values, const std::vector<int>& indices) {
  std::vector<T> out;
  out.reserve(indices.size());
  for (int i : indices) out.push_back(values[static_cast<size_t>(i)]);
  return out;
}

}  // namespace gv2r::core
