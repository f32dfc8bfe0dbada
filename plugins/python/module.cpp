// `uavmarl._uavmarl`: the simulator, its configuration and its policies for Python. Errors
// keep the CLI's messages: UsageError (exit code 2 there) becomes ValueError, RunError
// (exit code 1) RuntimeError.
#include <pybind11/stl.h>

#include "core/error.h"
#include "core/eval/evaluator.h"
#include "core/version.h"
#include "plugins/plugin_loader.h"
#include "plugins/python/bindings.h"
#include "plugins/python/module_registry.h"

namespace uavmarl::python {
namespace {

void translate_errors() {
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const RunError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace
}  // namespace uavmarl::python

PYBIND11_MODULE(_uavmarl, module) {
  using namespace uavmarl;
  using namespace uavmarl::python;
  module.doc() = "uavmarl's simulator, configuration and policies (see uavmarl/__init__.py)";
  translate_errors();
  module.attr("__version__") = version();
  module.def("load_plugin_directory", &load_plugin_directory, py::arg("directory"),
             "Load every libuavmarl_*.so of DIRECTORY once (the default plug-ins).");
  module.def(
      "load_plugin", [](const std::string& path) { load_plugin(module_registry(), path); },
      py::arg("path"), "Load one plug-in, as `uavmarl --plugin PATH` does.");
  module.def(
      "policy_names", [] { return module_registry().policy_names(); },
      "The registered heuristic policies, comma-separated.");
  module.def(
      "algorithm_names", [] { return module_registry().algorithm_names(); },
      "The registered learning algorithms, comma-separated.");
  module.def(
      "episode_seed",
      [](uint64_t seed, int episode) { return evaluation_episode_seed(seed, episode); },
      py::arg("seed"), py::arg("episode"),
      "The seed `uavmarl eval --seed SEED` gives its episode EPISODE.");
  bind_config(module);
  bind_batch_env(module);
  bind_policy(module);
}
