#include "harness/sweep/sweep_file.hpp"

#include "config/yaml_fields.hpp"
#include "harness/sweep/axis_formula.hpp"

#include <algorithm>
#include <limits>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

/// A value as `armsight run --set` parses it: scalars as written, lists and maps in YAML flow
/// style.
std::string YamlText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsNull()) return "null";
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);  // flow style at every depth: one line, for --set and --list
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

SetList ReadSets(const config::YamlReader& r, const YAML::Node& map, const std::string& key_path) {
  if (!map.IsMap())
    r.Fail(map, key_path, "expected a map of run keys to values (e.g. {tracker.method: paper})");
  SetList sets;
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (key.empty()) r.Fail(kv.first, key_path, "empty key");
    sets.emplace_back(key, YamlText(kv.second));
  }
  return sets;
}

std::string Slug(const std::string& label) {
  std::string s;
  for (char c : label) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '_';
    s += keep ? c : '_';
  }
  if (s.size() > 24) s.resize(24);
  return s.empty() ? "_" : s;
}

std::vector<std::string> TextList(const config::YamlReader& r, const YAML::Node& n,
                                  const std::string& key_path) {
  if (!n) return {};
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) r.Fail(n, key_path, "expected a name or a list of names");
  std::vector<std::string> out;
  for (const auto& e : n) {
    if (!e.IsScalar()) r.Fail(e, key_path, "expected a name");
    out.push_back(e.Scalar());
  }
  return out;
}

/// `sets:` of an axis: run key -> a formula in x, or a list of formulas (a YAML list, or text
/// in list form "[x, x/pi, 0]"); the values they give at x, as --set text.
SetList FormulaSets(const config::YamlReader& r, const YAML::Node& sets, const std::string& path,
                    double x) {
  SetList out;
  for (const auto& kv : sets) {
    const std::string key = kv.first.as<std::string>();
    const std::string kpath = path + "." + key;
    YAML::Node t = kv.second;
    if (t.IsScalar() && !t.Scalar().empty() && t.Scalar().front() == '[') {
      try {
        t = YAML::Load(t.Scalar());
      } catch (const YAML::Exception& e) {
        r.Fail(kv.second, kpath,
               std::string("expected a formula or a list of formulas: ") + e.what());
      }
    }
    const auto eval = [&](const YAML::Node& f) {
      if (!f.IsScalar()) r.Fail(kv.second, kpath, "expected a formula (text such as x/pi)");
      try {
        return FormulaNumber(EvalFormula(f.Scalar(), x));
      } catch (const std::invalid_argument& e) { r.Fail(kv.second, kpath, e.what()); }
    };
    std::string text;
    if (t.IsSequence()) {
      text = "[";
      for (size_t i = 0; i < t.size(); ++i) text += (i ? ", " : "") + eval(t[i]);
      text += "]";
    } else {
      text = eval(t);
    }
    out.emplace_back(key, text);
  }
  return out;
}

/// The numbers of a `range:` map.
std::vector<double> ReadRange(const config::YamlReader& r, const YAML::Node& range,
                              const std::string& path) {
  if (!range.IsMap())
    r.Fail(range, path,
           "expected {from, to, steps} or {from, to, step}, optional spacing: linear or log");
  r.CheckKeys(range, path, {"from", "to", "steps", "step", "spacing"});
  const double from = r.Number(range, "from", path);
  const double to = r.Number(range, "to", path);
  if (range["steps"] && range["step"])
    r.Fail(range, path, "give either 'steps' or 'step', not both");
  if (!range["steps"] && !range["step"]) r.Fail(range, path, "missing key 'steps' (or 'step')");
  const int steps = range["steps"] ? r.IntegerAt(range["steps"], path + ".steps",
                                                 config::Range::Closed(1, 100000))
                                   : 0;
  const double step =
      range["step"] ? r.NumberAt(range["step"], path + ".step", config::Range::Above(0)) : 0.0;
  const bool log = range["spacing"] && r.ChoiceAt(range["spacing"], path + ".spacing",
                                                  {{"linear", 0}, {"log", 1}}) == 1;
  try {
    return RangeValues(from, to, steps, step, log);
  } catch (const std::invalid_argument& e) { r.Fail(range, path, e.what()); }
}

SweepAxis ReadAxis(const config::YamlReader& r, const YAML::Node& a, const std::string& path) {
  r.CheckKeys(a, path, {"name", "key", "values", "range", "sets"});
  SweepAxis axis;
  axis.name = r.Text(a, "name", path);
  const std::string key = r.Text(a, "key", path, "");
  const YAML::Node sets = a["sets"];
  if (sets && !sets.IsMap())
    r.Fail(sets, path + ".sets",
           "expected a map of run keys to formulas in x (e.g. "
           "{trajectory.segments.0.amplitude_deg: x/pi})");
  if (a["values"] && a["range"])
    r.Fail(a["range"], path, "give either 'values' or 'range', not both");
  const YAML::Node values = a["values"] ? a["values"] : a["range"];
  if (!values) r.Fail(a, path, "missing key 'values' (or 'range')");
  const std::string vpath = path + (a["values"] ? ".values" : ".range");
  // A numeric value x: `key` set to x, and each of `sets` to its formula at x.
  const auto numeric = [&](double x, const std::string& label) {
    SweepAxisValue v;
    v.label = label;
    if (!key.empty()) v.sets.emplace_back(key, label);
    if (sets) {
      const SetList derived = FormulaSets(r, sets, path + ".sets", x);
      v.sets.insert(v.sets.end(), derived.begin(), derived.end());
    }
    axis.values.push_back(v);
  };
  if (a["range"]) {
    if (key.empty() && !sets)
      r.Fail(a, path, "missing key 'key' or 'sets' (what the range's values set)");
    for (double x : ReadRange(r, values, vpath)) numeric(x, FormulaNumber(x));
  } else if (values.IsSequence()) {
    if (key.empty() && !sets)
      r.Fail(
          a, path,
          "missing key 'key' (the run key a list of values sets; or give named values as a map)");
    for (size_t i = 0; i < values.size(); ++i) {
      const YAML::Node& v = values[i];
      if (sets) {
        numeric(r.NumberAt(v, vpath + "[" + std::to_string(i) + "]"), YamlText(v));
      } else {
        axis.values.push_back({YamlText(v), {{key, YamlText(v)}}});
      }
    }
  } else if (values.IsMap()) {
    if (sets)
      r.Fail(sets, path + ".sets",
             "formulas need numeric values (a list or a range), not named values");
    // Named values: each sets several keys (a map), or `key` to a value.
    for (const auto& kv : values) {
      const std::string label = kv.first.as<std::string>();
      if (kv.second.IsMap()) {
        axis.values.push_back({label, ReadSets(r, kv.second, vpath + "." + label)});
      } else if (!key.empty()) {
        axis.values.push_back({label, {{key, YamlText(kv.second)}}});
      } else {
        r.Fail(kv.second, vpath + "." + label,
               "expected a map of run keys to values (or give the axis a 'key')");
      }
    }
  } else {
    r.Fail(values, vpath, "expected a list of values or a map of named values");
  }
  if (axis.values.empty()) r.Fail(values, vpath, "expected at least one value");
  for (size_t i = 0; i < axis.values.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (axis.values[i].label == axis.values[j].label)
        r.Fail(values, vpath, "value '" + axis.values[i].label + "' appears twice");
    }
  }
  return axis;
}

}  // namespace

// Long (over ~80 lines) on purpose: reads the sweep file's keys in order, one block each, sharing
// the error context (file, line, key).
SweepSpec LoadSweep(const std::string& path) {
  const YAML::Node root = config::YamlReader::LoadFile(path);
  const config::YamlReader r(path);
  using S = SweepSpec;
  static const std::vector<config::Field<S>> fields = {
      config::Text("name", &S::name),
      config::Text("base", &S::base_scenario).Required(),
      config::Integer("repetitions", &S::repetitions, config::Range::Closed(1, 100000)),
      config::Integer("base_seed", &S::base_seed, config::Range::Closed(0, 2147483647)),
  };
  const fs::path dir = fs::path(path).parent_path();
  SweepSpec s;
  s.file = path;
  s.name = fs::path(path).stem().string();
  if (!root.IsMap()) r.Fail(root, "", "expected a map of sweep keys");
  s.base_seed = -1;  // not given: the base scenario's
  config::ReadFields(root, r, "", fields, s, {"set", "axes", "curves", "regression"});
  const std::string base = s.base_scenario;
  s.base_scenario = fs::path(base).is_absolute() ? base : (dir / base).lexically_normal().string();
  if (!fs::is_regular_file(s.base_scenario))
    r.Fail(root["base"], "base", "scenario not found: " + s.base_scenario);
  if (s.base_seed < 0) {
    s.base_seed = 1;
    try {
      const YAML::Node scenario = config::YamlReader::LoadFile(s.base_scenario);
      if (scenario.IsMap() && scenario["seed"])
        s.base_seed =
            config::YamlReader(s.base_scenario)
                .IntegerAt(scenario["seed"], "seed", config::Range::Closed(0, 2147483647));
    } catch (const std::runtime_error&) {
      // The run reports a broken scenario; the seed then stays 1.
    }
  }
  if (root["set"]) s.set = ReadSets(r, root["set"], "set");

  if (const YAML::Node axes = root["axes"]) {
    if (!axes.IsSequence()) r.Fail(axes, "axes", "expected a list of axes");
    for (size_t i = 0; i < axes.size(); ++i) {
      SweepAxis axis = ReadAxis(r, axes[i], "axes[" + std::to_string(i) + "]");
      const std::string npath = "axes[" + std::to_string(i) + "].name";
      for (const char* reserved : {"id", "seed", "status"}) {
        if (axis.name == reserved)
          r.Fail(axes[i]["name"], npath,
                 "'" + axis.name + "' is a sweep.csv column of its own; pick another name");
      }
      for (const auto& other : s.axes) {
        if (other.name == axis.name)
          r.Fail(axes[i]["name"], npath, "axis '" + axis.name + "' appears twice");
      }
      s.axes.push_back(std::move(axis));
    }
  }

  if (const YAML::Node curves = root["curves"]) {
    if (!curves.IsSequence()) r.Fail(curves, "curves", "expected a list of curves");
    const auto is_axis = [&](const std::string& n) {
      return std::any_of(s.axes.begin(), s.axes.end(),
                         [&](const SweepAxis& a) { return a.name == n; });
    };
    std::vector<std::string> axis_names;
    for (const auto& a : s.axes) axis_names.push_back(a.name);
    for (size_t i = 0; i < curves.size(); ++i) {
      const std::string cpath = "curves[" + std::to_string(i) + "]";
      const YAML::Node c = curves[i];
      r.CheckKeys(c, cpath, {"name", "x", "y", "group", "x_scale", "y_scale", "title", "where"});
      SweepCurve curve;
      curve.x = r.Text(c, "x", cpath);
      curve.y = r.Text(c, "y", cpath);
      curve.name = r.Text(c, "name", cpath, curve.y + "_vs_" + curve.x);
      curve.title = r.Text(c, "title", cpath, curve.y + " vs " + curve.x);
      curve.group = TextList(r, c["group"], cpath + ".group");
      static const std::vector<std::string> x_scales = {"auto", "linear", "symlog", "categorical"};
      std::vector<std::pair<std::string, int>> x_choices;
      for (size_t k = 0; k < x_scales.size(); ++k)
        x_choices.emplace_back(x_scales[k], static_cast<int>(k));
      if (c["x_scale"])
        curve.x_scale =
            x_scales[static_cast<size_t>(r.ChoiceAt(c["x_scale"], cpath + ".x_scale", x_choices))];
      if (c["y_scale"])
        curve.y_log =
            r.ChoiceAt(c["y_scale"], cpath + ".y_scale", {{"linear", 0}, {"log", 1}}) == 1;
      const auto unknown_axis = [&](const YAML::Node& at, const std::string& kpath,
                                    const std::string& n) {
        r.Fail(at, kpath, config::UnknownName("axis '" + n + "'", n, axis_names, "axes"));
      };
      if (!is_axis(curve.x)) unknown_axis(c["x"], cpath + ".x", curve.x);
      for (const auto& g : curve.group) {
        if (!is_axis(g)) unknown_axis(c["group"], cpath + ".group", g);
      }
      if (const YAML::Node w = c["where"]) {
        if (!w.IsMap())
          r.Fail(w, cpath + ".where",
                 "expected a map of axis names to values, e.g. {tracker: articulated}");
        for (const auto& kv : w) {
          const std::string axis = kv.first.as<std::string>();
          const std::string wpath = cpath + ".where." + axis;
          if (!is_axis(axis)) unknown_axis(kv.first, wpath, axis);
          const std::string value = kv.second.IsScalar() ? kv.second.Scalar() : "";
          const SweepAxis& a = *std::find_if(s.axes.begin(), s.axes.end(),
                                             [&](const SweepAxis& x) { return x.name == axis; });
          std::vector<std::string> labels;
          for (const auto& v : a.values) labels.push_back(v.label);
          if (std::find(labels.begin(), labels.end(), value) == labels.end()) {
            r.Fail(kv.second, wpath,
                   config::UnknownName("value '" + value + "'", value, labels,
                                       "values of axis '" + axis + "'"));
          }
          curve.where.emplace_back(axis, value);
        }
      }
      for (char& ch : curve.name) {
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.')
          ch = '_';
      }
      for (const auto& other : s.curves) {
        if (other.name == curve.name) {
          r.Fail(c, cpath,
                 "two curves are named '" + curve.name + "' (their PNG): give one a `name`");
        }
      }
      s.curves.push_back(curve);
    }
  }

  if (const YAML::Node reg = root["regression"]) {
    r.CheckKeys(reg, "regression", {"baseline", "tolerances"});
    RegressionSpec spec;
    const std::string b = r.Text(reg, "baseline", "regression");
    spec.baseline = fs::path(b).is_absolute() ? b : (dir / b).lexically_normal().string();
    if (const YAML::Node tols = reg["tolerances"]) {
      if (!tols.IsMap())
        r.Fail(tols, "regression.tolerances", "expected a map of metric to {abs, rel}");
      for (const auto& kv : tols) {
        const std::string metric = kv.first.as<std::string>();
        const std::string tpath = "regression.tolerances." + metric;
        static const std::vector<config::Field<Tolerance>> tolerance_fields = {
            config::Number("abs", &Tolerance::abs, config::Range::AtLeast(0)),
            config::Number("rel", &Tolerance::rel, config::Range::AtLeast(0)),
        };
        Tolerance t;
        t.abs = 0;
        t.rel = 0;
        config::ReadFields(kv.second, r, tpath, tolerance_fields, t);
        spec.tolerances.emplace_back(metric, t);
      }
    }
    s.regression = spec;
  }
  return s;
}

std::vector<SweepRun> ExpandGrid(const SweepSpec& spec) {
  // A grid is run, one process per run: more than a million runs is a typo, not a sweep.
  constexpr size_t kMaxRuns = 1000000;
  const auto too_many = [&] {
    throw std::invalid_argument(
        spec.file + ": the grid (repetitions x the values of every axis) has more than " +
        std::to_string(kMaxRuns) + " runs");
  };
  if (spec.repetitions < 1) {
    throw std::invalid_argument(spec.file + ": repetitions: expected >= 1, got " +
                                std::to_string(spec.repetitions));
  }
  size_t total = static_cast<size_t>(spec.repetitions);
  if (total > kMaxRuns) too_many();
  for (const auto& a : spec.axes) {
    total *= a.values.size();
    if (total > kMaxRuns) too_many();
  }
  if (static_cast<long long>(spec.base_seed) + spec.repetitions - 1 >
      std::numeric_limits<int>::max()) {
    throw std::invalid_argument(spec.file +
                                ": base_seed + repetitions - 1 exceeds the largest seed, " +
                                std::to_string(std::numeric_limits<int>::max()));
  }
  const int width =
      std::max<int>(3, static_cast<int>(std::to_string(total > 0 ? total - 1 : 0).size()));
  std::vector<SweepRun> runs;
  runs.reserve(total);
  for (size_t k = 0; k < total; ++k) {
    SweepRun run;
    run.index = static_cast<int>(k);
    const int rep = static_cast<int>(k % static_cast<size_t>(spec.repetitions));
    size_t rest = k / static_cast<size_t>(spec.repetitions);
    std::vector<size_t> pick(spec.axes.size());
    for (size_t a = spec.axes.size(); a-- > 0;) {  // the last axis varies fastest
      pick[a] = rest % spec.axes[a].values.size();
      rest /= spec.axes[a].values.size();
    }
    std::string id = std::to_string(k);
    id = std::string(
             static_cast<size_t>(width) - std::min<size_t>(id.size(), static_cast<size_t>(width)),
             '0') +
         id;
    run.sets = spec.set;
    for (size_t a = 0; a < spec.axes.size(); ++a) {
      const SweepAxisValue& v = spec.axes[a].values[pick[a]];
      run.axis_values.push_back(v.label);
      run.sets.insert(run.sets.end(), v.sets.begin(), v.sets.end());
      id += "-" + Slug(v.label);
    }
    run.seed = spec.base_seed + rep;
    run.sets.emplace_back("seed", std::to_string(run.seed));
    run.id = id + "-s" + std::to_string(run.seed);
    runs.push_back(std::move(run));
  }
  return runs;
}

Shard ParseShard(const std::string& text) {
  const auto fail = [&] {
    throw std::invalid_argument("--shard: expected I/N with 1 <= I <= N (e.g. 3/16), got '" + text +
                                "'");
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos) fail();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 8 && std::all_of(s.begin(), s.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
  };
  if (!digits(a) || !digits(b)) fail();
  Shard s{std::stoi(a), std::stoi(b)};
  if (s.count < 1 || s.index < 1 || s.index > s.count) fail();
  return s;
}

}  // namespace armsight::harness
