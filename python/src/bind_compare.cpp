// `compare` from Python: the CLI's comparison of two result CSVs (with their manifests), as the
// report text in any of the CLI's formats (the package parses the JSON one into verdicts).
#include "analysis/compare/compare_report.hpp"
#include "analysis/compare/run_compare.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace ab::python {

void bindCompare(py::module_& m) {
  m.def(
      "compare_report",
      [](const std::string& base, const std::string& candidate, const std::string& format,
         double alpha, double band_pct, bool force) {
        CompareSettings settings;
        settings.alpha = alpha;
        settings.band_pct = band_pct;
        const ReportFormat f = parseReportFormat(format);
        requireValidSettings(settings);
        const RunTable a = loadRun(base);
        const RunTable b = loadRun(candidate);
        requireComparable(a, b, force);
        return compareReport(compareRuns(a, b, settings), f);
      },
      py::arg("base"), py::arg("candidate"), py::arg("format") = "text", py::arg("alpha") = 0.05,
      py::arg("band_pct") = 5.0, py::arg("force") = false,
      "aislebench compare BASE.csv CANDIDATE.csv --format FORMAT as text");
}

}  // namespace ab::python
