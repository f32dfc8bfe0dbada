// Keys bound to the fields of a settings struct: one list gives the declarations (with
// each default read from the struct, so it is written once, in the struct), the read of a
// resolved Config into the struct, and the write back. The environment keys
// (core/env/env_keys.cpp), the training keys (core/train/train_keys.cpp) and every
// algorithm's keys (algorithms/*/..._config.cpp) are declared this way.
//
// A binding's KeySpec is declared without its section and without a default:
//   FieldBindings<PpoConfig> b;
//   b.bind(real_field("lr", "", "Adam learning rate").above(0), &PpoConfig::lr);
//   b.declare(schema, "ppo", PpoConfig{});      // ppo.lr, default PpoConfig{}.lr
//   PpoConfig c = b.read(config, "ppo");
// Fields of type int, int64_t, double, bool and std::string convert themselves; others
// (enums, lists) bind with a codec: an object with to_value(const T&) -> Value and
// from_value(const Value&, const std::string& key) -> T, which may throw UsageError
// naming KEY.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/config/config.h"
#include "core/config/key_spec.h"
#include "core/config/schema.h"
#include "core/config/value_text.h"

namespace uavmarl::config {

// The built-in conversions.
template <class T>
struct PlainCodec {
  Value to_value(const T& field) const {
    if constexpr (std::is_same_v<T, int>) {
      return std::int64_t{field};
    } else {
      return field;
    }
  }
  T from_value(const Value& value, const std::string&) const {
    if constexpr (std::is_same_v<T, int>) {
      return static_cast<int>(std::get<std::int64_t>(value));  // the schema checked the range
    } else {
      return std::get<T>(value);
    }
  }
};

// A choice key over an enum: WORDS[i] is the word of VALUES[i].
template <class E>
struct ChoiceCodec {
  std::vector<std::pair<E, std::string>> words;
  Value to_value(const E& field) const {
    for (const auto& [value, word] : words) {
      if (value == field) return word;
    }
    return words.front().second;  // unreachable for a field set from this codec
  }
  E from_value(const Value& value, const std::string&) const {
    const auto& text = std::get<std::string>(value);
    for (const auto& [e, word] : words) {
      if (word == text) return e;
    }
    return words.front().first;  // the schema admits only the listed words
  }
};

// Declarations without a section or a default: the binding supplies both.
inline KeySpec integer_field(std::string name, std::string unit, std::string help) {
  return integer_key(std::move(name), 0, std::move(unit), std::move(help));
}
inline KeySpec count_field(std::string name, std::string unit, std::string help) {
  return count_key(std::move(name), 0, std::move(unit), std::move(help));
}
inline KeySpec real_field(std::string name, std::string unit, std::string help) {
  return real_key(std::move(name), 0.0, std::move(unit), std::move(help));
}
inline KeySpec bool_field(std::string name, std::string help) {
  return bool_key(std::move(name), false, std::move(help));
}
inline KeySpec string_field(std::string name, std::string help) {
  return string_key(std::move(name), "", std::move(help));
}
inline KeySpec choice_field(std::string name, std::vector<std::string> choices, std::string help) {
  std::string first = choices.front();
  return choice_key(std::move(name), std::move(first), std::move(choices), std::move(help));
}

template <class Settings>
class FieldBindings {
 public:
  template <class T, class Codec = PlainCodec<T>>
  FieldBindings& bind(KeySpec spec, T Settings::*member, Codec codec = {}) {
    return bind_access(
        std::move(spec), [member](auto& s) -> auto& { return s.*member; }, codec);
  }

  // A field reached through ACCESS(s), which returns a reference to it for a const or a
  // mutable Settings (a nested struct's member, an array element).
  template <class Access,
            class Codec = PlainCodec<std::remove_cvref_t<std::invoke_result_t<Access, Settings&>>>>
  FieldBindings& bind_access(KeySpec spec, Access access, Codec codec = {}) {
    entries_.push_back({std::move(spec),
                        [access, codec](const Settings& s) { return codec.to_value(access(s)); },
                        [access, codec](Settings& s, const Value& v, const std::string& key) {
                          access(s) = codec.from_value(v, key);
                        }});
    return *this;
  }

  // Adds every key as SECTION.NAME (NAME alone where SECTION is empty) with DEFAULTS' value.
  void declare(Schema& schema, std::string_view section, const Settings& defaults) const {
    for (const Entry& e : entries_) {
      KeySpec spec = e.spec;
      spec.name = full_name(section, spec.name);
      spec.default_value = e.get(defaults);
      schema.add(std::move(spec));
    }
  }

  // Every bound field of START read from CONFIG, whose schema holds the keys.
  Settings read(const Config& config, std::string_view section, Settings start = {}) const {
    for (const Entry& e : entries_) {
      const std::string key = full_name(section, e.spec.name);
      e.set(start, config.value(key), key);
    }
    return start;
  }

  // Sets every key of CONFIG from S (origin ORIGIN): the inverse of read().
  void write(Config& config, std::string_view section, const Settings& s,
             std::string_view origin) const {
    for (const Entry& e : entries_) {
      config.set(full_name(section, e.spec.name), format_value(e.get(s), e.spec.type), origin);
    }
  }

  // VISIT(spec, value) for every key, SPEC named in SECTION, VALUE S's field.
  template <class Visit>
  void for_each_value(std::string_view section, const Settings& s, Visit&& visit) const {
    for (const Entry& e : entries_) {
      KeySpec spec = e.spec;
      spec.name = full_name(section, spec.name);
      visit(spec, e.get(s));
    }
  }

  // S's value of the key NAME (as bound, without its section); throws
  // std::invalid_argument for a name not bound (a programming error).
  Value value_of(std::string_view name, const Settings& s) const {
    for (const Entry& e : entries_) {
      if (e.spec.name == name) return e.get(s);
    }
    throw std::invalid_argument("no bound key '" + std::string(name) + "'");
  }

  // The declaration of each key, section-less, in binding order.
  std::vector<KeySpec> specs() const {
    std::vector<KeySpec> out;
    for (const Entry& e : entries_) out.push_back(e.spec);
    return out;
  }

 private:
  struct Entry {
    KeySpec spec;
    std::function<Value(const Settings&)> get;
    std::function<void(Settings&, const Value&, const std::string&)> set;
  };
  static std::string full_name(std::string_view section, const std::string& name) {
    return section.empty() ? name : std::string(section) + "." + name;
  }
  std::vector<Entry> entries_;
};

}  // namespace uavmarl::config
