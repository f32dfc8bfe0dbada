#include "algorithms/common/weight_broadcast.h"

#include <stdexcept>

namespace uavmarl {
namespace {

const nn::Parameter<float>& matching(const nn::ParameterSet<float>& from,
                                     const nn::Parameter<float>& like) {
  const nn::Parameter<float>* source = from.find(like.name);
  if (!source || source->value.rows() != like.value.rows() ||
      source->value.cols() != like.value.cols()) {
    throw std::invalid_argument("no tensor " + like.name + " of shape " +
                                nn::shape_text(like.value.rows(), like.value.cols()) +
                                " to copy from");
  }
  return *source;
}

}  // namespace

void copy_values_by_name(const nn::ParameterSet<float>& from, nn::ParameterSet<float>& to) {
  for (size_t i = 0; i < to.size(); ++i) to[i].value = matching(from, to[i]).value;
}

WeightBroadcast::WeightBroadcast(const nn::ParameterSet<float>& learner,
                                 const std::string& prefix) {
  for (size_t i = 0; i < learner.size(); ++i) {
    if (learner[i].name.starts_with(prefix)) slots_.push_back({&learner[i], learner[i].value});
  }
  if (slots_.empty()) throw std::invalid_argument("WeightBroadcast: no tensor named " + prefix);
}

void WeightBroadcast::publish(int64_t version) {
  std::lock_guard lock(mutex_);
  for (Slot& slot : slots_) slot.value = slot.source->value;  // same shape: no allocation
  version_ = version;
  serial_.fetch_add(1, std::memory_order_release);
}

int64_t WeightBroadcast::version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

void WeightBroadcast::fetch(Held& held, nn::ParameterSet<float>& actor) const {
  if (serial_.load(std::memory_order_acquire) == held.serial) return;  // nothing new
  std::lock_guard lock(mutex_);
  if (actor.size() != slots_.size())
    throw std::invalid_argument("WeightBroadcast: the actor holds another set of tensors");
  for (size_t i = 0; i < slots_.size(); ++i) {
    nn::Parameter<float>& to = actor[i];
    if (to.name != slots_[i].source->name || to.value.rows() != slots_[i].value.rows() ||
        to.value.cols() != slots_[i].value.cols()) {
      throw std::invalid_argument("WeightBroadcast: the actor's " + to.name +
                                  " does not match the learner's");
    }
    to.value = slots_[i].value;
  }
  held.serial = serial_.load(std::memory_order_relaxed);
  held.version = version_;
}

}  // namespace uavmarl
