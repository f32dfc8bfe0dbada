// The resolved value of every key of a schema, and where each came from. Values are layered:
// defaults, then presets and INI files, then the command line (see cli/options.h); each
// set() parses and validates at once, so a bad value is reported with its origin (file and
// line, or "command line") and never reaches a run. to_ini() writes the whole resolved
// configuration, which every result file stores as its `config` attribute.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/key_spec.h"
#include "core/config/schema.h"

namespace uavmarl::config {

inline constexpr std::string_view kDefaultOrigin = "default";
inline constexpr std::string_view kCommandLineOrigin = "command line";

class Config {
 public:
  // Every key at its default. The schema is copied (and shared between copies of the
  // Config), so keys declared on `schema` afterwards are not part of this Config.
  explicit Config(Schema schema);

  const Schema& schema() const { return *schema_; }

  // Parses `text` for `key` (a full name, e.g. "fleet.size") and stores it. Throws
  // UsageError for an unknown key (with close matches) or a bad value; both messages name
  // `origin` ("experiments/x.ini:12", "command line").
  void set(std::string_view key, std::string_view text, std::string_view origin);

  // Typed getters. Throw std::invalid_argument for a key the schema lacks or a getter that
  // does not fit the key's type (programming errors). get_int and get_count read integer
  // and count keys; get_real also reads them as doubles; get_string reads string and choice.
  int get_int(std::string_view key) const;
  std::int64_t get_count(std::string_view key) const;
  double get_real(std::string_view key) const;
  bool get_bool(std::string_view key) const;
  const std::string& get_string(std::string_view key) const;
  // The typed value, whatever its type (int64 for integer and count keys).
  const Value& value(std::string_view key) const;
  // The value as INI text, whatever its type ("8", "0.2", "true").
  std::string get_text(std::string_view key) const;

  // Where the value came from: "default", "preset paper-table:9", "x.ini:3", "command line".
  const std::string& origin(std::string_view key) const;
  bool is_default(std::string_view key) const { return origin(key) == kDefaultOrigin; }

  // The whole configuration as INI text: sections in declaration order, every key, with a
  // comment line per key (help, unit) when `with_comments`. Read back into a Config of the
  // same schema it gives equal values.
  std::string to_ini(bool with_comments = true) const;

  // Same keys and same values (origins are not compared).
  friend bool operator==(const Config& a, const Config& b);

 private:
  const KeySpec& spec_at(std::size_t index) const { return schema_->keys()[index]; }
  std::size_t checked_index(std::string_view key) const;
  std::size_t typed_index(std::string_view key, std::initializer_list<KeyType> types) const;

  std::shared_ptr<const Schema> schema_;
  std::vector<Value> values_;  // by schema index
  std::vector<std::string> origins_;
};

}  // namespace uavmarl::config
