#pragma once
/// @file One way to declare a settable field of a config struct: its YAML key (in the user's
/// units, "max_step_deg"), the member it sets (nested members too), the unit conversion (the
/// member holds the YAML value x scale: degrees at the edge, radians inside) and its range (or
/// the names of an enum). The same declaration reads the YAML (config/yaml_fields.hpp) and
/// validates the struct (Validate below), so a key, its unit and its range are written once:
///
///   const std::vector<config::Field<ArticulatedConfig>>& ArticulatedFields() {
///     using A = ArticulatedConfig;
///     static const std::vector<config::Field<A>> f = {
///         config::Integer("max_iterations", &A::max_iterations, config::Range::Closed(1, 10000)),
///         config::Angle("max_step_deg", &A::max_step_rad, config::Range::Above(0)),
///         config::Choice("loss", &A::loss,
///                        {{"huber", RobustLoss::kHuber}, {"tukey", RobustLoss::kTukey}}),
///     };
///     return f;
///   }
///   void ArticulatedConfig::ValidateOrThrow() const {
///     config::Validate(*this, ArticulatedFields(), "articulated.");
///   }

#include "config/check.hpp"
#include "config/range.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace armsight::config {

constexpr double kDegree = 3.14159265358979323846 / 180.0;  ///< rad per degree

enum class FieldKind { kNumber, kInteger, kBool, kChoice, kText, kTextList };

/// What a field is, without its struct.
struct FieldSpec {
  std::string key;
  FieldKind kind = FieldKind::kNumber;
  Range range;                                       ///< kNumber, kInteger: in the key's units
  double scale = 1;                                  ///< member value = YAML value x scale
  std::vector<std::pair<std::string, int>> choices;  ///< kChoice: name -> value
  bool required = false;
  size_t min_count = 0;  ///< kTextList: at least this many names
};

template <typename C>
struct Field : FieldSpec {
  std::function<double(const C&)> get;  ///< numbers, integers, flags, choices (as their value)
  std::function<void(C&, double)> set;
  std::function<std::vector<std::string>(const C&)> get_texts;  ///< kText (one), kTextList
  std::function<void(C&, const std::vector<std::string>&)> set_texts;

  /// The same field, required in YAML.
  Field Required() const {
    Field f = *this;
    f.required = true;
    return f;
  }
};

template <typename C, typename T>
Field<C> Number(std::string key, T C::*member, Range range, double scale = 1) {
  Field<C> f;
  f.key = std::move(key);
  f.kind = FieldKind::kNumber;
  f.range = range;
  f.scale = scale;
  f.get = [member](const C& c) { return static_cast<double>(c.*member); };
  f.set = [member](C& c, double v) { c.*member = static_cast<T>(v); };
  return f;
}

/// Degrees in YAML (the key ends in _deg, _deg_s, ...), radians in the member; `range` in degrees.
template <typename C>
Field<C> Angle(std::string key, double C::*member, Range range) {
  return Number(std::move(key), member, range, kDegree);
}

template <typename C>
Field<C> Integer(std::string key, int C::*member, Range range) {
  Field<C> f = Number(std::move(key), member, range);
  f.kind = FieldKind::kInteger;
  return f;
}

template <typename C>
Field<C> Flag(std::string key, bool C::*member) {
  Field<C> f;
  f.key = std::move(key);
  f.kind = FieldKind::kBool;
  f.get = [member](const C& c) { return c.*member ? 1.0 : 0.0; };
  f.set = [member](C& c, double v) { c.*member = v != 0; };
  return f;
}

/// An enum (or any member) set from one of a fixed list of names.
template <typename C, typename E>
Field<C> Choice(std::string key, E C::*member,
                const std::vector<std::pair<std::string, E>>& names) {
  Field<C> f;
  f.key = std::move(key);
  f.kind = FieldKind::kChoice;
  for (const auto& [name, value] : names) f.choices.emplace_back(name, static_cast<int>(value));
  f.get = [member](const C& c) { return static_cast<double>(static_cast<int>(c.*member)); };
  f.set = [member](C& c, double v) { c.*member = static_cast<E>(static_cast<int>(v)); };
  return f;
}

template <typename C>
Field<C> Text(std::string key, std::string C::*member) {
  Field<C> f;
  f.key = std::move(key);
  f.kind = FieldKind::kText;
  f.get_texts = [member](const C& c) { return std::vector<std::string>{c.*member}; };
  f.set_texts = [member](C& c, const std::vector<std::string>& v) { c.*member = v.at(0); };
  return f;
}

template <typename C>
Field<C> TextList(std::string key, std::vector<std::string> C::*member, size_t min_count) {
  Field<C> f;
  f.key = std::move(key);
  f.kind = FieldKind::kTextList;
  f.min_count = min_count;
  f.get_texts = [member](const C& c) { return c.*member; };
  f.set_texts = [member](C& c, const std::vector<std::string>& v) { c.*member = v; };
  return f;
}

/// The fields of a nested struct `C::*sub` as fields of C (same keys, in the same YAML map).
template <typename C, typename S>
std::vector<Field<C>> Nested(S C::*sub, const std::vector<Field<S>>& fields) {
  std::vector<Field<C>> out;
  for (const Field<S>& s : fields) {
    Field<C> f;
    static_cast<FieldSpec&>(f) = s;
    if (s.get) f.get = [sub, g = s.get](const C& c) { return g(c.*sub); };
    if (s.set) f.set = [sub, st = s.set](C& c, double v) { st(c.*sub, v); };
    if (s.get_texts) f.get_texts = [sub, g = s.get_texts](const C& c) { return g(c.*sub); };
    if (s.set_texts)
      f.set_texts = [sub, st = s.set_texts](C& c, const std::vector<std::string>& v) {
        st(c.*sub, v);
      };
    out.push_back(std::move(f));
  }
  return out;
}

/// `a` then `b`.
template <typename C>
std::vector<Field<C>> Concat(std::vector<Field<C>> a, const std::vector<Field<C>>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The YAML keys of `fields`, in order.
template <typename C>
std::vector<std::string> Keys(const std::vector<Field<C>>& fields) {
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.push_back(f.key);
  return keys;
}

/// Checks one field's value (numbers and integers against the range; text lists against their
/// minimum count). Throws ConfigError "PREFIX.KEY: expected RANGE, got VALUE" in the key's units.
void ValidateField(const FieldSpec& spec, double value, size_t text_count,
                   const std::string& prefix);

/// Checks every field of `c` in declaration order; `prefix` names the section ("articulated.").
template <typename C>
void Validate(const C& c, const std::vector<Field<C>>& fields, const std::string& prefix) {
  for (const Field<C>& f : fields) {
    const bool texts = f.kind == FieldKind::kText || f.kind == FieldKind::kTextList;
    ValidateField(f, texts ? 0.0 : f.get(c), texts ? f.get_texts(c).size() : 0, prefix);
  }
}

}  // namespace armsight::config
