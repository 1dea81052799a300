// The `bioloco` Python module (docs/python.md): thin pybind11 bindings over the library functions the `bioloco`
// command calls (tools/bioloco/*Command.cpp), with no gait logic of their own. C++ runs with the GIL released, on a
// worker thread, while the calling (main) thread checks for Ctrl-C: a KeyboardInterrupt sets the library's
// stop_requested flag, the run ends cleanly (a partial record, or the optimizer's last complete checkpoint) and the
// KeyboardInterrupt is raised once it has.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "bioloco/analysis/ValidationReport.h"
#include "bioloco/control/ControllerComposition.h"
#include "bioloco/control/ControllerFileWriter.h"
#include "bioloco/control/ReflexControllerParameterSpace.h"
#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/io/FolderLock.h"
#include "bioloco/io/InputError.h"
#include "bioloco/model/ModelDescription.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/MetabolicRatesTable.h"
#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/muscle/MusculotendonExperiments.h"
#include "bioloco/optimization/ControllerOptimizer.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/ResultSummary.h"

namespace py = pybind11;
/** Path arguments accept str and os.PathLike (pathlib.Path); the library takes them as strings. */
using Path = std::filesystem::path;

namespace bioloco::python {

namespace {

// ---- running C++ interruptibly ------------------------------------------------------------------------------

/** Runs `work` on a worker thread with the GIL released; the calling thread wakes every 50 ms, takes the GIL and
 *  runs Python's signal handlers (PyErr_CheckSignals). On Ctrl-C it sets `stop` (the library's stop_requested),
 *  waits for `work` to end cleanly and then raises the KeyboardInterrupt. Exceptions of `work` are rethrown here. */
template <class Work>
auto runInterruptible(Work work, std::atomic<bool>* stop) -> decltype(work()) {
  using Result = decltype(work());
  std::optional<Result> result;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  std::optional<py::error_already_set> interrupt;  // the KeyboardInterrupt, raised after the work has stopped
  std::thread worker;
  {
    py::gil_scoped_release release;
    worker = std::thread([&] {
      try {
        result.emplace(work());
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      cv.notify_all();
    });
  }
  for (;;) {
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mutex);
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
    }
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace();  // fetches (and clears) the pending exception
      stop->store(true);
    }
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (interrupt) throw *interrupt;
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

/** A CsvTable as {column: 1-D float64 array}, in column order. */
py::dict tableToDict(const CsvTable& t) {
  py::dict d;
  for (std::size_t c = 0; c < t.columns().size(); ++c) {
    py::array_t<double> a(static_cast<py::ssize_t>(t.rows()));
    auto v = a.mutable_unchecked<1>();
    for (std::size_t r = 0; r < t.rows(); ++r) v(static_cast<py::ssize_t>(r)) = t.at(r, c);
    d[py::str(t.columns()[c])] = a;
  }
  return d;
}

/** {column: sequence of numbers} (equal lengths) as a CsvTable. */
CsvTable dictToTable(const py::dict& d) {
  std::vector<std::string> columns;
  std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>> values;
  for (const auto& [k, v] : d) {
    columns.push_back(py::cast<std::string>(k));
    values.push_back(py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v));
    if (!values.back() || values.back().ndim() != 1)
      throw py::value_error("column '" + columns.back() + "': expected a 1-D sequence of numbers");
    if (values.back().size() != values.front().size())
      throw py::value_error("column '" + columns.back() + "' has " + std::to_string(values.back().size()) +
                            " values, column '" + columns.front() + "' " + std::to_string(values.front().size()));
  }
  CsvTable t(columns);
  const py::ssize_t n = values.empty() ? 0 : values.front().size();
  for (py::ssize_t r = 0; r < n; ++r) {
    std::vector<double> row;
    for (const auto& a : values) row.push_back(a.at(r));
    t.addRow(row);
  }
  return t;
}

/** Runs `f`, turning the library's InputError into a KeyError (lookups by name). */
template <class F>
auto asKeyError(F f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw py::key_error(e.what());
  }
}

// ---- Model ----------------------------------------------------------------------------------------------------

struct Model {
  ModelDescription description;
};

/** {name: item} for a list of named model entries (bodies, coordinates), each a view kept alive by `owner`: setting
 *  a field changes the model. */
template <class T>
py::dict namedViews(py::object owner, std::vector<T>& items) {
  py::dict d;
  for (T& item : items) d[py::str(item.name)] = py::cast(&item, py::return_value_policy::reference_internal, owner);
  return d;
}

/** One MTU of a Model, by name: reads and writes go through mtuParameters / setMtuParameters. */
struct Muscle {
  std::shared_ptr<Model> model;
  std::string name;
};

struct MuscleMap {
  std::shared_ptr<Model> model;
};

template <class Class>
void muscleField(Class& c, const char* name, const char* alias, double MusculotendonParameters::*field,
                 const char* doc) {
  auto get = [field](const Muscle& m) { return mtuParameters(m.model->description, m.name).*field; };
  auto set = [field](Muscle& m, double v) {
    MusculotendonParameters p = mtuParameters(m.model->description, m.name);
    p.*field = v;
    setMtuParameters(&m.model->description, p);
  };
  c.def_property(name, get, set, doc);
  if (alias) c.def_property(alias, get, set, (std::string("Same as ") + name + ".").c_str());
}

// ---- Controller -----------------------------------------------------------------------------------------------

struct Controller {
  std::string file;
  ControllerDescription description;      ///< as loaded (a composition's)
  std::optional<ControllerSetup> setup;   ///< a reflex controller file's numbers (edited by name)

  ControllerSetup& reflex() {
    if (!setup)
      throw py::key_error(file + ": a composition file (docs/controller_format.md); its numbers are in its "
                          "component files, load those to change them");
    return *setup;
  }
  /** What a simulation is built from: the edited numbers of a reflex controller, or the composition. */
  ControllerDescription current() const {
    if (!setup) return description;
    ControllerDescription d = reflexControllerDescription(setup->parameters, setup->initial_state);
    d.file = file;
    return d;
  }
};

std::vector<ProvenanceEntry> provenanceOf(const py::dict& d) {
  std::vector<ProvenanceEntry> out;
  for (const auto& [k, v] : d) {
    ProvenanceEntry e;
    e.key = py::str(k);
    if (py::isinstance<py::dict>(v)) e.children = provenanceOf(py::reinterpret_borrow<py::dict>(v));
    else e.value = py::str(v);
    out.push_back(e);
  }
  return out;
}

// ---- Result ---------------------------------------------------------------------------------------------------

struct Result {
  ResultSummary summary;
  std::optional<CsvTable> timeseries;
  ModelDescription model;
  std::string dir;  ///< where it was saved ("" until then)
  py::object timeseries_dict;  ///< cache

  /** What `bioloco simulate --out DIR` does around its run: one writer per folder, stale temporaries removed, a
   *  stale summary removed, then the time series and, last, the summary. */
  void save(const std::string& out) {
    const FolderLock lock(out, "bioloco Python module (Result.save)");
    for (const std::string& f : removeStaleTemporaryFiles(out))
      std::fprintf(stderr, "[simulate] removed a stale temporary file %s\n", f.c_str());
    prepareResultFolder(out);
    writeResultFolder(out, timeseries ? &*timeseries : nullptr, summary);
    dir = out;
  }
  GaitResult gaitResult() const {
    if (!timeseries)
      throw InputError("the result has no time series (simulated with record_every=0): nothing to validate");
    GaitResult g;
    g.dir = dir;
    g.model_path = model.file;
    g.controller_path = summary.controller;
    g.summary = summary;
    g.table = *timeseries;
    g.model = model;
    return g;
  }
};

py::dict summaryDict(const ResultSummary& s) {
  py::dict d;
  for (const SummaryValue& v : summaryYamlValues(s)) {
    switch (v.kind) {
      case SummaryValue::Kind::kText:
      case SummaryValue::Kind::kWord: d[py::str(v.key)] = v.text; break;
      case SummaryValue::Kind::kFlag: d[py::str(v.key)] = v.number != 0; break;
      case SummaryValue::Kind::kNumber: d[py::str(v.key)] = v.number; break;
      case SummaryValue::Kind::kCount: d[py::str(v.key)] = static_cast<long long>(v.number); break;
    }
  }
  return d;
}

// ---- Validation -----------------------------------------------------------------------------------------------

struct Validation {
  std::vector<ResultValidation> results;
  std::vector<SkippedResult> skipped;
  ValidationOptions options;
  std::vector<std::string> report_files, warnings;
};

py::list scoreRows(const Validation& v) {
  py::list rows;
  for (const auto& row : validationTableRows(v.results, v.options)) {
    py::dict d;
    for (const ValidationTableCell& c : row) {
      if (c.is_count) d[py::str(c.column)] = static_cast<long long>(c.number);
      else if (c.is_number) d[py::str(c.column)] = c.number;
      else d[py::str(c.column)] = c.text;
    }
    rows.append(d);
  }
  return rows;
}

}  // namespace
}  // namespace bioloco::python

PYBIND11_MODULE(bioloco, m) {
  using namespace bioloco;
  using namespace bioloco::python;
  m.doc() = "bioloco: Geyer & Herr muscle-reflex walkers on Simbody (docs/python.md). Thin bindings of the library "
            "functions the `bioloco` command calls.";
  // InputError (file:line:column: key 'KEY': message) → bioloco.InputError, a ValueError.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  // ---- Model ----
  py::class_<BodyDescription>(m, "Body", "A rigid body of a model file (docs/model_format.md); SI units.")
      .def_readonly("name", &BodyDescription::name)
      .def_readonly("parent", &BodyDescription::parent, "\"ground\" or an earlier body")
      .def_property_readonly("mobilizer", [](const BodyDescription& b) { return mobilizerTypeName(b.mobilizer); },
                             "pin, slider, universal, gimbal, ball, free, planar or weld")
      .def_readwrite("mass_kg", &BodyDescription::mass_kg, "mass (kg)")
      .def_readwrite("com_m", &BodyDescription::com_m, "centre of mass in the body frame (m)")
      .def_readwrite("inertia_moments_kgm2", &BodyDescription::inertia_moments_kgm2,
                     "Ixx, Iyy, Izz about the COM, body axes (kg m^2)")
      .def_readwrite("inertia_products_kgm2", &BodyDescription::inertia_products_kgm2,
                     "Ixy, Ixz, Iyz about the COM (kg m^2)")
      .def("__repr__", [](const BodyDescription& b) {
        return "<bioloco.Body " + b.name + ": " + std::to_string(b.mass_kg) + " kg on " + b.parent + ">";
      });

  py::class_<CoordinateDescription>(m, "Coordinate",
                                    "A named scalar coordinate: value = offset + sign*q (GH2010 inner angle in rad, "
                                    "or m)")
      .def_readonly("name", &CoordinateDescription::name)
      .def_readonly("body", &CoordinateDescription::body)
      .def_readonly("q_index", &CoordinateDescription::q_index)
      .def_readonly("rotational", &CoordinateDescription::rotational)
      .def_readwrite("offset", &CoordinateDescription::offset, "rad (rotational) or m")
      .def_readwrite("sign", &CoordinateDescription::sign, "+1 or -1")
      .def_readonly("clinical_name", &CoordinateDescription::clinical_name)
      .def("__repr__", [](const CoordinateDescription& c) { return "<bioloco.Coordinate " + c.name + ">"; });

  py::class_<Muscle> muscle(m, "Muscle",
                            "One MTU of a Model (muscle-set type + leg suffix, e.g. SOL_r). Setting a field changes "
                            "this MTU only; values the muscle-set loader would refuse raise bioloco.InputError.");
  muscle.def_property_readonly("name", [](const Muscle& x) { return x.name; });
  muscleField(muscle, "max_isometric_force_N", "max_isometric_force", &MusculotendonParameters::max_isometric_force_N,
              "maximum isometric force F0 (N)");
  muscleField(muscle, "optimal_fiber_length_m", "optimal_fiber_length",
              &MusculotendonParameters::optimal_fiber_length_m, "optimal fiber length l_opt (m)");
  muscleField(muscle, "tendon_slack_length_m", "tendon_slack_length", &MusculotendonParameters::tendon_slack_length_m,
              "tendon slack length l_slack (m)");
  muscleField(muscle, "max_contraction_velocity_lopt_per_s", "max_contraction_velocity",
              &MusculotendonParameters::max_contraction_velocity_lopt_per_s,
              "maximum contraction velocity v_max (optimal fiber lengths per s)");
  muscleField(muscle, "activation_time_constant_s", "activation_time_constant",
              &MusculotendonParameters::activation_time_constant_s, "activation time constant tau (s)");
  muscleField(muscle, "min_excitation", nullptr, &MusculotendonParameters::min_excitation,
              "lower bound of excitation and activation (1)");
  muscleField(muscle, "slow_twitch_fraction", nullptr, &MusculotendonParameters::slow_twitch_fraction,
              "fraction of slow-twitch fibers (1; metabolics)");
  muscleField(muscle, "mass_kg", "mass", &MusculotendonParameters::mass_kg,
              "muscle mass (kg); 0: derived from F0 and l_opt");
  muscle.def_property_readonly(
      "joints",
      [](const Muscle& x) {
        std::vector<std::string> j;
        for (const auto& a : mtuParameters(x.model->description, x.name).joints) j.push_back(a.joint);
        return j;
      },
      "the muscle-set joints it spans (hip, knee, ankle)");
  muscle.def("__repr__", [](const Muscle& x) {
    return "<bioloco.Muscle " + x.name + ": F0 " +
           std::to_string(mtuParameters(x.model->description, x.name).max_isometric_force_N) + " N>";
  });

  py::class_<MuscleMap>(m, "MuscleMap", "The MTUs of a Model by name (a read-only mapping of Muscle views).")
      .def("__getitem__",
           [](const MuscleMap& mm, const std::string& name) {
             asKeyError([&] { return mtuParameters(mm.model->description, name); });
             return Muscle{mm.model, name};
           })
      .def("__contains__",
           [](const MuscleMap& mm, const std::string& name) {
             const auto n = mtuNames(mm.model->description);
             return std::find(n.begin(), n.end(), name) != n.end();
           })
      .def("__len__", [](const MuscleMap& mm) { return mtuNames(mm.model->description).size(); })
      .def("__iter__", [](const MuscleMap& mm) { return py::iter(py::cast(mtuNames(mm.model->description))); })
      .def("keys", [](const MuscleMap& mm) { return mtuNames(mm.model->description); });

  py::class_<Model, std::shared_ptr<Model>>(m, "Model",
                                            "A model file (docs/model_format.md) as data: bodies, coordinates and MTUs "
                                            "readable and settable; simulate() builds it.")
      .def(py::init([](const Path& path) { return std::make_shared<Model>(Model{loadModelDescription(path.string())}); }),
           py::arg("path"), "Loads and checks a model file (bioloco.InputError naming file:line:column: key).")
      .def_property_readonly("name", [](const Model& x) { return x.description.name; })
      .def_property_readonly("file", [](const Model& x) { return x.description.file; })
      .def_property_readonly("total_mass_kg", [](const Model& x) { return x.description.totalMass(); })
      .def_property_readonly("muscle_set_file", [](const Model& x) { return x.description.muscle_set_path; })
      .def_property_readonly(
          "bodies",
          [](py::object self) { return namedViews(self, self.cast<Model&>().description.bodies); },
          "{name: Body} (views into the model: setting a field changes it)")
      .def_property_readonly(
          "coordinates",
          [](py::object self) { return namedViews(self, self.cast<Model&>().description.coordinates); },
          "{name: Coordinate} (views into the model)")
      .def_property_readonly("muscles", [](std::shared_ptr<Model> self) { return MuscleMap{self}; },
                             "{MTU name: Muscle}, e.g. m.muscles['SOL_r'].max_isometric_force_N")
      .def_property(
          "default_pose", [](const Model& x) { return x.description.default_pose; },
          [](Model& x, const std::map<std::string, double>& pose) {
            for (const auto& [name, v] : pose)
              if (!x.description.findCoordinate(name))
                throw py::key_error("default_pose: unknown coordinate '" + name + "'");
            x.description.default_pose = pose;
          },
          "{coordinate: value} (inner angle in rad, or m)")
      .def("__repr__", [](const Model& x) {
        return "<bioloco.Model " + x.description.name + " (" + x.description.file + ")>";
      });

  // ---- Controller ----
  py::class_<Controller>(m, "Controller",
                         "A controller file (docs/controller_format.md). A reflex controller's numbers are addressed "
                         "by name, c['G_SOL'] (the paper's symbol or the file's dotted key, file units: degrees for "
                         "_deg names).")
      .def_static(
          "load",
          [](const Path& path) {
            Controller c;
            c.file = path.string();
            c.description = loadControllerDescription(c.file, &c.setup);
            return c;
          },
          py::arg("path"), "Loads a reflex controller or a composition file (bioloco.InputError on bad input).")
      .def_property_readonly("file", [](const Controller& c) { return c.file; })
      .def_property_readonly("name",
                             [](const Controller& c) { return c.setup ? c.setup->parameters.name : c.description.name; })
      .def_property_readonly("is_reflex", [](const Controller& c) { return c.setup.has_value(); },
                             "True for a reflex controller file (numbers by name), False for a composition")
      .def("__getitem__",
           [](Controller& c, const std::string& name) {
             ControllerSetup& s = c.reflex();
             return asKeyError([&] {
               return ReflexControllerParameterSpace::get(s, ReflexControllerParameterSpace::resolveName(s, name));
             });
           })
      .def("__setitem__",
           [](Controller& c, const std::string& name, double value) {
             ControllerSetup& s = c.reflex();
             const std::string full = asKeyError([&] { return ReflexControllerParameterSpace::resolveName(s, name); });
             ReflexControllerParameterSpace::setInRange(s, full, value);
           })
      .def("__contains__",
           [](Controller& c, const std::string& name) {
             if (!c.setup) return false;
             try {
               ReflexControllerParameterSpace::resolveName(*c.setup, name);
               return true;
             } catch (const InputError&) {
               return false;
             }
           })
      .def("keys",
           [](Controller& c) {
             std::vector<std::string> names;
             for (const auto& p : ReflexControllerParameterSpace::parameters(c.reflex())) names.push_back(p.name);
             return names;
           },
           "the full dotted names, in file order")
      .def("full_name",
           [](Controller& c, const std::string& name) {
             return asKeyError([&] { return ReflexControllerParameterSpace::resolveName(c.reflex(), name); });
           },
           py::arg("name"), "the dotted key a paper symbol stands for ('G_SOL' -> 'stance.G_SOL')")
      .def("range",
           [](Controller& c, const std::string& name) {
             ControllerSetup& s = c.reflex();
             const auto i = asKeyError([&] {
               return ReflexControllerParameterSpace::info(s, ReflexControllerParameterSpace::resolveName(s, name));
             });
             return std::make_pair(i.min, i.max);
           },
           py::arg("name"), "(min, max) the loader accepts, file units")
      .def(
          "save",
          [](Controller& c, const Path& path, const py::dict& provenance, const std::string& comment) {
            std::vector<ProvenanceEntry> p = {{"tool", "bioloco Python module (Controller.save)", {}},
                                              {"derived_from", c.file, {}}};
            for (const auto& e : provenanceOf(provenance)) p.push_back(e);
            writeFileAtomically(path.string(), writeControllerYaml(c.reflex(), p, comment));
          },
          py::arg("path"), py::arg("provenance") = py::dict(), py::arg("comment") = "",
          "Writes a complete controller file (ControllerFileWriter: reads back to identical values) with a "
          "provenance block: tool, derived_from, and the given {key: value or dict} entries.")
      .def("__repr__", [](const Controller& c) { return "<bioloco.Controller " + c.file + ">"; });

  // ---- simulate ----
  py::class_<Result>(m, "Result", "One simulation: summary (summary.yaml's keys), time series (timeseries.csv's "
                                  "columns), written to a folder only by save().")
      .def_property_readonly("summary", [](const Result& r) { return summaryDict(r.summary); },
                             "{key: value} of summary.yaml at full precision (units in the keys)")
      .def_property_readonly(
          "timeseries",
          [](Result& r) -> py::object {
            if (!r.timeseries) return py::dict();
            if (!r.timeseries_dict) r.timeseries_dict = tableToDict(*r.timeseries);
            return r.timeseries_dict;
          },
          "{column: numpy array} of timeseries.csv's columns (simulation/ResultColumns.h; units in the names); "
          "empty when record_every=0")
      .def_property_readonly("columns",
                             [](const Result& r) {
                               return r.timeseries ? r.timeseries->columns() : std::vector<std::string>();
                             })
      .def_property_readonly("dir", [](const Result& r) { return r.dir; }, "the folder it was saved to, or ''")
      .def("save", [](Result& r, const Path& dir) { r.save(dir.string()); }, py::arg("dir"),
           "Writes DIR/timeseries.csv and, last, DIR/summary.yaml as `bioloco simulate --out DIR` does.")
      .def("__repr__", [](const Result& r) {
        return "<bioloco.Result " + r.summary.run.status + ": " + std::to_string(r.summary.run.simulated_time_s) +
               " s, " + std::to_string(r.summary.run.mean_speed_mps) + " m/s>";
      });

  m.def(
      "simulate",
      [](const Model& model, const Controller& controller, double duration, std::optional<std::string> integrator,
         std::optional<double> accuracy, std::optional<double> fixed_step, double record_every, bool stop_on_fall,
         std::optional<double> max_wall_time, std::optional<Path> out) {
        SimulationOptions o;  // as `bioloco simulate` fills it
        o.duration_s = duration;
        if (integrator) setIntegratorByName(*integrator, &o);
        else applyIntegratorHint(model.description, &o);  // none named: the model file's recommendation
        if (accuracy) o.accuracy = *accuracy;
        if (fixed_step) o.fixed_step_s = *fixed_step;
        o.record_interval_s = record_every;
        o.stop_on_fall = stop_on_fall;
        o.max_wall_time_s = max_wall_time.value_or(0.0);
        checkSimulationArguments(o, {"duration", "accuracy", "fixed_step", "record_every", "max_wall_time"});
        std::atomic<bool> stop{false};
        o.stop_requested = &stop;
        const ModelDescription desc = model.description;
        const ControllerDescription controllers = controller.current();
        const std::string controllerFile = controller.file;
        return runInterruptible(
            [&] {
              const GaitSimulation sim(desc, controllers);
              SimulationOptions used = o;  // the step actually taken, capped by a neural delay (in the summary)
              used.fixed_step_s = fixedStepUsed(o, sim.controllers().maxStepSize());
              Result r;
              r.model = desc;
              CsvTable ts(sim.timeSeriesColumns());
              const SimulationSummary s = sim.run(used, used.record_interval_s > 0 ? &ts : nullptr);
              if (used.record_interval_s > 0) r.timeseries = std::move(ts);
              r.summary = makeResultSummary(s, desc.file, controllerFile, used);
              if (out) r.save(out->string());  // also an interrupted run's partial record
              return r;
            },
            &stop);
      },
      py::arg("model"), py::arg("controller"), py::kw_only(), py::arg("duration") = 10.0,
      py::arg("integrator") = py::none(), py::arg("accuracy") = py::none(), py::arg("fixed_step") = py::none(),
      py::arg("record_every") = 0.01, py::arg("stop_on_fall") = true, py::arg("max_wall_time") = py::none(),
      py::arg("out") = py::none(),
      "Simulates `model` driven by `controller` from the controller's initial state, as `bioloco simulate`. "
      "duration (s), integrator (fixed_see | see2 | rkm | rk3 | cpodes | fixed_rk2; default the model file's "
      "simulation: block, else fixed_see), accuracy (relative), fixed_step (s), record_every (s; 0: summary "
      "only), stop_on_fall, max_wall_time (s of wall time; a longer run ends with status over_budget), out (a folder to "
      "write, as --out). Returns a Result. Ctrl-C stops the run at its next "
      "record interval (the partial record is written to out) and raises KeyboardInterrupt.");

  // ---- optimize ----
  m.def(
      "optimize",
      [](const Path& scenario_path, const Path& out, int threads, bool resume,
         std::optional<int> max_generations, std::optional<py::function> callback) {
        ControllerOptimizerOptions o;  // as `bioloco optimize` fills it
        o.out_dir = out.string();
        o.threads = threads;
        o.resume = resume;
        o.max_generations = max_generations.value_or(-1);
        if (o.threads < 0) throw InputError("threads must be >= 0");
        if (max_generations && *max_generations < 0) throw InputError("max_generations must be >= 0");
        OptimizationScenario scenario = loadOptimizationScenario(scenario_path.string());
        std::exception_ptr callbackError;
        if (callback)
          o.on_generation = [&](const GenerationRecord& g) {
            py::gil_scoped_acquire gil;
            try {
              const py::object keepGoing = (*callback)(g.generation, g.best_cost, g.generation_median, g.sigma);
              return keepGoing.is_none() || keepGoing.cast<bool>();
            } catch (...) {
              callbackError = std::current_exception();
              return false;
            }
          };
        std::atomic<bool> stop{false};
        o.stop_requested = &stop;
        const OptimizationResult r = runInterruptible([&] { return ControllerOptimizer(scenario, o).run(); }, &stop);
        if (callbackError) std::rethrow_exception(callbackError);
        py::dict d;
        d["generations"] = r.generations;
        d["evaluations"] = r.evaluations;
        d["best_cost"] = r.best_cost;
        d["best_generation"] = r.best_generation;
        d["stop_reason"] = r.stop_reason;
        d["wall_time_s"] = r.wall_time_s;
        py::dict best;
        for (std::size_t i = 0; i < scenario.free.size() && static_cast<Eigen::Index>(i) < r.best_parameters.size(); ++i)
          best[py::str(scenario.free[i].name)] = r.best_parameters(static_cast<Eigen::Index>(i));
        d["best_parameters"] = best;
        d["best_mean_speed_mps"] = r.best_terms.mean_speed_mps;
        py::list history;
        for (const GenerationRecord& g : r.history) {
          py::dict h;
          h["generation"] = g.generation;
          h["evaluations"] = g.evaluations;
          h["best_cost"] = g.best_cost;
          h["generation_best"] = g.generation_best;
          h["generation_median"] = g.generation_median;
          h["sigma"] = g.sigma;
          h["failures"] = g.failures;
          h["wall_time_s"] = g.wall_time_s;
          history.append(h);
        }
        d["history"] = history;
        d["best_controller"] = (out / "best_controller.yaml").string();
        return d;
      },
      py::arg("scenario"), py::kw_only(), py::arg("out"), py::arg("threads") = 1, py::arg("resume") = false,
      py::arg("max_generations") = py::none(), py::arg("callback") = py::none(),
      "CMA-ES over the scenario's free controller parameters, as `bioloco optimize SCENARIO --out OUT` "
      "(checkpoint.txt, best_controller.yaml, generations.csv in out). threads (0: all cores), resume (continue "
      "out/checkpoint.txt exactly), max_generations (total; overrides the scenario's), callback(generation, "
      "best_cost, median_cost, sigma) after each generation: returning False stops (stop_reason 'callback'). "
      "Returns a dict. Ctrl-C stops cleanly (the last complete checkpoint stays) and raises KeyboardInterrupt.");

  // ---- validate ----
  py::class_<Validation>(m, "Validation", "Standard scores against human gait data (bioloco validate).")
      .def_property_readonly("scores", &scoreRows,
                             "one dict per result with table.csv's columns (scores dimensionless, speeds m/s)")
      .def_property_readonly(
          "curves",
          [](const Validation& v) {
            py::dict d;
            for (const auto& r : v.results) d[py::str(r.name)] = tableToDict(validationCyclesTable(r));
            return d;
          },
          "{result: {column: array}}: the 101-point mean/SD cycle curves of <result>_cycles.csv (deg, N m/kg, a)")
      .def_property_readonly(
          "reference",
          [](const Validation& v) {
            py::dict d;
            for (const auto& r : v.results) d[py::str(r.name)] = r.reference.name;
            return d;
          },
          "{result: the human reference it was scored against}")
      .def_property_readonly("skipped",
                             [](const Validation& v) {
                               std::vector<std::pair<std::string, std::string>> s;
                               for (const auto& k : v.skipped) s.emplace_back(k.dir, k.reason);
                               return s;
                             },
                             "[(result folder, why it was not scored)]")
      .def_readonly("report_files", &Validation::report_files)
      .def_readonly("warnings", &Validation::warnings);

  m.def(
      "validate",
      [](const py::object& results, const std::string& reference, const std::string& reference_dir, double transient,
         const std::string& strikes, double sd_floor_angle, double sd_floor_moment, bool align, bool muscle_moments,
         std::optional<double> mass, std::optional<Path> report, bool plots) {
        Validation v;
        ValidationOptions& o = v.options;  // as `bioloco validate` fills it
        o.reference = reference;
        o.reference_dir = reference_dir;
        o.cycles.transient_s = transient;
        o.cycles.source = parseStrikeSource(strikes);
        o.score.angle_sd_floor_deg = sd_floor_angle;
        o.score.moment_sd_floor_Nm_per_kg = sd_floor_moment;
        o.score.align = align;
        o.net_moments = !muscle_moments;
        o.mass_kg = mass.value_or(0.0);
        checkValidationOptions(o, {"strikes", "sd_floor_angle/sd_floor_moment", "transient", "mass"});
        o.plots = plots;
        py::list items = py::isinstance<py::str>(results) || py::isinstance<Result>(results) ||
                                 py::hasattr(results, "__fspath__")
                             ? py::list(py::make_tuple(results))
                             : py::list(results);
        std::vector<std::string> dirs;
        std::vector<std::pair<GaitResult, std::string>> inMemory;
        for (std::size_t i = 0; i < items.size(); ++i) {
          if (py::isinstance<Result>(items[i])) {
            const Result& r = items[i].cast<const Result&>();
            inMemory.emplace_back(r.gaitResult(), "result" + std::to_string(i + 1));
          } else {
            dirs.push_back(py::str(py::module_::import("os").attr("fspath")(items[i])));
          }
        }
        if (!dirs.empty() && !inMemory.empty())
          throw py::type_error("validate: pass result folders or Result objects, not both");
        {
          py::gil_scoped_release release;
          if (!dirs.empty()) {
            ValidationBatch b = validateResults(dirs, o);
            v.results = std::move(b.results);
            v.skipped = std::move(b.skipped);
          }
          for (const auto& [g, name] : inMemory) v.results.push_back(validateGaitResult(g, name, o));
          if (report) {
            const ReportOutput ro = writeValidationReport(v.results, o, report->string(), v.skipped);
            v.report_files = ro.files;
            v.warnings = ro.warnings;
          }
        }
        return v;
      },
      py::arg("results"), py::kw_only(), py::arg("reference") = "auto", py::arg("reference_dir") = "",
      py::arg("transient") = 5.0, py::arg("strikes") = "grf", py::arg("sd_floor_angle") = 1.0,
      py::arg("sd_floor_moment") = 0.05, py::arg("align") = false, py::arg("muscle_moments") = false,
      py::arg("mass") = py::none(), py::arg("report") = py::none(), py::arg("plots") = false,
      "Scores result folders (paths) or Results against human gait data, as `bioloco validate`: reference "
      "(walk-1.25 | run-4.0 | FILE.csv | auto), reference_dir ('' = $BIOLOCO_VALIDATION_DATA or validation/data), "
      "transient (s), strikes (grf | phase), sd_floor_angle (deg), sd_floor_moment (N m/kg), align, "
      "muscle_moments, mass (kg; default the model's), report (a folder: table.md, table.csv, report.html, "
      "cycles; plots with plots=True and a display). Returns a Validation.");

  // ---- muscles ----
  m.def(
      "mtu_experiment",
      [](const py::object& muscle_set, std::optional<std::vector<std::string>> muscles, std::optional<Path> out) {
        MuscleSet set;
        std::string name;
        if (py::isinstance<Model>(muscle_set)) {
          set = muscle_set.cast<const Model&>().description.muscle_set;
          name = muscle_set.cast<const Model&>().description.muscle_set_path;
        } else {
          name = py::str(py::module_::import("os").attr("fspath")(muscle_set));
          set = loadMuscleSet(name);
        }
        ExperimentBatteryOptions o;
        if (muscles) o.muscles = *muscles;
        ExperimentBattery b;
        {
          py::gil_scoped_release release;
          b = runExperimentBattery(set, name, o);
          if (out) writeExperimentBattery(b, out->string());
        }
        py::dict d;
        d["activation_step"] = tableToDict(b.activation_step);
        d["twitch"] = tableToDict(b.twitch);
        d["force_length"] = tableToDict(b.force_length);
        d["force_velocity"] = tableToDict(b.force_velocity);
        d["summary_yaml"] = b.summary_yaml;
        d["wall_time_s"] = b.wall_time_s;
        return d;
      },
      py::arg("muscle_set"), py::kw_only(), py::arg("muscles") = py::none(), py::arg("out") = py::none(),
      "The `bioloco mtu-experiment` battery (activation step, twitch, force-length, quick release) on every MTU "
      "type of a muscle-set file or of a Model's muscle set (muscles: type names to run). Returns {experiment: "
      "{column: array}} (column muscle = index in the run) and summary_yaml; out: also write the CSV files.");

  m.def(
      "metabolic_rates",
      [](const py::object& states, const std::string& model) {
        MetabolicEnergyModelOptions options;
        if (!metabolicPresetFromName(model, &options))
          throw InputError("model: unknown model '" + model + "' (paper, opensim_bhargava2004, umberger2010)");
        const MetabolicEnergyModel met(options);
        const bool inMemory = py::isinstance<py::dict>(states);
        const std::string source =
            inMemory ? "states" : std::string(py::str(py::module_::import("os").attr("fspath")(states)));
        std::optional<CsvTable> in, rates;
        if (inMemory) in.emplace(dictToTable(states.cast<py::dict>()));
        {
          py::gil_scoped_release release;
          if (!in) in.emplace(CsvTable::read(source));
          rates.emplace(metabolicRatesTable(met, *in, source));
        }
        return tableToDict(*rates);
      },
      py::arg("states"), py::kw_only(), py::arg("model") = "paper",
      "Metabolic rates of given muscle states, as `bioloco metabolics`: states is {column: array} or a CSV path "
      "(columns excitation, activation, normalized_fiber_length, fiber_velocity_mps, active_fiber_force_N, "
      "passive_fiber_force_N, mtu_force_N, force_length, optimal_fiber_length_m, "
      "max_contraction_velocity_lopt_per_s, mass_kg, slow_twitch_fraction; SI units); model paper | "
      "opensim_bhargava2004 | umberger2010. Returns {column: array} with activation_heat_W, maintenance_heat_W, "
      "shortening_heat_W, work_rate_W, total_W (W per muscle) appended.");

  m.attr("integrators") = integratorKindNames();
}
