// _uavmarl.BatchEnv (batch_env.h) for Python: numpy views of its buffers, made once by the
// wrapper (uavmarl/__init__.py) and rewritten in place by every step; step() copies the
// actions into the batch's own int8 buffer, checking each, and steps without the GIL.
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <type_traits>

#include "core/env/env_keys.h"
#include "core/env/global_state.h"
#include "core/env/observation_bounds.h"
#include "core/env/observation_layout.h"
#include "core/eval/episode_columns.h"
#include "plugins/python/batch_env.h"
#include "plugins/python/bindings.h"

namespace uavmarl::python {
namespace {

using Batch = std::shared_ptr<BatchEnv>;

std::shared_ptr<BatchEnv> make_batch(const config::Config& config, int num_envs, uint64_t seed,
                                     int threads, bool auto_reset) {
  const EnvConfig env = env_config_from(config);
  return std::make_shared<BatchEnv>(env, Scenario::load(env),
                                    BatchOptions{num_envs, seed, threads, auto_reset});
}

[[noreturn]] void bad_action(const BatchEnv& batch, size_t index, const std::string& value) {
  const size_t k = index / batch.fleet_size();
  const size_t i = index % batch.fleet_size();
  throw py::value_error("actions[" + std::to_string(k) + ", " + std::to_string(i) + "] = " + value +
                        " is not an action; allowed: 0 stay, 1 north, 2 south, 3 east, 4 west");
}

// Copies ACTIONS (E x N, any strides) of element type T into the batch's buffer.
template <typename T>
void copy_actions(const py::array& actions, BatchEnv& batch) {
  const auto* base = static_cast<const char*>(actions.data());
  const py::ssize_t fleet = batch.fleet_size();
  const py::ssize_t row_stride = actions.ndim() == 2 ? actions.strides(0) : 0;
  const py::ssize_t column_stride = actions.strides(actions.ndim() - 1);
  const std::span<int8_t> out = batch.action_buffer();
  for (py::ssize_t k = 0; k < batch.num_envs(); ++k) {
    for (py::ssize_t i = 0; i < fleet; ++i) {
      const T value = *reinterpret_cast<const T*>(base + k * row_stride + i * column_stride);
      const size_t index = static_cast<size_t>(k * fleet + i);
      bool valid = value < static_cast<T>(kActionCount);
      if constexpr (std::is_signed_v<T>) valid = valid && value >= 0;
      if (!valid) {
        bad_action(batch, index, std::to_string(value));
      }
      out[index] = static_cast<int8_t>(value);
    }
  }
}

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) text += (d ? ", " : "") + std::to_string(a.shape(d));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

// Integer arrays of shape (E, N), or (N,) when E is 1; int8 is the native type.
void load_actions(const py::object& given, BatchEnv& batch) {
  const py::array actions = py::array::ensure(given);
  if (!actions) throw py::type_error("actions: expected an integer numpy array");
  const bool fits =
      (actions.ndim() == 2 && actions.shape(0) == batch.num_envs() &&
       actions.shape(1) == batch.fleet_size()) ||
      (actions.ndim() == 1 && batch.num_envs() == 1 && actions.shape(0) == batch.fleet_size());
  if (!fits) {
    throw py::value_error("actions: shape " + shape_text(actions) + "; expected (" +
                          std::to_string(batch.num_envs()) + ", " +
                          std::to_string(batch.fleet_size()) + ") (environments, UAVs)");
  }
  const py::dtype dtype = actions.dtype();
  const char kind = dtype.kind();
  const auto size = dtype.itemsize();
  if (kind == 'i' && size == 1) return copy_actions<int8_t>(actions, batch);
  if (kind == 'i' && size == 2) return copy_actions<int16_t>(actions, batch);
  if (kind == 'i' && size == 4) return copy_actions<int32_t>(actions, batch);
  if (kind == 'i' && size == 8) return copy_actions<int64_t>(actions, batch);
  if (kind == 'u' && size == 1) return copy_actions<uint8_t>(actions, batch);
  if (kind == 'u' && size == 2) return copy_actions<uint16_t>(actions, batch);
  if (kind == 'u' && size == 4) return copy_actions<uint32_t>(actions, batch);
  if (kind == 'u' && size == 8) return copy_actions<uint64_t>(actions, batch);
  throw py::type_error("actions: dtype " +
                       py::str(static_cast<const py::handle&>(dtype)).cast<std::string>() +
                       "; expected an integer type (int8 is the native one, int64 is accepted)");
}

// The metrics of an episode as a dict, named as the /eval/episodes columns are.
py::dict metrics_dict(const EpisodeMetrics& metrics, const MissionBound& bound, int fleet_size,
                      uint64_t episode) {
  py::dict out;
  out["episode"] = episode;
  out["seed"] = metrics.seed;
  for (const MetricColumn& column : episode_metric_columns()) {
    const double value = column.value(metrics, fleet_size);
    switch (column.kind) {
      case MetricKind::kFlag:
        out[column.name] = value != 0.0;
        break;
      case MetricKind::kCount:
        out[column.name] = static_cast<long long>(value);
        break;
      case MetricKind::kReal:
        out[column.name] = value;
        break;
    }
  }
  for (const BoundColumn& column : mission_bound_columns()) {
    out[column.name] = column.value(metrics, bound);
  }
  return out;
}

// Environment k's state between steps, for tests, rendering and heuristics in Python.
py::dict state_dict(const BatchEnv& batch, int k) {
  const Env& env = batch.env(k);
  const int fleet = env.fleet_size();
  py::array_t<int16_t> positions({fleet, 2});
  py::array_t<int8_t> payload(fleet);
  py::array_t<float> battery(fleet);
  py::array_t<int32_t> task(fleet);
  py::array_t<bool> grounded(fleet);
  for (int i = 0; i < fleet; ++i) {
    const Uav& uav = env.uavs()[i];
    positions.mutable_at(i, 0) = static_cast<int16_t>(uav.cell.x);
    positions.mutable_at(i, 1) = static_cast<int16_t>(uav.cell.y);
    payload.mutable_at(i) = static_cast<int8_t>(uav.payload);
    battery.mutable_at(i) = static_cast<float>(uav.battery_wh);
    task.mutable_at(i) = uav.task_id;
    grounded.mutable_at(i) = uav.grounded;
  }
  const int clinics = static_cast<int>(env.scenario().clinics().size());
  py::array_t<float> inventory(clinics);
  for (int c = 0; c < clinics; ++c) inventory.mutable_at(c) = static_cast<float>(env.inventory(c));
  py::dict out;
  out["step"] = env.step_count();
  out["positions"] = positions;
  out["payload"] = payload;
  out["battery_wh"] = battery;
  out["task_id"] = task;
  out["grounded"] = grounded;
  out["inventory"] = inventory;
  out["active_tasks"] = static_cast<int>(env.active_tasks().size());
  return out;
}

// (low, high) as two float32 arrays, for a Box.
py::tuple bounds_arrays(const FloatBounds& bounds) {
  const auto size = static_cast<py::ssize_t>(bounds.low.size());
  py::array_t<float> low(size), high(size);
  std::copy(bounds.low.begin(), bounds.low.end(), low.mutable_data());
  std::copy(bounds.high.begin(), bounds.high.end(), high.mutable_data());
  return py::make_tuple(low, high);
}

void check_env_index(const BatchEnv& batch, int k) {
  if (k < 0 || k >= batch.num_envs()) {
    throw py::index_error("environment " + std::to_string(k) + "; the batch has " +
                          std::to_string(batch.num_envs()) + " (0 to " +
                          std::to_string(batch.num_envs() - 1) + ")");
  }
}

}  // namespace

void bind_batch_env(py::module_& module) {
  py::class_<BatchEnv, std::shared_ptr<BatchEnv>>(module, "BatchEnv")
      .def(py::init(&make_batch), py::arg("config"), py::arg("num_envs"), py::arg("seed"),
           py::arg("threads"), py::arg("auto_reset"))
      .def_property_readonly("num_envs", &BatchEnv::num_envs)
      .def_property_readonly("fleet_size", &BatchEnv::fleet_size)
      .def_property_readonly("observation_size", &BatchEnv::observation_size)
      .def_property_readonly("threads", &BatchEnv::threads)
      .def_property_readonly("seed", &BatchEnv::seed)
      .def_property_readonly("auto_reset", &BatchEnv::auto_reset)
      .def_property_readonly("observation_layout",
                             [](const BatchEnv& b) { return observation_layout(b.config()); })
      .def_property_readonly(
          "observation_bounds",
          [](const BatchEnv& b) { return bounds_arrays(observation_bounds(b.config())); },
          "(low, high): the bounds of every observation float (core/env/observation_bounds.h)")
      .def_property_readonly("global_state_size",
                             [](const BatchEnv& b) { return global_state_size(b.config()); })
      .def_property_readonly(
          "global_state_bounds",
          [](const BatchEnv& b) { return bounds_arrays(global_state_bounds(b.config())); })
      .def(
          "global_state",
          [](const BatchEnv& b, int k, int uav) {
            check_env_index(b, k);
            if (uav < 0 || uav >= b.fleet_size()) {
              throw py::index_error("UAV " + std::to_string(uav) + "; the fleet has " +
                                    std::to_string(b.fleet_size()));
            }
            py::array_t<float> out(global_state_size(b.config()));
            write_global_state(b.env(k), uav, out.mutable_data());
            return out;
          },
          py::arg("k"), py::arg("uav"),
          "Environment k's global state (core/env/global_state.h), task offsets relative to "
          "UAV uav; a new array")
      .def("observations_view",
           [](const Batch& b) {
             return numpy_view(b, b->observations().data(), py::dtype::of<float>(),
                               {b->num_envs(), b->fleet_size(), b->observation_size()});
           })
      .def("final_observations_view",
           [](const Batch& b) {
             return numpy_view(b, b->final_observations().data(), py::dtype::of<float>(),
                               {b->num_envs(), b->fleet_size(), b->observation_size()});
           })
      .def("rewards_view",
           [](const Batch& b) {
             return numpy_view(b, b->rewards().data(), py::dtype::of<float>(),
                               {b->num_envs(), b->fleet_size()});
           })
      .def("terminated_view",
           [](const Batch& b) {
             return numpy_view(b, b->terminated().data(), py::dtype::of<bool>(), {b->num_envs()});
           })
      .def("truncated_view",
           [](const Batch& b) {
             return numpy_view(b, b->truncated().data(), py::dtype::of<bool>(), {b->num_envs()});
           })
      .def("episodes_view",
           [](const Batch& b) {
             return numpy_view(b, b->episodes().data(), py::dtype::of<uint64_t>(), {b->num_envs()});
           })
      .def("episode_seeds_view",
           [](const Batch& b) {
             return numpy_view(b, b->episode_seeds().data(), py::dtype::of<uint64_t>(),
                               {b->num_envs()});
           })
      .def(
          "reset",
          [](BatchEnv& b, uint64_t seed) {
            const HoldInUse hold(b.in_use, "this VecEnv");
            b.reset(seed);
          },
          py::arg("seed"))
      .def(
          "reset_env",
          [](BatchEnv& b, int k, uint64_t episode) {
            check_env_index(b, k);
            const HoldInUse hold(b.in_use, "this VecEnv");
            b.reset_env(k, episode);
          },
          py::arg("k"), py::arg("episode"))
      .def(
          "step",
          [](BatchEnv& b, const py::object& actions) {
            const HoldInUse hold(b.in_use, "this VecEnv");
            load_actions(actions, b);
            py::gil_scoped_release unlocked;
            b.step();
          },
          py::arg("actions"))
      .def(
          "finished_metrics",
          [](const BatchEnv& b, int k) {
            check_env_index(b, k);
            return metrics_dict(b.finished_metrics(k), b.finished_bound(k), b.fleet_size(),
                                b.finished_episode(k));
          },
          py::arg("k"))
      .def(
          "metrics",
          [](const BatchEnv& b, int k) {
            check_env_index(b, k);
            return metrics_dict(b.env(k).metrics(), b.bound(k), b.fleet_size(), b.episode(k));
          },
          py::arg("k"))
      .def(
          "state",
          [](const BatchEnv& b, int k) {
            check_env_index(b, k);
            return state_dict(b, k);
          },
          py::arg("k"));
}

}  // namespace uavmarl::python
