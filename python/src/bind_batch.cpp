// Batches from Python: a component registry (built-ins, libraries, .py files, Python classes),
// a scenario loaded against it, its rows run on the worker pool with the GIL released, and the
// CLI's CSV, manifest and timing files. Rows cross process boundaries as plain tuples
// (config, episode, seed, status, message, metrics) so worker processes can hand them back.
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>

#include "batch/plugins/plugin_registry.hpp"
#include "batch/results/build_info.hpp"
#include "batch/results/file_io.hpp"
#include "batch/results/manifest.hpp"
#include "batch/results/result_csv.hpp"
#include "batch/results/row_journal.hpp"
#include "batch/runner/batch_runner.hpp"
#include "python/src/bindings.hpp"
#include "python/src/loaded_set.hpp"
#include "python/src/python_components.hpp"
#include "python/src/python_plugin_file.hpp"
#include "robot/api/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/scenario_name.hpp"
#include "sim/score/metrics.hpp"

namespace py = pybind11;

namespace ab::python {
namespace {

using RowTuple = std::tuple<int, int, std::uint64_t, int, std::string, std::vector<double>>;

RowTuple toTuple(const EpisodeRow& r) {
  return {r.config, r.episode, r.seed, static_cast<int>(r.status), r.message, r.metrics};
}

EpisodeRow fromTuple(const RowTuple& t) {
  EpisodeRow r;
  r.config = std::get<0>(t);
  r.episode = std::get<1>(t);
  r.seed = std::get<2>(t);
  r.status = static_cast<EpisodeStatus>(std::get<3>(t));
  r.message = std::get<4>(t);
  r.metrics = std::get<5>(t);
  return r;
}

std::vector<EpisodeRow> fromTuples(const std::vector<RowTuple>& rows) {
  std::vector<EpisodeRow> out;
  out.reserve(rows.size());
  for (const RowTuple& t : rows) out.push_back(fromTuple(t));
  return out;
}

std::string buildId(const BuildInfo& b) {
  return b.tool_version + " " + b.git_commit + " " + b.compiler;
}

}  // namespace

Registry::Registry() : plugins(std::make_shared<PluginRegistry>()) {
  plugins->setScriptLoader(loadPythonFile);
}

LoadedSet loadSet(const Registry& registry, const std::string& path,
                  const std::vector<std::string>& sets, std::optional<std::uint64_t> seed,
                  std::optional<int> episodes) {
  LoadOptions load;
  for (const std::string& s : sets) load.overrides.push_back(parseOverride(s));
  load.seed = seed;
  load.episodes = episodes;
  registry.plugins->bind(load);
  const std::string file = resolveScenario(path, scenarioDir());
  if (!file.empty()) (void)readTextFile(file);
  return LoadedSet{registry.plugins, loadScenario(file, load)};
}

namespace {

std::vector<RowTuple> runRows(const LoadedSet& s, int jobs, int shard_index, int shard_count,
                              std::optional<int> episode) {
  BatchOptions options;
  options.jobs = jobs;
  options.selection.shard = {shard_index, shard_count};
  options.selection.episode = episode;
  options.require_finite = true;
  BatchResult result;
  {
    py::gil_scoped_release release;  // Python components take it back per call
    result = runBatch(s.set, runEpisode, options);
  }
  std::vector<RowTuple> out;
  for (const EpisodeRow& r : result.rows) out.push_back(toTuple(r));
  return out;
}

// The given (config, episode) rows in order on this thread, with the set's kept resources.
std::vector<RowTuple> runRowList(const LoadedSet& s, const std::vector<std::pair<int, int>>& refs) {
  std::vector<RowTuple> out;
  py::gil_scoped_release release;
  for (const auto& [config, episode] : refs) {
    const RowRef ref{config, episode};
    const EpisodeRow row = runRow(s.set, ref, runEpisode, {}, true, s.resources.get());
    out.push_back(toTuple(row));
  }
  return out;
}

std::vector<std::pair<int, int>> rowRefs(const LoadedSet& s) {
  std::vector<std::pair<int, int>> out;
  for (const RowRef& r : allRows(s.set)) out.emplace_back(r.config, r.episode);
  return out;
}

// The CLI's three files beside each other: OUT.csv, OUT.csv.json, OUT.csv.timing.json.
void writeOutputs(const LoadedSet& s, const std::string& out, const std::vector<RowTuple>& tuples,
                  const std::vector<std::string>& command_line, double wall_s) {
  const std::vector<EpisodeRow> rows = fromTuples(tuples);
  writeFileAtomically(out, resultCsv(s.set, rows));
  RunManifest manifest;
  manifest.build = buildInfo();
  manifest.command_line = command_line;
  manifest.rows = rows.size();
  manifest.batch_key = batchKey(s.set, manifest.selection, buildId(manifest.build));
  manifest.plugins = s.plugins->loaded();
  writeFileAtomically(manifestPath(out), manifestText(manifest, s.set));
  writeFileAtomically(
      timingPath(out),
      timingText(withCpuTimes({wall_s, rows.size(), totalSimTime(rows), 0.0, 0.0})));
}

py::list metricList() {
  py::list out;
  for (const MetricInfo& m : metricRegistry())
    out.append(py::make_tuple(std::string(m.name), std::string(m.unit), m.decimals,
                              std::string(m.definition)));
  return out;
}

}  // namespace

void bindBatch(py::module_& m) {
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::class_<ParamSpec>(m, "ParamSpec")
      .def(py::init([](std::string name, std::string unit, double def, double lo, double hi,
                       std::string meaning) {
             return ParamSpec{std::move(name), std::move(unit), def, lo, hi, std::move(meaning)};
           }),
           py::arg("name"), py::arg("unit") = "", py::arg("default") = 0.0,
           py::arg("min") = -std::numeric_limits<double>::infinity(),
           py::arg("max") = std::numeric_limits<double>::infinity(), py::arg("meaning") = "")
      .def_readonly("name", &ParamSpec::name)
      .def_readonly("unit", &ParamSpec::unit)
      .def_readonly("default", &ParamSpec::default_value)
      .def_readonly("min", &ParamSpec::min)
      .def_readonly("max", &ParamSpec::max)
      .def_readonly("meaning", &ParamSpec::meaning);

  py::class_<Registry>(m, "Registry")
      .def(py::init<>())
      .def(
          "load", [](Registry& r, const std::string& path) { r.plugins->load(path); },
          py::arg("path"), "Loads a plugin: a shared library or a .py file")
      .def(
          "add",
          [](Registry& r, const std::string& kind, const std::string& name,
             const std::string& summary, const std::vector<ParamSpec>& params, py::object factory,
             const std::string& origin) {
            addPythonComponent(r.plugins->mutableComponents(), kind, name, summary, params,
                               std::move(factory), origin);
          },
          py::arg("kind"), py::arg("name"), py::arg("summary"), py::arg("params"),
          py::arg("factory"), py::arg("origin"))
      .def(
          "record",
          [](Registry& r, const std::string& path, const std::string& version,
             std::vector<std::string> components) {
            r.plugins->record({path, fileSha256(path), version, std::move(components)});
          },
          py::arg("path"), py::arg("version"), py::arg("components"))
      .def("components",
           [](const Registry& r) {
             py::list out;
             forEachTable(r.plugins->components(), [&](const TableKeys& keys, const auto& t) {
               for (const auto& e : t.entries())
                 out.append(py::make_tuple(keys.kind, e.name, e.summary, e.origin));
             });
             return out;
           })
      .def("plugins", [](const Registry& r) {
        py::list out;
        for (const LoadedPlugin& p : r.plugins->loaded())
          out.append(py::make_tuple(p.path, p.sha256, p.version, p.components));
        return out;
      });

  py::class_<LoadedSet>(m, "LoadedSet")
      .def(py::init(&loadSet), py::arg("registry"), py::arg("path"), py::arg("sets"),
           py::arg("seed"), py::arg("episodes"))
      .def_property_readonly("source", [](const LoadedSet& s) { return s.set.source; })
      .def_property_readonly("digest", [](const LoadedSet& s) { return s.set.digest; })
      .def_property_readonly("swept_keys", [](const LoadedSet& s) { return s.set.swept_keys; })
      .def_property_readonly("config_count",
                             [](const LoadedSet& s) { return s.set.configs.size(); })
      .def_property_readonly("row_count", [](const LoadedSet& s) { return allRows(s.set).size(); })
      .def("run_rows", &runRows, py::arg("jobs"), py::arg("shard_index") = 1,
           py::arg("shard_count") = 1, py::arg("episode") = std::nullopt)
      .def("run_row_list", &runRowList, py::arg("rows"),
           "The (config, episode) rows in order in this thread (a worker's share)")
      .def_property_readonly("row_refs", &rowRefs)
      .def("csv",
           [](const LoadedSet& s, const std::vector<RowTuple>& rows) {
             return resultCsv(s.set, fromTuples(rows));
           })
      .def("write", &writeOutputs, py::arg("out"), py::arg("rows"), py::arg("command_line"),
           py::arg("wall_s"));

  m.def("metrics", &metricList, "(name, unit, decimals, definition) of every metric column");
  m.def("default_jobs", &defaultJobs);
  m.def("build_info", [] {
    const BuildInfo b = buildInfo();
    return py::make_tuple(b.tool_version, b.git_commit, b.compiler);
  });
}

}  // namespace ab::python
