// uavmarl.Config: a resolved configuration of the CLI's schema, made by make_config.
#include <pybind11/stl.h>

#include <variant>

#include "core/config/config.h"
#include "plugins/python/bindings.h"
#include "plugins/python/module_config.h"
#include "plugins/python/module_registry.h"

namespace uavmarl::python {
namespace {

// The typed value of a key: int for integer and count keys, float, bool or str.
py::object key_value(const config::Config& config, const std::string& key) {
  if (!config.schema().contains(key)) {
    throw py::key_error("unknown key '" + key + "'" + config.schema().suggest_for_unknown(key));
  }
  return std::visit([](const auto& value) { return py::cast(value); }, config.value(key));
}

}  // namespace

void bind_config(py::module_& module) {
  py::class_<config::Config>(module, "Config",
                             "A resolved configuration: every key of `uavmarl eval` and `uavmarl "
                             "train`, with its value and where it came from.")
      .def("__getitem__", &key_value, py::arg("key"))
      .def("__contains__",
           [](const config::Config& c, const std::string& key) { return c.schema().contains(key); })
      .def("keys", [](const config::Config& c) { return c.schema().key_names(); })
      .def("text", &config::Config::get_text, py::arg("key"),
           "The value as INI text (\"8\", \"0.2\", \"true\").")
      .def("origin", &config::Config::origin, py::arg("key"),
           "Where the value came from: \"default\", \"preset NAME:LINE\", \"FILE:LINE\", "
           "\"overrides\".")
      .def("to_ini", &config::Config::to_ini, py::arg("with_comments") = true,
           "The whole configuration as INI text, as result files store it.")
      .def("__eq__", [](const config::Config& a, const config::Config& b) { return a == b; })
      // Pickling (and so copy.deepcopy): the keys not at their default, as (key, INI text,
      // origin), set again on the defaults of this module's schema, so a copy has the same
      // values and origins. A key of a plug-in the unpickling process has not loaded is
      // refused there as unknown.
      .def(py::pickle(
          [](const config::Config& c) {
            py::list given;
            for (const auto& key : c.schema().key_names()) {
              if (c.is_default(key)) continue;
              given.append(py::make_tuple(key, c.get_text(key), c.origin(key)));
            }
            return py::make_tuple(1, given);
          },
          [](const py::tuple& state) {
            if (state.size() != 2 || state[0].cast<int>() != 1) {
              throw py::value_error("uavmarl.Config: not a pickled Config of this version");
            }
            config::Config c = make_config(module_registry(), {});
            for (const auto& item : state[1].cast<py::list>()) {
              const auto entry = item.cast<py::tuple>();
              c.set(entry[0].cast<std::string>(), entry[1].cast<std::string>(),
                    entry[2].cast<std::string>());
            }
            return c;
          }))
      .def("__repr__", [](const config::Config& c) {
        // The keys that differ from their defaults: what makes this configuration this one.
        std::string given;
        for (const auto& key : c.schema().key_names()) {
          if (c.is_default(key)) continue;
          given += (given.empty() ? "" : ", ") + key + "=" + c.get_text(key);
        }
        return "uavmarl.Config(" + (given.empty() ? std::string("defaults") : given) + ")";
      });

  module.def(
      "_make_config",
      [](const std::vector<std::string>& presets, const std::vector<std::string>& ini_files,
         const std::vector<std::pair<std::string, std::string>>& overrides) {
        return make_config(module_registry(), {presets, ini_files, overrides});
      },
      py::arg("presets"), py::arg("ini_files"), py::arg("overrides"));
  module.def(
      "_stored_config",
      [](const std::string& path) { return stored_config(module_registry(), path); },
      py::arg("path"));
}

}  // namespace uavmarl::python
