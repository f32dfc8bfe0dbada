#include "core/sweep/axis.h"

#include <algorithm>
#include <cctype>

#include "core/config/value_text.h"
#include "core/error.h"

namespace uavmarl::sweep {
namespace {

std::string trimmed(std::string_view text) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return std::string(text);
}

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(separator, start);
    parts.push_back(trimmed(text.substr(start, end - start)));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::string origin_of(std::string_view where) { return std::string(where); }

// The items of LIST, refusing an empty list and empty items.
std::vector<std::string> list_items(const config::KeySpec& spec, std::string_view list,
                                    std::string_view where) {
  if (trimmed(list).empty()) {
    throw UsageError(std::string(where) + ": the list of " + spec.name +
                     " values is empty; give one or more values separated by commas "
                     "(e.g. 4,8,12)");
  }
  const char separator = list.find('|') != std::string_view::npos ? '|' : ',';
  std::vector<std::string> items = split(list, separator);
  for (const std::string& item : items) {
    if (item.empty()) {
      throw UsageError(std::string(where) + ": the list '" + std::string(list) + "' of " +
                       spec.name + " values has an empty item");
    }
  }
  return items;
}

std::string canonical(const config::KeySpec& spec, std::string_view item, std::string_view where) {
  return config::format_value(config::parse_value(spec, item, origin_of(where)), spec.type);
}

void refuse_repeats(const config::KeySpec& spec, const std::vector<std::string>& values,
                    std::string_view where) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (std::find(values.begin(), values.begin() + i, values[i]) != values.begin() + i) {
      throw UsageError(std::string(where) + ": " + spec.name + " value '" + values[i] +
                       "' is listed twice");
    }
  }
}

bool all_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
  });
}

// "0-4" as its values, if ITEM is such a range.
bool expand_range(const config::KeySpec& spec, const std::string& item, std::string_view where,
                  std::vector<std::string>& values) {
  const size_t dash = item.find('-');
  if (dash == 0 || dash == std::string::npos) return false;
  const std::string first_text = trimmed(item.substr(0, dash));
  const std::string last_text = trimmed(item.substr(dash + 1));
  if (!all_digits(first_text) || !all_digits(last_text)) {
    throw UsageError(std::string(where) + ": '" + item + "' is not a range of " + spec.name +
                     " values; write FIRST-LAST with whole numbers, e.g. 0-4");
  }
  const auto first = config::parse_value(spec, first_text, origin_of(where));
  const auto last = config::parse_value(spec, last_text, origin_of(where));
  const int64_t from = std::get<int64_t>(first), to = std::get<int64_t>(last);
  if (from > to) {
    throw UsageError(std::string(where) + ": the range '" + item + "' of " + spec.name +
                     " values is empty (its first value is above its last)");
  }
  for (int64_t v = from; v <= to; ++v) values.push_back(canonical(spec, std::to_string(v), where));
  return true;
}

}  // namespace

std::vector<std::string> parse_values(const config::KeySpec& spec, std::string_view list,
                                      std::string_view where) {
  std::vector<std::string> values;
  for (const std::string& item : list_items(spec, list, where)) {
    values.push_back(canonical(spec, item, where));
  }
  refuse_repeats(spec, values, where);
  return values;
}

std::vector<std::string> parse_seed_values(const config::KeySpec& spec, std::string_view list,
                                           std::string_view where) {
  std::vector<std::string> values;
  for (const std::string& item : list_items(spec, list, where)) {
    if (!expand_range(spec, item, where, values)) values.push_back(canonical(spec, item, where));
  }
  refuse_repeats(spec, values, where);
  return values;
}

Axis parse_axis(const config::Schema& schema, std::string_view text, std::string_view where) {
  const size_t equals = text.find('=');
  if (equals == std::string_view::npos) {
    throw UsageError(std::string(where) + ": '" + std::string(text) +
                     "' is not an axis; write KEY=V1,V2 (e.g. ppo.lr=1e-3,3e-4)");
  }
  Axis axis;
  axis.key = trimmed(text.substr(0, equals));
  const config::KeySpec* spec = schema.find(axis.key);
  if (!spec) {
    throw UsageError(std::string(where) + ": unknown key '" + axis.key + "' in axis '" +
                     std::string(text) + "'" + schema.suggest_for_unknown(axis.key));
  }
  axis.values = parse_values(*spec, text.substr(equals + 1), std::string(where) + " " + axis.key);
  return axis;
}

std::vector<Axis> parse_axis_list(const config::Schema& schema, std::string_view text,
                                  std::string_view where) {
  std::vector<Axis> axes;
  std::string word;
  const auto flush = [&] {
    if (!word.empty()) axes.push_back(parse_axis(schema, word, where));
    word.clear();
  };
  for (const char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ';') {
      flush();
    } else {
      word += c;
    }
  }
  flush();
  return axes;
}

std::string format_axis(const Axis& axis) {
  const bool commas = std::any_of(axis.values.begin(), axis.values.end(),
                                  [](const auto& v) { return v.find(',') != std::string::npos; });
  std::string text = axis.key + "=";
  for (size_t i = 0; i < axis.values.size(); ++i) {
    if (i > 0) text += commas ? "|" : ",";
    text += axis.values[i];
  }
  return text;
}

}  // namespace uavmarl::sweep
