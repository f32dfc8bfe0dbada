#include "core/nn/parameter_set.h"

#include <algorithm>
#include <stdexcept>

namespace uavmarl::nn {
namespace {

bool valid_name(std::string_view name) {
  if (name.empty() || name.front() == '/' || name.back() == '/') return false;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string_view part = name.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return true;
}

}  // namespace

template <class S>
Parameter<S>& ParameterSet<S>::add(std::string name, Index rows, Index cols) {
  if (!valid_name(name)) throw std::invalid_argument("invalid parameter name '" + name + "'");
  if (find(name) != nullptr) throw std::invalid_argument("duplicate parameter '" + name + "'");
  if (rows < 0 || cols < 0) {
    throw std::invalid_argument("parameter '" + name + "' has negative shape " +
                                shape_text(rows, cols));
  }
  auto entry = std::make_unique<Parameter<S>>();
  entry->name = std::move(name);
  entry->value = Matrix<S>::Zero(rows, cols);
  entry->grad = Matrix<S>::Zero(rows, cols);
  entries_.push_back(std::move(entry));
  return *entries_.back();
}

template <class S>
Parameter<S>* ParameterSet<S>::find(std::string_view name) {
  for (auto& entry : entries_) {
    if (entry->name == name) return entry.get();
  }
  return nullptr;
}

template <class S>
const Parameter<S>* ParameterSet<S>::find(std::string_view name) const {
  for (const auto& entry : entries_) {
    if (entry->name == name) return entry.get();
  }
  return nullptr;
}

template <class S>
Index ParameterSet<S>::num_scalars() const {
  Index total = 0;
  for (const auto& entry : entries_) total += entry->value.size();
  return total;
}

template <class S>
void ParameterSet<S>::zero_grad() {
  for (auto& entry : entries_) entry->grad.setZero();
}

template <class S>
void ParameterSet<S>::copy_values_from(const ParameterSet& other) {
  if (other.size() != size()) {
    throw std::invalid_argument("cannot copy " + std::to_string(other.size()) +
                                " parameters into a set of " + std::to_string(size()));
  }
  for (std::size_t i = 0; i < size(); ++i) {
    const Parameter<S>& from = other[i];
    const Parameter<S>& to = *entries_[i];
    if (from.name != to.name || from.value.rows() != to.value.rows() ||
        from.value.cols() != to.value.cols()) {
      throw std::invalid_argument("cannot copy parameter '" + from.name + "' " +
                                  shape_text(from.value.rows(), from.value.cols()) + " into '" +
                                  to.name + "' " + shape_text(to.value.rows(), to.value.cols()));
    }
  }
  for (std::size_t i = 0; i < size(); ++i) entries_[i]->value = other[i].value;
}

template class ParameterSet<float>;
template class ParameterSet<double>;

}  // namespace uavmarl::nn
