// _uavmarl.Policy (batch_policy.h) for Python: act on a batch's state, or on observation
// arrays of shape (N, D) or (E, N, D); actions come back as int8 arrays, into OUT when given.
#include <pybind11/stl.h>

#include <array>
#include <optional>
#include <span>
#include <string>

#include "core/config/config.h"
#include "plugins/python/batch_policy.h"
#include "plugins/python/bindings.h"
#include "plugins/python/module_registry.h"

namespace uavmarl::python {
namespace {

// The shape of an actions array: (E, N), or (N,) for one environment's or one row's.
struct ActionShape {
  std::array<py::ssize_t, 2> dims{};
  size_t rank = 2;
  std::span<const py::ssize_t> view() const { return {dims.data() + (2 - rank), rank}; }
};

ActionShape action_shape(py::ssize_t rows, py::ssize_t fleet, bool squeeze) {
  return {{rows, fleet}, squeeze ? 1u : 2u};
}

// OUT if given (int8, C-contiguous, writeable, of SHAPE), else a new array of SHAPE. With
// OUT nothing is allocated, so a loop that passes it acts without allocating.
py::array_t<int8_t> actions_out(const std::optional<py::array>& out, const ActionShape& shape) {
  const auto dims = shape.view();
  if (!out) return py::array_t<int8_t>(std::vector<py::ssize_t>(dims.begin(), dims.end()));
  const bool fits = py::isinstance<py::array_t<int8_t>>(*out) &&
                    (out->flags() & py::array::c_style) && out->writeable() &&
                    out->ndim() == static_cast<py::ssize_t>(dims.size()) &&
                    std::equal(dims.begin(), dims.end(), out->shape());
  if (!fits) {
    std::string expected;
    for (const auto d : dims) expected += (expected.empty() ? "" : ", ") + std::to_string(d);
    throw py::value_error("out: expected a writeable C-contiguous int8 array of shape (" +
                          expected + (dims.size() == 1 ? ",)" : ")"));
  }
  return py::reinterpret_borrow<py::array_t<int8_t>>(*out);
}

py::array_t<int8_t> act_env(BatchPolicy& policy, const std::shared_ptr<BatchEnv>& batch,
                            bool stochastic, const std::optional<py::array>& out, bool squeeze) {
  py::array_t<int8_t> actions =
      actions_out(out, action_shape(batch->num_envs(), batch->fleet_size(), squeeze));
  int8_t* destination = actions.mutable_data();
  const HoldInUse hold_policy(policy.in_use, "this Policy");
  const HoldInUse hold_batch(batch->in_use, "the VecEnv it acts on");
  {
    py::gil_scoped_release unlocked;
    const std::span<const int8_t> chosen = policy.act_env(batch, stochastic);
    std::copy(chosen.begin(), chosen.end(), destination);
  }
  return actions;
}

py::array_t<int8_t> act(BatchPolicy& policy, const py::object& given, bool deterministic,
                        const std::optional<py::array>& out) {
  using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;
  const Floats observations = Floats::ensure(given);
  if (!observations || (observations.ndim() != 2 && observations.ndim() != 3)) {
    throw py::value_error("observations: expected a float32 array of shape (N, D) or (E, N, D)");
  }
  const bool batched = observations.ndim() == 3;
  const py::ssize_t rows = batched ? observations.shape(0) : 1;
  const py::ssize_t fleet = observations.shape(batched ? 1 : 0);
  const py::ssize_t size = observations.shape(batched ? 2 : 1);
  py::array_t<int8_t> actions = actions_out(out, action_shape(rows, fleet, !batched));
  int8_t* destination = actions.mutable_data();
  const HoldInUse hold(policy.in_use, "this Policy");
  {
    py::gil_scoped_release unlocked;
    policy.act_observations(observations.data(), static_cast<int>(rows), static_cast<int>(fleet),
                            static_cast<int>(size), destination, !deterministic);
  }
  return actions;
}

}  // namespace

void bind_policy(py::module_& module) {
  py::class_<BatchPolicy>(module, "Policy")
      .def_static(
          "from_checkpoint",
          [](const std::string& path, const config::Config& config) {
            return BatchPolicy::from_checkpoint(path, module_registry(), config);
          },
          py::arg("path"), py::arg("config"))
      .def_static(
          "heuristic",
          [](const std::string& name) { return BatchPolicy::heuristic(name, module_registry()); },
          py::arg("name"))
      .def_property_readonly("name", &BatchPolicy::name)
      .def_property_readonly("reads_state", &BatchPolicy::reads_state)
      .def_property_readonly("fleet_size",
                             [](const BatchPolicy& p) -> std::optional<int> {
                               if (!p.env_config()) return std::nullopt;
                               return p.env_config()->fleet_size;
                             })
      .def_property_readonly("observation_size",
                             [](const BatchPolicy& p) -> std::optional<int> {
                               if (!p.env_config()) return std::nullopt;
                               return Env::observation_size(*p.env_config());
                             })
      .def("act_env", &act_env, py::arg("batch"), py::arg("stochastic"), py::arg("out"),
           py::arg("squeeze"))
      .def("act", &act, py::arg("observations"), py::arg("deterministic"), py::arg("out"))
      .def("reset", &BatchPolicy::reset, py::arg("seed"));
}

}  // namespace uavmarl::python
