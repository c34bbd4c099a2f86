#pragma once
// A component's parameters as one typed struct: the struct's member initialisers are the
// defaults, and a ParameterBinding next to it names each key, its doc and its bounds once. The
// binding gives the schema (validation, `thicket list`, docs/config-reference.md, with every
// default written from the struct) and reads a validated section back into the struct, so a
// default cannot differ between the docs, the validation and the code.
//
//   struct DragParameters { double scale = 1.0; };
//   ParameterBinding<DragParameters> drag_binding() {
//     ParameterBinding<DragParameters> binding("drag", "Stokes drag");
//     binding.real(&DragParameters::scale, "scale", "factor on the drag").greater_than(0.0);
//     return binding;
//   }
//   ... binding.schema() ... binding.read(settings) ...
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/parameter_schema.hpp"
#include "thicket/framework/settings.hpp"

namespace thicket {

// The YAML text of a default from its value: the shortest text that reads back as the same
// number, powers of ten from 1e3 up and 1e-3 down written as 1eN ("1e4", "1e-3", "0.05").
[[nodiscard]] std::string default_text(double value);
[[nodiscard]] std::string default_text(std::int64_t value);
[[nodiscard]] std::string default_text(bool value);
[[nodiscard]] std::string default_text(const std::vector<double>& values);  // "[1, 1.4]"
[[nodiscard]] std::string default_text(const Vec3& value);                  // "[0, 0, 0]"

template <class Values>
class ParameterBinding {
 public:
  ParameterBinding(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  // Each binds `key` to a member; the default is the member's value in a default-made Values
  // (a key declared .is_required() afterwards has none). They return the declared spec for the
  // chained bounds (.greater_than(0.0), ...).
  ParameterSpec& real(double Values::*member, std::string key, std::string doc) {
    return bind(declare(std::move(key), ParameterType::real, std::move(doc)).defaults_to(default_text(defaults().*member)),
                [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.real(k); });
  }
  ParameterSpec& integer(std::int64_t Values::*member, std::string key, std::string doc) {
    return bind(
        declare(std::move(key), ParameterType::integer, std::move(doc)).defaults_to(default_text(defaults().*member)),
        [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.integer(k); });
  }
  ParameterSpec& flag(bool Values::*member, std::string key, std::string doc) {
    return bind(
        declare(std::move(key), ParameterType::boolean, std::move(doc)).defaults_to(default_text(defaults().*member)),
        [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.boolean(k); });
  }
  ParameterSpec& text(std::string Values::*member, std::string key, std::string doc) {
    return bind(declare(std::move(key), ParameterType::text, std::move(doc)).defaults_to(defaults().*member),
                [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.text(k); });
  }
  ParameterSpec& reals(std::vector<double> Values::*member, std::string key, std::string doc) {
    const std::vector<double>& initial = defaults().*member;
    ParameterSpec spec = declare(std::move(key), ParameterType::real_list, std::move(doc));
    if (!initial.empty()) spec.defaults_to(default_text(initial));
    return bind(std::move(spec), [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.reals(k); });
  }
  ParameterSpec& vector3(Vec3 Values::*member, std::string key, std::string doc) {
    return bind(
        declare(std::move(key), ParameterType::vector3, std::move(doc)).defaults_to(default_text(defaults().*member)),
        [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.vector3(k); });
  }
  // One word of `words`, read into the enum value it names.
  // (`Owner`: Values or a base of it, whose members Values has.)
  template <class Enum, class Owner>
  ParameterSpec& choice(Enum Owner::*owner_member, std::string key, std::string doc,
                        std::vector<std::pair<std::string, Enum>> words) {
    static_assert(std::is_base_of_v<Owner, Values>, "the member must be one of Values");
    Enum Values::*member = owner_member;
    std::vector<std::string> names;
    std::string initial;
    for (const auto& [word, value] : words) {
      names.push_back(word);
      if (value == defaults().*member) initial = word;
    }
    if (initial.empty()) throw std::logic_error("ParameterBinding: the default of '" + key + "' is not one of its words");
    return bind(declare(std::move(key), ParameterType::choice, std::move(doc)).one_of(names).defaults_to(initial),
                [member, words](const Settings& s, const std::string& k, Values& v) {
                  const std::string word = s.text(k);
                  for (const auto& [name, value] : words) {
                    if (name == word) v.*member = value;
                  }
                });
  }
  // A number or the word `auto`: a number sets *value, `auto` sets *automatic (and leaves *value).
  ParameterSpec& real_or_auto(double Values::*value, bool Values::*automatic, std::string key, std::string doc) {
    const Values& initial = defaults();
    return bind(declare(std::move(key), ParameterType::real_or_auto, std::move(doc))
                    .defaults_to(initial.*automatic ? "auto" : default_text(initial.*value)),
                [value, automatic](const Settings& s, const std::string& k, Values& v) {
                  v.*automatic = s.is_auto(k);
                  if (!(v.*automatic)) v.*value = s.real(k);
                });
  }
  // A key without a default: absent, the member stays empty.
  ParameterSpec& optional_real(std::optional<double> Values::*member, std::string key, std::string doc) {
    return bind(declare(std::move(key), ParameterType::real, std::move(doc)),
                [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.real(k); });
  }
  // A key without a default into a plain number: absent, the member keeps the struct's value
  // (for a value that means "not given", e.g. a dashpot of 0).
  ParameterSpec& real_if_given(double Values::*member, std::string key, std::string doc) {
    return bind(declare(std::move(key), ParameterType::real, std::move(doc)),
                [member](const Settings& s, const std::string& k, Values& v) { v.*member = s.real(k); });
  }
  // A nested section bound to its own struct: absent (no default), the member stays empty.
  template <class Part>
  ParameterSpec& section(std::optional<Part> Values::*member, const ParameterBinding<Part>& part, std::string key,
                         std::string doc) {
    return bind(declare(std::move(key), ParameterType::section, std::move(doc)).of(part.schema()),
                [member, part](const Settings& s, const std::string& k, Values& v) { v.*member = part.read(s.section(k)); });
  }
  // A nested section that is always there (default {}: every key of it at its default).
  template <class Part>
  ParameterSpec& section(Part Values::*member, const ParameterBinding<Part>& part, std::string key, std::string doc) {
    return bind(declare(std::move(key), ParameterType::section, std::move(doc)).of(part.schema()).defaults_to("{}"),
                [member, part](const Settings& s, const std::string& k, Values& v) { v.*member = part.read(s.section(k)); });
  }
  void exactly_one_of(std::vector<std::string> keys) { exactly_one_.push_back(std::move(keys)); }
  void at_most_one_of(std::vector<std::string> keys) { at_most_one_.push_back(std::move(keys)); }

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& doc() const { return doc_; }
  [[nodiscard]] std::shared_ptr<const ParameterSchema> schema() const {
    auto schema = std::make_shared<ParameterSchema>(name_, doc_);
    for (const ParameterSpec& spec : specs_) schema->add(spec);
    for (const auto& group : exactly_one_) schema->exactly_one_of(group);
    for (const auto& group : at_most_one_) schema->at_most_one_of(group);
    return schema;
  }
  // The struct of a section validated against schema(): every key present (given or filled
  // from its default) read into its member, the others left at the struct's defaults.
  [[nodiscard]] Values read(const Settings& settings) const {
    Values values{};
    for (std::size_t k = 0; k < specs_.size(); ++k) {
      if (settings.has(specs_[k].name)) readers_[k](settings, specs_[k].name, values);
    }
    return values;
  }

 private:
  using Reader = std::function<void(const Settings&, const std::string&, Values&)>;
  static const Values& defaults() {
    static const Values initial{};  // immutable: the struct's member initialisers
    return initial;
  }
  ParameterSpec& bind(ParameterSpec spec, Reader reader) {
    specs_.push_back(std::move(spec));
    readers_.push_back(std::move(reader));
    return specs_.back();
  }

  std::string name_;
  std::string doc_;
  std::deque<ParameterSpec> specs_;  // a deque: the references bind() returns stay valid
  std::vector<Reader> readers_;
  std::vector<std::vector<std::string>> exactly_one_;
  std::vector<std::vector<std::string>> at_most_one_;
};

}  // namespace thicket
