// The yieldscale Python module (pybind11): the engine, campaigns and analysis from a notebook.
// Thin: every argument goes through the same key table and checks as the CLI (io/key_table.hpp),
// results come back as JSON text that python/yieldscale/__init__.py turns into dicts and pandas
// DataFrames. Bad input raises ValueError with the CLI's message.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <variant>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/campaign/analysis_input.hpp"
#include "yieldscale/campaign/analysis_options.hpp"
#include "yieldscale/campaign/run_campaign.hpp"
#include "yieldscale/campaign/status_export.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"
#include "yieldscale/snapshot/trial_files.hpp"

namespace py = pybind11;

namespace {

// A Python value as a key-table Value (bool is refused: no key is boolean).
ys::io::Value to_value(const std::string& key, const py::handle& v) {
  if (py::isinstance<py::bool_>(v))
    throw ys::io::ConfigError("keyword argument '" + key + "' = " + py::str(v).cast<std::string>() +
                              " is not allowed (no key takes True/False)");
  if (py::isinstance<py::int_>(v)) return v.cast<long long>();
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw ys::io::ConfigError("keyword argument '" + key + "' has type " +
                            py::str(py::type::of(v)).cast<std::string>() +
                            " (allowed: int, float or str)");
}

ys::Params params_from(const py::dict& kw) {
  ys::Params p;
  for (const auto& [k, v] : kw) {
    const std::string key = py::str(k).cast<std::string>();
    ys::io::set_param(p, key, to_value(key, v), "run_trial");
  }
  ys::io::validate(p, "run_trial");
  return p;
}

template <class F>
auto checked(F&& f) {
  try {
    return f();
  } catch (const ys::io::ConfigError& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace

PYBIND11_MODULE(_yieldscale, m) {
  m.doc() = "yieldscale engine bindings (use the yieldscale package, not this module)";
  m.def("version", [] { return ys::protocol::version_string(); });
  m.def("keys", [] {
    py::list out;
    const ys::Params def;
    for (const auto& k : ys::io::param_keys()) {
      py::dict d;
      d["name"] = k.name;
      d["type"] = k.type;
      d["allowed"] = k.allowed;
      d["doc"] = k.doc;
      d["physics"] = k.physics;
      std::visit([&](const auto& x) { d["default"] = x; }, k.get(def));
      out.append(d);
    }
    return out;
  });
  m.def(
      "run_trial",
      [](const py::dict& kw, const std::string& snapshot_dir, long snapshot_every,
         const std::string& thermo, long thermo_every) {
        return checked([&] {
          const ys::Params p = params_from(kw);
          ys::protocol::TrialOptions opt;
          opt.snapshot_dir = snapshot_dir;
          if (!snapshot_dir.empty()) opt.snapshot_writer = &ys::snapshot::snapshot_files();
          opt.snapshot_every = snapshot_every;
          opt.thermo_path = thermo;
          opt.thermo_every = thermo_every;
          ys::protocol::TrialResult r;
          {
            py::gil_scoped_release release;
            r = ys::protocol::run_trial(p, opt);
          }
          return ys::protocol::to_json(r).dump();
        });
      },
      py::arg("params"), py::arg("snapshot_dir") = "", py::arg("snapshot_every") = 0,
      py::arg("thermo") = "", py::arg("thermo_every") = 100);
  m.def(
      "run_campaign",
      [](const std::string& path, int jobs) {
        return checked([&] {
          ys::campaign::RunOptions o;
          o.jobs = jobs;
          o.progress = false;
          py::gil_scoped_release release;
          const auto s = ys::campaign::run_campaign(path, o);
          return s.ran;
        });
      },
      py::arg("path"), py::arg("jobs") = 0);
  m.def("export_csv", [](const std::string& db) {
    return checked([&] {
      std::ostringstream os;
      ys::campaign::export_trials(db, "csv", os);
      return os.str();
    });
  });
  m.def(
      "packings",
      [](const std::string& db, int L) {
        return checked([&] {
          // The stored MS packings (campaign/store.hpp), read-only: a damaged one is skipped
          // with the store's note on stderr.
          const auto store = ys::campaign::Store::open(db, true);
          py::list out;
          for (const auto& [size, trial] : store->stored_packings()) {
            if (L > 0 && size != L) continue;
            const auto k = store->load_packing(size, trial);
            if (!k) continue;
            py::dict d;
            d["L"] = k->L;
            d["trial"] = trial;
            d["dim"] = k->dim;
            d["pos"] = k->pos;
            d["diameter"] = k->diameter;
            d["plate_x"] = k->plate_x;
            d["plate_y"] = k->plate_y;
            d["plate_z"] = k->plate_z;
            out.append(d);
          }
          return out;
        });
      },
      py::arg("db"), py::arg("L") = 0);
  m.def(
      "analyze",
      [](const std::vector<std::string>& inputs, const std::string& out_dir,
         const std::vector<std::pair<std::string, std::string>>& options) {
        return checked([&] {
          // The options as `yieldscale analyze` parses them (campaign/analysis_options.hpp).
          ys::analysis::AnalysisOptions o = ys::campaign::parse_analysis_options(options, "");
          // The inputs as `yieldscale analyze` takes them (campaign/analysis_input.hpp): one
          // store or several as one study, dumps (.jsonl.gz) as the stores they were dumped
          // from, or one CSV file of trials.
          std::vector<ys::analysis::TrialRecord> records;
          nlohmann::json a;
          {
            py::gil_scoped_release release;
            records = ys::campaign::read_analysis_input(inputs, out_dir, o);
            try {
              a = ys::analysis::analyze(records, o);
            } catch (const std::runtime_error& e) {
              throw ys::io::ConfigError(std::string("analyze: ") + e.what());
            }
            // Every file through io::AtomicFile, all finished before any is renamed.
            ys::campaign::write_analysis_files(a, out_dir);
          }
          return a.dump();
        });
      },
      py::arg("inputs"), py::arg("out_dir"), py::arg("options"));
}
